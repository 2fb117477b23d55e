target_sources(lgp_engine PRIVATE evaluation.cpp rollout.cpp tree.cpp evaluation_cache.cpp
                                  worker_pool.cpp bound.cpp stacking.cpp mcts.cpp)
