#!/usr/bin/env bash
# The rendering benchmark (not a test): `unfurl render --stats` on the 48-rib scene at 1920x1080
# with 4x MSAA and at 1280x720 without, then the raw llvmpipe limit of the same frames (their draw
# and read-back alone, build/render_raw_bench), and the ratio of the two. Builds nothing: build
# first (README). The scene's "iso" view (its "review" view orbits). Usage: bench/render_benchmark.sh [FRAMES (default 120)] [BUILD (default build)]
set -euo pipefail
frames="${1:-120}"
build="${2:-build}"
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
for exe in unfurl render_raw_bench; do
  if [ ! -x "$build/$exe" ]; then
    echo "render_benchmark.sh: $build/$exe is missing: build first" >&2
    exit 2
  fi
done
scene=scenes/antenna_48.toml
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

for setting in "1920x1080 4" "1280x720 1"; do
  set -- $setting
  size="$1" msaa="$2"
  echo "== $scene, $frames frames, $size, msaa $msaa"
  "$build/unfurl" render "$scene" --view iso --size "$size" --msaa "$msaa" --frames "$frames" --video none --out "$out/run" --stats \
    >/dev/null 2>"$out/stats.txt"
  cat "$out/stats.txt"
  "$build/render_raw_bench" "$scene" --view iso --size "$size" --msaa "$msaa" --frames "$frames" | tee "$out/raw.txt"
  # end to end (the frame loop a picture drawn: a figure no frame gives is drawn too) against the
  # raw draw + read-back of a frame
  drawn="$(sed -n 's/.* and \([0-9]*\) drawn in all.*/\1/p' "$out/stats.txt")"
  loop_s="$(sed -n 's/.*the frame loop alone: \([0-9.]*\) s.*/\1/p' "$out/stats.txt")"
  total_s="$(sed -n 's/.*end to end: \([0-9.]*\) s.*/\1/p' "$out/stats.txt")"
  raw_s="$(sed -n 's/.*Renderer::Render \([0-9.]*\) s.*/\1/p' "$out/raw.txt")"
  awk -v loop="$loop_s" -v total="$total_s" -v raw="$raw_s" -v drawn="$drawn" -v frames="$frames" 'BEGIN {
    printf "ratio: end to end / raw limit = %.2f a picture drawn (the whole command, start-up included: %.2f)\n",
           (loop / drawn) / (raw / frames), (total / drawn) / (raw / frames) }'
  rm -rf "$out/run"
  echo
done
