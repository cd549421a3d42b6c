#!/bin/bash
# Compiles tools/probe/first_plan_probe.cc against build/'s libraries (after tools/setup.sh) and
# runs it: bash tools/probe/first_plan_probe.sh [SIMS] [NAME VALUE ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
B=build
g++ -std=c++20 -O2 -march=native -ffp-contract=off -DNDEBUG -DFMT_SHARED -DROPRAS3_FP_CONTRACT_OFF \
  -I. -isystem /usr/include/eigen3 tools/probe/first_plan_probe.cc -o "$B/first_plan_probe" \
  "$B/sim/libropras3_sim.a" "$B/planner/libropras3_planner.a" -ltbb -lfmt -lmujoco -lOSMesa \
  -lassimp -lz -ltinyxml2 -lpng
"$B/first_plan_probe" worlds/maze2d.xml "$@"
