# item 9: a composite plot's y pattern of 100k '*' ("internal error: Number of NFA states exceeds
# limit", with no file:line). Now refused at its line, by length.
set -e
python3 - "$SCRATCH/stars.toml" <<'PY'
import sys
open(sys.argv[1], "w").write('[[view]]\nname = "iso"\n[[composite]]\nname = "c"\n[[composite.plot]]\n'
                             'y = ["' + "*" * 100000 + '"]\n')
PY
exec "$UNFURL" render "$SCRATCH/stars.toml" --size 64x48 --frames 2 --video none --out "$SCRATCH/out"
