target_sources(lgp_engine PRIVATE shape.cpp mesh.cpp)
