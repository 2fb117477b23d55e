lgp_add_test(logic_test parser_test.cpp problem_test.cpp state_test.cpp grounder_test.cpp
             brute_force_test.cpp limits_test.cpp)
