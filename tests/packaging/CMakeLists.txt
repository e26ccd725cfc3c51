# The package: the installed tree (every build) and the Debian package itself (when CPack has built
# it in this build folder, as scripts/package-test does; skipped otherwise).
add_test(NAME packaging.install_tree
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
        -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/install_tree -DVERSION=${PROJECT_VERSION}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install_tree.cmake)
set_tests_properties(packaging.install_tree PROPERTIES TIMEOUT 300)

add_test(NAME packaging.deb
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
        -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/deb -DVERSION=${PROJECT_VERSION}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.cmake)
set_tests_properties(packaging.deb PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: " TIMEOUT 120)
