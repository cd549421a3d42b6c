#!/usr/bin/env bash
# What a results file promises (README "What a results file guarantees"), tested on the real
# command by breaking it the ways a machine does (issue 18):
#   1. kill -9 a running batch at seeded random moments, again and again, resuming each time:
#      the finished file's report is byte for byte an uninterrupted run's, no episode twice;
#   2. the disk fills up mid-run (a small tmpfs in a private mount namespace, where the machine
#      allows it) and 3. a file-size limit (RLIMIT_FSIZE, allowed everywhere) cuts a write
#      part-way: the run fails naming the file, the file keeps only whole records of the run
#      (every one as the uninterrupted run wrote it), and resuming gives the same report.
#   durability_test.sh ROPRAS3_BINARY [SEED]
set -euo pipefail
bin=${1:?usage: durability_test.sh ROPRAS3_BINARY [SEED]}
seed=${2:-18}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
RANDOM=$seed

# Light-Dark at a fixed simulation budget: every episode the same whatever the timing, so a
# resumed run must report exactly what an uninterrupted one does.
episodes=10
run_args=(run --world lightdark --sims 10 --max-plans 6 --episodes $episodes --seed 7 --quiet)

# The fields of each record that depend only on the episode (not on timing), one line per
# episode: what "the same records" means for two runs.
summarise() {
  python3 - "$1" <<'PY'
import json, sys
seen = {}
with open(sys.argv[1], encoding="utf-8") as f:
    text = f.read()
if text and not text.endswith("\n"):
    sys.exit(f"{sys.argv[1]}: ends in a partial line")
for n, line in enumerate(text.splitlines(), 1):
    r = json.loads(line)  # every line a whole record
    k = r["episode"]
    if k in seen:
        sys.exit(f"{sys.argv[1]}:{n}: episode {k} twice")
    seen[k] = [r[f] for f in ("success", "outcome", "total_reward", "steps", "plans")]
    seen[k].append([s["true"] for s in r["trajectory"]])
for k in sorted(seen):
    print(k, json.dumps(seen[k]))
PY
}

now_ms() { echo $(($(date +%s%N) / 1000000)); }
start=$(now_ms)
"$bin" "${run_args[@]}" --jobs 2 --out "$tmp/ref.jsonl" > /dev/null 2> "$tmp/ref.log"
ref_ms=$(($(now_ms) - start))
# The start alone (load the world, read the file, nothing left to run).
start=$(now_ms)
"$bin" "${run_args[@]}" --jobs 2 --out "$tmp/ref.jsonl" > /dev/null 2>&1
start_ms=$(($(now_ms) - start))
# The report without its one measured column (ms/plan, the 15th field of a table row), which
# differs between any two runs of the same episodes.
untimed_report() { "$bin" report "$1" | awk 'BEGIN { FS = OFS = "|" } NF == 18 { $15 = " " } { print }'; }
untimed_report "$tmp/ref.jsonl" > "$tmp/ref.md"
summarise "$tmp/ref.jsonl" > "$tmp/ref.sum"
[ "$(wc -l < "$tmp/ref.sum")" = $episodes ] || fail "reference run: $(cat "$tmp/ref.sum")"

# 1. kill -9 at random moments, resuming until every episode is recorded: each kill lands
#    uniformly within the run's start and the time of at most 4 more episodes, so that kills
#    keep landing while the file fills (during the start too: loading, reading, cutting). A
#    round ends with the file complete; rounds repeat (at most 4) until 6 kills have landed.
episodes_ms=$((ref_ms > start_ms ? ref_ms - start_ms : 1))
kills=0
rounds=0
moments=()
while [ $kills -lt 6 ] && [ $rounds -lt 4 ]; do
  rounds=$((rounds + 1))
  out="$tmp/killed-$rounds.jsonl"
  for attempt in $(seq 1 20); do
    done_now=0
    [ -e "$out" ] && done_now=$(tr -cd '\n' < "$out" | wc -c)
    [ "$done_now" -lt $episodes ] || break
    left=$((episodes - done_now))
    [ $left -le 4 ] || left=4
    window=$((start_ms + episodes_ms * left / episodes + 1))
    ms=$(((RANDOM * 32768 + RANDOM) % window))
    "$bin" "${run_args[@]}" --jobs 2 --out "$out" > /dev/null 2>> "$tmp/killed.log" &
    pid=$!
    sleep "$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000)))"
    if kill -9 "$pid" 2> /dev/null; then
      kills=$((kills + 1))
      moments+=("${ms}ms@${done_now}")
      wait "$pid" 2> /dev/null || true
    elif ! wait "$pid"; then
      fail "round $rounds attempt $attempt failed on its own: $(tail -n 3 "$tmp/killed.log")"
    fi
    # Between kills: what is on disk is whole records of this run (a half line at most).
    if [ -s "$out" ]; then
      python3 - "$out" <<'PY' || fail "after kill $kills: $(cat "$tmp/killed.log")"
import json, sys
text = open(sys.argv[1], encoding="utf-8").read()
for line in text.split("\n")[:-1]:
    json.loads(line)
PY
    fi
  done
  "$bin" "${run_args[@]}" --jobs 2 --out "$out" > /dev/null 2>> "$tmp/killed.log"
  untimed_report "$out" > "$tmp/killed.md"
  cmp "$tmp/ref.md" "$tmp/killed.md" ||
    { diff "$tmp/ref.md" "$tmp/killed.md"; fail "round $rounds: report after $kills kills differs"; }
  summarise "$out" > "$tmp/killed.sum"
  cmp "$tmp/ref.sum" "$tmp/killed.sum" || fail "round $rounds: records after $kills kills differ"
done
[ $kills -ge 4 ] || fail "only $kills kills landed in $rounds rounds (a run takes ${ref_ms} ms)"
echo "durability: $kills kills in $rounds rounds (seed $seed; run ${ref_ms} ms, start" \
  "${start_ms} ms; at ms@records-done ${moments[*]}): same report and records"

# A write that fails part-way: the run stops naming the file and the reason, the file holds
# only whole records of this run, and a resumed run ends with the uninterrupted report.
# $1: name, $2: the results file as written by the failing run, $3: its stderr, $4: reason.
check_write_failure() {
  local name=$1 file=$2 log=$3 reason=$4
  grep -q "'.*$(basename "$file")'.*$reason" "$log" ||
    fail "$name: message does not name the file and '$reason': $(cat "$log")"
  grep -q "terminate called" "$log" && fail "$name: crashed: $(cat "$log")"
  summarise "$file" > "$tmp/$name.sum" || fail "$name: file not whole records"
  local kept
  kept=$(wc -l < "$tmp/$name.sum")
  [ "$kept" -ge 1 ] && [ "$kept" -lt $episodes ] || fail "$name: kept $kept of $episodes records"
  # Every record kept is the uninterrupted run's record of that episode.
  grep -Fxf "$tmp/$name.sum" "$tmp/ref.sum" | cmp -s - "$tmp/$name.sum" ||
    fail "$name: a kept record differs from the uninterrupted run's"
  "$bin" "${run_args[@]}" --jobs 2 --out "$file" > /dev/null 2> "$tmp/$name-resume.log" ||
    fail "$name: resume failed: $(cat "$tmp/$name-resume.log")"
  untimed_report "$file" > "$tmp/$name.md"
  cmp "$tmp/ref.md" "$tmp/$name.md" || fail "$name: resumed report differs"
  echo "durability: $name: stopped after $kept records, named the file, resumed to the same report"
}

# Where to fail: half-way through the third record (episode 2; the failing runs take one
# episode at a time, so records land in episode order).
limit=$(python3 -c "
import json, sys
size = {json.loads(l)['episode']: len(l) + 1 for l in open(sys.argv[1], 'rb') if l.strip()}
print(size[0] + size[1] + size[2] // 2)" "$tmp/ref.jsonl")

# 2. A full disk: a tmpfs of that size (rounded up to pages) in a private mount namespace.
if unshare -m true 2> /dev/null; then
  mkdir -p "$tmp/disk"
  rc=0
  unshare -m bash -c '
    limit=$1 tmp=$2 bin=$3
    shift 3
    mount -t tmpfs -o size="$limit" tmpfs "$tmp/disk" || exit 4
    "$bin" "$@" --jobs 1 --out "$tmp/disk/full.jsonl" > /dev/null 2> "$tmp/full.log" && exit 0
    cp "$tmp/disk/full.jsonl" "$tmp/full.jsonl"
    exit 3' _ "$limit" "$tmp" "$bin" "${run_args[@]}" || rc=$?
  if [ $rc = 4 ]; then
    echo "durability: full disk skipped (cannot mount a tmpfs here); the size limit below still runs"
  else
    [ $rc = 3 ] || fail "full disk: the run did not fail (status $rc)"
    check_write_failure full "$tmp/full.jsonl" "$tmp/full.log" "No space left on device"
  fi
else
  echo "durability: full disk skipped (no private mount namespace here); the size limit below still runs"
fi

# 3. A file-size limit: the kernel refuses the write past it (EFBIG, SIGXFSZ ignored).
rc=0
(
  ulimit -f $(((limit + 1023) / 1024))
  trap '' XFSZ
  exec "$bin" "${run_args[@]}" --jobs 1 --out "$tmp/limit.jsonl"
) > /dev/null 2> "$tmp/limit.log" || rc=$?
[ $rc != 0 ] || fail "file-size limit: the run did not fail"
check_write_failure limit "$tmp/limit.jsonl" "$tmp/limit.log" "File too large"
echo "durability_test: ok"
