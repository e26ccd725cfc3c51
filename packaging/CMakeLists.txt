# Packaging: the desktop entry and icon, and a Debian package through CPack (packaging issue deepens
# it with AppStream metadata, a man page and run-time plugin dependencies).
install(FILES rehabmotion.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/rehabmotion.svg
    DESTINATION share/icons/hicolor/scalable/apps)

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "rehabmotion")
set(CPACK_PACKAGE_VENDOR "RehabMotion")
set(CPACK_PACKAGE_CONTACT "RehabMotion developers <rehabmotion@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Plugins Qt loads at run time, which the shared-library scan cannot see.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite, qt6-qpa-plugins")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
