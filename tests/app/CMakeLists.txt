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

# `lgp plan` and `lgp bench endspace` (plan_test.sh, one ctest entry per case).
foreach(case plan_summary_and_json plan_flags_override_scene plan_same_seed_same_plan plan_bad_input
             bench_endspace_smoke)
  add_test(NAME lgp_cli_${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plan_test.sh $<TARGET_FILE:lgp>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plan_work ${case})
endforeach()
