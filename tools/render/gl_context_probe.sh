#!/bin/bash
# Compiles gl_context_probe.cc twice (OSMesa, EGL surfaceless) into a temporary folder and
# times the two side by side with farm-bench when it is on PATH (else once each), then
# OSMesa with softpipe once. Usage: tools/render/gl_context_probe.sh [WORLD.xml] [FRAMES]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
world=${1:-$here/../../worlds/maze2d.xml}
frames=${2:-100}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
g++ -O2 "$here/gl_context_probe.cc" -o "$out/osmesa" -lmujoco -lOSMesa
g++ -O2 -DUSE_EGL "$here/gl_context_probe.cc" -o "$out/egl" -lmujoco -lEGL -lOpenGL
if command -v farm-bench >/dev/null; then
  farm-bench -n 8 --timeout 900 --vs "$out/osmesa $world $frames" -- "$out/egl" "$world" "$frames"
else
  "$out/osmesa" "$world" "$frames"
  "$out/egl" "$world" "$frames"
fi
GALLIUM_DRIVER=softpipe "$out/osmesa" "$world" $((frames / 5))
