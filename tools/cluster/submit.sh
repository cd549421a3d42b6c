#!/usr/bin/env bash
# Submits a suite to Slurm: an N-task job array (one shard each) and the merge step after it.
#   tools/cluster/submit.sh SUITE OUT_DIR N [CPUS_PER_TASK] [extra sbatch options…]
# Prints the two job ids ("ARRAY_ID MERGE_ID"). OUT_DIR must be on a file system every node
# sees. The merge job waits with afterok: if a task fails it stays pending (DependencyNeverSatisfied);
# re-submit the array (finished episodes are skipped) and the merge step, or scancel it.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
suite=${1:?usage: submit.sh SUITE OUT_DIR N [CPUS_PER_TASK] [sbatch options...]}
out=${2:?usage: submit.sh SUITE OUT_DIR N [CPUS_PER_TASK] [sbatch options...]}
n=${3:?usage: submit.sh SUITE OUT_DIR N [CPUS_PER_TASK] [sbatch options...]}
cpus=${4:-2}
shift $(($# < 4 ? $# : 4))
bin=${ROPRAS3:-$(cd "$here/../.." && pwd)/build/bin/ropras3}
mkdir -p "$out"
out=$(cd "$out" && pwd)  # the tasks run in $out (--chdir): every path absolute
[ -f "$suite" ] && suite=$(cd "$(dirname "$suite")" && pwd)/$(basename "$suite")
# Check the suite before queueing anything: a bad file fails here, not in N tasks.
"$bin" bench --suite "$suite" --out "$out" --dry-run > /dev/null
array=$(sbatch --parsable --array=0-$((n - 1)) --cpus-per-task="$cpus" --chdir="$out" "$@" \
  "$here/suite.sbatch" "$suite" "$out" "$bin")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --chdir="$out" "$@" \
  "$here/merge.sbatch" "$out" "${AGAINST:-rop}" "$bin")
merge=${merge%%;*}
echo "$array $merge"
