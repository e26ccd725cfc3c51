rehab_add_qt_gtest(rehab_acquisition_tests
    SOURCES simulated_suit_test.cpp
    LIBS Rehab::Acquisition)
