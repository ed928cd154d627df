#!/usr/bin/env bash
# issue 14 item 8: an exception on the GL thread while the writer thread still copied frame 0's PNG
# into a loop-local figure buffer (FramePipeline's `keep`) was a use after free: SIGSEGV, exit 139.
# Here the camera's keyframes carry its eye through its target at the middle frame (dolly_to =
# 1e300 or a keyframe distance = 1e-300 did the same). Fixed: exit 2 naming the view's line.
# Run from the repository root: UNFURL=build/unfurl SCRATCH=/empty/dir bash tools/repro/08_render_pipeline_uaf.sh
set -eu
: "${UNFURL:?}" "${SCRATCH:?}"
cat > "$SCRATCH/through.toml" <<TOML
[[view]]
name = "through"
fov_deg = 120.0
[[view.keyframe]]
at = 0.0
position_mm = [2000.0, 0.0, 4000.0]
target_mm = [0.0, 0.0, 3000.0]
[[view.keyframe]]
at = 1.0
position_mm = [-2000.0, 0.0, 2000.0]
target_mm = [0.0, 0.0, 3000.0]

[[part]]
name = "base plate"
file = "$PWD/assets/base_plate.glb"
body = "hub"
[[part]]
name = "slider"
file = "$PWD/assets/slider.glb"
body = "slider"
[[part]]
name = "parabolic rib"
file = "$PWD/assets/rib.glb"
body = "rocker"
TOML
# a large frame 0, slowly encoded, so that the writer is still at it when frame 1's camera fails
exec "$UNFURL" render "$SCRATCH/through.toml" --out "$SCRATCH/out" --frames 3 --size 1280x720 --png-level 9 --video none --quiet
