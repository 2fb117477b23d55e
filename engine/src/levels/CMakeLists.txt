target_sources(lgp_engine PRIVATE structure.cpp end_space.cpp symbolic.cpp)
