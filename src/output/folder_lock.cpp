// The output folder's lock (folder_lock.h).
#include "output/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace unfurl {

int LockFolder(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / ".unfurl.lock").string();
  // O_NOFOLLOW: a symlink planted under the lock's name is refused, never followed
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
  if (fd < 0) throw InputError(SourceLoc{path, 0, 0}, std::string("cannot open the folder's lock file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(SourceLoc{path, 0, 0}, "the folder's lock file is not a regular file");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    if (error != EWOULDBLOCK) {
      ::close(fd);
      throw InputError(SourceLoc{path, 0, 0}, std::string("cannot lock the folder: ") + std::strerror(error));
    }
    // the holder wrote its pid when it took the lock
    char text[32] = {};
    const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
    ::close(fd);
    std::string pid = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : "";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) pid = "unknown";
    throw InputError(SourceLoc{dir, 0, 0}, "another unfurl (pid " + pid +
                                               ") is writing to this folder; wait for it to finish or choose another --out");
  }
  // the pid is for the message above only: a full disk that refuses it does not stop the command
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) {
    const ssize_t written = ::pwrite(fd, pid.data(), pid.size(), 0);
    (void)written;
  }
  return fd;
}

void UnlockFolder(int fd) {
  if (fd < 0) return;
  if (::ftruncate(fd, 0) != 0) {
    // the pid stays behind; the lock goes with the descriptor all the same
  }
  ::close(fd);
}

}  // namespace unfurl
