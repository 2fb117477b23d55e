# ui/: the renderer (lgp_render: OpenGL 3.3 core + EGL, no ImGui) and the panels (lgp_ui: ImGui
# over planner snapshots). The engine never sees either.
add_subdirectory(render)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/panels/CMakeLists.txt)
  add_subdirectory(panels)
endif()
