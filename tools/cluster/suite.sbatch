#!/usr/bin/env bash
# One shard of a suite per task of a Slurm job array:
#   sbatch --array=0-(N-1) --cpus-per-task=C tools/cluster/suite.sbatch SUITE OUT_DIR [ROPRAS3]
# Task i runs `ropras3 bench --suite SUITE --shard i/N --out OUT_DIR` with --jobs from the
# task's CPUs. Shards are dealt by episode (sim/experiment/suite.h), each writes its own results
# files into OUT_DIR (a shared file system), and a re-submitted task resumes where it stopped.
# tools/cluster/submit.sh submits this array and the merge step (merge.sbatch) after it.
#SBATCH --job-name=ropras3-suite
#SBATCH --output=ropras3-suite-%A_%a.out
set -euo pipefail
suite=${1:?usage: suite.sbatch SUITE OUT_DIR [ROPRAS3]}
out=${2:?usage: suite.sbatch SUITE OUT_DIR [ROPRAS3]}
bin=${3:-build/bin/ropras3}
: "${SLURM_ARRAY_TASK_ID:?suite.sbatch is a job array script: sbatch --array=0-(N-1) ...}"
n=${SLURM_ARRAY_TASK_COUNT}
i=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
jobs=${SLURM_CPUS_PER_TASK:-1}
echo "suite.sbatch: $suite shard $i/$n on $(hostname) with $jobs jobs -> $out"
exec "$bin" bench --suite "$suite" --out "$out" --shard "$i/$n" --jobs "$jobs" --quiet
