// Writing output files so that a file appears only when complete (a temporary name, then rename),
// and a manifest of every file written with its size and SHA-256.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace unfurl {

// Creates `dir` and its parents. Throws InputError "<dir>: error: cannot create output folder: <why>"
// (an output folder that cannot be created is bad input, DESIGN.md), or SystemError
// "<dir>: error: cannot create output folder: <strerror>" when the machine fails (ENOSPC, EDQUOT,
// EIO, ENOMEM), as a file write that fills the disk does.
void CreateDirectories(const std::string& dir);

// Writes bytes to `path` through "<path>.tmp-<pid>" and rename(2), so readers never see a partial
// file and a failure leaves nothing behind: the temporary is fsync'ed before the rename and its
// folder after it, so this holds across a power cut too. Renames only over a regular file or
// nothing: a FIFO, device, socket, folder or symbolic link already at `path` is never replaced
// (InputError "<path>: error: a FIFO is in the way; unfurl replaces only regular files"). This is
// the mode for files inside an output folder (frames, figures, manifest). A folder that is missing
// or not writable is an InputError; a disk that fills or fails (ENOSPC, EDQUOT, EIO, also from
// fsync) a SystemError "<path>: error: <strerror>".
void WriteFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Where WriteOutputFile put the bytes.
enum class WrittenTo {
  kFile,      // a regular file, atomically (WriteFileAtomically), perhaps a symbolic link's target
  kThrough,   // an existing character device or FIFO, opened and written, not replaced
  kStdout,    // standard output ("-", /dev/stdout, /dev/fd/1): print nothing else there
};

// A single output file a user named on the command line (solve --csv, still -o, diff
// --diff-image). The rule for what `path` names:
//   "-", /dev/stdout, /dev/fd/N, /proc/self/fd/N: that descriptor of this process (written as
//       it is, at its offset, like a shell redirection);
//   a character device or FIFO (or a link to one): written through, never replaced; a FIFO no
//       process reads is InputError "<path>: error: a FIFO with no reader" (it never waits);
//   a symbolic link to a regular file: followed, and its final target replaced atomically, so the
//       link stays a link;
//   a dangling or looping link, a link to a folder, a folder, a block device, a socket: InputError
//       naming the path and what it is;
//   otherwise (a regular file or nothing): WriteFileAtomically.
// Throws as WriteFileAtomically; a write error on a device is an InputError, ENOSPC/EIO a
// SystemError.
WrittenTo WriteOutputFile(const std::string& path, const std::vector<std::uint8_t>& bytes);

// The whole file. Throws InputError "<path>: error: cannot read: <why>".
std::vector<std::uint8_t> ReadFileBytes(const std::string& path);

// Collects what a command wrote under one output folder, then writes manifest.json there.
class OutputFolder {
 public:
  explicit OutputFolder(std::string root);  // creates root

  const std::string& root() const { return root_; }
  // writes root/relative_path (creating folders) and records its size and hash, and `meta`: more
  // already-JSON fields for its manifest entry, such as `"kind": "frame", "view": "iso"` (JsonFields)
  void Write(const std::string& relative_path, const std::vector<std::uint8_t>& bytes, const std::string& meta = "");
  // removes files in root/folder whose names start with `prefix` and are not recorded in this run
  void RemoveStale(const std::string& folder, const std::string& prefix);
  // manifest.json: {"files": [{"path", "bytes", "sha256", meta...}...]} sorted by path, one entry a
  // line, plus `fields` (already-JSON key/value pairs, such as the renderer string). Written
  // atomically, last. Files an earlier manifest here listed, and this run did not write, stay
  // listed with their meta if they still exist, with their size and hash read from disk.
  void WriteManifest(const std::vector<std::pair<std::string, std::string>>& fields);

  struct Entry {
    std::string path;
    std::size_t bytes = 0;
    std::string sha256;
    std::string meta;  // more fields of the entry, already JSON, no braces; may be empty
  };
  // records a file already under root, as an earlier run wrote it and its manifest listed it (the
  // caller has checked its size and hash), so that this run's manifest keeps it and RemoveStale
  // spares it
  void Record(const Entry& entry);
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::string root_;
  std::vector<Entry> entries_;
};

// JSON string literal with escapes, quotes included.
std::string JsonString(const std::string& text);

// `"key": value, ...` from already-JSON values, for OutputFolder::Write's meta.
std::string JsonFields(const std::vector<std::pair<std::string, std::string>>& fields);

// A manifest.json as WriteManifest writes it: its top-level fields (raw JSON values) and its
// entries. Reads only that format (one entry a line). Throws InputError "<path>: error: ..." when
// the file cannot be read or is not such a manifest.
struct Manifest {
  std::vector<std::pair<std::string, std::string>> fields;
  std::vector<OutputFolder::Entry> files;
  // the raw JSON value of a top-level field, "" when absent
  std::string Field(const std::string& key) const;
};
Manifest ReadManifest(const std::string& path);

// A string value of an entry's meta or a manifest field: `"view": "iso"` gives iso. "" when absent.
std::string JsonStringField(const std::string& json, const std::string& key);

}  // namespace unfurl
