lgp_add_test(optim_test solver_test.cpp linear_algebra_test.cpp derivatives_test.cpp)
