find_package(GTest REQUIRED)
include(GoogleTest)

# lgp_add_test(NAME SOURCES...): one test executable per engine module; every TEST becomes its
# own ctest entry. Tests find shipped assets through LGP_SOURCE_DIR.
function(lgp_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lgp_engine GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE LGP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             LGP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

set(LGP_ALL_TEST_MODULES core geom kin collision scene optim komo levels logic search planner io
    physics)
set(LGP_TEST_MODULES "${LGP_ALL_TEST_MODULES};ui;app" CACHE STRING
    "Test suites to build (engine modules, ui for the renderer and panels, app for the CLI tests)")
foreach(module ${LGP_ALL_TEST_MODULES})
  if(module IN_LIST LGP_TEST_MODULES)
    add_subdirectory(engine/${module})
  endif()
endforeach()
if(ui IN_LIST LGP_TEST_MODULES AND LGP_BUILD_UI)
  add_subdirectory(ui)
endif()
if(app IN_LIST LGP_TEST_MODULES)
  add_subdirectory(app)
endif()
