# rehab_reporting: reports and exports of measured sessions (the PDF report adds QtGui).
add_library(rehab_reporting STATIC
    include/rehab/reporting/range_summary_csv.h
    src/range_summary_csv.cpp
)
add_library(Rehab::Reporting ALIAS rehab_reporting)
# The file exports (CSV, raw CSV, BVH, C3D, OpenSim) of plain session data (export_data.h).
target_sources(rehab_reporting PRIVATE
    include/rehab/reporting/export_data.h
    include/rehab/reporting/csv_export.h
    include/rehab/reporting/bvh_writer.h
    include/rehab/reporting/c3d_writer.h
    include/rehab/reporting/opensim_writer.h
    src/export_data.cpp
    src/csv_export.cpp
    src/bvh_writer.cpp
    src/c3d_writer.cpp
    src/opensim_writer.cpp
)
# The PDF report (QtGui: QPainter on QPdfWriter, and the same painting for the preview).
target_sources(rehab_reporting PRIVATE
    include/rehab/reporting/report_content.h
    include/rehab/reporting/report_document.h
    include/rehab/reporting/report_text.h
    include/rehab/reporting/body_sides.h
    include/rehab/reporting/report_headline.h
    src/body_sides.cpp
    src/report_headline.cpp
    src/report_charts.cpp
    src/report_document.cpp
    src/report_document_impl.h
    src/report_layout.cpp
    src/report_layout.h
    src/report_text.cpp
)
target_include_directories(rehab_reporting PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_reporting PUBLIC Rehab::Motion Rehab::MotionIo Qt6::Core Qt6::Gui)
rehab_set_target_options(rehab_reporting)
