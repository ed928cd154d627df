# item 8: the default scene with its "iso" view dollied to 1e20 times the framed distance (near and
# far planes one number; an exception on the GL thread, then SIGSEGV). Now refused where it is written.
set -e
sed -e "s#\.\./assets/#$PWD/assets/#g" -e 's/^name = "iso"$/name = "iso"\ndolly_to = 1e20/' scenes/six_bar.toml \
  > "$SCRATCH/dolly.toml"
grep -q '^dolly_to = 1e20$' "$SCRATCH/dolly.toml"
exec "$UNFURL" render "$SCRATCH/dolly.toml" --view iso --size 64x48 --frames 2 --video none --out "$SCRATCH/out"
