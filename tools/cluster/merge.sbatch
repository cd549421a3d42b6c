#!/usr/bin/env bash
# The merge step after a suite's job array (submitted with --dependency=afterok by submit.sh):
#   sbatch tools/cluster/merge.sbatch OUT_DIR [AGAINST] [ROPRAS3]
# writes OUT_DIR/report.md (the table and, with AGAINST, e.g. rop, the paired comparison),
# OUT_DIR/report.csv and the figures under OUT_DIR/plots/. `ropras3 report` sorts the records,
# so the merged report is byte for byte the one an unsharded run gives (but the measured CPU
# seconds per plan, ms/plan).
#SBATCH --job-name=ropras3-merge
#SBATCH --output=ropras3-merge-%j.out
set -euo pipefail
out=${1:?usage: merge.sbatch OUT_DIR [AGAINST] [ROPRAS3]}
against=${2:-rop}
bin=${3:-build/bin/ropras3}
shopt -s nullglob
files=("$out"/*.jsonl)
((${#files[@]})) || { echo "merge.sbatch: no results files in $out" >&2; exit 1; }
args=()
[ -n "$against" ] && args+=(--against "$against")
"$bin" report "${files[@]}" "${args[@]}" > "$out/report.md"
"$bin" report "${files[@]}" --csv > "$out/report.csv"
if [ -z "${ROPRAS3_NO_PLOTS:-}" ]; then
  "$bin" report "${files[@]}" --plot "$out/plots" > /dev/null
fi
echo "merge.sbatch: $out/report.md from ${#files[@]} results files"
