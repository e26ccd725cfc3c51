# The two programs: the workstation and the command-line tool. Both are thin mains over the libraries.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/rehab_version.h @ONLY)

if(REHAB_BUILD_UI)
    qt_add_executable(rehabmotion workstation_main.cpp)
    target_include_directories(rehabmotion PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
    target_link_libraries(rehabmotion PRIVATE Rehab::Ui rehab_resources)
    rehab_set_target_options(rehabmotion)
endif()

# The command-line tool's code apart from main(), shared with its tests (tests/app).
set(REHAB_CLI_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/cli.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cli.h
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/commands.h
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/command_table.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/command_line.h
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/command_line.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/angles_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/simulate_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/calibrate_mag_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/calibration_report_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/orientation_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/eval_broad_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/command_database.h
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/command_database.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/patient_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/sessions_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/report_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/import_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/export_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/import_xsens_command.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/commands/audit_command.cpp
    CACHE INTERNAL "rehabmotion-cli sources")
# Compiled once, as a library that the program and the CLI tests (tests/app) link.
add_library(rehab_cli_commands STATIC ${REHAB_CLI_SOURCES})
target_include_directories(rehab_cli_commands PUBLIC ${CMAKE_CURRENT_BINARY_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rehab_cli_commands PUBLIC Rehab::Session Rehab::MotionIo Rehab::MotionSim
    Rehab::MotionEval)
rehab_set_target_options(rehab_cli_commands)

add_executable(rehabmotion-cli cli_main.cpp)
target_link_libraries(rehabmotion-cli PRIVATE rehab_cli_commands)
rehab_set_target_options(rehabmotion-cli)

if(REHAB_BUILD_UI)
    install(TARGETS rehabmotion rehabmotion-cli RUNTIME DESTINATION bin)
else()
    install(TARGETS rehabmotion-cli RUNTIME DESTINATION bin)
endif()

# Translations: the .ts files in translations/ are compiled into the workstation under :/i18n.
# `cmake --build <dir> --target update_translations` refreshes them from every library's tr() strings
# and from the error texts marked with REHAB_TR_NOOP(context, source) (rehab/motion/result.h): the
# Qt-free motion core cannot call QT_TRANSLATE_NOOP, so lupdate is told that the macro is one.
# The command-line tool's own messages (app/commands) are English only and not scanned.
file(GLOB_RECURSE rehab_translatable_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
    ${PROJECT_SOURCE_DIR}/core/motion/*.cpp ${PROJECT_SOURCE_DIR}/core/storage/*.cpp
    ${PROJECT_SOURCE_DIR}/core/acquisition/*.cpp ${PROJECT_SOURCE_DIR}/core/session/*.cpp
    ${PROJECT_SOURCE_DIR}/core/reporting/*.cpp
    ${PROJECT_SOURCE_DIR}/app/workstation_main.cpp)
# Without the workstation (the sanitizer build) the CLI's reports still need the .qm files: the
# same translation step is attached to the CLI instead.
if(REHAB_BUILD_UI)
    set(rehab_translated_target rehabmotion)
else()
    set(rehab_translated_target rehabmotion-cli)
endif()
qt_add_translations(${rehab_translated_target}
    TS_FILES
        ${PROJECT_SOURCE_DIR}/translations/rehabmotion_en.ts
        ${PROJECT_SOURCE_DIR}/translations/rehabmotion_zh_CN.ts
        ${PROJECT_SOURCE_DIR}/translations/rehabmotion_de.ts
    SOURCES ${rehab_translatable_sources}
    RESOURCE_PREFIX "/i18n"
    LUPDATE_OPTIONS -no-obsolete -locations none -tr-function-alias QT_TRANSLATE_NOOP+=REHAB_TR_NOOP,QT_TRANSLATE_N_NOOP+=REHAB_TR_N_NOOP)

# The command-line tool's reports print in the language asked for (report --language): the same
# .qm files, built by the workstation's translation step above, compiled in under :/i18n too.
if(REHAB_BUILD_UI)
    set(rehab_cli_qm_files
        ${CMAKE_CURRENT_BINARY_DIR}/rehabmotion_en.qm
        ${CMAKE_CURRENT_BINARY_DIR}/rehabmotion_zh_CN.qm
        ${CMAKE_CURRENT_BINARY_DIR}/rehabmotion_de.qm)
    set_source_files_properties(${rehab_cli_qm_files} PROPERTIES GENERATED TRUE)
    qt_add_resources(rehabmotion-cli rehabmotion_cli_translations
        PREFIX "/i18n"
        BASE ${CMAKE_CURRENT_BINARY_DIR}
        FILES ${rehab_cli_qm_files})
endif()
