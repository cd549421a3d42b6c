#!/usr/bin/env bash
# The committed smoke suite end to end (every scenario with every planner, 2 episodes of at most
# 8 plans at 20 simulations; about 25 s in Release on 2 cores): every run writes its records,
# the table has a row per run and the paired report a row per baseline and world.
#   smoke_suite_test.sh ROPRAS3_BINARY
set -euo pipefail
bin=${1:?usage: smoke_suite_test.sh ROPRAS3_BINARY}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
"$bin" bench --suite smoke --out "$tmp/smoke" --jobs 2 --quiet > "$tmp/bench.md" 2> "$tmp/bench.log" ||
  fail "bench: $(tail -5 "$tmp/bench.log")"
[ "$(ls "$tmp"/smoke/*.jsonl | wc -l)" = 20 ] || fail "expected 20 results files"
for f in "$tmp"/smoke/*.jsonl; do [ "$(wc -l < "$f")" = 2 ] || fail "$f: not 2 records"; done
"$bin" report "$tmp"/smoke/*.jsonl --against rop > "$tmp/report.md"
[ "$(grep -c ' | 20 sims, ≤ 8 plans | 1000 | [0-9]* | 2 | ' "$tmp/report.md")" = 20 ] || fail "table: $(cat "$tmp/report.md")"
[ "$(grep -c ' | 20 sims | rop [a-z]* | ' "$tmp/report.md")" = 16 ] || fail "paired: $(cat "$tmp/report.md")"
echo "smoke_suite_test: ok"
