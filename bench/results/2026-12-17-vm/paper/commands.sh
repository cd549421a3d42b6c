#!/usr/bin/env bash
# The Light-Dark cells of the paper suite, most informative first (ROP-RaS3 entropy, then the
# baselines); each resumes what an earlier, interrupted pass left.
cd /work/wt-suites
for sel in "rop entropy" "pomcp" "rpomcp" "refbasic" "rop uniform" "rop distance"; do
  set -- $sel
  args=(); for w in "$@"; do args+=(--only "$w"); done
  build/bin/ropras3 bench --suite paper --only lightdark "${args[@]}" --out /tmp/paper-run/paper --jobs 2 >> /tmp/paper-run/bench.md 2>> /tmp/paper-run/bench.log
done
echo chain done >> /tmp/paper-run/bench.log
