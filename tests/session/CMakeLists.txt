rehab_add_qt_gtest(rehab_session_tests
    SOURCES
        acquisition_thread_test.cpp
        app_settings_test.cpp
        comparison_queries_test.cpp
        live_calibration_test.cpp
        patient_service_test.cpp
        pipeline_output_test.cpp
        pipeline_test.cpp
        protocol_run_test.cpp
        recording_service_test.cpp
        sample_queue_test.cpp
        session_controller_test.cpp
        session_playback_test.cpp
        source_factory_test.cpp
        stored_replay_test.cpp
        ${PROJECT_SOURCE_DIR}/tests/motion/allocation_counter.cpp
    LIBS Rehab::Session Qt6::Sql)
# The allocation counter (tests/motion) replaces the global operator new; a file of its own, as
# there.
set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/motion/allocation_counter.cpp
    TARGET_DIRECTORY rehab_session_tests PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(rehab_session_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/motion)

# Import of raw recordings and the exports of stored sessions, on a temporary database.
rehab_add_qt_gtest(rehab_session_import_tests
    SOURCES session_import_test.cpp
    LIBS Rehab::Session)

# rehab::Error in the user's language: core and storage errors under the German translator, their
# codes, and an Error through a queued connection. Needs the workstation's .qm files.
if(TARGET rehabmotion_lrelease)
    rehab_add_qt_gtest(rehab_session_error_tests
        SOURCES user_message_test.cpp
        LIBS Rehab::Session Rehab::MotionIo)
    target_compile_definitions(rehab_session_error_tests PRIVATE
        REHAB_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/translations"
        REHAB_QM_DIR="${PROJECT_BINARY_DIR}/app")
    add_dependencies(rehab_session_error_tests rehabmotion_lrelease)
endif()
