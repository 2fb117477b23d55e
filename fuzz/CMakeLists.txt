# libFuzzer targets for the input readers (docs/fuzzing.md), built with -DLGP_BUILD_FUZZERS=ON
# under clang into <build>/fuzz/. The whole project is compiled with
# -fsanitize=fuzzer-no-link,address,undefined (the top-level CMakeLists.txt), so the readers are
# instrumented for coverage; each target links -fsanitize=fuzzer for libFuzzer's main.
#
# The scene and mesh targets link a small library of exactly the sources the scene reader needs
# (not lgp_engine, which would compile the whole planner with the sanitizers for nothing).
add_library(lgp_fuzz_scene STATIC
  ${PROJECT_SOURCE_DIR}/engine/src/scene/load.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/validate.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/scene.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/unclosed_quote.cpp
  # A scene's robot may come from a URDF file (robot: {urdf: FILE}).
  ${PROJECT_SOURCE_DIR}/engine/src/scene/urdf.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/geom/mesh.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/geom/shape.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/write.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/kin/model.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/kin/forward.cpp
  # The validator checks the start scene for interpenetrating bodies with the collision module.
  ${PROJECT_SOURCE_DIR}/engine/src/scene/overlap.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/kinematics.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/kin/features.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/collision/collision.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/collision/model.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/collision/distance.cpp)
target_include_directories(lgp_fuzz_scene PUBLIC ${PROJECT_SOURCE_DIR}/engine/include)
target_link_libraries(lgp_fuzz_scene PUBLIC lgp_core PRIVATE yaml-cpp assimp::assimp fcl urdfdom::urdfdom_model)

# The plan reader (io::parsePlan) with what it reads into: search's level statuses, the
# trajectory value (lgp_core), the scene's kinds and default densities (lgp_fuzz_scene).
add_library(lgp_fuzz_plan STATIC ${PROJECT_SOURCE_DIR}/engine/src/io/plan_reader.cpp)
target_include_directories(lgp_fuzz_plan PUBLIC ${PROJECT_SOURCE_DIR}/engine/include)
target_link_libraries(lgp_fuzz_plan PUBLIC lgp_fuzz_scene lgp_search lgp_core
                      PRIVATE nlohmann_json::nlohmann_json)

set(LGP_FUZZERS fuzz_scene fuzz_domain fuzz_problem fuzz_mesh fuzz_plan fuzz_urdf)
add_executable(fuzz_scene scene_fuzzer.cpp)
target_link_libraries(fuzz_scene PRIVATE lgp_fuzz_scene)
add_executable(fuzz_mesh mesh_fuzzer.cpp)
target_link_libraries(fuzz_mesh PRIVATE lgp_fuzz_scene)
add_executable(fuzz_urdf urdf_fuzzer.cpp)
target_link_libraries(fuzz_urdf PRIVATE lgp_fuzz_scene)
add_executable(fuzz_domain domain_fuzzer.cpp)
target_link_libraries(fuzz_domain PRIVATE lgp_logic)
add_executable(fuzz_problem problem_fuzzer.cpp)
target_link_libraries(fuzz_problem PRIVATE lgp_logic)
add_executable(fuzz_plan plan_fuzzer.cpp)
target_link_libraries(fuzz_plan PRIVATE lgp_fuzz_plan)
foreach(t ${LGP_FUZZERS})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
add_custom_target(lgp_fuzzers DEPENDS ${LGP_FUZZERS})
