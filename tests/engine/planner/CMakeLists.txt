lgp_add_test(planner_test planner_test.cpp evaluators_test.cpp refine_test.cpp)
