# Checks the library boundaries of docs/architecture.md by reading the sources:
#   core/motion includes no Qt header; ui/ includes no QtBluetooth or QtSql header; acquisition and
#   storage do not include each other. Run as: cmake -DSOURCE_DIR=<repo> -P check_boundaries.cmake
if(NOT SOURCE_DIR)
    message(FATAL_ERROR "SOURCE_DIR is not set")
endif()

set(violations "")

# check(<glob root> <regex> <why>)
function(check root regex why)
    file(GLOB_RECURSE files "${SOURCE_DIR}/${root}/*.h" "${SOURCE_DIR}/${root}/*.cpp")
    foreach(file IN LISTS files)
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
check(ui "[<\"](QtBluetooth|QtSql|QBluetooth|QLowEnergy|QSql)" "the UI reaches devices and data through the session and storage APIs")
check(core/acquisition "rehab/storage/" "acquisition never includes storage")
check(core/storage "rehab/acquisition/" "storage never includes acquisition")
check(core/motion "rehab/(acquisition|storage|session|reporting|ui)/" "motion depends on nothing above it")

file(GLOB_RECURSE motion_files "${SOURCE_DIR}/core/motion/*.h" "${SOURCE_DIR}/core/motion/*.cpp")
list(LENGTH motion_files motion_count)
if(motion_count EQUAL 0)
    message(FATAL_ERROR "no sources found under ${SOURCE_DIR}/core/motion: wrong SOURCE_DIR?")
endif()

if(violations)
    message(FATAL_ERROR "Library boundary violations:${violations}")
endif()
message(STATUS "Library boundaries hold (${motion_count} motion files checked among others).")
