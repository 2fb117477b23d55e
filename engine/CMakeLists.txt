# The modules that know no geometry are libraries of their own, so that the link graph shows the
# layering (docs/architecture.md): lgp_core (Eigen only), lgp_logic on lgp_core, lgp_search on
# lgp_logic and lgp_core alone. tests/engine/search builds search_alone_test against lgp_search
# only, so a search that reached into levels, scene or planner would not link.
add_library(lgp_core STATIC)
target_include_directories(lgp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lgp_core PUBLIC Eigen3::Eigen Threads::Threads)
add_library(lgp_logic STATIC)
target_link_libraries(lgp_logic PUBLIC lgp_core)
add_library(lgp_search STATIC)
target_link_libraries(lgp_search PUBLIC lgp_logic lgp_core)

# lgp_engine: the planner without any graphics. It links Eigen, FCL, assimp, yaml-cpp, nlohmann_json,
# urdfdom, Bullet and GLPK only; the link line is the proof that no GL, GLFW or ImGui reaches the
# engine.
add_library(lgp_engine STATIC)
target_include_directories(lgp_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lgp_engine
  PUBLIC lgp_search lgp_logic lgp_core Eigen3::Eigen Threads::Threads
  PRIVATE fcl assimp::assimp yaml-cpp nlohmann_json::nlohmann_json urdfdom::urdfdom_model
          # Bullet's include path and BT_USE_DOUBLE_PRECISION reach src/physics/simulate.cpp only
          $<LINK_ONLY:PkgConfig::BULLET> glpk::glpk)
# Linked into executables only (PIE by default on Debian): no -fPIC, which would make every
# function interposable and stop GCC inlining across the engine's own functions.

# Each module lists its own sources (target_sources into lgp_engine, or into lgp_core, lgp_logic
# and lgp_search for those three).
foreach(module core geom kin collision scene optim komo levels logic search planner io physics)
  add_subdirectory(src/${module})
endforeach()
