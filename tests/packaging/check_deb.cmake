# packaging.deb: checks the Debian package CPack built in this build folder (`cmake --build <dir>
# --target package`; scripts/package-test does it): its name, version, the file list (dpkg-deb -c)
# and Depends (dpkg-deb -f), among them the run-time plugins the shared-library scan cannot see.
# Without a package in the build folder it prints SKIPPED and ctest counts it as skipped.
#   cmake -DBUILD_DIR=<build> -DVERSION=<project version> [-DSCRATCH=<dir>] -P check_deb.cmake
cmake_minimum_required(VERSION 3.25)

foreach(var BUILD_DIR VERSION)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "check_deb.cmake needs -D${var}=...")
    endif()
endforeach()

file(GLOB debs "${BUILD_DIR}/rehabmotion_${VERSION}-*.deb")
if(NOT debs)
    message("SKIPPED: no rehabmotion_${VERSION}-*.deb in ${BUILD_DIR} (build it with "
            "`cmake --build ${BUILD_DIR} --target package` or scripts/package-test)")
    return()
endif()
list(GET debs 0 deb)
find_program(DPKG_DEB dpkg-deb REQUIRED)

set(failures "")
macro(fail text)
    string(APPEND failures "  ${text}\n")
endmacro()

function(control_field out field)
    execute_process(COMMAND ${DPKG_DEB} -f "${deb}" ${field} OUTPUT_VARIABLE value
        OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "dpkg-deb -f ${deb} ${field} failed")
    endif()
    set(${out} "${value}" PARENT_SCOPE)
endfunction()

control_field(package Package)
control_field(version Version)
control_field(depends Depends)
control_field(section Section)
if(NOT package STREQUAL "rehabmotion")
    fail("Package is '${package}', not rehabmotion")
endif()
if(NOT version MATCHES "^${VERSION}-[0-9]+$")
    fail("Version is '${version}', not ${VERSION}-<revision>")
endif()
if(NOT section STREQUAL "science")
    fail("Section is '${section}', not science")
endif()

# Depends: the shared libraries (from dpkg-shlibdeps) and what Qt loads at run time.
string(REPLACE ", " ";" depends_list "${depends}")
set(names "")
foreach(entry IN LISTS depends_list)
    # "libqt6core6 (>= 6.4.0)" or "a | b": every alternative's name counts.
    string(REGEX REPLACE " *\\([^)]*\\)" "" entry "${entry}")
    string(REPLACE " | " ";" alternatives "${entry}")
    list(APPEND names ${alternatives})
endforeach()
foreach(required libc6 libqt6core6 libqt6gui6 libqt6widgets6 libqt6sql6 libqt6bluetooth6
        libqt6charts6 libqt63dcore6 libqt63drender6 libqt63dextras6
        libqt6sql6-sqlite libqt6sql6-psql qt6-qpa-plugins libqt6svg6 fonts-dejavu-core
        fonts-noto-cjk libgl1-mesa-dri)
    if(NOT required IN_LIST names)
        fail("Depends lacks ${required}: ${depends}")
    endif()
endforeach()

# The file list: every installed path, "./usr/bin/rehabmotion" style, from the sixth column on.
execute_process(COMMAND ${DPKG_DEB} -c "${deb}" OUTPUT_VARIABLE listing RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "dpkg-deb -c ${deb} failed")
endif()
set(app_id "invalid.rehabmotion.RehabMotion")
set(expected
    ./usr/bin/rehabmotion
    ./usr/bin/rehabmotion-cli
    ./usr/share/applications/${app_id}.desktop
    ./usr/share/metainfo/${app_id}.metainfo.xml
    ./usr/share/icons/hicolor/scalable/apps/rehabmotion.svg
    ./usr/share/man/man1/rehabmotion.1.gz
    ./usr/share/man/man1/rehabmotion-cli.1.gz
    ./usr/share/rehabmotion/skeleton.txt
    ./usr/share/doc/rehabmotion/copyright
    ./usr/share/doc/rehabmotion/changelog.gz
    ./usr/share/doc/rehabmotion/changelog.Debian.gz
    ./usr/share/doc/rehabmotion/user-guide.md
    ./usr/share/doc/rehabmotion/validation.md)
foreach(size 16 22 24 32 48 64 128 256)
    list(APPEND expected ./usr/share/icons/hicolor/${size}x${size}/apps/rehabmotion.png)
endforeach()
foreach(path IN LISTS expected)
    string(REPLACE "." "\\." pattern "${path}")
    if(NOT listing MATCHES " ${pattern}\n")
        fail("the package lacks ${path}")
    endif()
endforeach()
# Nothing of the build leaks in: no static libraries, headers or test programs, and only /usr.
if(listing MATCHES "\\.a\n|\\.h\n|_tests\n|/include/")
    fail("the package holds build files (static libraries, headers or tests)")
endif()
string(REGEX MATCHALL " \\./[^ \n]*" paths "${listing}")
foreach(path IN LISTS paths)
    if(NOT path MATCHES "^ \\./(usr(/.*)?)?$")
        fail("installs outside /usr: ${path}")
    endif()
endforeach()
# Stripped programs: a ci build carries -g1 debug information, which does not belong in a package.
find_program(READELF readelf)
if(READELF AND DEFINED SCRATCH)
    file(REMOVE_RECURSE "${SCRATCH}/deb")
    file(MAKE_DIRECTORY "${SCRATCH}/deb")
    execute_process(COMMAND ${DPKG_DEB} -x "${deb}" "${SCRATCH}/deb" RESULT_VARIABLE status)
    foreach(program rehabmotion rehabmotion-cli)
        execute_process(COMMAND ${READELF} -S "${SCRATCH}/deb/usr/bin/${program}"
            OUTPUT_VARIABLE sections RESULT_VARIABLE status)
        if(NOT status EQUAL 0)
            fail("readelf cannot read /usr/bin/${program} of the package")
        elseif(sections MATCHES "\\.debug_info")
            fail("/usr/bin/${program} is not stripped")
        endif()
    endforeach()
endif()

if(NOT failures STREQUAL "")
    message(FATAL_ERROR "${deb} is not right:\n${failures}")
endif()
message(STATUS "${deb}: ${package} ${version}, ${section}\n  Depends: ${depends}")
