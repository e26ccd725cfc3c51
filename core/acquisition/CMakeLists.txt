# rehab_acquisition: every sensor source (Bluetooth nodes, the simulated suit, replay) behind one
# interface. QtCore + QtBluetooth; never includes storage. The Qt-free decoders and the timeline are
# a library of their own (protocol/, rehab_protocol), which the fuzzers link too.
add_subdirectory(protocol)

add_library(rehab_acquisition STATIC
    include/rehab/acquisition/ble_source.h
    include/rehab/acquisition/node_connection.h
    include/rehab/acquisition/node_status.h
    include/rehab/acquisition/replay_source.h
    include/rehab/acquisition/sensor_source.h
    include/rehab/acquisition/simulated_suit.h
    src/ble_source.cpp
    src/node_connection.cpp
    src/qt_node_link.cpp
    src/qt_node_link.h
    src/replay_source.cpp
    src/sensor_source.cpp
    src/simulated_suit.cpp
)
add_library(Rehab::Acquisition ALIAS rehab_acquisition)
target_include_directories(rehab_acquisition PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_acquisition
    PUBLIC Rehab::Protocol Rehab::Motion Rehab::MotionSim Qt6::Core
    PRIVATE Rehab::MotionIo Qt6::Bluetooth)
rehab_set_target_options(rehab_acquisition)
