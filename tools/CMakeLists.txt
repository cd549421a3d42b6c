# The one CLI, `ropras3`: every .cc under tools/cli/ is part of it.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(ropras3 ${cli_sources})
target_link_libraries(ropras3 PRIVATE ropras3_sim CLI11::CLI11 TBB::tbb)
target_compile_definitions(ropras3 PRIVATE ROPRAS3_VERSION="${PROJECT_VERSION}")
