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
set(LGP_SANITIZE "" CACHE STRING
    "Sanitizers to build with: address, undefined, thread, or address and undefined together \
(address+undefined, address;undefined or address,undefined)")
option(LGP_WERROR "Treat compiler warnings as errors (CI turns it on)" OFF)

add_compile_options(-Wall -Wextra)
if(LGP_WERROR)
  add_compile_options(-Werror)
endif()

# LGP_SANITIZE: '+', ',' and ';' all separate sanitizer names; each name at most once, from
# address, undefined and thread, and thread alone (TSan cannot share a process with ASan).
if(LGP_SANITIZE)
  string(REGEX REPLACE "[+,;]" ";" lgp_sanitizers "${LGP_SANITIZE}")
  set(lgp_known_sanitizers address undefined thread)
  set(lgp_seen_sanitizers "")
  foreach(name IN LISTS lgp_sanitizers)
    if(NOT name IN_LIST lgp_known_sanitizers)
      message(FATAL_ERROR "LGP_SANITIZE='${LGP_SANITIZE}': unknown sanitizer '${name}'; expected "
                          "address, undefined, thread or address+undefined")
    endif()
    if(name IN_LIST lgp_seen_sanitizers)
      message(FATAL_ERROR "LGP_SANITIZE='${LGP_SANITIZE}': '${name}' is given twice")
    endif()
    list(APPEND lgp_seen_sanitizers ${name})
  endforeach()
  if(NOT lgp_seen_sanitizers)
    message(FATAL_ERROR "LGP_SANITIZE='${LGP_SANITIZE}' names no sanitizer; expected address, "
                        "undefined, thread or address+undefined")
  endif()
  list(LENGTH lgp_seen_sanitizers lgp_sanitizer_count)
  if("thread" IN_LIST lgp_seen_sanitizers AND lgp_sanitizer_count GREATER 1)
    message(FATAL_ERROR "LGP_SANITIZE='${LGP_SANITIZE}': thread cannot be combined with another "
                        "sanitizer; build ThreadSanitizer on its own (scripts/tsan.sh)")
  endif()
  list(JOIN lgp_seen_sanitizers "," lgp_sanitize_flag)
  message(STATUS "Sanitizers: ${lgp_sanitize_flag}")
  add_compile_options(-fsanitize=${lgp_sanitize_flag} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${lgp_sanitize_flag})
  if("undefined" IN_LIST lgp_seen_sanitizers)
    # A UBSan finding aborts the process, so the test that reached it fails.
    add_compile_options(-fno-sanitize-recover=undefined)
    add_link_options(-fno-sanitize-recover=undefined)
  endif()
  # ifunc resolvers of function multi-versioning run before the sanitizer runtime is up.
  add_compile_definitions(LGP_NO_MULTIVERSION)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# urdfdom for robots from URDF files (engine/src/scene/urdf.cpp, Debian liburdfdom-dev 3.0): its
# CMake config gives urdfdom::urdfdom_model, which brings console_bridge and the TinyXML (1) it
# parses with.
find_package(urdfdom REQUIRED)

find_package(PkgConfig REQUIRED)
# Bullet for the physics verifier (engine/physics, Debian libbullet-dev), the double-precision
# build: pkg-config's bullet-float64 carries -DBT_USE_DOUBLE_PRECISION with the -float64 libraries
# (Debian's BulletConfig-float64.cmake gives relative paths only).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# GLPK for the static-equilibrium margin's linear programs (engine/physics/equilibrium.cpp,
# Debian libglpk-dev, which ships neither a CMake nor a pkg-config file).
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(glpk::glpk UNKNOWN IMPORTED)
set_target_properties(glpk::glpk PROPERTIES IMPORTED_LOCATION "${GLPK_LIBRARY}"
                                            INTERFACE_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}")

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
