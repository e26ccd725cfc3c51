# The test suite: one GoogleTest executable per library, discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)
# The shared data sets: beside the checkout by default; a worktree elsewhere points here with
# -DREHAB_SHARED_DATA_DIR=...
set(REHAB_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets"
    CACHE PATH "Folder of the shared data sets (broad/, raw-examples/)")

# rehab_add_gtest(<name> SOURCES ... LIBS ...): a GoogleTest executable whose tests ctest lists one by
# one. Test data shipped with the project is found through REHAB_TEST_DATA_DIR, the shared data sets
# (../shared/datasets beside the checkout) through REHAB_SHARED_DATA_DIR.
function(rehab_add_gtest name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    target_compile_definitions(${name} PRIVATE
        REHAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        REHAB_SHARED_DATA_DIR="${REHAB_SHARED_DATA_DIR}")
    rehab_set_target_options(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# rehab_add_qt_gtest(<name> SOURCES ... LIBS ...): the same with a QCoreApplication for the whole run.
function(rehab_add_qt_gtest name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/qt_gtest_main.cpp)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Core Qt6::Test GTest::gtest)
    target_compile_definitions(${name} PRIVATE
        REHAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
    rehab_set_target_options(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(motion)
add_subdirectory(acquisition)
add_subdirectory(session)
add_subdirectory(storage)
add_subdirectory(reporting)
if(REHAB_BUILD_UI)
    add_subdirectory(ui)
endif()
if(REHAB_BUILD_PROGRAMS)
    add_subdirectory(bluez)
    add_subdirectory(app)
    add_subdirectory(tools)
endif()
add_subdirectory(architecture)
# Benchmarks measure the ci build; under the sanitizers they would measure ASan and only repeat
# what the tests already run (docs/reliability.md, "CI time").
if(NOT REHAB_SANITIZE)
    add_subdirectory(bench)
endif()
if(REHAB_BUILD_UI AND REHAB_BUILD_PROGRAMS)
    add_subdirectory(packaging)
endif()

# The protocol fuzzer needs clang; scripts/fuzz configures build/fuzz with it and this option.
option(REHAB_FUZZ "Build the libFuzzer targets (clang only; see scripts/fuzz)" OFF)
if(REHAB_FUZZ)
    add_subdirectory(fuzz)
endif()
