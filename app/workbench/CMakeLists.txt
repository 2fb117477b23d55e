# lgp-workbench: the interactive workbench (GLFW window) and its headless snapshot mode (EGL).
add_executable(lgp-workbench main.cpp)
target_link_libraries(lgp-workbench PRIVATE lgp_ui CLI11::CLI11)
