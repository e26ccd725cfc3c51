# Tests of rehab_storage: schema creation, refusal of foreign files, patients and sessions. Qt6::Sql
# lets tests prepare files (foreign, newer, unknown channels) behind the library's back.
rehab_add_gtest(rehab_storage_tests
    SOURCES
        database_test.cpp
    LIBS Rehab::Storage Qt6::Core Qt6::Sql)
