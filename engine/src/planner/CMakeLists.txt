target_sources(lgp_engine PRIVATE snapshot.cpp planner.cpp evaluators.cpp refine.cpp)
