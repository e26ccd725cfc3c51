# Tests of rehab_storage. Qt6::Sql lets tests prepare databases (foreign, older, newer) behind the
# library's back.
#
# The repository suite (store_test) runs twice: on SQLite, and on a real PostgreSQL server that the
# fixture below starts for the test run (postgres_server.sh: initdb + pg_ctl on a temporary folder,
# Unix socket only, password auth) and stops afterwards. PostgreSQL tests FAIL when the server is
# not there; they never skip.
set(REHAB_PG_STATE "${CMAKE_CURRENT_BINARY_DIR}/postgres")

add_executable(storage_test_recorder test_recorder.cpp)
target_link_libraries(storage_test_recorder PRIVATE Rehab::Storage Qt6::Core)
rehab_set_target_options(storage_test_recorder)

# Another program holding a database file locked (bad_files_test).
add_executable(storage_lock_holder lock_holder.cpp)
target_link_libraries(storage_lock_holder PRIVATE Qt6::Core Qt6::Sql)
rehab_set_target_options(storage_lock_holder)

add_executable(rehab_storage_tests
    audit_trail_test.cpp
    calibration_json_test.cpp
    chunk_codec_test.cpp
    bad_files_test.cpp
    database_test.cpp
    migration_test.cpp
    node_setup_store_test.cpp
    protocol_store_test.cpp
    power_loss_test.cpp
    store_test.cpp
    unknown_nodes_test.cpp
    crash_test.cpp
    test_backends.h
    ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
# The power-loss test registers a VFS in the system's libsqlite3, the library Qt's SQLite driver
# uses (Debian's libqsqlite.so links it), so it needs SQLite's own headers (libsqlite3-dev).
find_package(SQLite3 REQUIRED)
target_link_libraries(rehab_storage_tests PRIVATE Rehab::Storage Qt6::Core Qt6::Sql Qt6::Test
    GTest::gtest SQLite::SQLite3)
target_compile_definitions(rehab_storage_tests PRIVATE
    REHAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    REHAB_TEST_RECORDER="$<TARGET_FILE:storage_test_recorder>"
    REHAB_TEST_LOCK_HOLDER="$<TARGET_FILE:storage_lock_holder>")
# chunk_codec_test reaches the library's private codec header.
target_include_directories(rehab_storage_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/storage/src)
add_dependencies(rehab_storage_tests storage_test_recorder storage_lock_holder)
rehab_set_target_options(rehab_storage_tests)

gtest_discover_tests(rehab_storage_tests
    TEST_FILTER "-PostgreSql/*"
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
gtest_discover_tests(rehab_storage_tests
    TEST_FILTER "PostgreSql/*"
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120
        FIXTURES_REQUIRED storage_postgres
        ENVIRONMENT "REHAB_TEST_PG_STATE=${REHAB_PG_STATE}")

add_test(NAME storage.postgres_start
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/postgres_server.sh start ${REHAB_PG_STATE})
add_test(NAME storage.postgres_stop
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/postgres_server.sh stop ${REHAB_PG_STATE})
set_tests_properties(storage.postgres_start PROPERTIES FIXTURES_SETUP storage_postgres TIMEOUT 120)
set_tests_properties(storage.postgres_stop PROPERTIES FIXTURES_CLEANUP storage_postgres TIMEOUT 120)
