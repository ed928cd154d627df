#!/usr/bin/env bash
# Runs every crash and hang reproducer of tools/repro/ against a built unfurl, each under
# `ulimit -v 8000000` and a 60 s limit, and prints one line each: its exit code, its time and the
# first line unfurl printed on stderr. Fails unless every one ends in 0, 2 or 3 in time.
#   usage: tools/hostile-reproducers.sh [build/unfurl] [scratch folder]
set -uo pipefail
cd "$(dirname "$0")/.."
unfurl="$(realpath "${1:-build/unfurl}")"
scratch_root="${2:-$(mktemp -d)}"
mkdir -p "$scratch_root"
failed=0 count=0
for script in tools/repro/*.sh; do
  name="$(basename "$script" .sh)"
  scratch="$scratch_root/$name"
  rm -rf "$scratch" && mkdir -p "$scratch"
  start=$(date +%s%N)
  ( ulimit -v 8000000; UNFURL="$unfurl" SCRATCH="$scratch" timeout -k 5 60 bash "$script" ) \
      >"$scratch_root/$name.out" 2>"$scratch_root/$name.err"
  code=$?
  tenths=$(( ($(date +%s%N) - start) / 100000000 ))
  seconds="$((tenths / 10)).$((tenths % 10))"
  message="$(grep -v '^\s*$' "$scratch_root/$name.err" | head -1 | cut -c1-220)"
  count=$((count + 1))
  case $code in
    0|2|3) verdict=ok ;;
    124|137) verdict="FAILED (timed out)"; failed=$((failed + 1)) ;;
    *) verdict="FAILED"; failed=$((failed + 1)) ;;
  esac
  printf '%-34s exit %-3s %5ss  %s  %s\n' "$name" "$code" "$seconds" "$verdict" "$message"
done
echo "$((count - failed)) passed, $failed failed"
[ "$failed" -eq 0 ]
