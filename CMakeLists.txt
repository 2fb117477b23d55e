cmake_minimum_required(VERSION 3.25)
project(lgp_workbench VERSION 0.1.0 LANGUAGES CXX)

# LGP Workbench: Logic-Geometric Programming planner (Toussaint, IJCAI 2015).
# Every dependency comes from Debian 12 packages; nothing is downloaded at build time.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(LGP_BUILD_TESTS "Build the test suite" ON)
option(LGP_BUILD_UI "Build the renderer, the panels and lgp-workbench" ON)
option(LGP_SANITIZE "Sanitizer to build with: '', 'thread', 'address'" "")

add_compile_options(-Wall -Wextra)
if(LGP_SANITIZE)
  # ifunc resolvers of function multi-versioning run before the sanitizer runtime is up.
  add_compile_options(-fsanitize=${LGP_SANITIZE} -fno-omit-frame-pointer -g)
  add_compile_definitions(LGP_NO_MULTIVERSION)
  add_link_options(-fsanitize=${LGP_SANITIZE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

find_package(PkgConfig REQUIRED)
# Bullet for the physics verifier (engine/physics, Debian libbullet-dev), the double-precision
# build: pkg-config's bullet-float64 carries -DBT_USE_DOUBLE_PRECISION with the -float64 libraries
# (Debian's BulletConfig-float64.cmake gives relative paths only).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

# libFuzzer targets for the input readers (fuzz/, docs/fuzzing.md): clang only, everything built
# with coverage instrumentation and AddressSanitizer + UBSan; scripts/fuzz.sh configures this.
option(LGP_BUILD_FUZZERS "Build the libFuzzer targets into <build>/fuzz (clang only)" OFF)
if(LGP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LGP_BUILD_FUZZERS needs clang (libFuzzer), but the C++ compiler is "
                        "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}: configure with "
                        "CXX=clang++ (Debian packages clang and libclang-rt-14-dev)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_compile_definitions(LGP_NO_MULTIVERSION)
  add_link_options(-fsanitize=address,undefined)
endif()

# Optional reference solver for `lgp bench nlp` (Debian coinor-libipopt-dev).
pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)

add_subdirectory(engine)
if(LGP_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(LGP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(LGP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
