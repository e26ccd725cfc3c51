# packaging.install_tree: installs the build into a scratch prefix (as the Debian package does) and
# checks that every file a clinic's machine needs is there and well-formed: the two programs, which
# report the project version; the desktop entry and AppStream metadata, validated with
# desktop-file-validate and appstreamcli when those are installed; the icon in every hicolor size
# with the size its folder names; both man pages; the skeleton template and the documentation.
#   cmake -DBUILD_DIR=<build> -DSCRATCH=<dir> -DVERSION=<project version> -P check_install_tree.cmake
cmake_minimum_required(VERSION 3.25)

foreach(var BUILD_DIR SCRATCH VERSION)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "check_install_tree.cmake needs -D${var}=...")
    endif()
endforeach()

set(root "${SCRATCH}/root")
file(REMOVE_RECURSE "${root}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${root}/usr"
    OUTPUT_QUIET ERROR_VARIABLE install_errors RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "cmake --install failed: ${install_errors}")
endif()

set(failures "")
macro(fail text)
    string(APPEND failures "  ${text}\n")
endmacro()

set(app_id "invalid.rehabmotion.RehabMotion")
set(expected
    usr/bin/rehabmotion
    usr/bin/rehabmotion-cli
    usr/share/applications/${app_id}.desktop
    usr/share/metainfo/${app_id}.metainfo.xml
    usr/share/icons/hicolor/scalable/apps/rehabmotion.svg
    usr/share/man/man1/rehabmotion.1.gz
    usr/share/man/man1/rehabmotion-cli.1.gz
    usr/share/rehabmotion/skeleton.txt
    usr/share/doc/rehabmotion/copyright
    usr/share/doc/rehabmotion/README.md
    usr/share/doc/rehabmotion/changelog.gz
    usr/share/doc/rehabmotion/changelog.Debian.gz
    usr/share/doc/rehabmotion/user-guide.md
    usr/share/doc/rehabmotion/validation.md)
set(icon_sizes 16 22 24 32 48 64 128 256)
foreach(size IN LISTS icon_sizes)
    list(APPEND expected usr/share/icons/hicolor/${size}x${size}/apps/rehabmotion.png)
endforeach()
foreach(path IN LISTS expected)
    if(NOT EXISTS "${root}/${path}")
        fail("missing: /${path}")
    endif()
endforeach()

# The PNG header's IHDR chunk holds width and height as big-endian 32-bit numbers at bytes 16-23.
foreach(size IN LISTS icon_sizes)
    set(png "${root}/usr/share/icons/hicolor/${size}x${size}/apps/rehabmotion.png")
    if(EXISTS "${png}")
        file(READ "${png}" header LIMIT 24 HEX)
        string(SUBSTRING "${header}" 0 16 signature)
        string(SUBSTRING "${header}" 32 8 width_hex)
        string(SUBSTRING "${header}" 40 8 height_hex)
        math(EXPR width "0x${width_hex}")
        math(EXPR height "0x${height_hex}")
        if(NOT signature STREQUAL "89504e470d0a1a0a" OR NOT width EQUAL size
           OR NOT height EQUAL size)
            fail("${size}x${size}/apps/rehabmotion.png is not a ${size}x${size} PNG (${width}x${height})")
        endif()
    endif()
endforeach()

# One version everywhere: the CLI, the workstation, the metainfo and the man pages.
if(EXISTS "${root}/usr/bin/rehabmotion-cli")
    execute_process(COMMAND "${root}/usr/bin/rehabmotion-cli" --version
        OUTPUT_VARIABLE cli_version RESULT_VARIABLE status)
    if(NOT status EQUAL 0 OR NOT cli_version STREQUAL "rehabmotion-cli ${VERSION}\n")
        fail("rehabmotion-cli --version says '${cli_version}', not 'rehabmotion-cli ${VERSION}'")
    endif()
endif()
if(EXISTS "${root}/usr/bin/rehabmotion")
    set(ENV{QT_QPA_PLATFORM} offscreen)
    execute_process(COMMAND "${root}/usr/bin/rehabmotion" --version
        OUTPUT_VARIABLE gui_version ERROR_QUIET RESULT_VARIABLE status TIMEOUT 60)
    if(NOT status EQUAL 0 OR NOT gui_version MATCHES "^RehabMotion ${VERSION}\n")
        fail("rehabmotion --version says '${gui_version}', not 'RehabMotion ${VERSION}'")
    endif()
endif()
set(metainfo "${root}/usr/share/metainfo/${app_id}.metainfo.xml")
if(EXISTS "${metainfo}")
    file(READ "${metainfo}" text)
    if(NOT text MATCHES "<release version=\"${VERSION}\"")
        fail("${app_id}.metainfo.xml names no release ${VERSION}")
    endif()
endif()
foreach(page rehabmotion rehabmotion-cli)
    set(gz "${root}/usr/share/man/man1/${page}.1.gz")
    if(EXISTS "${gz}")
        execute_process(COMMAND gzip -dc "${gz}" OUTPUT_VARIABLE text RESULT_VARIABLE status)
        if(NOT status EQUAL 0)
            fail("${page}.1.gz is not a gzip file")
        elseif(NOT text MATCHES "\\.TH [A-Z-]+ 1 \"[0-9-]+\" \"RehabMotion ${VERSION}\"")
            fail("${page}.1 does not name version ${VERSION} in its .TH line")
        elseif(NOT text MATCHES "\\.SS angles\n" AND NOT text MATCHES "\\\\-\\\\-database <file>")
            # The generated part: the cli's commands or the workstation's options, from --help.
            fail("${page}.1 has no generated commands or options")
        endif()
    endif()
endforeach()

# The metadata validators, when this machine has them (scripts/common.sh installs both).
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
if(DESKTOP_FILE_VALIDATE AND EXISTS "${root}/usr/share/applications/${app_id}.desktop")
    execute_process(COMMAND ${DESKTOP_FILE_VALIDATE} "${root}/usr/share/applications/${app_id}.desktop"
        OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
    if(NOT status EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
        fail("desktop-file-validate: ${out}${err}")
    endif()
else()
    message(STATUS "desktop-file-validate not installed: the desktop entry is not validated")
endif()
find_program(APPSTREAMCLI appstreamcli)
if(APPSTREAMCLI AND EXISTS "${metainfo}")
    # Infos are allowed: the id's top-level domain (.invalid) is one the validator does not know.
    execute_process(COMMAND ${APPSTREAMCLI} validate --no-net --no-color "${metainfo}"
        OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
    if(NOT status EQUAL 0 OR "${out}" MATCHES "(^|\n)[EW]: ")
        fail("appstreamcli validate: ${out}${err}")
    endif()
else()
    message(STATUS "appstreamcli not installed: the AppStream metadata is not validated")
endif()

if(NOT failures STREQUAL "")
    message(FATAL_ERROR "The installed tree in ${root} is not complete:\n${failures}")
endif()
message(STATUS "Installed tree complete: ${root}")
