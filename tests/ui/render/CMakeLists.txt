# Renderer tests. Camera, picking and image tests need no GL; the render tests skip with a
# message where no EGL context can be created.
lgp_add_test(render_test
  camera_test.cpp
  image_test.cpp
  pick_test.cpp
  render_test.cpp)
target_link_libraries(render_test PRIVATE lgp_render)
# render_test calls GL directly to set up and check the state the renderer must restore.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
target_link_libraries(render_test PRIVATE OpenGL::OpenGL)

lgp_add_test(video_test video_test.cpp)
target_link_libraries(video_test PRIVATE lgp_video)
