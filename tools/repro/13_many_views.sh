# item 13: 190 views (a contact sheet taller than Cairo's 32767 px: SIGSEGV after everything else
# was written). Now refused at the 65th [[view]]: a scene has at most 64.
set -e
python3 - "$SCRATCH/views.toml" <<'PY'
import sys
open(sys.argv[1], "w").write("".join('[[view]]\nname = "v%d"\n' % i for i in range(190)))
PY
exec "$UNFURL" render "$SCRATCH/views.toml" --size 64x48 --frames 2 --video none --out "$SCRATCH/out"
