# Fails when a translation file other than English has a string without a finished translation,
# so that a string added to the code without translating it is noticed at once.
# Usage: cmake -DTS_DIR=<translations folder> -P check_translations.cmake
file(GLOB ts_files "${TS_DIR}/rehabmotion_*.ts")
set(problems "")
foreach(ts IN LISTS ts_files)
    get_filename_component(name "${ts}" NAME)
    if(name STREQUAL "rehabmotion_en.ts")
        continue() # the source language: its entries stay empty by design
    endif()
    file(READ "${ts}" text)
    # CMake lists split at semicolons, which XML entities (&apos;) contain.
    string(REPLACE ";" "" text "${text}")
    string(REGEX MATCHALL "<source>[^<]*</source>[ \t\r\n]*<translation type=\"unfinished\"" open
        "${text}")
    list(LENGTH open count)
    if(count GREATER 0)
        foreach(entry IN LISTS open)
            string(REGEX REPLACE "<source>([^<]*)</source>.*" "\\1" source "${entry}")
            string(APPEND problems "  ${name}: \"${source}\"\n")
        endforeach()
    endif()
endforeach()
list(LENGTH ts_files ts_count)
if(ts_count LESS 3)
    message(FATAL_ERROR "Expected the en, zh_CN and de translation files in ${TS_DIR}.")
endif()
if(problems)
    message(FATAL_ERROR "Untranslated strings (run the update_translations target, then translate):\n${problems}")
endif()
message(STATUS "Every string is translated in ${ts_count} files.")
