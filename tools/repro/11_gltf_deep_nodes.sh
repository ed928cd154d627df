# item 11: a glTF whose nodes form one chain 20000 deep; assimp overflowed its stack (SIGSEGV)
set -e
scene=$(python3 "$(dirname "$0")/hostile_meshes.py" gltf_deep_nodes "$SCRATCH")
exec "$UNFURL" check "$scene"
