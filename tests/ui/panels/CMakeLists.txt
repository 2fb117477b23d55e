# Panel and workbench tests. Layout, tree graph, level badges and the draw list need no GL; the
# golden, smoke and export tests skip with a message where no EGL context can be created.
# Goldens: tests/golden/workbench_*.png; LGP_UPDATE_GOLDENS=1 rewrites them (docs/workbench.md).
lgp_add_test(panels_test
  camera_view_test.cpp
  clip_physics_test.cpp
  clip_test.cpp
  explain_test.cpp
  input_queue_test.cpp
  layout_test.cpp
  level_badges_test.cpp
  plot_test.cpp
  scene_draw_test.cpp
  tree_graph_test.cpp)
target_link_libraries(panels_test PRIVATE lgp_ui)

lgp_add_test(workbench_test
  analysis_test.cpp
  animation_test.cpp
  controls_test.cpp
  damage_test.cpp
  export_test.cpp
  golden_test.cpp
  session_test.cpp
  smoke_test.cpp
  text_fit_test.cpp)
target_link_libraries(workbench_test PRIVATE lgp_ui lgp_render)

# tree_layout_bench: Google Benchmark of the tree graph's layout and culling (docs/benchmarks.md,
# "Tree layout"); not a test. Built where Debian's libbenchmark-dev is installed.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(tree_layout_bench tree_layout_bench.cpp)
  target_link_libraries(tree_layout_bench PRIVATE lgp_ui benchmark::benchmark)
  target_include_directories(tree_layout_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  set_target_properties(tree_layout_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                     ${PROJECT_BINARY_DIR}/tests)
endif()
