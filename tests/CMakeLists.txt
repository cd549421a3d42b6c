include(GoogleTest)
# One test program per folder: tests/planner (no MuJoCo), tests/sim, tests/regression
# (closed-loop success-rate gates, CTest label `regression`). Files are globbed, so a new
# *_test.cc needs no edit here. `cost` orders a parallel ctest run (highest first): the
# closed-loop gates take minutes, so they start first instead of running alone at the end.
function(ropras3_test_program name folder libs label cost)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cc)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${libs} GTest::gtest GTest::gmock ropras3_options)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} COST ${cost} DISCOVERY_TIMEOUT 60)
endfunction()

ropras3_test_program(planner_tests planner "ropras3_planner;GTest::gtest_main" unit 1)
ropras3_test_program(sim_tests sim "ropras3_sim;GTest::gtest_main" unit 1)
# The hostile-input table (tests/sim/hostile_inputs_test.cc) runs the real command.
target_compile_definitions(sim_tests PRIVATE ROPRAS3_CLI="$<TARGET_FILE:ropras3>")
add_dependencies(sim_tests ropras3)
ropras3_test_program(regression_tests regression "ropras3_sim;GTest::gtest_main" regression 1000)

# The CLI end to end (shell scripts under tests/cli/, each given the ropras3 binary).
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.sh)
foreach(script ${cli_tests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:ropras3>)
  set_tests_properties(cli.${name} PROPERTIES LABELS unit COST 50 TIMEOUT 600)
endforeach()
