# Renderer and panel tests. They need an EGL surfaceless context (Mesa llvmpipe); where none
# exists they skip with a message instead of failing.
add_subdirectory(render)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/panels/CMakeLists.txt)
  add_subdirectory(panels)
endif()
