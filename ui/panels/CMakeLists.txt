# lgp_ui: the ImGui panels over planner snapshots, the workbench's frame loop, and its window
# (GLFW) and headless (EGL) front ends. Links the engine and the renderer; the engine never
# sees ImGui or GLFW.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)

add_library(lgp_ui STATIC
  src/badge_draw.cpp
  src/camera_view.cpp
  src/candidates.cpp
  src/clip.cpp
  src/clip_physics.cpp
  src/controls.cpp
  src/damage.cpp
  src/text_audit.cpp
  src/text_fit.cpp
  src/explain.cpp
  src/file_browser.cpp
  src/headless.cpp
  src/help.cpp
  src/input_queue.cpp
  src/inspector.cpp
  src/layout.cpp
  src/level_badges.cpp
  src/log.cpp
  src/plot.cpp
  src/scene_draw.cpp
  src/solver.cpp
  src/tidy_layout.cpp
  src/timeline.cpp
  src/tree.cpp
  src/tree_graph.cpp
  src/tree_list.cpp
  src/tree_view.cpp
  src/viewport.cpp
  src/window.cpp
  src/workbench.cpp
  src/workbench_commands.cpp
  src/workbench_physics.cpp
  src/workbench_playback.cpp
  src/workbench_session.cpp
  src/workbench_views.cpp)
target_include_directories(lgp_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lgp_ui
  PUBLIC lgp_engine lgp_render lgp_video PkgConfig::IMGUI
  PRIVATE glfw OpenGL::OpenGL ${CMAKE_DL_LIBS})
