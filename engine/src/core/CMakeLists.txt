target_sources(lgp_core PRIVATE error.cpp rng.cpp file.cpp input_file.cpp memory.cpp stats.cpp thread.cpp trajectory.cpp
            magnitudes.cpp signals.cpp)
