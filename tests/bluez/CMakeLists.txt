# Bluetooth through Qt's real BlueZ backend: rehab-fake-bluez (a BlueZ look-alike on a private
# D-Bus daemon) and the integration tests that run Qt Bluetooth against it (ctest -R bluez).
find_package(Qt6 6.4 REQUIRED COMPONENTS DBus)

add_executable(rehab-fake-bluez fake_bluez.cpp fake_bluez.h fake_bluez_bus.cpp fake_bluez_objects.cpp
    fake_bluez_streaming.cpp fake_movella_dot.cpp fake_movella_dot.h)
target_link_libraries(rehab-fake-bluez PRIVATE Rehab::Acquisition Rehab::Motion Rehab::MotionSim
    Qt6::Core Qt6::DBus)
rehab_set_target_options(rehab-fake-bluez)

add_executable(rehab_bluez_tests bluez_test.cpp private_bus.cpp private_bus.h)
target_link_libraries(rehab_bluez_tests PRIVATE Rehab::Acquisition Rehab::Session Qt6::Core
    Qt6::DBus Qt6::Test GTest::gtest)
target_compile_definitions(rehab_bluez_tests PRIVATE
    REHAB_FAKE_BLUEZ="$<TARGET_FILE:rehab-fake-bluez>"
    REHAB_PRIVATE_BUS_CONF="${CMAKE_CURRENT_SOURCE_DIR}/private-bus.conf")
add_dependencies(rehab_bluez_tests rehab-fake-bluez)
rehab_set_target_options(rehab_bluez_tests)
# Each test is its own process with its own dbus-daemon and look-alike (Qt Bluetooth caches what
# it found on the bus for the life of a process).
gtest_discover_tests(rehab_bluez_tests TEST_PREFIX "bluez." DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)

# The workstation's main window on Bluetooth under Xvfb (Qt 3D needs an X server), as the UI
# tests; not in the sanitizer build, which has no UI.
if(REHAB_BUILD_UI)
    add_executable(rehab_bluez_workstation_tests bluez_workstation_test.cpp private_bus.cpp private_bus.h)
    target_link_libraries(rehab_bluez_workstation_tests PRIVATE Rehab::Ui Rehab::Acquisition
        Rehab::Session Qt6::Widgets Qt6::DBus Qt6::Test GTest::gtest)
    target_compile_definitions(rehab_bluez_workstation_tests PRIVATE
        REHAB_FAKE_BLUEZ="$<TARGET_FILE:rehab-fake-bluez>"
        REHAB_PRIVATE_BUS_CONF="${CMAKE_CURRENT_SOURCE_DIR}/private-bus.conf")
    target_include_directories(rehab_bluez_workstation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/ui)
    add_dependencies(rehab_bluez_workstation_tests rehab-fake-bluez)
    rehab_set_target_options(rehab_bluez_workstation_tests)
    add_test(NAME bluez.workstation
        COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:rehab_bluez_workstation_tests>)
    set_tests_properties(bluez.workstation PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT3D_RENDERER=opengl" TIMEOUT 180)
endif()

# Notification-to-pose latency through the real D-Bus path (docs/performance.md); not run by ctest.
add_executable(rehab_bluez_latency_bench bluez_latency_bench.cpp notification_tap.cpp
    notification_tap.h private_bus.cpp private_bus.h)
target_link_libraries(rehab_bluez_latency_bench PRIVATE Rehab::Acquisition Rehab::Session
    Qt6::Core Qt6::DBus)
target_compile_definitions(rehab_bluez_latency_bench PRIVATE
    REHAB_FAKE_BLUEZ="$<TARGET_FILE:rehab-fake-bluez>"
    REHAB_PRIVATE_BUS_CONF="${CMAKE_CURRENT_SOURCE_DIR}/private-bus.conf")
add_dependencies(rehab_bluez_latency_bench rehab-fake-bluez)
rehab_set_target_options(rehab_bluez_latency_bench)
