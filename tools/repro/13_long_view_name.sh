# item 13: a view named with 250 characters (the render failed with "file name too long" after 5
# files were written, and left no manifest). Now refused by check and render alike, at its line.
set -e
python3 - "$SCRATCH/name.toml" <<'PY'
import sys
open(sys.argv[1], "w").write('[[view]]\nname = "' + "v" * 250 + '"\n')
PY
exec "$UNFURL" render "$SCRATCH/name.toml" --size 64x48 --frames 2 --video none --out "$SCRATCH/out"
