# The search depends on logic and core alone: its library links nothing else (engine/CMakeLists.txt)
# and tests/engine/search checks its includes (SearchIncludes.LogicAndCoreOnly).
target_sources(lgp_search PRIVATE evaluation.cpp rollout.cpp tree.cpp evaluation_cache.cpp
                                  evaluation_log.cpp worker_pool.cpp stacking.cpp mcts.cpp
                                  options.cpp tree_policy.cpp backup.cpp simplification.cpp
                                  multi_bound.cpp)
