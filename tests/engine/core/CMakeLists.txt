lgp_add_test(core_test core_test.cpp trajectory_test.cpp file_test.cpp)
