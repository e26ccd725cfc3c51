# Tests of rehab_reporting: the range-of-motion CSV export.
rehab_add_gtest(rehab_reporting_tests
    SOURCES
        range_summary_csv_test.cpp
    LIBS Rehab::Reporting Qt6::Core)
