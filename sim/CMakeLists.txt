# ropras3_sim: the only library that knows MJCF, mjModel/mjData, OSMesa and the video encoder.
file(GLOB_RECURSE sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
find_package(tinyxml2 REQUIRED)  # MJCF mesh declarations (MuJoCo keeps no file names)
find_package(Boost 1.74 REQUIRED)  # header-only Boost.Math: the report's statistics (stats.cc)
add_library(ropras3_sim STATIC ${sim_sources})
target_include_directories(ropras3_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(ropras3_sim
  PUBLIC ropras3_planner mujoco::mujoco nlohmann_json::nlohmann_json
  PRIVATE Boost::headers PkgConfig::OSMESA assimp::assimp tinyxml2::tinyxml2 PNG::PNG TBB::tbb Threads::Threads)
# The source tree's folder goes into one object alone (world::source_tree()): a definition on
# every object would make each clone's objects differ and defeat the compiler cache.
set_source_files_properties(world/world_files.cc PROPERTIES
  COMPILE_DEFINITIONS "ROPRAS3_SOURCE_DIR=\"${ROPRAS3_SOURCE_DIR}\"")
