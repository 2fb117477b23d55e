# Command-line tests of `lgp`: every shipped scene passes `lgp check`; `lgp gen` and `lgp check`
# reject bad flags and files with exit 2 and write nothing; the same seed gives the same bytes
# (cli_test.sh, one ctest entry per case).
file(GLOB LGP_SHIPPED_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/scenes/*.yaml)
foreach(scene ${LGP_SHIPPED_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME lgp_check_${name} COMMAND $<TARGET_FILE:lgp> check ${scene})
endforeach()

foreach(case gen_bad_flags gen_same_seed_same_bytes gen_reproduces_random100 check_summary
             check_bad_input)
  add_test(NAME lgp_cli_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:lgp>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_work ${case})
endforeach()

# The input readers through `lgp gen --domain` and `lgp check`: broken, deep, binary and special
# files (readers_test.sh, one ctest entry per case).
foreach(case gen_checks_the_domain check_deep_and_special_files)
  add_test(NAME lgp_cli_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readers_test.sh $<TARGET_FILE:lgp>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readers_work ${case})
  set_tests_properties(lgp_cli_${case} PROPERTIES TIMEOUT 120)
endforeach()

# `lgp plan` and the smoke runs of `lgp bench endspace`, `rollout`, `quality` and `reach`
# (plan_test.sh, one ctest entry per case).
foreach(case plan_summary_and_json plan_flags_override_scene plan_same_seed_same_plan plan_bad_input
             plan_exhaustion_b3
             plan_time_budget plan_goes_on_after_a_refutation plan_urdf_robot plan_panda
             bench_endspace_smoke bench_rollout_smoke bench_quality_smoke bench_reach_smoke
             bench_path_smoke bench_repairs_smoke)
  add_test(NAME lgp_cli_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plan_test.sh $<TARGET_FILE:lgp>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plan_work ${case})
endforeach()

# `lgp verify` and `lgp plan --verify` (verify_test.sh, one ctest entry per case).
foreach(case verify_plan_stands verify_motion verify_board_off_cylinder_falls verify_bad_input
             plan_verify_adds_verification)
  add_test(NAME lgp_cli_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_test.sh $<TARGET_FILE:lgp>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/verify_work ${case})
endforeach()

# `lgp-workbench` (workbench_test.sh, one ctest entry per case): headless snapshots, bad input,
# no display, exports that `lgp plan` runs, and the real GLFW window under xvfb-run. Cases skip
# (exit 77) where EGL or xvfb-run is missing.
if(TARGET lgp-workbench)
  foreach(case headless_snapshot_reproducible headless_panels_and_select headless_bad_input
               headless_time no_display_suggests_headless export_runs_in_lgp_plan xvfb_window)
    add_test(NAME lgp_workbench_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/workbench_test.sh $<TARGET_FILE:lgp-workbench>
                     $<TARGET_FILE:lgp> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/workbench_work
                     ${case})
    set_tests_properties(lgp_workbench_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()

# Usage errors of both tools (usage_test.sh, one ctest entry per case): output paths checked
# before any work, unknown subcommands named, flags out of range or without effect refused.
foreach(case unknown_command output_paths plan_ignored_flags)
  add_test(NAME lgp_usage_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/usage_test.sh $<TARGET_FILE:lgp> ""
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/usage_work ${case})
endforeach()
if(TARGET lgp-workbench)
  foreach(case workbench_output_paths workbench_ignored_flags)
    add_test(NAME lgp_usage_${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/usage_test.sh $<TARGET_FILE:lgp>
                     $<TARGET_FILE:lgp-workbench> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/usage_work ${case})
    set_tests_properties(lgp_usage_${case} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()

# `lgp soak` (soak_test.sh, one ctest entry per case): a tiny soak, a time-out finding kept
# with replayable flags, bad flags.
foreach(case soak_tiny_passes soak_timeout_is_a_finding soak_bad_flags)
  add_test(NAME lgp_cli_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_test.sh $<TARGET_FILE:lgp>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/soak_work ${case})
endforeach()

# Issue #22 (hardening_test.sh, one ctest entry per case): full disks, signals, the plan reader's
# limits and numbers, the range policy of scenes, the actionless plan, empty and odd flags.
foreach(case full_disk_keeps_old_files signal_stops_plan_and_keeps_the_best
             plan_reader_limits_and_numbers scene_magnitudes plan_without_actions_reads_back
             empty_and_odd_flag_values gen_failure_cites_no_unwritten_file)
  add_test(NAME lgp_hardening_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening_test.sh $<TARGET_FILE:lgp>
                   "$<$<TARGET_EXISTS:lgp-workbench>:$<TARGET_FILE:lgp-workbench>>"
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/hardening_work ${case})
endforeach()
if(TARGET lgp-workbench)
  add_test(NAME lgp_hardening_workbench_full_disk_keeps_old_files
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening_test.sh $<TARGET_FILE:lgp>
                   $<TARGET_FILE:lgp-workbench> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/hardening_work workbench_full_disk_keeps_old_files)
  add_test(NAME lgp_hardening_workbench_relative_export
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening_test.sh $<TARGET_FILE:lgp>
                   $<TARGET_FILE:lgp-workbench> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/hardening_work workbench_relative_export)
  add_test(NAME lgp_hardening_workbench_signal_leaves_no_temporary
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening_test.sh $<TARGET_FILE:lgp>
                   $<TARGET_FILE:lgp-workbench> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/hardening_work workbench_signal_leaves_no_temporary)
  set_tests_properties(lgp_hardening_workbench_full_disk_keeps_old_files
                       lgp_hardening_workbench_relative_export
                       lgp_hardening_workbench_signal_leaves_no_temporary PROPERTIES SKIP_RETURN_CODE 77)
endif()
