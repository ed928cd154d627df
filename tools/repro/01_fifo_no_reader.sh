#!/usr/bin/env bash
# issue 14 item 1: --csv names a FIFO that no process reads. Writing through it must not wait for
# a reader that never comes (nor replace the FIFO): exit 2 at once, naming it.
set -euo pipefail
mkfifo "$SCRATCH/samples.csv"
exec "$UNFURL" solve scenes/six_bar_linkage.toml --csv "$SCRATCH/samples.csv"
