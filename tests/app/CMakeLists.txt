rehab_add_qt_gtest(rehab_cli_tests
    SOURCES cli_test.cpp calibration_commands_test.cpp fusion_commands_test.cpp angles_commands_test.cpp ${REHAB_CLI_SOURCES}
    LIBS Rehab::Session)
target_include_directories(rehab_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_BINARY_DIR}/app)

# The installed programs themselves, run as a user would.
add_test(NAME app.cli_version COMMAND rehabmotion-cli --version)
set_tests_properties(app.cli_version PROPERTIES
    PASS_REGULAR_EXPRESSION "^rehabmotion-cli ${PROJECT_VERSION}\n$")
add_test(NAME app.cli_help COMMAND rehabmotion-cli --help)
set_tests_properties(app.cli_help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: rehabmotion-cli")
# Without any display the workstation explains how to run it instead of aborting inside Qt.
add_test(NAME app.workstation_without_display
    COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=QT_QPA_PLATFORM
        $<TARGET_FILE:rehabmotion>)
set_tests_properties(app.workstation_without_display PROPERTIES
    PASS_REGULAR_EXPRESSION "no display found.*xvfb-run")
# The workstation's --source/--replay options, each run as its own process.
rehab_add_qt_gtest(rehab_workstation_sources_tests SOURCES workstation_sources_test.cpp LIBS Qt6::Core)
target_compile_definitions(rehab_workstation_sources_tests PRIVATE
    REHAB_WORKSTATION_PATH="$<TARGET_FILE:rehabmotion>")
add_dependencies(rehab_workstation_sources_tests rehabmotion)
