# item 11: a glTF whose nodes form one chain `depth` deep, the last holding a triangle (assimp)
set -e
scene=$(python3 "$(dirname "$0")/hostile_meshes.py" gltf_deep_nodes "$SCRATCH")
exec "$UNFURL" check "$scene"
