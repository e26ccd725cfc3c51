rehab_add_qt_gtest(rehab_session_tests
    SOURCES
        acquisition_thread_test.cpp
        app_settings_test.cpp
        live_calibration_test.cpp
        pipeline_output_test.cpp
        pipeline_test.cpp
        protocol_run_test.cpp
        sample_queue_test.cpp
        session_controller_test.cpp
        session_playback_test.cpp
        stored_replay_test.cpp
    LIBS Rehab::Session Qt6::Sql)

# Import of raw recordings and the exports of stored sessions, on a temporary database.
rehab_add_qt_gtest(rehab_session_import_tests
    SOURCES session_import_test.cpp
    LIBS Rehab::Session)
