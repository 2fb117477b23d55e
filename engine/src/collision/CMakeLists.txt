target_sources(lgp_engine PRIVATE collision.cpp model.cpp distance.cpp)
