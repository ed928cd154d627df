# item 11: a 3MF whose model entry inflates to `gib` GiB of zeros (the zip's header says so honestly) (assimp)
set -e
scene=$(python3 "$(dirname "$0")/hostile_meshes.py" 3mf_zip_bomb "$SCRATCH")
exec "$UNFURL" check "$scene"
