# Google Benchmark programs: each bench/*.cc is one program, linked against both libraries
# and OMPL (the benchmark peer for the motion core).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ropras3_sim benchmark::benchmark ${OMPL_LIBRARIES} ropras3_options)
  target_include_directories(${name} PRIVATE ${OMPL_INCLUDE_DIRS})
endforeach()
