// Writing output files so that a file appears only when complete (a temporary name, then rename),
// and a manifest of every file written with its size and SHA-256.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace unfurl {

// Creates `dir` and its parents. Throws InputError "<dir>: error: cannot create output folder: <why>"
// (an output folder that cannot be created is bad input, DESIGN.md).
void CreateDirectories(const std::string& dir);

// Writes bytes to `path` through "<path>.tmp-<pid>" and rename(2), so readers never see a partial
// file and a failure leaves nothing behind. A folder that is missing or not writable is an
// InputError; a disk that fills (ENOSPC, EDQUOT, EIO) a SystemError "<path>: error: <strerror>".
void WriteFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Collects what a command wrote under one output folder, then writes manifest.json there.
class OutputFolder {
 public:
  explicit OutputFolder(std::string root);  // creates root

  const std::string& root() const { return root_; }
  // writes root/relative_path (creating folders) and records its size and hash
  void Write(const std::string& relative_path, const std::vector<std::uint8_t>& bytes);
  // removes files in root/folder whose names start with `prefix` and are not recorded in this run
  void RemoveStale(const std::string& folder, const std::string& prefix);
  // manifest.json: {"files": [{"path", "bytes", "sha256"}...]} sorted by path, plus `fields`
  // (already-JSON key/value pairs, such as the renderer string). Written atomically, last. Files an
  // earlier manifest here listed, and this run did not write, stay listed if they still exist,
  // with their size and hash read from disk.
  void WriteManifest(const std::vector<std::pair<std::string, std::string>>& fields);

  struct Entry {
    std::string path;
    std::size_t bytes;
    std::string sha256;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::string root_;
  std::vector<Entry> entries_;
};

// JSON string literal with escapes, quotes included.
std::string JsonString(const std::string& text);

}  // namespace unfurl
