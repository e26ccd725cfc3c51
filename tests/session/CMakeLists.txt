rehab_add_qt_gtest(rehab_session_tests
    SOURCES
        pipeline_output_test.cpp
        pipeline_test.cpp
        session_controller_test.cpp
        stored_replay_test.cpp
    LIBS Rehab::Session)
