add_test(NAME architecture.library_boundaries
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_boundaries.cmake)

add_test(NAME translations.complete
    COMMAND ${CMAKE_COMMAND} -DTS_DIR=${PROJECT_SOURCE_DIR}/translations
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.cmake)

# The boundary check must name a broken rule: each case plants one violation in a small tree of its
# own (a clean motion file beside it) and passes only when the check reports that very line.
# ALSO <file>... writes those files too (empty), e.g. the header a planted include names; EXPECT
# <message> is the report line to expect when it is not "<file>: <text>".
function(rehab_planted_boundary_case name file text)
    cmake_parse_arguments(ARG "" "EXPECT" "ALSO" ${ARGN})
    set(root ${CMAKE_CURRENT_BINARY_DIR}/planted/${name})
    file(REMOVE_RECURSE ${root})
    file(WRITE ${root}/core/motion/src/clean.cpp "#include <cmath>\n")
    foreach(also IN LISTS ARG_ALSO)
        file(WRITE ${root}/${also} "")
    endforeach()
    file(WRITE ${root}/${file} "${text}\n")
    set(expected "${file}: ${text}")
    if(ARG_EXPECT)
        set(expected "${ARG_EXPECT}")
    endif()
    string(REGEX REPLACE "([][.*+?()^$|\\\\])" "\\\\\\1" escaped "${expected}")
    add_test(NAME architecture.catches_${name}
        COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${root}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_boundaries.cmake)
    set_tests_properties(architecture.catches_${name} PROPERTIES
        PASS_REGULAR_EXPRESSION "${escaped}")
endfunction()

rehab_planted_boundary_case(qt_in_motion core/motion/src/body/pose.cpp "#include <QString>")
rehab_planted_boundary_case(qt_in_protocol core/acquisition/protocol/src/node_protocol.cpp
    "#include <QByteArray>")
rehab_planted_boundary_case(qt_module_in_protocol core/acquisition/protocol/include/rehab/acquisition/timeline.h
    "#include <QtCore/qglobal.h>")
rehab_planted_boundary_case(qt_linked_by_protocol core/acquisition/protocol/CMakeLists.txt
    "target_link_libraries(rehab_protocol PUBLIC Qt6::Core)")
rehab_planted_boundary_case(storage_in_acquisition core/acquisition/src/ble.cpp
    "#include \"rehab/storage/database.h\"")
rehab_planted_boundary_case(acquisition_in_storage core/storage/src/db.cpp
    "#include \"rehab/acquisition/timeline.h\"")
rehab_planted_boundary_case(session_in_reporting core/reporting/src/report.cpp
    "#include \"rehab/session/report_data.h\"")
rehab_planted_boundary_case(ui_in_session core/session/src/controller.cpp
    "#include \"rehab/ui/main_window.h\"")
rehab_planted_boundary_case(widgets_in_core core/session/src/pipeline.cpp "#include <QWidget>")
rehab_planted_boundary_case(sql_in_ui ui/src/page.cpp "#include <QSqlQuery>")
rehab_planted_boundary_case(bluetooth_in_ui ui/src/page.cpp "#include <QLowEnergyController>")
rehab_planted_boundary_case(storage_in_new_ui_file ui/src/new_page.cpp
    "#include \"rehab/storage/database.h\"")
# The files that reached storage or acquisition until issue 21 item 2 are held to the rule too.
rehab_planted_boundary_case(storage_in_ui_header ui/include/rehab/ui/workstation_context.h
    "#include \"rehab/storage/database.h\"")
rehab_planted_boundary_case(acquisition_in_ui ui/src/capture_page.cpp
    "#include \"rehab/acquisition/simulated_suit.h\"")
rehab_planted_boundary_case(other_library_in_ui ui/src/page.cpp
    "#include \"rehab/cli/command_table.h\"")
rehab_planted_boundary_case(global_include_directories core/motion/CMakeLists.txt
    "include_directories(/usr/include)")
# The real-time motion core holds no file reader, simulator or evaluation and needs no zlib.
rehab_planted_boundary_case(motion_io_in_motion_core core/motion/src/body/pose.cpp
    "#include \"rehab/motion/broad_trial.h\""
    ALSO core/motion/io/include/rehab/motion/broad_trial.h)
rehab_planted_boundary_case(motion_eval_in_motion_core_header
    core/motion/include/rehab/motion/pose_estimator.h
    "#include \"rehab/motion/broad_evaluation.h\""
    ALSO core/motion/eval/include/rehab/motion/broad_evaluation.h)
rehab_planted_boundary_case(zlib_in_motion_core core/motion/src/fusion/fqa.cpp "#include <zlib.h>")
rehab_planted_boundary_case(zlib_linked_by_motion_core core/motion/CMakeLists.txt
    "target_link_libraries(rehab_motion PRIVATE ZLIB::ZLIB)")
rehab_planted_boundary_case(motion_io_source_in_motion_core core/motion/CMakeLists.txt
    "add_library(rehab_motion STATIC src/body/pose.cpp src/io/broad_trial.cpp)"
    EXPECT "core/motion/CMakeLists.txt: rehab_motion compiles src/io/broad_trial.cpp")
# A widget accessor that no program code calls (tests find widgets by object name, issue 21).
rehab_planted_boundary_case(test_only_accessor_in_ui_header ui/include/rehab/ui/page.h
    "QPushButton* fooButton() const { return m_fooButton; }")
