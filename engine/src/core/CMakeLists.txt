target_sources(lgp_engine PRIVATE error.cpp rng.cpp file.cpp memory.cpp stats.cpp trajectory.cpp)
