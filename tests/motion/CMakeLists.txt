rehab_add_gtest(rehab_motion_tests
    SOURCES
        allocation_counter.cpp
        quaternion_math_test.cpp
        body_model_test.cpp
        kinematics_test.cpp
        joint_angles_test.cpp
        range_of_motion_test.cpp
        orientation_filter_test.cpp
        motion_simulator_test.cpp
    LIBS Rehab::Motion)
# Plain C++ tests: no Qt code generators needed.
set_target_properties(rehab_motion_tests PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
