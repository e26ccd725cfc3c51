# rehab_storage: the clinical data store (schema, migrations, patients, sessions, results) on QtSql.
# QtSql stays PRIVATE: no header of this library exposes a QtSql type.
add_library(rehab_storage STATIC
    include/rehab/storage/records.h
    include/rehab/storage/database.h
    src/database.cpp
    src/schema.cpp
    src/schema.h
)
add_library(Rehab::Storage ALIAS rehab_storage)
target_include_directories(rehab_storage PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_storage
    PUBLIC Rehab::Motion Qt6::Core
    PRIVATE Qt6::Sql)
rehab_set_target_options(rehab_storage)
