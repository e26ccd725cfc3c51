# Packaging: what `cmake --install` puts under the prefix besides the programs (desktop entry, icons,
# AppStream metadata, man pages, documentation), and the Debian package CPack builds from it:
#   cmake --build build/ci --target package        (or: cd build/ci && cpack)
# The version everywhere (package, --version, About box, reports, metainfo, man pages) is the one of
# project() in the top-level CMakeLists.txt. scripts/package-test builds, installs and tries it.
include(GNUInstallDirs)

# The AppStream component id, also the desktop entry's file name (reverse DNS of the homepage's
# domain, which is a placeholder until the project has its own).
set(REHAB_APP_ID "invalid.rehabmotion.RehabMotion")
# The date of the release PROJECT_VERSION names: AppStream and the man pages show it.
set(REHAB_RELEASE_DATE "2026-12-15")
set(REHAB_RELEASE_DAY "Tue, 15 Dec 2026") # the same day as Debian's changelog writes it

install(FILES ${REHAB_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/rehabmotion.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# The PNG sizes are rendered from the same SVG by packaging/icons/render-icons and committed.
foreach(size 16 22 24 32 48 64 128 256)
    install(FILES icons/hicolor/${size}x${size}/apps/rehabmotion.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()

configure_file(${REHAB_APP_ID}.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/${REHAB_APP_ID}.metainfo.xml
    @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${REHAB_APP_ID}.metainfo.xml
    DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

# Man pages: hand-written templates whose OPTIONS / COMMANDS come from the built programs' --help
# (target rehab_man_pages, built with everything).
set(rehab_man_pages "")
foreach(program rehabmotion rehabmotion-cli)
    if(program STREQUAL "rehabmotion-cli")
        set(kind cli)
    else()
        set(kind workstation)
    endif()
    set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${program}.1.gz)
    add_custom_command(OUTPUT ${page}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> -DKIND=${kind}
            -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/man/${program}.1.in -DOUTPUT=${page}
            -DVERSION=${PROJECT_VERSION} -DDATE=${REHAB_RELEASE_DATE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/man/render_man_page.cmake
        DEPENDS ${program} ${CMAKE_CURRENT_SOURCE_DIR}/man/${program}.1.in
            ${CMAKE_CURRENT_SOURCE_DIR}/man/render_man_page.cmake
        COMMENT "Writing the man page of ${program}"
        VERBATIM)
    list(APPEND rehab_man_pages ${page})
endforeach()
add_custom_target(rehab_man_pages ALL DEPENDS ${rehab_man_pages})
install(FILES ${rehab_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# Documentation a clinic reads without the source (the guide, the validation, the formats, ...), in
# the folder Debian names after the package.
set(rehab_docdir ${CMAKE_INSTALL_DATADIR}/doc/rehabmotion)
file(GLOB rehab_docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CONTRIBUTING.md ${rehab_docs}
    DESTINATION ${rehab_docdir})
# The changelogs under the names Debian gives them: the project's, and the package's own.
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
configure_file(changelog.Debian.in ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian @ONLY)
set(rehab_changelogs ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.gz
    ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.Debian.gz)
add_custom_command(OUTPUT ${rehab_changelogs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/doc
    COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/CHANGELOG.md
        -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.gz
        -P ${CMAKE_CURRENT_SOURCE_DIR}/gzip_file.cmake
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian
        -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.Debian.gz
        -P ${CMAKE_CURRENT_SOURCE_DIR}/gzip_file.cmake
    DEPENDS ${PROJECT_SOURCE_DIR}/CHANGELOG.md ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian
        ${CMAKE_CURRENT_SOURCE_DIR}/gzip_file.cmake
    COMMENT "Compressing the changelogs"
    VERBATIM)
add_custom_target(rehab_changelogs ALL DEPENDS ${rehab_changelogs})
install(FILES ${rehab_changelogs} DESTINATION ${rehab_docdir})
install(FILES copyright DESTINATION ${rehab_docdir})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/images DESTINATION ${rehab_docdir}
    FILES_MATCHING PATTERN "*.png")

# The Debian package.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "rehabmotion")
set(CPACK_PACKAGE_VENDOR "RehabMotion")
set(CPACK_PACKAGE_CONTACT "RehabMotion developers <rehabmotion@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# The long description; CPack puts the summary above it.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "RehabMotion is a workstation for physiotherapists who measure a patient's
joint range of motion with wireless inertial sensors strapped to the body:
patients and sessions, sensor and posture calibration, a live 3D skeleton
with the clinical joint angles, replay, before/after comparison, PDF reports
and CSV, BVH, C3D and OpenSim exports. rehabmotion-cli does the same work in
batch. A simulated sensor suit lets every workflow be tried without hardware.
.
It is research software, not a certified medical device.")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What the program loads at run time and the shared-library scan cannot see (measured by installing
# the package on a bare Debian 12; docs/user-guide.md, "Installation"): Qt's platform plugins
# (xcb is in libqt6gui6, qt6-qpa-plugins has the others), the SQLite and PostgreSQL database
# drivers, the SVG plugin for the window icon, the report's fonts (DejaVu Sans for Latin text, Noto
# Sans CJK for Chinese), and Mesa for Qt 3D's OpenGL on machines without a GPU driver of their own.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libqt6sql6-sqlite, libqt6sql6-psql, qt6-qpa-plugins, libqt6svg6, fonts-dejavu-core, fonts-noto-cjk, libgl1-mesa-dri")
# Bluetooth LE needs the BlueZ daemon; Qt's own dialogs are translated by qt6-translations-l10n;
# xvfb runs the workstation on a machine without a screen.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "bluez, qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb, postgresql")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Only the programs and the files above: the static libraries are linked in.
include(CPack)
