rehab_add_qt_gtest(rehab_acquisition_tests
    SOURCES
        ble_identify_test.cpp
        ble_movella_dot_test.cpp
        ble_source_test.cpp
        replay_source_test.cpp
        fake_node_link.h
        movella_dot_protocol_test.cpp
        node_connection_test.cpp
        node_protocol_test.cpp
        simulated_suit_test.cpp
        timeline_test.cpp
        witmotion_protocol_test.cpp
    LIBS Rehab::Acquisition Qt6::Bluetooth)
