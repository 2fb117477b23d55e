lgp_add_test(search_test mcts_test.cpp guided_test.cpp evaluation_log_test.cpp exhaustion_test.cpp
              multi_bound_test.cpp)

# The layering of the search (docs/architecture.md): it builds, links and runs against logic and
# core alone (search_alone_test links lgp_search and nothing of the rest of the engine), and no
# file of it, or of what it builds on, includes a header of another module.
add_executable(search_alone_test search_alone_test.cpp)
target_link_libraries(search_alone_test PRIVATE lgp_search GTest::gtest_main)
target_compile_definitions(search_alone_test PRIVATE LGP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(search_alone_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                   ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(search_alone_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
function(lgp_check_includes module)
  string(REPLACE ";" "," allowed "${ARGN}")
  add_test(NAME ModuleIncludes.${module}
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DMODULE=${module}
                   -DALLOWED=${allowed} -P ${PROJECT_SOURCE_DIR}/tests/support/check_includes.cmake)
endfunction()
lgp_check_includes(search core logic search)
lgp_check_includes(logic core logic)
lgp_check_includes(core core)
