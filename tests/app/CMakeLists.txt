rehab_add_qt_gtest(rehab_cli_tests
    SOURCES cli_test.cpp calibration_commands_test.cpp fusion_commands_test.cpp angles_commands_test.cpp
    LIBS rehab_cli_commands)

# The installed programs themselves, run as a user would.
add_test(NAME app.cli_version COMMAND rehabmotion-cli --version)
set_tests_properties(app.cli_version PROPERTIES
    PASS_REGULAR_EXPRESSION "^rehabmotion-cli ${PROJECT_VERSION}\n$")
add_test(NAME app.cli_help COMMAND rehabmotion-cli --help)
set_tests_properties(app.cli_help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: rehabmotion-cli")
# The workstation itself (not in the sanitizer build, which has no UI).
if(REHAB_BUILD_UI)
    # Without any display the workstation explains how to run it instead of aborting inside Qt.
    add_test(NAME app.workstation_without_display
        COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY --unset=QT_QPA_PLATFORM
            $<TARGET_FILE:rehabmotion>)
    set_tests_properties(app.workstation_without_display PROPERTIES
        PASS_REGULAR_EXPRESSION "no display found.*xvfb-run")
    # The workstation's --source/--replay options, each run as its own process.
    rehab_add_qt_gtest(rehab_workstation_sources_tests SOURCES workstation_sources_test.cpp
        LIBS Qt6::Core Qt6::Sql Rehab::Storage)
    target_compile_definitions(rehab_workstation_sources_tests PRIVATE
        REHAB_WORKSTATION_PATH="$<TARGET_FILE:rehabmotion>")
    add_dependencies(rehab_workstation_sources_tests rehabmotion)
endif()

# The import and export commands, in-process on a temporary database.
rehab_add_qt_gtest(rehab_export_cli_tests
    SOURCES export_commands_test.cpp
    LIBS rehab_cli_commands)

# The session commands (patient, sessions, report, the global --database), run as the real program.
add_executable(rehab_session_commands_tests session_commands_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
target_include_directories(rehab_session_commands_tests PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/reporting)
target_link_libraries(rehab_session_commands_tests PRIVATE Rehab::Session Qt6::Core Qt6::Gui Qt6::Sql
    GTest::gtest)
target_compile_definitions(rehab_session_commands_tests PRIVATE
    REHAB_CLI_PATH="$<TARGET_FILE:rehabmotion-cli>"
    REHAB_ZH_QM_PATH="${PROJECT_BINARY_DIR}/app/rehabmotion_zh_CN.qm")
rehab_set_target_options(rehab_session_commands_tests)
add_dependencies(rehab_session_commands_tests rehabmotion-cli)
gtest_discover_tests(rehab_session_commands_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
