lgp_add_test(levels_test end_space_test.cpp stability_test.cpp symbolic_test.cpp bound_test.cpp reach_test.cpp
             motion_test.cpp motion_record_test.cpp motion_check_test.cpp inspect_test.cpp)
