# lgp_engine: the planner without any graphics. It links Eigen, FCL, assimp, yaml-cpp, nlohmann_json
# and Bullet only; the link line is the proof that no GL, GLFW or ImGui reaches the engine.
add_library(lgp_engine STATIC)
target_include_directories(lgp_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lgp_engine
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE fcl assimp::assimp yaml-cpp nlohmann_json::nlohmann_json
          # Bullet's include path and BT_USE_DOUBLE_PRECISION reach src/physics/simulate.cpp only
          $<LINK_ONLY:PkgConfig::BULLET>)
# Linked into executables only (PIE by default on Debian): no -fPIC, which would make every
# function interposable and stop GCC inlining across the engine's own functions.

# Each module lists its own sources (target_sources into lgp_engine).
foreach(module core geom kin collision scene optim komo levels logic search planner io physics)
  add_subdirectory(src/${module})
endforeach()
