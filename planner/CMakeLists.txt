# ropras3_planner: plain C++ (Eigen, no MuJoCo, no GL). Every .cc under planner/ is part of it,
# so adding a file needs no edit here.
file(GLOB_RECURSE planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(ropras3_planner STATIC ${planner_sources})
target_include_directories(ropras3_planner PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ropras3_planner PUBLIC Eigen3::Eigen fmt::fmt ropras3_options)

# The motion core's scalar and SIMD checkers share their overlap kernels and must round
# identically; GCC would otherwise fuse multiply-adds in one instantiation and not the other.
file(GLOB_RECURSE motion_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/motion/*.cc)
set_source_files_properties(${motion_sources} PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
