rehab_add_gtest(rehab_motion_tests
    SOURCES
        quaternion_math_test.cpp
        body_model_test.cpp
        kinematics_test.cpp
        joint_angles_test.cpp
        orientation_filter_test.cpp
        motion_simulator_test.cpp
    LIBS Rehab::Motion)
