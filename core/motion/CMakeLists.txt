# The motion code: Qt-free, Eigen only; nothing here may include a Qt header. Four libraries, the
# sources in one folder per concern (src/<concern>/):
#
#   rehab_motion       Rehab::Motion     the real-time core: what the live pipeline runs and what
#                                        works on its data in memory
#                        src/fusion/       orientation filters, FQA, quaternion math, gyroscope bias,
#                                          accelerometer filter, the filter registry
#                        src/calibration/  sensor, accelerometer, magnetometer (ellipsoid fit) and node
#                                          calibration; posture and movement calibration
#                        src/body/         body model, skeleton definition, pose, joint and clinical
#                                          angles, range of motion, normal ranges, the pose estimator
#                                          (live and offline), joint heading, movement protocol, input
#                                          limits, the raw recording in memory and its batch angles
#   rehab_motion_io    Rehab::MotionIo   src/io/: file formats read from outside: raw CSV, Xsens
#                                        export, BROAD trials (zlib)
#   rehab_motion_sim   Rehab::MotionSim  src/sim/: the motion simulator
#   rehab_motion_eval  Rehab::MotionEval src/eval/: accuracy evaluation against the BROAD benchmark
#                                        (fusion filters, sensor calibration)
#
# The rule: a source goes into the core when the live pipeline or a computation on its data in
# memory needs it (no file parsing, no zlib); it goes to io when it parses or writes a file format
# that comes from outside the session, to sim when it makes up sensor data, to eval when it scores
# the core against a reference. Dependencies point inwards only: eval -> io -> core, sim -> io ->
# core; the core's sources include no header of the other three (tests/architecture checks it).
# The public include paths are rehab/motion/<name>.h for all four; each library has its own include
# directory, so a target that does not link io cannot include an io header by accident.

add_library(rehab_motion STATIC
    src/fusion/quaternion_math.cpp
    src/fusion/orientation_filter.cpp
    src/fusion/fqa.cpp
    src/fusion/legacy_orientation_filter.cpp
    src/fusion/paper_orientation_filter.cpp
    src/fusion/vqf_orientation_filter.cpp
    src/fusion/orientation_filter_registry.cpp
    src/fusion/gyro_bias_estimator.cpp
    src/fusion/acc_filter.cpp
    src/calibration/sensor_calibration.cpp
    src/calibration/acc_calibration.cpp
    src/calibration/mag_calibration.cpp
    src/calibration/ellipsoid_fit.cpp
    src/calibration/node_calibrator.cpp
    src/calibration/posture_calibration.cpp
    src/calibration/movement_calibration.cpp
    src/body/body_model.cpp
    src/body/skeleton_definition.cpp
    src/body/pose.cpp
    src/body/joint_angles.cpp
    src/body/clinical_angles.cpp
    src/body/range_of_motion.cpp
    src/body/normative_ranges.cpp
    src/body/pose_estimator.cpp
    src/body/pose_estimator_offline.cpp
    src/body/joint_heading.cpp
    src/body/movement_protocol.cpp
    src/body/input_limits.cpp
    src/body/raw_recording_data.cpp
    src/body/recording_angles.cpp
)
add_library(Rehab::Motion ALIAS rehab_motion)
# The fusion filters' update() is the real-time path: compiled as translation units of their own
# even in a unity build, where GCC's per-unit inlining limits made it 13-17 % slower (default
# filter 322 ns against 282 ns a sample; docs/performance.md, "Orientation fusion").
set_source_files_properties(
    src/fusion/quaternion_math.cpp src/fusion/orientation_filter.cpp src/fusion/fqa.cpp
    src/fusion/legacy_orientation_filter.cpp src/fusion/paper_orientation_filter.cpp
    src/fusion/vqf_orientation_filter.cpp src/fusion/gyro_bias_estimator.cpp
    src/fusion/acc_filter.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(rehab_motion
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    # text_fields.h, shared by calibration and body
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rehab_motion PUBLIC Eigen3::Eigen tl::expected)
# The normal ranges of motion are a resource file compiled in: one copy, read at configure time.
set(REHAB_NORMATIVE_FILE ${PROJECT_SOURCE_DIR}/resources/normative/rom_normative.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${REHAB_NORMATIVE_FILE})
file(READ ${REHAB_NORMATIVE_FILE} REHAB_NORMATIVE_TEXT)
configure_file(src/body/normative_ranges.h.in
    ${CMAKE_CURRENT_BINARY_DIR}/generated/rehab/motion/normative_ranges_text.h @ONLY)
target_include_directories(rehab_motion PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_library(rehab_motion_io STATIC
    src/io/raw_recording.cpp
    src/io/xsens_import.cpp
    src/io/broad_trial.cpp
)
add_library(Rehab::MotionIo ALIAS rehab_motion_io)
target_include_directories(rehab_motion_io PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io/include>)
# zlib reads the gzip'd trials of the BROAD benchmark (broad_trial.cpp); only this library links it.
find_package(ZLIB REQUIRED)
target_link_libraries(rehab_motion_io PUBLIC Rehab::Motion PRIVATE ZLIB::ZLIB)

add_library(rehab_motion_sim STATIC
    src/sim/motion_simulator.cpp
)
add_library(Rehab::MotionSim ALIAS rehab_motion_sim)
target_include_directories(rehab_motion_sim PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/include>)
# io because a simulated recording is a RawRecording that its users write as raw CSV
# (motion_simulator.h includes raw_recording.h for them).
target_link_libraries(rehab_motion_sim PUBLIC Rehab::MotionIo)

add_library(rehab_motion_eval STATIC
    src/eval/broad_evaluation.cpp
    src/eval/broad_metric.cpp
    src/eval/calibration_evaluation.cpp
)
add_library(Rehab::MotionEval ALIAS rehab_motion_eval)
target_include_directories(rehab_motion_eval PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/eval/include>)
target_link_libraries(rehab_motion_eval PUBLIC Rehab::MotionIo)

foreach(lib rehab_motion rehab_motion_io rehab_motion_sim rehab_motion_eval)
    # qt_standard_project_setup() turns the Qt code generators on project-wide; these libraries
    # have nothing for them to do.
    set_target_properties(${lib} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
    rehab_set_target_options(${lib})
endforeach()
