lgp_add_test(geom_test geom_test.cpp)
