# Tests of rehab_reporting: the range-of-motion CSV export.
rehab_add_gtest(rehab_reporting_tests
    SOURCES
        range_summary_csv_test.cpp
    LIBS Rehab::Reporting Qt6::Core)

# The PDF report: the renderer read back with poppler-utils, and its data read from a database.
# Its own main() makes a QGuiApplication on the offscreen platform (fonts need one).
add_executable(rehab_report_tests report_test_main.cpp report_document_test.cpp
    report_data_test.cpp)
target_include_directories(rehab_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(rehab_report_tests PRIVATE Rehab::Session Rehab::Reporting Qt6::Gui
    GTest::gtest)
rehab_set_target_options(rehab_report_tests)
gtest_discover_tests(rehab_report_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The file exports (BVH, C3D, OpenSim, CSV), each read back by an independent reader in the test.
rehab_add_gtest(rehab_export_format_tests
    SOURCES export_formats_test.cpp
    LIBS Rehab::Reporting Qt6::Core)

# Optional: Blender (Debian's blender package) imports a BVH export (only when it is installed).
find_program(REHAB_BLENDER blender)
if(REHAB_BLENDER AND REHAB_BUILD_PROGRAMS)
    add_test(NAME reporting.bvh_blender_import
        COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/export_blender_test.sh $<TARGET_FILE:rehabmotion-cli>)
    set_tests_properties(reporting.bvh_blender_import PROPERTIES TIMEOUT 300)
endif()
