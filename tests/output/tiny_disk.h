// A tiny tmpfs mounted in a scratch folder and filled, for tests of a disk that is full (tests only).
#pragma once

#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace unfurl::testing {

// Mounts a 64 KiB tmpfs with 8 inodes at `dir` and uses up every inode, so that creating a file
// or a folder in it fails with ENOSPC; unmounts when it goes. `why` says why it could not mount
// (not root, no CAP_SYS_ADMIN): the caller skips then.
class TinyFullDisk {
 public:
  explicit TinyFullDisk(const std::filesystem::path& dir) : dir_(dir) {
    std::filesystem::create_directories(dir_);
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=64k,nr_inodes=8") != 0) {
      why = std::string("cannot mount a tmpfs here: ") + std::strerror(errno);
      return;
    }
    mounted_ = true;
    for (int i = 0; i < 16; ++i) {
      std::error_code ec;
      if (!std::filesystem::create_directory(dir_ / ("fill" + std::to_string(i)), ec)) break;
    }
  }
  ~TinyFullDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  TinyFullDisk(const TinyFullDisk&) = delete;
  TinyFullDisk& operator=(const TinyFullDisk&) = delete;

  bool mounted() const { return mounted_; }
  std::string why;

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
};

}  // namespace unfurl::testing
