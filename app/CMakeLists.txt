# `lgp`: the command-line tool. It links the engine alone (no GL, GLFW or ImGui).
# Every .cpp in app/lgp/ is part of it: main.cpp plus one file per subcommand (cmd_*.cpp).
file(GLOB LGP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lgp/*.cpp)
add_executable(lgp ${LGP_CLI_SOURCES})
target_link_libraries(lgp PRIVATE lgp_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
if(IPOPT_FOUND)
  target_link_libraries(lgp PRIVATE PkgConfig::IPOPT)
  target_compile_definitions(lgp PRIVATE LGP_HAVE_IPOPT=1)
endif()

# lgp-workbench: links the panels and the renderer (only when the UI is built).
if(TARGET lgp_ui)
  add_subdirectory(workbench)
endif()
