# item 11: an OBJ whose mtllib names a FIFO beside it; assimp waited for a writer forever
set -e
scene=$(python3 "$(dirname "$0")/hostile_meshes.py" obj_fifo_mtllib "$SCRATCH")
exec "$UNFURL" check "$scene"
