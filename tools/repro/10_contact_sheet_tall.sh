#!/usr/bin/env bash
# issue 14 item 10: a contact sheet taller than Cairo's 32767 px (a row a view: ~190 views, or 90
# views of portrait 36x64 frames, rows of 200x356 px thumbnails, ~37000 px in all) crashed with
# SIGSEGV after everything else was written. Fixed twice: a scene has at most 64 views (13_many_views
# is refused when parsed), and the sheet is split into contact_sheet.png, contact_sheet_2.png ...
# past 16384 px. Here the most views a scene may have, 64 of them portrait, ~26000 px: two pages.
# Run from the repository root: UNFURL=build/unfurl SCRATCH=/empty/dir bash tools/repro/10_contact_sheet_tall.sh
set -eu
: "${UNFURL:?}" "${SCRATCH:?}"
root=$PWD
python3 - "$root" "$SCRATCH/many_views.toml" <<'PY'
import re, sys
root, out = sys.argv[1], sys.argv[2]
text = open(f"{root}/scenes/six_bar_linkage.toml").read()
head = text[:text.index("[[view]]")]
parts = text[text.index("[[part]]"):text.index("[[composite]]")].replace("../assets/", f"{root}/assets/")
views = "".join(f'[[view]]\nname = "v{i:03d}"\nazimuth_deg = {-90 + i}.0\nelevation_deg = 20.0\n\n' for i in range(64))
open(out, "w").write(head + views + parts)
PY
"$UNFURL" render "$SCRATCH/many_views.toml" --out "$SCRATCH/out" --size 36x64 --frames 2 --msaa 1 --video none --quiet || exit $?
# a reproducer that no longer reaches the split proves nothing: exit 1, which the runner fails
test -f "$SCRATCH/out/contact_sheet_2.png" || { echo "10_contact_sheet_tall: no contact_sheet_2.png: the sheet was not split" >&2; exit 1; }
