# lgp_render: OpenGL 3.3 core + EGL renderer for draw lists (no ImGui, no planner types).
# GL entry points come from GLVND's libOpenGL (GL_GLEXT_PROTOTYPES), which dispatches to
# whichever context is current, EGL (headless) or GLX (the app's GLFW window).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# The GLSL sources in shaders/ are compiled into the library, so executables run from any
# directory. The generated file is rebuilt whenever a shader or the script changes.
file(GLOB LGP_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(LGP_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${LGP_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${LGP_EMBEDDED_SHADERS} "-DSHADERS=${LGP_SHADER_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${LGP_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders into lgp_render"
  VERBATIM)

add_library(lgp_render STATIC
  src/camera.cpp
  src/context.cpp
  src/draw_list.cpp
  src/framebuffer.cpp
  src/gl_state.cpp
  src/gpu_mesh.cpp
  src/image.cpp
  src/primitives.cpp
  src/pick.cpp
  src/renderer.cpp
  src/shader_program.cpp
  ${LGP_EMBEDDED_SHADERS})
target_include_directories(lgp_render
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(lgp_render PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(lgp_render
  PUBLIC Eigen3::Eigen
  PRIVATE lgp_core OpenGL::OpenGL OpenGL::EGL PkgConfig::STB)
set_target_properties(lgp_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

# lgp_video: MP4 encoding of rendered frames (video.hpp) with Debian's FFmpeg libraries, a
# library of its own so that only the workbench and its tests link libav*.
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
add_library(lgp_video STATIC src/video.cpp)
target_link_libraries(lgp_video PUBLIC lgp_render PRIVATE lgp_core PkgConfig::LIBAV)
set_target_properties(lgp_video PROPERTIES POSITION_INDEPENDENT_CODE ON)
