# item 11: a 3MF whose model entry inflates to 10 GiB of zeros from 10 MB (its zip directory says so honestly); assimp aborted after ~56 s under ulimit -v 8000000
set -e
scene=$(python3 "$(dirname "$0")/hostile_meshes.py" 3mf_zip_bomb "$SCRATCH")
exec "$UNFURL" check "$scene"
