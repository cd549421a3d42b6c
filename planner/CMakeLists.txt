# ropras3_planner: plain C++ (Eigen, no MuJoCo, no GL). Every .cc under planner/ is part of it,
# so adding a file needs no edit here.
file(GLOB_RECURSE planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(ropras3_planner STATIC ${planner_sources})
target_include_directories(ropras3_planner PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ropras3_planner PUBLIC Eigen3::Eigen fmt::fmt ropras3_options)

# The motion core's scalar and SIMD checkers share their overlap kernels (motion/kernels.h) and
# must round identically; GCC would otherwise fuse multiply-adds in one instantiation and not in
# another (its C++ default is -ffp-contract=fast). PUBLIC, so every translation unit that sees
# the kernels (the planner's, and those of every target linking it: sim, tools, tests, bench)
# compiles without contraction; kernels.h refuses to compile where the definition is missing.
target_compile_options(ropras3_planner PUBLIC -ffp-contract=off)
target_compile_definitions(ropras3_planner PUBLIC ROPRAS3_FP_CONTRACT_OFF)
