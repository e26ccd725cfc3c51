# rehab_reporting: reports and exports of measured sessions (the PDF report adds QtGui).
add_library(rehab_reporting STATIC
    include/rehab/reporting/range_summary_csv.h
    src/range_summary_csv.cpp
)
add_library(Rehab::Reporting ALIAS rehab_reporting)
target_include_directories(rehab_reporting PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_reporting PUBLIC Rehab::Motion Qt6::Core)
rehab_set_target_options(rehab_reporting)
