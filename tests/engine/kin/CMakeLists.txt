lgp_add_test(kin_test jacobian_test.cpp model_test.cpp)
