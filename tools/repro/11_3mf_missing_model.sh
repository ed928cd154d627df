# item 11: a 3MF whose _rels/.rels names a model part the zip does not hold; assimp ai_assert (SIGABRT)
set -e
scene=$(python3 "$(dirname "$0")/hostile_meshes.py" 3mf_missing_model "$SCRATCH")
exec "$UNFURL" check "$scene"
