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
