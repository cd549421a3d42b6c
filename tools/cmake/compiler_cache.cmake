# Compiler cache for every build of this repository (the main build and fuzz/).
#
# CI builds a clean clone three times (Release, ASan/UBSan, the clang fuzz targets), and most
# sources are unchanged between two runs; with ccache (a Debian package, in tools/setup.sh) an
# unchanged object is taken from the cache instead of compiled again. Paths are made relative
# to the repository root and the build folder is left out of the hash, so a clone anywhere on
# the machine reuses what another clone compiled (the source folder's name is compiled into one
# object alone, sim/world/world_files.cc: a clone's second build took 115 of 118 objects from
# the cache). Debug information may then name the other
# clone's folder; pass -DROPRAS3_CCACHE=OFF for a build whose debug paths must be exact.
# A launcher set by the user (CMAKE_CXX_COMPILER_LAUNCHER, also from the environment) wins.
option(ROPRAS3_CCACHE "Compile through ccache when it is installed" ON)
get_filename_component(ropras3_cache_root "${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
find_program(ROPRAS3_CCACHE_PROGRAM ccache)
if(ROPRAS3_CCACHE AND ROPRAS3_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${ropras3_cache_root} CCACHE_NOHASHDIR=1
      ${ROPRAS3_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
