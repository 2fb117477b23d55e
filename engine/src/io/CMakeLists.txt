target_sources(lgp_engine PRIVATE plan_json.cpp)
