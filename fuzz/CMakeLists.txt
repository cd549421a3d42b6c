# libFuzzer targets, a project of their own: libFuzzer needs clang (Debian's clang and
# libclang-rt-14-dev), while the main build is GCC's. Each target compiles only the sources it
# fuzzes, with ASan and UBSan, so this build takes a minute, not a second full build.
#
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
#   build-fuzz/results_reader_fuzz -max_total_time=20 CORPUS_COPY/   (tools/test.sh does this)
cmake_minimum_required(VERSION 3.25)
project(ropras3_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)

set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)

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
