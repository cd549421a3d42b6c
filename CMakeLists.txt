cmake_minimum_required(VERSION 3.25)
project(ropras3 VERSION 0.1.0 LANGUAGES C CXX)
include(tools/cmake/compiler_cache.cmake)

# ropras3: a MuJoCo testbed and the ROP-RaS3 online POMDP planner.
# Dependencies point one way: tools -> sim -> planner. planner/ never sees MuJoCo or GL.

option(ROPRAS3_WERROR "Treat compiler warnings as errors" OFF)
option(ROPRAS3_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROPRAS3_NATIVE "Compile for this machine's instruction set (-march=native)" ON)
option(ROPRAS3_BUILD_BENCH "Build the Google Benchmark programs under bench/" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(assimp REQUIRED)
find_package(GTest REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Debian's mujocoConfig.cmake names /usr/include/libqhull_r (a package it does not depend on)
# as an include directory, so we import the header and library directly instead.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)
add_library(mujoco::mujoco UNKNOWN IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION ${MUJOCO_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${MUJOCO_INCLUDE_DIR})

# Warnings and instruction set, applied to our own targets only.
add_library(ropras3_options INTERFACE)
target_compile_options(ropras3_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-psabi)
if(ROPRAS3_WERROR)
  target_compile_options(ropras3_options INTERFACE -Werror)
endif()
if(ROPRAS3_NATIVE)
  target_compile_options(ropras3_options INTERFACE -march=native)
endif()
if(ROPRAS3_SANITIZE)
  target_compile_options(ropras3_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    # GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 code once ASan
    # instruments it; the Release build keeps the warning.
    -Wno-maybe-uninitialized)
  target_link_options(ropras3_options INTERFACE -fsanitize=address,undefined)
endif()

# Where the committed worlds and models live, so tests and the CLI find them from any folder
# (sim::world::source_tree()).
set(ROPRAS3_SOURCE_DIR ${CMAKE_SOURCE_DIR})

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
if(ROPRAS3_BUILD_BENCH AND NOT ROPRAS3_SANITIZE)
  find_package(benchmark REQUIRED)
  find_package(ompl REQUIRED)
  add_subdirectory(bench)
endif()
