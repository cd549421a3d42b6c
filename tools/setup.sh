#!/usr/bin/env bash
# One-command setup for ropras3 on Debian 12 (run as root, or with sudo available):
# installs every Debian package the project needs (skipping those already present),
# then configures and builds the project.
#
#   tools/setup.sh                 # install + Release build in build/
#   tools/setup.sh --sanitize      # install + ASan/UBSan build in build-asan/
#   tools/setup.sh --no-build      # install only
#   tools/setup.sh --werror        # treat compiler warnings as errors (CI does)
#   tools/setup.sh --cluster       # also Slurm and munge (tools/cluster/local_slurm_test.sh)
#
# Nothing is downloaded at build time: every dependency comes from Debian's archive.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_type=Release
build_dir="$here/build"
sanitize=OFF
werror=OFF
do_build=1
cluster=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=ON; build_type=RelWithDebInfo; build_dir="$here/build-asan" ;;
    --werror) werror=ON ;;
    --no-build) do_build=0 ;;
    --cluster) cluster=1 ;;
    -h|--help) sed -n '2,13p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "setup.sh: unknown option '$arg' (see --help)" >&2; exit 2 ;;
  esac
done

# The project's Debian packages, one per line with why it is here.
packages=(
  g++ cmake ninja-build pkg-config git      # toolchain (std::experimental::simd ships with g++)
  ccache                                    # compiler cache: rebuilds reuse unchanged objects (tools/cmake/compiler_cache.cmake)
  libmujoco-dev                             # physics, MJCF, rendering (MuJoCo 2.2.2)
  libosmesa6-dev                            # off-screen OpenGL on the CPU
  libassimp-dev                             # mesh import for the scene extractor
  libtinyxml2-dev                           # reading MJCF mesh declarations (scene extractor)
  libeigen3-dev                             # linear algebra
  libgtest-dev libgmock-dev                 # unit and integration tests
  libbenchmark-dev                          # benchmarks under bench/
  libompl-dev                               # benchmark peer (RRTConnect)
  libfcl-dev                                # benchmark peer: FCL 0.7 as OMPL's checker (bench_motion)
  libnanoflann-dev                          # benchmark peer: nanoflann's k-d trees (bench_motion_nn)
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev  # OMPL's link libraries
  libboost-dev                              # Boost.Math: binomial and Student t distributions (report statistics)
  libcli11-dev nlohmann-json3-dev libfmt-dev libtbb-dev
  libpng-dev                                # PNG frames
  ffmpeg                                    # video encoding (child process)
  clang libclang-rt-14-dev                  # libFuzzer targets under fuzz/ (tools/test.sh runs them)
  python3-matplotlib                        # `ropras3 report --plot` (tools/plot/report_plots.py)
)
# Only for testing the Slurm scripts on this machine (a single-node cluster): the job array and
# merge step of tools/cluster/ need sbatch, slurmctld, slurmd and munged.
if ((cluster)); then packages+=(slurm-wlm munge); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  sudo=""
  if [ "$(id -u)" != 0 ]; then
    command -v sudo >/dev/null || { echo "setup.sh: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo=sudo
  fi
  echo "setup.sh: installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq || { echo "setup.sh: apt-get update failed" >&2; exit 1; }
  if ! $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/ropras3-apt.log 2>&1; then
    # Name the package(s) that could not be installed, one at a time.
    for p in "${missing[@]}"; do
      if ! $sudo apt-get install -y -qq --no-install-recommends "$p" >>/tmp/ropras3-apt.log 2>&1; then
        echo "setup.sh: could not install Debian package '$p' (log: /tmp/ropras3-apt.log)" >&2
        exit 1
      fi
    done
  fi
else
  echo "setup.sh: all ${#packages[@]} Debian packages already installed"
fi

((do_build)) || exit 0

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S "$here" -B "$build_dir" -G Ninja \
  -DCMAKE_BUILD_TYPE="$build_type" \
  -DROPRAS3_SANITIZE="$sanitize" \
  -DROPRAS3_WERROR="$werror" >/dev/null
cmake --build "$build_dir" -j "$jobs"
echo "setup.sh: built $build_type in $build_dir"
