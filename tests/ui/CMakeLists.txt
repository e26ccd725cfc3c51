# UI tests. They need a QApplication, so each executable has its own main() and links GTest::gtest
# rather than gtest_main; the screenshot tests also need an X server for Qt 3D, hence xvfb-run.
# Qt 3D renders only with an X server here; the offscreen platform plus Qt 3D's OpenGL renderer is
# the combination whose QRenderCapture images are right (the RHI renderer's come out flipped or
# empty).
set(REHAB_UI_XVFB xvfb-run -a -s "-screen 0 1280x800x24")
set(REHAB_UI_TEST_ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT3D_RENDERER=opengl")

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
