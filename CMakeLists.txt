# RehabMotion: a clinical motion-capture workstation for physiotherapists.
# The top level only sets project-wide policy and adds one folder per library; each folder owns its
# own CMake fragment (see docs/architecture.md for the layers and the direction of dependencies).
cmake_minimum_required(VERSION 3.25)

project(RehabMotion
    VERSION 0.1.0
    DESCRIPTION "Clinical joint range-of-motion measurement with wearable inertial sensors"
    HOMEPAGE_URL "https://rehabmotion.invalid"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(REHAB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
option(REHAB_BUILD_TESTS "Build the test suite" ON)
option(REHAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The workstation (ui/, the rehabmotion program, its UI tests and the package).
option(REHAB_BUILD_UI "Build the workstation, its UI tests and the package" ON)
# The programs (rehabmotion-cli, the workstation) and the tests that run them as a user would
# (tests/app, the Bluetooth integration tests of tests/bluez). The sanitizer build turns this and
# REHAB_BUILD_UI off: ASan runs over the core libraries and their own tests (docs/reliability.md).
option(REHAB_BUILD_PROGRAMS "Build the programs and their integration tests" ON)
if(REHAB_BUILD_UI AND NOT REHAB_BUILD_PROGRAMS)
    message(STATUS "REHAB_BUILD_PROGRAMS is off, so the workstation's UI is not built either")
    set(REHAB_BUILD_UI OFF)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(RehabCompileOptions)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tl-expected REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Sql Bluetooth Charts 3DCore 3DRender 3DExtras Test
    3DInput LinguistTools)
qt_standard_project_setup()

# Libraries, in the order of the dependency arrows: motion <- {acquisition, storage, reporting} <- session
# <- ui <- app.
add_subdirectory(core/motion)
add_subdirectory(core/acquisition)
add_subdirectory(core/storage)
add_subdirectory(core/reporting)
add_subdirectory(core/session)
add_subdirectory(resources)
if(REHAB_BUILD_UI)
    add_subdirectory(ui)
endif()
if(REHAB_BUILD_PROGRAMS)
    add_subdirectory(app)
    # Developer tools (the reliability soak): built with the programs, not installed.
    add_subdirectory(tools)
endif()
if(REHAB_BUILD_UI AND REHAB_BUILD_PROGRAMS)
    add_subdirectory(packaging)
endif()

if(REHAB_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
