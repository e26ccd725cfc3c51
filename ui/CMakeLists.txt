# rehab_ui: the Qt Widgets workstation (panels, models, main window) with Qt 3D and Qt Charts.
# No QtBluetooth or QtSql here: the UI reaches devices and data only through rehab_session.
add_library(rehab_ui STATIC
    include/rehab/ui/skeleton_view.h
    include/rehab/ui/settings_dialog.h
    include/rehab/ui/about_dialog.h
    include/rehab/ui/angle_chart.h
    include/rehab/ui/background_job_dialog.h
    include/rehab/ui/patient_dialog.h
    include/rehab/ui/main_window.h
    include/rehab/ui/node_status_model.h
    include/rehab/ui/node_panel.h
    include/rehab/ui/mag_calibration_dialog.h
    include/rehab/ui/body_figure.h
    include/rehab/ui/sensor_setup_page.h
    include/rehab/ui/calibration_wizard.h
    include/rehab/ui/workstation_context.h
    include/rehab/ui/patients_page.h
    include/rehab/ui/comparison_page.h
    include/rehab/ui/eliding_combo_box.h
    include/rehab/ui/capture_page.h
    include/rehab/ui/protocol_panel.h
    include/rehab/ui/range_bars.h
    include/rehab/ui/replay_page.h
    include/rehab/ui/report_dialog.h
    include/rehab/ui/message_log.h
    src/skeleton_view.cpp
    src/settings_dialog.cpp
    src/about_dialog.cpp
    src/angle_chart.cpp
    src/background_job_dialog.cpp
    src/patient_dialog.cpp
    src/main_window.cpp
    src/main_window_screenshot.cpp
    src/node_status_model.cpp
    src/node_panel.cpp
    src/mag_calibration_dialog.cpp
    src/body_figure.cpp
    src/sensor_setup_page.cpp
    src/calibration_wizard.cpp
    src/pose_picture.cpp
    src/pose_picture.h
    src/workstation_context.cpp
    src/patients_page.cpp
    src/comparison_charts.cpp
    src/comparison_page.cpp
    src/comparison_support.h
    src/comparison_table.cpp
    src/eliding_combo_box.cpp
    src/capture_page.cpp
    src/protocol_panel.cpp
    src/range_bars.cpp
    src/replay_page.cpp
    src/report_dialog.cpp
    src/message_log.cpp
)
add_library(Rehab::Ui ALIAS rehab_ui)
# Not a unity build (CONTRIBUTING.md, "Build"): several pages still define helpers of the same name
# in their anonymous namespaces (clockText, keyOf), which a unity build would merge.
set_target_properties(rehab_ui PROPERTIES UNITY_BUILD OFF)
# File > Export session data... and File > Import recording...
target_sources(rehab_ui PRIVATE
    include/rehab/ui/export_dialog.h
    include/rehab/ui/import_dialog.h
    src/export_dialog.cpp
    src/import_dialog.cpp
)
# A patient's own target ranges (settings file), used by the curves and range bars.
target_sources(rehab_ui PRIVATE
    include/rehab/ui/target_ranges.h
    src/target_ranges.cpp
    include/rehab/ui/target_range_dialog.h
    src/target_range_dialog.cpp
)
# Correcting a stored session's kind, exercise and notes (Patients page).
target_sources(rehab_ui PRIVATE
    include/rehab/ui/session_details_dialog.h
    src/session_details_dialog.cpp
)
target_include_directories(rehab_ui PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_ui
    PUBLIC Rehab::Session Qt6::Widgets
    PRIVATE Qt6::Charts Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput)
rehab_set_target_options(rehab_ui)
# The About box shows the one project version: the same template as the programs' rehab_version.h.
configure_file(${PROJECT_SOURCE_DIR}/app/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/rehab_version.h
    @ONLY)
target_include_directories(rehab_ui PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

rehab_precompile_ui_headers(rehab_ui)
