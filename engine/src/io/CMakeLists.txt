target_sources(lgp_engine PRIVATE plan_json.cpp plan_reader.cpp verification_json.cpp
                                  session_json.cpp document_text.cpp)
