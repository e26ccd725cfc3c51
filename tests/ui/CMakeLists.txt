# UI tests. They need a QApplication, so each executable has its own main() and links GTest::gtest
# rather than gtest_main; the screenshot tests also need an X server for Qt 3D, hence xvfb-run.
# Qt 3D renders only with an X server here; the offscreen platform plus Qt 3D's OpenGL renderer is
# the combination whose QRenderCapture images are right (the RHI renderer's come out flipped or
# empty).
set(REHAB_UI_XVFB xvfb-run -a -s "-screen 0 1280x800x24")
# The offscreen platform's screen is 800x600 unless told otherwise: the tests' screen is the
# 1280x800 of the clinic laptop the layout is made for, as the X server's is.
set(REHAB_UI_TEST_ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/offscreen-1280x800.json;QT3D_RENDERER=opengl")

add_executable(rehab_ui_skeleton_view_tests skeleton_view_test.cpp)
target_link_libraries(rehab_ui_skeleton_view_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test Qt6::3DCore Qt6::3DRender Qt6::3DExtras)
rehab_set_target_options(rehab_ui_skeleton_view_tests)
add_test(NAME ui.skeleton_view
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_skeleton_view_tests>)
set_tests_properties(ui.skeleton_view PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 120)

# The main window driven by the simulated suit: the skeleton is drawn and moves, a patient is created
# through the dialog, a recording becomes a session in the list.
add_executable(rehab_ui_main_window_tests main_window_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_main_window_tests PRIVATE REHAB_TEST_GUI)
target_link_libraries(rehab_ui_main_window_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test Qt6::3DRender)
rehab_set_target_options(rehab_ui_main_window_tests)
add_test(NAME ui.main_window
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_main_window_tests>)
set_tests_properties(ui.main_window PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 180)

# Calibration in the UI: the "Sensors" dock and the magnetometer calibration dialog fed synthetic
# captures (accepted and stored; refused and nothing stored), and both hooked into the main window.
add_executable(rehab_ui_calibration_tests calibration_ui_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_calibration_tests PRIVATE REHAB_TEST_GUI
    REHAB_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations")
target_link_libraries(rehab_ui_calibration_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test)
rehab_set_target_options(rehab_ui_calibration_tests)
add_test(NAME ui.calibration
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_calibration_tests>)
set_tests_properties(ui.calibration PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 120)

# Replay: a stored session opens from a replay request; a marker click moves the 3D skeleton and
# the chart cursor together; scrubbing and playing at a chosen speed.
add_executable(rehab_ui_replay_page_tests replay_page_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_replay_page_tests PRIVATE REHAB_TEST_GUI)
target_link_libraries(rehab_ui_replay_page_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test Qt6::3DRender)
rehab_set_target_options(rehab_ui_replay_page_tests)
add_test(NAME ui.replay_page
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_replay_page_tests>)
set_tests_properties(ui.replay_page PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 180)

# Settings: the dialog round-trips every field through a temporary settings file, reports a corrupt
# value, refuses a database it cannot open; the About box and the shortcut list. No 3D: offscreen.
add_executable(rehab_ui_settings_dialog_tests settings_dialog_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_settings_dialog_tests PRIVATE REHAB_TEST_GUI)
target_link_libraries(rehab_ui_settings_dialog_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test)
rehab_set_target_options(rehab_ui_settings_dialog_tests)
add_test(NAME ui.settings_dialog COMMAND $<TARGET_FILE:rehab_ui_settings_dialog_tests>)
set_tests_properties(ui.settings_dialog PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)

# Patients: create (a field's message next to the field, corrected), search as you type, edit,
# delete after a confirmation naming what goes (audit entry afterwards), sessions with replay and
# compare requests. Widgets only: offscreen, no X server needed.
add_executable(rehab_ui_patients_page_tests patients_page_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_patients_page_tests PRIVATE REHAB_TEST_GUI)
target_link_libraries(rehab_ui_patients_page_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test)
rehab_set_target_options(rehab_ui_patients_page_tests)
add_test(NAME ui.patients_page COMMAND $<TARGET_FILE:rehab_ui_patients_page_tests>)
set_tests_properties(ui.patients_page PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)

# Compare: two recorded sessions with known ranges; the table's numbers, the bar chart's sets, the
# overlaid curves, one trend point per session, the latest pre/post pair. Qt Charts: offscreen.
add_executable(rehab_ui_comparison_page_tests comparison_page_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_comparison_page_tests PRIVATE REHAB_TEST_GUI)
target_link_libraries(rehab_ui_comparison_page_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Charts Qt6::Test)
rehab_set_target_options(rehab_ui_comparison_page_tests)
add_test(NAME ui.comparison_page COMMAND $<TARGET_FILE:rehab_ui_comparison_page_tests>)
set_tests_properties(ui.comparison_page PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)

# Live capture: several curves, range bars and the node status on the simulated suit; a recording
# with markers (M key and button) and a pause stored into a temporary database.
add_executable(rehab_ui_capture_page_tests capture_page_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_capture_page_tests PRIVATE REHAB_TEST_GUI)
target_link_libraries(rehab_ui_capture_page_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test)
rehab_set_target_options(rehab_ui_capture_page_tests)
add_test(NAME ui.capture_page
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_capture_page_tests>)
set_tests_properties(ui.capture_page PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 180)

# File > Export report...: the preview dialog (pages, paper, save, failures), and the comparison
# table's headers printed whole in German and Chinese (read back with pdftotext). Offscreen: no 3D.
add_executable(rehab_ui_report_dialog_tests report_dialog_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_report_dialog_tests PRIVATE REHAB_TEST_GUI
    REHAB_QM_DIR="${PROJECT_BINARY_DIR}/app")
target_include_directories(rehab_ui_report_dialog_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
    ${PROJECT_SOURCE_DIR}/tests/reporting)
add_dependencies(rehab_ui_report_dialog_tests rehabmotion_lrelease)
target_link_libraries(rehab_ui_report_dialog_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test)
rehab_set_target_options(rehab_ui_report_dialog_tests)
add_test(NAME ui.report_dialog COMMAND $<TARGET_FILE:rehab_ui_report_dialog_tests>)
set_tests_properties(ui.report_dialog PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)

# The Sensors page and the calibration wizard on the simulated suit (setup by preset, by clicking the
# body figure and by the list; identify; the setup remembered per patient; the wizard run to the end,
# and a failed step repeated).
foreach(name sensor_setup calibration_wizard)
    add_executable(rehab_ui_${name}_tests ${name}_test.cpp
        ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
    target_compile_definitions(rehab_ui_${name}_tests PRIVATE REHAB_TEST_GUI)
    target_link_libraries(rehab_ui_${name}_tests PRIVATE
        Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test)
    rehab_set_target_options(rehab_ui_${name}_tests)
    add_test(NAME ui.${name}
        COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_${name}_tests>)
    set_tests_properties(ui.${name} PROPERTIES
        ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 240)
endforeach()

# File > Import recording... and File > Export session data...: a bad file refused with its line,
# a good one stored and selected, exports written (pseudonymised without the name). Offscreen.
add_executable(rehab_ui_export_import_tests export_import_dialog_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_export_import_tests PRIVATE REHAB_TEST_GUI)
target_link_libraries(rehab_ui_export_import_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test)
rehab_set_target_options(rehab_ui_export_import_tests)
add_test(NAME ui.export_import_dialogs COMMAND $<TARGET_FILE:rehab_ui_export_import_tests>)
set_tests_properties(ui.export_import_dialogs PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)

# Translations on screen: the window in Simplified Chinese (the workstation's own .qm files), a
# dialog switching language at run time, and every visible string of the main workflows checked
# against the English sources of rehabmotion_zh_CN.ts.
add_executable(rehab_ui_translation_tests translation_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_translation_tests PRIVATE REHAB_TEST_GUI
    REHAB_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations"
    REHAB_QM_DIR="${PROJECT_BINARY_DIR}/app")
target_link_libraries(rehab_ui_translation_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Test Qt6::Charts)
add_dependencies(rehab_ui_translation_tests rehabmotion_lrelease)
rehab_set_target_options(rehab_ui_translation_tests)
add_test(NAME ui.translation
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_translation_tests>)
set_tests_properties(ui.translation PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 180)

# The whole workflow through the main window's widgets: patient, sensor setup, calibration wizard,
# two recordings, finding and replaying a session, the before/after table.
add_executable(rehab_ui_workflow_tests workflow_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_workflow_tests PRIVATE REHAB_TEST_GUI)
target_link_libraries(rehab_ui_workflow_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Charts Qt6::Test)
rehab_set_target_options(rehab_ui_workflow_tests)
add_test(NAME ui.workflow
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_workflow_tests>)
set_tests_properties(ui.workflow PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 600)

# The normal values the window draws: the curves' band and the range bars against
# rom_normative.txt read by the test itself, Table 1 as labelled activity-limit lines, "not
# measured" and gaps for missing values, a patient's target range set and refused in its dialog.
add_executable(rehab_ui_normal_ranges_tests normal_ranges_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_normal_ranges_tests PRIVATE REHAB_TEST_GUI
    REHAB_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
target_link_libraries(rehab_ui_normal_ranges_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Charts Qt6::Test)
rehab_set_target_options(rehab_ui_normal_ranges_tests)
add_test(NAME ui.normal_ranges
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_normal_ranges_tests>)
set_tests_properties(ui.normal_ranges PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 120)

# The recording protocol through the main window: a preset chosen on the Capture page, two
# sessions stepped through its prompts on the simulated suit, Compare pairing their steps, and a
# step performed in one session only shown as "not performed"; Compare's bars, curves and
# left/right view and the report's curves by step.
add_executable(rehab_ui_protocol_tests protocol_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_protocol_tests PRIVATE REHAB_TEST_GUI)
target_link_libraries(rehab_ui_protocol_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Charts Qt6::Test)
rehab_set_target_options(rehab_ui_protocol_tests)
add_test(NAME ui.protocol
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_protocol_tests>)
set_tests_properties(ui.protocol PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 300)

# The user guide's walkthrough at 1280x800 in English, German and Chinese on the simulated suit:
# patient, calibration wizard, two recordings, Replay, Compare's tabs, the report preview; no text
# cut off, no window larger than the screen, one decimal mark per language. REHAB_WALKTHROUGH_DIR
# saves a picture of each stage.
add_executable(rehab_ui_walkthrough_tests walkthrough_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_compile_definitions(rehab_ui_walkthrough_tests PRIVATE REHAB_TEST_GUI
    REHAB_QM_DIR="${PROJECT_BINARY_DIR}/app")
add_dependencies(rehab_ui_walkthrough_tests rehabmotion_lrelease)
target_link_libraries(rehab_ui_walkthrough_tests PRIVATE
    Rehab::Ui GTest::gtest Qt6::Widgets Qt6::Charts Qt6::Test)
rehab_set_target_options(rehab_ui_walkthrough_tests)
add_test(NAME ui.walkthrough
    COMMAND ${REHAB_UI_XVFB} $<TARGET_FILE:rehab_ui_walkthrough_tests>)
set_tests_properties(ui.walkthrough PROPERTIES
    ENVIRONMENT "${REHAB_UI_TEST_ENVIRONMENT}" TIMEOUT 600)

rehab_reuse_ui_headers_in_directory()
