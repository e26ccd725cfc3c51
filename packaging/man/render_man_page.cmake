# render_man_page.cmake: writes a man page from its hand-written template and the program's own help,
# so that the options and commands in the man page are always the ones the program has. Run by
# packaging/CMakeLists.txt after the program is built:
#   cmake -DPROGRAM=<exe> -DKIND=cli|workstation -DTEMPLATE=<x.1.in> -DOUTPUT=<x.1.gz>
#         -DVERSION=<v> -DDATE=<YYYY-MM-DD> -P render_man_page.cmake
# The template's @REHAB_MAN_VERSION@, @REHAB_MAN_DATE@ and @REHAB_MAN_GENERATED@ are replaced; the last
# by the commands (cli) or the options (workstation), each as the program prints them.
cmake_minimum_required(VERSION 3.25)

foreach(var PROGRAM KIND TEMPLATE OUTPUT VERSION DATE)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "render_man_page.cmake needs -D${var}=...")
    endif()
endforeach()

# English help whatever the build machine's locale; the workstation needs no display for --help.
set(ENV{LC_ALL} C)
set(ENV{LANG} C)
set(ENV{LANGUAGE} "")
set(ENV{QT_QPA_PLATFORM} offscreen)
# A sanitizer build (the asan preset) must not fail the build over what Qt leaks at exit.
set(ENV{ASAN_OPTIONS} "$ENV{ASAN_OPTIONS}:detect_leaks=0")

# run_help(<out-var> args...): the program's standard output for these arguments.
function(run_help out)
    execute_process(COMMAND "${PROGRAM}" ${ARGN}
        OUTPUT_VARIABLE text ERROR_VARIABLE ignored RESULT_VARIABLE status TIMEOUT 60)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "'${PROGRAM} ${ARGN}' failed (${status}): ${ignored}")
    endif()
    set(${out} "${text}" PARENT_SCOPE)
endfunction()

# roff_literal(<out-var> text): text safe inside .nf/.fi: backslashes, minus signs and lines that
# start with a control character escaped.
function(roff_literal out text)
    string(REPLACE "\\" "\\e" text "${text}")
    string(REPLACE "-" "\\-" text "${text}")
    string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
    string(REGEX REPLACE "\n+$" "" text "${text}")
    set(${out} "${text}" PARENT_SCOPE)
endfunction()

set(generated "")
if(KIND STREQUAL "cli")
    run_help(usage --help)
    # The command lines of the help: two spaces, the name, spaces, the summary.
    string(REGEX MATCH "\nCommands:\n(.*)" commands_part "${usage}")
    # (A semicolon would split a CMake list: kept as a placeholder until the line is parsed.)
    string(REPLACE ";" "<semicolon>" commands_part "${CMAKE_MATCH_1}")
    string(REPLACE "\n" ";" lines "${commands_part}")
    foreach(line IN LISTS lines)
        if(NOT line MATCHES "^  ([a-z][a-z0-9-]*) +(.*)$")
            continue()
        endif()
        set(name "${CMAKE_MATCH_1}")
        string(REPLACE "<semicolon>" ";" summary "${CMAKE_MATCH_2}")
        if(name STREQUAL "help" OR name STREQUAL "version")
            continue()
        endif()
        run_help(command_help ${name} --help)
        roff_literal(summary_roff "${summary}")
        roff_literal(help_roff "${command_help}")
        string(APPEND generated ".SS ${name}\n${summary_roff}\n.PP\n.nf\n.RS 4\n${help_roff}\n.RE\n.fi\n")
    endforeach()
    if(generated STREQUAL "")
        message(FATAL_ERROR "No commands found in '${PROGRAM} --help'")
    endif()
elseif(KIND STREQUAL "workstation")
    run_help(usage --help)
    # From "Options:" on; the usage line names the build folder's path, the man page has SYNOPSIS.
    string(REGEX MATCH "\nOptions:\n(.*)" options_part "${usage}")
    if(CMAKE_MATCH_1 STREQUAL "")
        message(FATAL_ERROR "No options found in '${PROGRAM} --help'")
    endif()
    roff_literal(options_roff "${CMAKE_MATCH_1}")
    set(generated ".nf\n.RS 4\n${options_roff}\n.RE\n.fi\n")
else()
    message(FATAL_ERROR "KIND must be cli or workstation, not '${KIND}'")
endif()

file(READ "${TEMPLATE}" page)
string(REPLACE "@REHAB_MAN_VERSION@" "${VERSION}" page "${page}")
string(REPLACE "@REHAB_MAN_DATE@" "${DATE}" page "${page}")
string(REPLACE "@REHAB_MAN_GENERATED@\n" "${generated}" page "${page}")

# Debian installs man pages gzip-compressed, without a time stamp (reproducible: -n).
get_filename_component(output_dir "${OUTPUT}" DIRECTORY)
string(REGEX REPLACE "\\.gz$" "" plain "${OUTPUT}")
file(WRITE "${plain}" "${page}")
execute_process(COMMAND gzip -n -9 -f "${plain}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "gzip ${plain} failed")
endif()
