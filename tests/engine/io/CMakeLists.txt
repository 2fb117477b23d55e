lgp_add_test(io_test plan_json_test.cpp plan_reader_test.cpp session_json_test.cpp)
target_link_libraries(io_test PRIVATE nlohmann_json::nlohmann_json)
