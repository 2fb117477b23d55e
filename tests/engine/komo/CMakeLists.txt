lgp_add_test(komo_test feature_test.cpp path_test.cpp solve_test.cpp)
