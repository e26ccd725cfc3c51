# rehab_motion: the Qt-free motion core (units, body model, fusion, kinematics, joint angles,
# simulator). Eigen only; nothing here may include a Qt header.
add_library(rehab_motion STATIC
    src/body_model.cpp
    src/quaternion_math.cpp
    src/pose.cpp
    src/joint_angles.cpp
    src/range_of_motion.cpp
    src/movement_protocol.cpp
    src/orientation_filter.cpp
    src/broad_trial.cpp
    src/broad_evaluation.cpp
    src/fqa.cpp
    src/legacy_orientation_filter.cpp
    src/paper_orientation_filter.cpp
    src/vqf_orientation_filter.cpp
    src/orientation_filter_registry.cpp
    src/motion_simulator.cpp
    src/input_limits.cpp
    src/raw_recording.cpp
    src/clinical_angles.cpp
    src/posture_calibration.cpp
    src/recording_angles.cpp
    src/joint_heading.cpp
    src/xsens_import.cpp
    src/movement_calibration.cpp
    src/pose_estimator.cpp
    src/pose_estimator_offline.cpp
    src/skeleton_definition.cpp
    src/sensor_calibration.cpp
    src/gyro_bias_estimator.cpp
    src/acc_filter.cpp
    src/acc_calibration.cpp
    src/ellipsoid_fit.cpp
    src/mag_calibration.cpp
    src/node_calibrator.cpp
    src/calibration_evaluation.cpp
    src/normative_ranges.cpp
)
add_library(Rehab::Motion ALIAS rehab_motion)
# The fusion filters' update() is the real-time path: compiled as translation units of their own
# even in a unity build, where GCC's per-unit inlining limits made it 13-17 % slower (default
# filter 322 ns against 282 ns a sample; docs/performance.md, "Orientation fusion").
set_source_files_properties(
    src/quaternion_math.cpp src/orientation_filter.cpp src/fqa.cpp
    src/legacy_orientation_filter.cpp src/paper_orientation_filter.cpp
    src/vqf_orientation_filter.cpp src/gyro_bias_estimator.cpp src/acc_filter.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(rehab_motion PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rehab_motion PUBLIC Eigen3::Eigen tl::expected)
# The normal ranges of motion are a resource file compiled in: one copy, read at configure time.
set(REHAB_NORMATIVE_FILE ${PROJECT_SOURCE_DIR}/resources/normative/rom_normative.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${REHAB_NORMATIVE_FILE})
file(READ ${REHAB_NORMATIVE_FILE} REHAB_NORMATIVE_TEXT)
configure_file(src/normative_ranges.h.in
    ${CMAKE_CURRENT_BINARY_DIR}/generated/rehab/motion/normative_ranges_text.h @ONLY)
target_include_directories(rehab_motion PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# zlib reads the gzip'd trials of the BROAD benchmark (broad_trial.cpp).
find_package(ZLIB REQUIRED)
target_link_libraries(rehab_motion PRIVATE ZLIB::ZLIB)
# qt_standard_project_setup() turns the Qt code generators on project-wide; this library has nothing
# for them to do.
set_target_properties(rehab_motion PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
rehab_set_target_options(rehab_motion)
