# The real-time core's own tests link the core alone (Rehab::Motion): what they test needs no
# file reader, simulator or evaluation code. Their truths are formulas, hand-built rotations and
# hand-computed values.
rehab_add_gtest(rehab_motion_core_tests
    SOURCES
        allocation_counter.cpp
        quaternion_math_test.cpp
        body_model_test.cpp
        kinematics_test.cpp
        joint_angles_test.cpp
        range_of_motion_test.cpp
        orientation_filter_test.cpp
        joint_heading_test.cpp
        movement_calibration_test.cpp
        skeleton_definition_test.cpp
        clinical_angles_test.cpp
        normative_ranges_test.cpp
        sensor_calibration_test.cpp
        fqa_test.cpp
        vqf_filter_test.cpp
    LIBS Rehab::Motion)
# The skeleton definition test compares the compiled-in default with the resource file.
target_compile_definitions(rehab_motion_core_tests PRIVATE
    REHAB_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
# Plain C++ tests: no Qt code generators needed.
set_target_properties(rehab_motion_core_tests PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# The core against the simulator (a truth that shares no code with the estimator) and the file
# formats: raw CSV, the independent simulator's raw examples, the Xsens export.
rehab_add_gtest(rehab_motion_tests
    SOURCES
        allocation_counter.cpp
        movement_protocol_test.cpp
        motion_simulator_test.cpp
        raw_recording_test.cpp
        raw_examples_test.cpp
        simulated_accuracy_test.cpp
        posture_calibration_test.cpp
        xsens_import_test.cpp
        clinical_angles_full_range_test.cpp
        pose_estimator_test.cpp
    LIBS Rehab::Motion Rehab::MotionIo Rehab::MotionSim)
set_target_properties(rehab_motion_tests PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# Orientation fusion (issue 4) and calibration against data: the filters on simulated motion, the
# BROAD reader and metric, the BROAD regression and the calibration's evaluation on BROAD.
rehab_add_gtest(rehab_fusion_tests
    SOURCES
        allocation_counter.cpp
        fusion_filters_test.cpp
        broad_trial_test.cpp
        broad_calibration_test.cpp
    LIBS Rehab::Motion Rehab::MotionIo Rehab::MotionSim Rehab::MotionEval)
set_target_properties(rehab_fusion_tests PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# The allocation counter replaces the global operator new and delete; in a unity build GCC would
# see them beside the tests' own allocations and warn about mismatched pairs, so it stays a file of
# its own.
set_source_files_properties(allocation_counter.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
