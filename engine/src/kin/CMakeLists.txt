target_sources(lgp_engine PRIVATE model.cpp forward.cpp features.cpp)
