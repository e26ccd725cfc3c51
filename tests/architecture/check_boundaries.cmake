# Checks the library boundaries of docs/architecture.md and ../shared/STYLE.md by reading the
# sources (tests/architecture/CMakeLists.txt plants a violation of each rule in a tree of its own
# and expects this check to name it):
#   dependencies point one way, app -> ui -> session -> {acquisition, storage, reporting} -> motion;
#   core/motion includes no Qt header, nor do the protocol decoders (core/acquisition/protocol,
#   which the fuzzers link without Qt); no library below ui includes Qt Widgets; ui/ includes no
#   QtBluetooth or QtSql header; acquisition and storage do not include each other; ui/ includes
#   of the libraries only session, motion and reporting headers (storage and acquisition types
#   reach it through rehab/session/records.h and source_types.h, the database through the
#   session's services); neither Qt-free library links a Qt module; no CMakeLists.txt sets global
#   include directories or link libraries.
# Run as: cmake -DSOURCE_DIR=<repo> -P check_boundaries.cmake
cmake_minimum_required(VERSION 3.25)

if(NOT SOURCE_DIR)
    message(FATAL_ERROR "SOURCE_DIR is not set")
endif()

set(violations "")

# check(<glob root> <regex> <why> [<file relative to SOURCE_DIR> ...allowed])
function(check root regex why)
    file(GLOB_RECURSE files "${SOURCE_DIR}/${root}/*.h" "${SOURCE_DIR}/${root}/*.cpp")
    foreach(file IN LISTS files)
        file(RELATIVE_PATH rel_file "${SOURCE_DIR}" "${file}")
        set(allowed ${ARGN})
        if(rel_file IN_LIST allowed)
            continue()
        endif()
        file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
        foreach(line IN LISTS lines)
            if(line MATCHES "${regex}")
                file(RELATIVE_PATH rel "${SOURCE_DIR}" "${file}")
                set(violations "${violations}\n  ${rel}: ${line}  (${why})")
            endif()
        endforeach()
    endforeach()
    set(violations "${violations}" PARENT_SCOPE)
endfunction()

check(core/motion "[<\"](Q[A-Za-z0-9]+|Qt[A-Za-z0-9]*/)" "the motion core is Qt-free")
check(core/acquisition/protocol "[<\"](Q[A-Za-z0-9]+|Qt[A-Za-z0-9]*/)"
    "the protocol decoders are Qt-free: the fuzzers link them without Qt")
check(ui "[<\"](QtBluetooth|QtSql|QBluetooth|QLowEnergy|QSql)" "the UI reaches devices and data through the session and storage APIs")
check(core/acquisition "rehab/storage/" "acquisition never includes storage")
check(core/storage "rehab/acquisition/" "storage never includes acquisition")
check(core/motion "rehab/(acquisition|storage|session|reporting|ui)/" "motion depends on nothing above it")
check(core/acquisition "rehab/(session|reporting|ui)/" "acquisition depends on motion only")
check(core/storage "rehab/(session|reporting|ui)/" "storage depends on motion only")
check(core/reporting "rehab/(acquisition|storage|session|ui)/" "reporting depends on motion only")
check(core/session "rehab/ui/" "the session never includes the UI")
check(core "[<\"](QtWidgets|QWidget|QApplication|QMainWindow|QDialog)" "no library below ui uses Qt Widgets")
check(core/reporting "[<\"](QtSql|QSql|QtBluetooth|QBluetooth|QLowEnergy)" "reporting writes files from plain data")
check(ui "rehab/(acquisition|storage)/" "ui/ reaches storage and acquisition through the session's services")
# ui/ includes of the libraries only rehab/session, rehab/motion and rehab/reporting (the report
# preview renders the PDF; ReportText names exercises in every language), besides its own.
file(GLOB_RECURSE ui_files "${SOURCE_DIR}/ui/*.h" "${SOURCE_DIR}/ui/*.cpp")
foreach(file IN LISTS ui_files)
    file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]rehab/")
    foreach(line IN LISTS lines)
        # storage and acquisition are named by the rule above, once.
        if(line MATCHES "[<\"]rehab/([A-Za-z0-9_]+)/" AND
           NOT CMAKE_MATCH_1 MATCHES "^(session|motion|reporting|ui|storage|acquisition)$")
            file(RELATIVE_PATH rel "${SOURCE_DIR}" "${file}")
            set(violations "${violations}\n  ${rel}: ${line}  (ui/ includes only rehab/session, rehab/motion, rehab/reporting and rehab/ui)")
        endif()
    endforeach()
endforeach()

# Targets carry their own include directories and libraries (STYLE.md: no global
# include_directories).
file(GLOB_RECURSE cmake_lists "${SOURCE_DIR}/CMakeLists.txt" "${SOURCE_DIR}/*/CMakeLists.txt")
foreach(file IN LISTS cmake_lists)
    file(RELATIVE_PATH rel "${SOURCE_DIR}" "${file}")
    if(rel MATCHES "^build/")
        continue()
    endif()
    file(STRINGS "${file}" lines REGEX "^[ \t]*(include_directories|link_libraries|link_directories)[ \t]*\\(")
    foreach(line IN LISTS lines)
        set(violations "${violations}\n  ${rel}: ${line}  (targets carry their own include directories and libraries)")
    endforeach()
endforeach()

# The Qt-free libraries link no Qt module either.
foreach(rel core/motion/CMakeLists.txt core/acquisition/protocol/CMakeLists.txt)
    if(EXISTS "${SOURCE_DIR}/${rel}")
        file(STRINGS "${SOURCE_DIR}/${rel}" lines REGEX "Qt6?::")
        foreach(line IN LISTS lines)
            set(violations "${violations}\n  ${rel}: ${line}  (a Qt-free library links no Qt module)")
        endforeach()
    endif()
endforeach()

file(GLOB_RECURSE motion_files "${SOURCE_DIR}/core/motion/*.h" "${SOURCE_DIR}/core/motion/*.cpp")
list(LENGTH motion_files motion_count)
if(motion_count EQUAL 0)
    message(FATAL_ERROR "no sources found under ${SOURCE_DIR}/core/motion: wrong SOURCE_DIR?")
endif()

if(violations)
    message(FATAL_ERROR "Library boundary violations:${violations}")
endif()
message(STATUS "Library boundaries hold (${motion_count} motion files checked among others).")
