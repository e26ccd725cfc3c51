# rehab_storage: the clinical data store on QtSql, over SQLite or PostgreSQL: a connection owner
# (schema, migrations, recovery) and a repository per purpose (patients, sessions, calibrations,
# recordings, queries across sessions, audit log). QtSql stays PRIVATE: no header of this library
# exposes a QtSql type.
add_library(rehab_storage STATIC
    include/rehab/storage/audit_log.h
    include/rehab/storage/calibration_repository.h
    include/rehab/storage/connection_settings.h
    include/rehab/storage/database.h
    include/rehab/storage/patient_repository.h
    include/rehab/storage/recording_repository.h
    include/rehab/storage/recording_writer.h
    include/rehab/storage/records.h
    include/rehab/storage/session_queries.h
    include/rehab/storage/session_repository.h
    include/rehab/storage/unknown_nodes.h
    src/audit_chain.cpp
    src/audit_chain.h
    src/audit_log.cpp
    src/calibration_json.cpp
    src/calibration_json.h
    src/calibration_repository.cpp
    src/chunk_codec.cpp
    src/chunk_codec.h
    src/connection_settings.cpp
    src/database.cpp
    src/patient_repository.cpp
    src/recording_repository.cpp
    src/recording_writer.cpp
    src/records.cpp
    src/schema.cpp
    src/schema.h
    src/session_queries.cpp
    src/session_repository.cpp
    src/session_store.cpp
    src/session_store.h
    src/sql_connection.cpp
    src/sql_connection.h
    src/store_context.cpp
    src/store_context.h
    src/unknown_nodes.cpp
)
add_library(Rehab::Storage ALIAS rehab_storage)
target_include_directories(rehab_storage PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_storage
    PUBLIC Rehab::Motion Qt6::Core
    PRIVATE Qt6::Sql)
rehab_set_target_options(rehab_storage)
