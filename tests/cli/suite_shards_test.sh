#!/usr/bin/env bash
# `ropras3 bench` end to end on a tiny suite (Light-Dark, two planners, 3 episodes of at most 3
# plans at 10 simulations): a 2-shard run merged by `ropras3 report` gives byte for byte the
# report of the unsharded run (table and paired comparison), but for the measured CPU seconds
# per planning call (the table's ms/plan column, blanked before comparing); a suite with an episode removed
# resumes and runs only that one; a bad suite file is refused naming the file and field;
# `report --plot` writes PNG and SVG.
#   suite_shards_test.sh ROPRAS3_BINARY
set -euo pipefail
bin=${1:?usage: suite_shards_test.sh ROPRAS3_BINARY}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# The report without its one measured column (ms/plan, the 15th field of a table row).
untimed() { awk 'BEGIN { FS = OFS = "|" } NF == 18 { $15 = " " } { print }' "$1"; }

cat > "$tmp/tiny.json" <<'JSON'
{"description": "shard test", "seed": 11, "episodes": 3,
 "groups": [{"worlds": ["lightdark"], "planners": ["rop", "pomcp"],
             "budgets": [{"sims": 10}], "max_plans": 3}]}
JSON

"$bin" bench --suite "$tmp/tiny.json" --out "$tmp/full" --jobs 2 --quiet > "$tmp/full-bench.md" 2> "$tmp/full.log"
for i in 0 1; do
  "$bin" bench --suite "$tmp/tiny.json" --out "$tmp/sharded" --shard "$i/2" --jobs 1 --quiet \
    > /dev/null 2> "$tmp/shard$i.log"
done
ls "$tmp/sharded" | grep -q 'shard-1-of-2.jsonl' || fail "no shard files: $(ls "$tmp/sharded")"
"$bin" report "$tmp"/full/*.jsonl --against rop > "$tmp/full.md"
"$bin" report "$tmp"/sharded/*.jsonl --against rop > "$tmp/sharded.md"
cmp <(untimed "$tmp/full.md") <(untimed "$tmp/sharded.md") ||
  { diff "$tmp/full.md" "$tmp/sharded.md"; fail "sharded report differs"; }
grep -q '| lightdark | 10 sims | rop entropy | pomcp entropy | 3 |' "$tmp/full.md" ||
  fail "no paired row: $(cat "$tmp/full.md")"
[ "$(grep -c '^| lightdark |' "$tmp/full.md")" = 3 ] || fail "expected 2 table rows + 1 paired row"

# A killed suite resumes: drop one record, re-run, only that episode runs, same report.
f=$(ls "$tmp"/full/*rop*.jsonl)
head -n 2 "$f" > "$tmp/cut" && mv "$tmp/cut" "$f"
"$bin" bench --suite "$tmp/tiny.json" --out "$tmp/full" --jobs 2 --quiet > /dev/null 2> "$tmp/resume.log"
grep -q 'ran 1 episodes (5 already done)' "$tmp/resume.log" || fail "resume: $(cat "$tmp/resume.log")"
"$bin" report "$tmp"/full/*.jsonl --against rop > "$tmp/resumed.md"
cmp <(untimed "$tmp/full.md") <(untimed "$tmp/resumed.md") || fail "resumed report differs"

# Bad suite files name the file and the field; nothing runs.
sed 's/"pomcp"/"pomdp"/' "$tmp/tiny.json" > "$tmp/bad.json"
if "$bin" bench --suite "$tmp/bad.json" --out "$tmp/bad" 2> "$tmp/bad.log"; then fail "bad suite accepted"; fi
grep -q "$tmp/bad.json: groups\[0\].planners\[1\]: unknown planner 'pomdp'" "$tmp/bad.log" ||
  fail "bad suite message: $(cat "$tmp/bad.log")"
[ ! -e "$tmp/bad" ] || fail "a refused suite wrote results"

# Figures (matplotlib).
"$bin" report "$tmp"/full/*.jsonl --plot "$tmp/plots" > /dev/null
for f in success.png success.svg reward.png reward.svg entropy.png entropy.svg; do
  [ -s "$tmp/plots/$f" ] || fail "no $f from --plot"
done
echo "suite_shards_test: ok"
