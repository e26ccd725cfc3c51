rehab_add_gtest(rehab_motion_tests
    SOURCES
        allocation_counter.cpp
        quaternion_math_test.cpp
        body_model_test.cpp
        kinematics_test.cpp
        joint_angles_test.cpp
        range_of_motion_test.cpp
        movement_protocol_test.cpp
        orientation_filter_test.cpp
        motion_simulator_test.cpp
        raw_recording_test.cpp
        raw_examples_test.cpp
        simulated_accuracy_test.cpp
        posture_calibration_test.cpp
        joint_heading_test.cpp
        movement_calibration_test.cpp
        xsens_import_test.cpp
        skeleton_definition_test.cpp
        clinical_angles_test.cpp
        clinical_angles_full_range_test.cpp
        normative_ranges_test.cpp
        pose_estimator_test.cpp
        sensor_calibration_test.cpp
        broad_calibration_test.cpp
    LIBS Rehab::Motion Rehab::MotionIo Rehab::MotionSim Rehab::MotionEval)
# The skeleton definition test compares the compiled-in default with the resource file.
target_compile_definitions(rehab_motion_tests PRIVATE
    REHAB_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
# Plain C++ tests: no Qt code generators needed.
set_target_properties(rehab_motion_tests PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# Orientation fusion (issue 4): FQA, the filters, the BROAD reader and the BROAD regression.
rehab_add_gtest(rehab_fusion_tests
    SOURCES
        allocation_counter.cpp
        fqa_test.cpp
        fusion_filters_test.cpp
        vqf_filter_test.cpp
        broad_trial_test.cpp
    LIBS Rehab::Motion Rehab::MotionIo Rehab::MotionSim Rehab::MotionEval)
set_target_properties(rehab_fusion_tests PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# The allocation counter replaces the global operator new and delete; in a unity build GCC would
# see them beside the tests' own allocations and warn about mismatched pairs, so it stays a file of
# its own.
set_source_files_properties(allocation_counter.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
