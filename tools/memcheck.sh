#!/usr/bin/env bash
# Memcheck on a small render: every pass (shadow, OIT, ambient occlusion, feature lines, 4x MSAA)
# and every overlay (labels, legend) of the six-bar's review view, then a composite frame (the view
# beside its plots, a second renderer), under valgrind, which fails the run (exit 9) on any read of
# uninitialised memory or bad access. Not in ctest: it takes a minute
# or two. Usage: tools/memcheck.sh [BUILD (default build)]
set -euo pipefail
build="${1:-build}"
cd "$(dirname "$0")/.."
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
# LP_NUM_THREADS=0: llvmpipe rasterises on the calling thread, which valgrind follows best
LP_NUM_THREADS=0 valgrind --error-exitcode=9 --leak-check=no --suppressions=tools/valgrind.supp \
  "$build/unfurl" still scenes/six_bar.toml --view review --at 0.5 --size 128x72 --msaa 4 -o "$out/still.png"
LP_NUM_THREADS=0 valgrind --error-exitcode=9 --leak-check=no --suppressions=tools/valgrind.supp \
  "$build/unfurl" still scenes/six_bar_linkage.toml --view matlab_animation --at 0.5 --size 640x360 --msaa 1 \
  -o "$out/composite.png"
echo "memcheck: clean"
