#!/usr/bin/env bash
# Two bench_render binaries (an older commit's and this one's) world by world, one after the
# other, for a number of rounds, so both sides see the same machine load; writes one JSON file
# per run and prints the median fps and calling-thread CPU ms of each side.
#
#   bench/render_side_by_side.sh OLD_BENCH_RENDER NEW_BENCH_RENDER [ROUNDS] [OUT_DIR]
#
# Build the older side in a worktree: git worktree add /tmp/old COMMIT && cmake -S /tmp/old
# -B /tmp/old/build -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C /tmp/old/build bench_render
set -euo pipefail
old=${1:?old bench_render}
new=${2:?new bench_render}
rounds=${3:-3}
out=${4:-$(mktemp -d)}
worlds=(lightdark maze2d maze2d_corridors random3d_1 random3d_2 random3d_3 random3d_4 dronetag
  dronetag_pillars)
mkdir -p "$out"
echo "load at the start: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for ((round = 1; round <= rounds; ++round)); do
  for w in "${worlds[@]}"; do
    for side in old new; do
      bin=$old
      [ "$side" = new ] && bin=$new
      "$bin" --benchmark_filter="^frame/$w/(overlays|bare)/" --benchmark_format=json \
        >"$out/${side}_${w}_$round.json" 2>/dev/null
    done
  done
  echo "round $round of $rounds done" >&2
done
echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
python3 - "$out" "${worlds[@]}" <<'PY'
import collections, glob, json, os, statistics, sys
out, worlds = sys.argv[1], sys.argv[2:]
runs = collections.defaultdict(list)
for f in glob.glob(os.path.join(out, "*.json")):
    side = os.path.basename(f).split("_")[0]
    for b in json.load(open(f))["benchmarks"]:
        if b.get("run_type") == "iteration":
            _, w, kind = b["name"].split("/")[:3]
            runs[(w, kind, side)].append((1000.0 / b["real_time"], b["cpu_time"]))
med = lambda v, i: statistics.median(x[i] for x in v) if v else float("nan")
print("| world | old fps, overlays | new fps, overlays | old fps, bare | new fps, bare "
      "| old CPU ms/frame, overlays | new CPU ms/frame, overlays |")
print("|---|---:|---:|---:|---:|---:|---:|")
for w in worlds:
    g = lambda kind, side, i: med(runs[(w, kind, side)], i)
    print(f"| {w} | {g('overlays','old',0):.1f} | {g('overlays','new',0):.1f} "
          f"| {g('bare','old',0):.1f} | {g('bare','new',0):.1f} "
          f"| {g('overlays','old',1):.1f} | {g('overlays','new',1):.1f} |")
PY
