lgp_add_test(scene_test load_test.cpp errors_test.cpp roundtrip_test.cpp kinematics_test.cpp
             generator_test.cpp limits_test.cpp urdf_test.cpp urdf_scene_test.cpp)
