# libFuzzer targets (clang only): scripts/fuzz configures build/fuzz with clang and -DREHAB_FUZZ=ON,
# builds these targets and runs each for a bounded time from its committed seed corpus
# (tests/fuzz/corpus/<target>/). Every target is compiled with the fuzzer's coverage, AddressSanitizer
# and UndefinedBehaviorSanitizer (no recovery: the first report is a crash).
#   rehab_protocol_fuzz   the node protocol and WitMotion decoders and the timeline behind them
#   rehab_movella_dot_fuzz  the Movella DOT payload decoder, its timestamp unwrap and the timeline
#   rehab_raw_csv_fuzz    the raw CSV importer (motion::readRawCsv)
#   rehab_broad_fuzz      the BROAD CSV(.gz) reader (motion::readBroadTrial)
#   rehab_skeleton_fuzz   the skeleton-definition loader (motion::parseSkeletonDefinition)
#   rehab_chunk_codec_fuzz  the stored-chunk decoder (storage::detail::decodeSampleChunk, ...Angle...)
#   rehab_import_end_to_end_fuzz  reader, posture calibration, storage (SQLite) and replay
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "REHAB_FUZZ needs clang (libFuzzer); run scripts/fuzz")
endif()
find_package(ZLIB REQUIRED)
set(_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
set(_fuzz_link -fsanitize=fuzzer,address,undefined)

# rehab_fuzzable_copy(<target> LIBS ...): the library <target> compiled once more from its own
# source list, with the fuzzer's coverage instrumentation, as <target>_fuzzable (the <target> of
# this build is not instrumented, so libFuzzer could not see inside it). LIBS are its links, with
# the fuzzable copies in place of the libraries they copy.
function(rehab_fuzzable_copy target)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    get_target_property(_dir ${target} SOURCE_DIR)
    get_target_property(_relative_sources ${target} SOURCES)
    set(_sources "")
    set(_own_units "")
    foreach(_source IN LISTS _relative_sources)
        get_source_file_property(_own_unit ${_source} DIRECTORY ${_dir} SKIP_UNITY_BUILD_INCLUSION)
        cmake_path(ABSOLUTE_PATH _source BASE_DIRECTORY ${_dir})
        list(APPEND _sources ${_source})
        if(_own_unit)
            list(APPEND _own_units ${_source})
        endif()
    endforeach()
    add_library(${target}_fuzzable STATIC ${_sources})
    # Source properties belong to a directory: the files the library compiles as units of their
    # own (core/motion's fusion filters) stay so here, in a unity build as in the library's.
    if(_own_units)
        set_source_files_properties(${_own_units} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
    # its public include directories (several libraries may share one source directory, each with
    # an include directory of its own, as core/motion's do),
    target_include_directories(${target}_fuzzable PUBLIC
        $<TARGET_PROPERTY:${target},INTERFACE_INCLUDE_DIRECTORIES>)
    # and its private ones (e.g. the generated header of motion's compiled-in normal ranges).
    target_include_directories(${target}_fuzzable PRIVATE
        $<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>)
    target_compile_definitions(${target}_fuzzable PRIVATE
        $<TARGET_PROPERTY:${target},COMPILE_DEFINITIONS>)
    target_link_libraries(${target}_fuzzable ${ARG_LIBS})
    target_compile_options(${target}_fuzzable PRIVATE ${_fuzz_flags})
    set_target_properties(${target}_fuzzable PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
    rehab_set_target_options(${target}_fuzzable)
endfunction()

# The motion core, its file readers (raw CSV, BROAD with zlib), and the Qt-free protocol decoders
# and timeline (core/acquisition/protocol).
rehab_fuzzable_copy(rehab_motion LIBS PUBLIC Eigen3::Eigen tl::expected)
rehab_fuzzable_copy(rehab_motion_io LIBS PUBLIC rehab_motion_fuzzable PRIVATE ZLIB::ZLIB)
rehab_fuzzable_copy(rehab_protocol LIBS PUBLIC rehab_motion_fuzzable)

# rehab_add_fuzzer(<name> SOURCES ... LIBS ... INCLUDES ...)
function(rehab_add_fuzzer name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS})
    target_compile_options(${name} PRIVATE ${_fuzz_flags})
    target_link_options(${name} PRIVATE ${_fuzz_link})
    set_target_properties(${name} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
    rehab_set_target_options(${name})
endfunction()

rehab_add_fuzzer(rehab_protocol_fuzz SOURCES protocol_fuzz.cpp LIBS rehab_protocol_fuzzable)
rehab_add_fuzzer(rehab_movella_dot_fuzz SOURCES movella_dot_fuzz.cpp LIBS rehab_protocol_fuzzable)
rehab_add_fuzzer(rehab_raw_csv_fuzz SOURCES raw_csv_fuzz.cpp LIBS rehab_motion_io_fuzzable)
rehab_add_fuzzer(rehab_broad_fuzz SOURCES broad_trial_fuzz.cpp LIBS rehab_motion_io_fuzzable)
rehab_add_fuzzer(rehab_skeleton_fuzz SOURCES skeleton_fuzz.cpp LIBS rehab_motion_fuzzable)

# The stored-chunk decoder (storage's chunk_codec.cpp, instrumented here) on QtCore.
set(_storage ${PROJECT_SOURCE_DIR}/core/storage)
rehab_add_fuzzer(rehab_chunk_codec_fuzz
    SOURCES chunk_codec_fuzz.cpp ${_storage}/src/chunk_codec.cpp
    INCLUDES ${_storage}/src ${PROJECT_SOURCE_DIR}/core/motion/include
    LIBS Qt6::Core Eigen3::Eigen tl::expected)

# The whole import (issue 18, item 1): the raw CSV reader, the posture calibration and angles, the
# storage library (instrumented here, with its QObject writer moc'ed) on a real SQLite file, and
# the replay of what was stored.
get_target_property(_storage_sources rehab_storage SOURCES)
list(TRANSFORM _storage_sources PREPEND ${_storage}/)
rehab_add_fuzzer(rehab_import_end_to_end_fuzz
    SOURCES import_end_to_end_fuzz.cpp ${_storage_sources}
    INCLUDES ${_storage}/include ${_storage}/src
    LIBS rehab_motion_io_fuzzable Qt6::Core Qt6::Sql)
set_target_properties(rehab_import_end_to_end_fuzz PROPERTIES AUTOMOC ON)
