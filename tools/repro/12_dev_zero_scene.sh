# item 12: a character device that never ends as the scene (/dev/zero was read until bad_alloc),
# on a private node. Now refused before it is opened: a scene is a regular file of at most 4 MiB.
set -e
mknod "$SCRATCH/zero" c 1 5
exec "$UNFURL" check "$SCRATCH/zero"
