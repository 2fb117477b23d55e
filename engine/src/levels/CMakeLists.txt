target_sources(lgp_engine PRIVATE structure.cpp planar_chain.cpp end_space.cpp symbolic.cpp inspect.cpp)
