target_sources(lgp_engine PRIVATE snapshot.cpp planner.cpp inspect.cpp evaluators.cpp refine.cpp)
