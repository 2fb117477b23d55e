lgp_add_test(physics_test calibration_test.cpp equilibrium_test.cpp simulate_test.cpp)
