#!/usr/bin/env bash
# Contact sheets of real episodes, one per scenario: runs one recorded episode of each committed
# world below (ROP-RaS3, a fixed simulation budget so the episode is the same on every machine)
# and writes renders/examples/sheet_WORLD.png, 6 frames from the start to the outcome, with
# `ropras3 render --contact-sheet` (MuJoCo's renderer, the video's camera and overlays).
#
#   tools/render/contact_sheets.sh [BUILD_DIR] [WORLD ...]   # default: build, the four below
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bin="${1:-$here/build}/bin/ropras3"
shift || true
worlds=("$@")
((${#worlds[@]})) || worlds=(lightdark maze2d random3d_1 dronetag)
[ -x "$bin" ] || { echo "contact_sheets.sh: no $bin (build first: tools/setup.sh)" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$here/renders/examples"
for w in "${worlds[@]}"; do
  # Light-Dark plans in 0.1 s, the others in 1 s (the paper's budgets): the simulation counts
  # below are about what those budgets give on this machine, fixed so the sheets reproduce.
  case "$w" in
    lightdark) sims=2000; seed=3 ;;
    maze2d) sims=300; seed=1 ;;
    dronetag) sims=300; seed=1 ;;
    *) sims=300; seed=1 ;;
  esac
  "$bin" run --world "$w" --sims "$sims" --seed "$seed" --episodes 1 --jobs 1 --quiet \
    --out "$work/$w.jsonl" --video "$work/$w.mp4" --width 640 --height 480 >/dev/null
  "$bin" render "$work/$w.jsonl" --episode 0 --contact-sheet 6 --width 480 --height 360 \
    -o "$here/renders/examples/sheet_$w.png"
done
