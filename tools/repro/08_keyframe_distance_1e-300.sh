# item 8: the default scene with a keyframe at a distance of 1e-300 times the framed one (SIGSEGV in
# render after `check` said ok). Now refused where it is written.
set -e
sed -e "s#\.\./assets/#$PWD/assets/#g" \
  -e 's/^name = "iso"$/name = "iso"\n[[view.keyframe]]\nat = 0\n[[view.keyframe]]\nat = 1\ndistance = 1e-300\n[[view]]\nname = "iso_still"/' \
  scenes/six_bar.toml > "$SCRATCH/distance.toml"
grep -q '^distance = 1e-300$' "$SCRATCH/distance.toml"
exec "$UNFURL" render "$SCRATCH/distance.toml" --view iso --size 64x48 --frames 2 --video none --out "$SCRATCH/out"
