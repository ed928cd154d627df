# item 9: a composite plot's y pattern of 100k characters with a '*' (std::regex's recursion
# overflowed the stack: SIGSEGV in check, render and still). Now refused at its line, by length.
set -e
python3 - "$SCRATCH/pattern.toml" <<'PY'
import sys
open(sys.argv[1], "w").write('[[view]]\nname = "iso"\n[[composite]]\nname = "c"\n[[composite.plot]]\n'
                             'y = ["rib' + "x" * 100000 + '*_deg"]\n')
PY
exec "$UNFURL" check "$SCRATCH/pattern.toml"
