# rehab_protocol: the pure packet decoders (RehabMotion node protocol, WitMotion, Movella DOT) and
# the timeline that puts their samples on one clock. No Qt (tests/architecture checks it), so that
# the fuzzers link it as it is (tests/fuzz) and rehab_acquisition adds the Bluetooth and Qt parts.
add_library(rehab_protocol STATIC
    include/rehab/acquisition/movella_dot_protocol.h
    include/rehab/acquisition/node_protocol.h
    include/rehab/acquisition/timeline.h
    include/rehab/acquisition/witmotion_protocol.h
    src/movella_dot_protocol.cpp
    src/node_protocol.cpp
    src/timeline.cpp
    src/witmotion_protocol.cpp
)
add_library(Rehab::Protocol ALIAS rehab_protocol)
target_include_directories(rehab_protocol PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# Its headers hand out motion::ImuSample and tl::expected results.
target_link_libraries(rehab_protocol PUBLIC Rehab::Motion)
set_target_properties(rehab_protocol PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
rehab_set_target_options(rehab_protocol)
