# item 12: a view framing 200,000 instants (a 1 MB scene: `still` ran past 60 s and 3.6 GB). Now
# refused: a view's frame_at holds at most 100.
set -e
python3 - "$SCRATCH/frame_at.toml" <<'PY'
import sys
open(sys.argv[1], "w").write('[[view]]\nname = "iso"\nframe_at = [' + ", ".join(["0.5"] * 200000) + ']\n')
PY
exec "$UNFURL" still "$SCRATCH/frame_at.toml" --at 1 --size 64x48 -o "$SCRATCH/still.png"
