# libFuzzer target for the node protocol decoders (the RehabMotion protocol and WitMotion frames)
# and the timeline behind them. Needs clang: scripts/fuzz configures build/fuzz with it and
# -DREHAB_FUZZ=ON, builds only this target (the codec sources, no Qt) and runs it for a bounded
# time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "REHAB_FUZZ needs clang (libFuzzer); run scripts/fuzz")
endif()
set(_acq ${PROJECT_SOURCE_DIR}/core/acquisition)
add_executable(rehab_protocol_fuzz
    protocol_fuzz.cpp
    ${_acq}/src/node_protocol.cpp
    ${_acq}/src/timeline.cpp
    ${_acq}/src/witmotion_protocol.cpp)
target_include_directories(rehab_protocol_fuzz PRIVATE
    ${_acq}/include ${PROJECT_SOURCE_DIR}/core/motion/include)
target_link_libraries(rehab_protocol_fuzz PRIVATE Eigen3::Eigen tl::expected)
target_compile_options(rehab_protocol_fuzz PRIVATE
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(rehab_protocol_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
set_target_properties(rehab_protocol_fuzz PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
rehab_set_target_options(rehab_protocol_fuzz)
