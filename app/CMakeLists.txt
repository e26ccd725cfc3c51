# The two programs: the workstation and the command-line tool. Both are thin mains over the libraries.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/rehab_version.h @ONLY)

qt_add_executable(rehabmotion workstation_main.cpp)
target_include_directories(rehabmotion PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(rehabmotion PRIVATE Rehab::Ui rehab_resources)
rehab_set_target_options(rehabmotion)

add_executable(rehabmotion-cli cli_main.cpp cli.cpp cli.h)
target_include_directories(rehabmotion-cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(rehabmotion-cli PRIVATE Rehab::Session)
rehab_set_target_options(rehabmotion-cli)

install(TARGETS rehabmotion rehabmotion-cli RUNTIME DESTINATION bin)
