add_test(NAME architecture.library_boundaries
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_boundaries.cmake)

add_test(NAME translations.complete
    COMMAND ${CMAKE_COMMAND} -DTS_DIR=${PROJECT_SOURCE_DIR}/translations
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.cmake)
