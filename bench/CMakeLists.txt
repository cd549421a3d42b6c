# Google Benchmark programs: each bench/*.cc is one program, linked against both libraries,
# OMPL and FCL (the benchmark peers of the motion core; nanoflann is header-only).
find_package(fcl REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ropras3_sim benchmark::benchmark ${OMPL_LIBRARIES} fcl ropras3_options)
  target_include_directories(${name} PRIVATE ${OMPL_INCLUDE_DIRS})
endforeach()
# bench_motion's synthetic problems are the motion tests' seeded scenes: the one place scenes
# are built in code (tests/planner/scene_builder.h) serves the benchmark too.
target_sources(bench_motion PRIVATE ${CMAKE_SOURCE_DIR}/tests/planner/motion_problems.cc)
# GCC 12 reports false -Wmaybe-uninitialized inside other projects' headers, not ours to fix:
# nanoflann 1.4's dynamic index (root_bbox of a sub-index not yet built), and Eigen's AVX-512
# reductions as FCL instantiates them (_mm256_undefined_pd in avx512fintrin.h; only where
# -march=native selects AVX-512).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/bench_motion_nn.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/bench_motion.cc PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
