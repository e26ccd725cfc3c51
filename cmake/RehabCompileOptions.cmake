# Project-wide compile options, applied per target through rehab_set_target_options() so that nothing
# leaks into imported targets or global state.

function(rehab_set_target_options target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
        -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion -Wno-sign-conversion)
    # A unity build includes each source into a combined file, so GCC takes a test fixture in an
    # anonymous namespace for one defined in a header and warns about the TEST_F types derived
    # from it; within one unity file there is no second definition to disagree with.
    if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
    endif()
    if(REHAB_WARNINGS_AS_ERRORS)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
    # Keep Qt's keywords out of the way of other libraries (Eigen, GoogleTest); use Q_SIGNALS / Q_SLOTS
    # / Q_EMIT in our headers.
    target_compile_definitions(${target} PRIVATE QT_NO_KEYWORDS QT_NO_CAST_FROM_ASCII
        QT_NO_URL_CAST_FROM_STRING)
endfunction()

if(REHAB_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
endif()

# Precompiled headers (issue 21 item 5). Only where they pay: rehab_ui is built file by file (33
# translation units that each parse the same Qt Widgets and Eigen headers; a precompiled set
# saves about 2 s of 3-5 s per file, docs/reliability.md "CI time"), and the UI tests reuse its
# header. The unity-built libraries parse their headers once per eight files already, and a test
# target of one or two files would spend more building its own header than it saves.
option(REHAB_PRECOMPILE_HEADERS "Precompile the Qt Widgets and Eigen headers of the UI and its tests" ON)

function(rehab_precompile_ui_headers target)
    if(NOT REHAB_PRECOMPILE_HEADERS)
        return()
    endif()
    target_precompile_headers(${target} PRIVATE
        <algorithm> <cmath> <functional> <memory> <optional> <vector>
        <Eigen/Core> <Eigen/Geometry>
        <QtCore/QDateTime> <QtCore/QLocale> <QtCore/QObject> <QtCore/QString> <QtCore/QTimer>
        <QtWidgets/QComboBox> <QtWidgets/QDialog> <QtWidgets/QHBoxLayout> <QtWidgets/QLabel>
        <QtWidgets/QPushButton> <QtWidgets/QVBoxLayout> <QtWidgets/QWidget>)
endfunction()

# Every executable defined so far in the calling directory compiles against rehab_ui's
# precompiled header (a test's own one or two files would not repay one of their own). GCC takes a
# precompiled header only with the macros it was made with, so each such target also gets
# rehab_ui's own libraries (the Qt modules' QT_*_LIB definitions); it links them anyway, through
# the static rehab_ui.
function(rehab_reuse_ui_headers_in_directory)
    if(NOT REHAB_PRECOMPILE_HEADERS)
        return()
    endif()
    get_target_property(ui_libraries rehab_ui LINK_LIBRARIES)
    get_property(targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
        get_target_property(type ${target} TYPE)
        if(type STREQUAL "EXECUTABLE")
            target_link_libraries(${target} PRIVATE ${ui_libraries})
            target_precompile_headers(${target} REUSE_FROM rehab_ui)
        endif()
    endforeach()
endfunction()
