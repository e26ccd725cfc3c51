# rehab_ui: the Qt Widgets workstation (panels, models, main window) with Qt 3D and Qt Charts.
# No QtBluetooth or QtSql here: the UI reaches devices and data only through rehab_session.
add_library(rehab_ui STATIC
    include/rehab/ui/skeleton_view.h
    include/rehab/ui/angle_chart.h
    include/rehab/ui/patient_dialog.h
    include/rehab/ui/main_window.h
    include/rehab/ui/node_status_model.h
    include/rehab/ui/node_panel.h
    include/rehab/ui/mag_calibration_dialog.h
    src/skeleton_view.cpp
    src/angle_chart.cpp
    src/patient_dialog.cpp
    src/main_window.cpp
    src/node_status_model.cpp
    src/node_panel.cpp
    src/mag_calibration_dialog.cpp
)
add_library(Rehab::Ui ALIAS rehab_ui)
target_include_directories(rehab_ui PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_ui
    PUBLIC Rehab::Session Qt6::Widgets
    PRIVATE Qt6::Charts Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput)
rehab_set_target_options(rehab_ui)
