// A tiny tmpfs mounted in a scratch folder, for tests of a disk that fills (tests only).
#pragma once

#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace unfurl::testing {

// Mounts a tmpfs at `dir` with `options` ("size=64k,nr_inodes=8": at most 8 files and folders,
// its root included, so creating one more fails with ENOSPC) and unmounts it when it goes.
// `why` says why it could not mount (not root, no CAP_SYS_ADMIN): the caller skips then.
class TinyDisk {
 public:
  TinyDisk(const std::filesystem::path& dir, const std::string& options) : dir_(dir) {
    std::filesystem::create_directories(dir_);
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) != 0) {
      why = std::string("cannot mount a tmpfs here: ") + std::strerror(errno);
      return;
    }
    mounted_ = true;
  }
  ~TinyDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  TinyDisk(const TinyDisk&) = delete;
  TinyDisk& operator=(const TinyDisk&) = delete;

  bool mounted() const { return mounted_; }
  // uses up every inode left, so that no file or folder can be created
  void Fill() {
    for (int i = 0; i < 1000; ++i) {
      std::error_code ec;
      if (!std::filesystem::create_directory(dir_ / ("fill" + std::to_string(i)), ec)) break;
    }
  }
  std::string why;

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
};

}  // namespace unfurl::testing
