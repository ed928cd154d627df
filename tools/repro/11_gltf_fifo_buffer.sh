# item 11: a glTF whose buffer uri names a FIFO beside it; assimp waited for a writer forever
set -e
scene=$(python3 "$(dirname "$0")/hostile_meshes.py" gltf_fifo_buffer "$SCRATCH")
exec "$UNFURL" check "$scene"
