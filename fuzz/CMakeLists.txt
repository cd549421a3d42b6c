# libFuzzer targets, a project of their own: libFuzzer needs clang (Debian's clang and
# libclang-rt-14-dev), while the main build is GCC's. Each target compiles only the sources it
# fuzzes, with ASan and UBSan, so this build takes a minute, not a second full build.
#
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   build-fuzz/results_reader_fuzz -max_total_time=20 CORPUS_COPY/   (tools/test.sh does this)
#
# Targets: results_reader (results files and resume), trace_reader (trace files), world_loader
# (World::load: MJCF, the world-file contract, task checks, reachability; it needs the planner,
# compiled here once as a library with the same flags).
cmake_minimum_required(VERSION 3.25)
project(ropras3_fuzz LANGUAGES CXX)
include(../tools/cmake/compiler_cache.cmake)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)  # world meshes (sim/world/extract_scene_mesh.cc)

set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
# The planner's kernels must be compiled without contraction (planner/CMakeLists.txt).
set(planner_flags -ffp-contract=off -DROPRAS3_FP_CONTRACT_OFF -march=native)

# The results reader and the resume check: read_results, format_report, unique_episodes and
# ResultsFile on arbitrary bytes.
add_executable(results_reader_fuzz results_reader_fuzz.cc
  ${root}/sim/experiment/results.cc ${root}/sim/experiment/report.cc
  ${root}/sim/experiment/run_identity.cc
  ${root}/sim/experiment/stats.cc)
target_include_directories(results_reader_fuzz PRIVATE ${root} ${MUJOCO_INCLUDE_DIR})
target_compile_options(results_reader_fuzz PRIVATE ${flags})
target_link_options(results_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(results_reader_fuzz PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  ${MUJOCO_LIBRARY})

# The trace reader: is_trace_file, load_trace, and fitting a trace to a small model.
add_executable(trace_reader_fuzz trace_reader_fuzz.cc ${root}/sim/render/trace.cc
  ${root}/sim/world/mujoco_errors.cc)
target_include_directories(trace_reader_fuzz PRIVATE ${root} ${MUJOCO_INCLUDE_DIR})
target_compile_options(trace_reader_fuzz PRIVATE ${flags})
target_link_options(trace_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(trace_reader_fuzz PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  Eigen3::Eigen ${MUJOCO_LIBRARY})

# The world loader: sim/world/ on the whole planner library, instrumented alike (coverage
# guides the fuzzer through the contract and the planner's checks; MuJoCo is not instrumented).
file(GLOB_RECURSE planner_sources CONFIGURE_DEPENDS ${root}/planner/*.cc)
add_library(planner_fuzz STATIC ${planner_sources})
target_include_directories(planner_fuzz PUBLIC ${root})
target_compile_options(planner_fuzz PRIVATE -fsanitize=fuzzer-no-link,address,undefined
  -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1 ${planner_flags})
target_link_libraries(planner_fuzz PUBLIC Eigen3::Eigen fmt::fmt)
file(GLOB world_sources CONFIGURE_DEPENDS ${root}/sim/world/*.cc)
add_executable(world_loader_fuzz world_loader_fuzz.cc ${world_sources})
target_include_directories(world_loader_fuzz PRIVATE ${root} ${MUJOCO_INCLUDE_DIR})
target_compile_options(world_loader_fuzz PRIVATE ${flags} ${planner_flags})
target_compile_definitions(world_loader_fuzz PRIVATE ROPRAS3_SOURCE_DIR="${root}")
target_link_options(world_loader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(world_loader_fuzz PRIVATE planner_fuzz fmt::fmt tinyxml2::tinyxml2
  assimp::assimp ${MUJOCO_LIBRARY})
