# Checks the library boundaries of docs/architecture.md and ../shared/STYLE.md by reading the
# sources (tests/architecture/CMakeLists.txt plants a violation of each rule in a tree of its own
# and expects this check to name it):
#   dependencies point one way, app -> ui -> session -> {acquisition, storage, reporting} -> motion;
#   core/motion includes no Qt header, nor do the protocol decoders (core/acquisition/protocol,
#   which the fuzzers link without Qt); no library below ui includes Qt Widgets; ui/ includes no
#   QtBluetooth or QtSql header; acquisition and storage do not include each other; ui/ includes
#   of the libraries only session, motion and reporting headers (storage and acquisition types
#   reach it through rehab/session/records.h and source_types.h, the database through the
#   session's services); neither Qt-free library links a Qt module; the real-time motion core
#   (rehab_motion) includes, compiles and links nothing of motion's io, sim and eval libraries and
#   no zlib; no CMakeLists.txt sets global include directories or link libraries; no ui header has
#   an inline member accessor that only tests call (they find widgets by object name).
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

# The real-time core (rehab_motion: core/motion/include and core/motion/src apart from its io, sim
# and eval folders) parses no file format from outside and needs no zlib: it includes no header of
# rehab_motion_io, _sim or _eval (the headers in core/motion/{io,sim,eval}/include, whichever there
# are) and no zlib header; its target compiles no source of those folders and links no zlib and
# none of those libraries (core/motion/CMakeLists.txt says which file goes where).
set(outer_motion_headers "")
foreach(lib io sim eval)
    file(GLOB headers RELATIVE "${SOURCE_DIR}/core/motion/${lib}/include/rehab/motion"
        "${SOURCE_DIR}/core/motion/${lib}/include/rehab/motion/*.h")
    list(APPEND outer_motion_headers ${headers})
endforeach()
list(TRANSFORM outer_motion_headers REPLACE "\\." "\\\\.")
list(JOIN outer_motion_headers "|" outer_motion_alternatives)
file(GLOB_RECURSE outer_motion_sources RELATIVE "${SOURCE_DIR}"
    "${SOURCE_DIR}/core/motion/src/io/*" "${SOURCE_DIR}/core/motion/src/sim/*"
    "${SOURCE_DIR}/core/motion/src/eval/*")
set(core_regex "[<\"](zlib\\.h|zconf\\.h|rehab/motion/(${outer_motion_alternatives}))[>\"]")
set(core_why "the real-time motion core includes no zlib and no header of motion io, sim or eval")
check(core/motion/include "${core_regex}" "${core_why}")
check(core/motion/src "${core_regex}" "${core_why}" ${outer_motion_sources})
if(EXISTS "${SOURCE_DIR}/core/motion/CMakeLists.txt")
    file(READ "${SOURCE_DIR}/core/motion/CMakeLists.txt" motion_cmake)
    string(REGEX MATCHALL "target_link_libraries\\(rehab_motion[ \t\r\n][^)]*\\)" core_links
        "${motion_cmake}")
    foreach(call IN LISTS core_links)
        if(call MATCHES "(ZLIB::|[ \t\r\n]z[ \t\r\n)]|rehab_motion_(io|sim|eval)|Rehab::Motion(Io|Sim|Eval))")
            set(violations "${violations}\n  core/motion/CMakeLists.txt: ${call}  (the real-time motion core links no zlib and no motion io, sim or eval)")
        endif()
    endforeach()
    string(REGEX MATCHALL "add_library\\(rehab_motion[ \t\r\n][^)]*\\)" core_adds "${motion_cmake}")
    foreach(call IN LISTS core_adds)
        string(REGEX MATCHALL "src/(io|sim|eval)/[A-Za-z0-9_.]+" outer_sources "${call}")
        foreach(source IN LISTS outer_sources)
            set(violations "${violations}\n  core/motion/CMakeLists.txt: rehab_motion compiles ${source}  (the real-time motion core compiles no source of motion io, sim or eval)")
        endforeach()
    endforeach()
endif()

# Tests find a page's widgets by object name (findChild), so a ui header hands out a member only to
# code of the program: every inline accessor of the form `T* name() const { return m_x; }` in
# ui/include is called somewhere in ui/ or app/ (`.name(`, `->name(`, `&Class::name`, or a bare
# `name(` in ui/src). The check is by name, so it never flags an accessor the program calls; it
# misses one that only tests call when its name is also called on something else (e.g. `model()`,
# which Qt's views have too), and accessors defined out of line.
set(ui_program_text "")
file(GLOB_RECURSE ui_program_files "${SOURCE_DIR}/ui/*.h" "${SOURCE_DIR}/ui/*.cpp"
    "${SOURCE_DIR}/app/*.h" "${SOURCE_DIR}/app/*.cpp")
set(ui_body_text "")
foreach(file IN LISTS ui_program_files)
    file(READ "${file}" text)
    string(APPEND ui_program_text "${text}\n")
    if(file MATCHES "/ui/src/")
        string(APPEND ui_body_text "${text}\n")
    endif()
endforeach()
file(GLOB ui_headers "${SOURCE_DIR}/ui/include/rehab/ui/*.h")
set(accessor_regex "^[ \t]*[A-Za-z_:]+[ \t]*\\*[ \t]*([a-z][A-Za-z0-9_]*)\\(\\)[ \t]*const[ \t]*\\{[ \t]*return[ \t]+m_[A-Za-z0-9_]+;[ \t]*\\}")
foreach(file IN LISTS ui_headers)
    file(STRINGS "${file}" lines REGEX "${accessor_regex}")
    foreach(line IN LISTS lines)
        string(REGEX MATCH "${accessor_regex}" ignored "${line}")
        set(name "${CMAKE_MATCH_1}")
        if(ui_program_text MATCHES "(\\.|->)[ \t\r\n]*${name}\\(|&[A-Za-z0-9_:]+::${name}[^A-Za-z0-9_]"
           OR ui_body_text MATCHES "[^A-Za-z0-9_:.>]${name}\\(")
            continue()
        endif()
        file(RELATIVE_PATH rel "${SOURCE_DIR}" "${file}")
        string(STRIP "${line}" stripped)
        set(violations "${violations}\n  ${rel}: ${stripped}  (an accessor no program code calls: tests find the widget by its object name)")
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
