lgp_add_test(search_test mcts_test.cpp guided_test.cpp)
