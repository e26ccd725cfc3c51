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

# The motion core once more, with the fuzzer's coverage instrumentation (the rehab_motion target of
# this build is not instrumented, so libFuzzer could not see inside it).
get_target_property(_motion_sources rehab_motion SOURCES)
set(_motion_dir ${PROJECT_SOURCE_DIR}/core/motion)
list(TRANSFORM _motion_sources PREPEND ${_motion_dir}/)
add_library(rehab_motion_fuzzable STATIC ${_motion_sources})
target_include_directories(rehab_motion_fuzzable PUBLIC ${_motion_dir}/include)
# and its private ones (the generated header of the compiled-in normal ranges).
target_include_directories(rehab_motion_fuzzable PRIVATE
    $<TARGET_PROPERTY:rehab_motion,INCLUDE_DIRECTORIES>)
target_compile_definitions(rehab_motion_fuzzable PRIVATE
    $<TARGET_PROPERTY:rehab_motion,COMPILE_DEFINITIONS>)
target_link_libraries(rehab_motion_fuzzable PUBLIC Eigen3::Eigen tl::expected PRIVATE ZLIB::ZLIB)
target_compile_options(rehab_motion_fuzzable PRIVATE ${_fuzz_flags})
set_target_properties(rehab_motion_fuzzable PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
rehab_set_target_options(rehab_motion_fuzzable)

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

set(_acq ${PROJECT_SOURCE_DIR}/core/acquisition)
rehab_add_fuzzer(rehab_protocol_fuzz
    SOURCES protocol_fuzz.cpp ${_acq}/src/node_protocol.cpp ${_acq}/src/timeline.cpp
        ${_acq}/src/witmotion_protocol.cpp
    INCLUDES ${_acq}/include ${PROJECT_SOURCE_DIR}/core/motion/include
    LIBS Eigen3::Eigen tl::expected)
rehab_add_fuzzer(rehab_movella_dot_fuzz
    SOURCES movella_dot_fuzz.cpp ${_acq}/src/movella_dot_protocol.cpp ${_acq}/src/node_protocol.cpp
        ${_acq}/src/timeline.cpp
    INCLUDES ${_acq}/include ${PROJECT_SOURCE_DIR}/core/motion/include
    LIBS Eigen3::Eigen tl::expected)
rehab_add_fuzzer(rehab_raw_csv_fuzz SOURCES raw_csv_fuzz.cpp LIBS rehab_motion_fuzzable)
rehab_add_fuzzer(rehab_broad_fuzz SOURCES broad_trial_fuzz.cpp LIBS rehab_motion_fuzzable)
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
    LIBS rehab_motion_fuzzable Qt6::Core Qt6::Sql)
set_target_properties(rehab_import_end_to_end_fuzz PROPERTIES AUTOMOC ON)
