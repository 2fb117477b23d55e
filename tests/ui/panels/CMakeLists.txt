# Panel and workbench tests. Layout, tree graph, level badges and the draw list need no GL; the
# golden, smoke and export tests skip with a message where no EGL context can be created.
# Goldens: tests/golden/workbench_*.png; LGP_UPDATE_GOLDENS=1 rewrites them (docs/workbench.md).
lgp_add_test(panels_test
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
  damage_test.cpp
  export_test.cpp
  golden_test.cpp
  smoke_test.cpp)
target_link_libraries(workbench_test PRIVATE lgp_ui lgp_render)
