// The output folder's lock: one unfurl at a time writes a folder (flock on <folder>/.unfurl.lock).
#pragma once

#include <string>

namespace unfurl {

// Takes an exclusive flock(2) on `dir`/.unfurl.lock (created, 0644, and left in place afterwards:
// removing it would let a third process lock a new file while a second still waits on the old one)
// and writes this process's pid into it (UnlockFolder empties it again, so that a finished
// folder's lock file is the same empty file whoever wrote the folder). Returns the open descriptor, which holds the lock until it
// is closed (close-on-exec, so ffmpeg and other children do not keep it). Never waits: a folder
// another process has locked is an InputError "<dir>: error: another unfurl (pid N) is writing to
// this folder; wait for it to finish or choose another --out"; a lock file that cannot be opened,
// or is not a regular file, an InputError naming it.
int LockFolder(const std::string& dir);

// Empties the lock file (no pid: nobody holds it) and closes `fd`, which releases the lock.
void UnlockFolder(int fd);

}  // namespace unfurl
