// Writing output files so that a file appears only when complete (a temporary name, then rename),
// and the output folder: its lock and a manifest of every file written with its size and SHA-256.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>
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
// Whether WriteOutputFile(path, ...) would write to standard output: "-", or a name of this
// process's descriptor 1 (/dev/stdout, /dev/fd/1, /proc/self/fd/1).
bool NamesStandardOutput(const std::string& path);

// The whole file. Throws InputError "<path>: error: cannot read: <why>".
std::vector<std::uint8_t> ReadFileBytes(const std::string& path);

// A manifest.json as OutputFolder writes it: its top-level fields (raw JSON values) and its
// entries. Reads only that format (one entry a line). Throws InputError "<path>: error: ..." when
// the file cannot be read or is not such a manifest.
struct ManifestEntry {
  std::string path;
  std::size_t bytes = 0;
  std::string sha256;
  std::string meta;  // more fields of the entry, already JSON, no braces; may be empty
};
struct Manifest {
  std::vector<std::pair<std::string, std::string>> fields;
  std::vector<ManifestEntry> files;
  // the raw JSON value of a top-level field, "" when absent
  std::string Field(const std::string& key) const;
};
Manifest ReadManifest(const std::string& path);

// Collects what a command writes under one output folder and keeps the folder's manifest.json
// true at every moment: each entry it lists is on disk with its recorded size and SHA-256. The
// folder is the user's disk: only files a manifest of it says unfurl wrote are ever deleted.
//
// manifest.json: {fields..., "status": ..., "superseded": [...], "files": [{"path", "bytes",
// "sha256", meta...}...]}, one entry a line, sorted by path. "status" is "writing" while a command
// writes (or after it was killed), "stopped" (Ctrl-C), "failed" (an error) or "complete".
// "superseded" lists files an earlier unfurl wrote here that the manifest no longer vouches for (a
// later run may have begun to replace them): never trusted, but known to be unfurl's, so that a
// later whole render may delete them as stale.
class OutputFolder {
 public:
  using Fields = std::vector<std::pair<std::string, std::string>>;
  using Entry = ManifestEntry;

  // Creates root, takes its lock (FolderLock: held until destruction), reads the manifest an
  // earlier command left there, and removes the temporary files (`<name>.tmp-<digits>`) that a run
  // killed before its rename left, for the names unfurl writes (IsUnfurlOutputName) or that manifest
  // lists, and ffmpeg's (video/.video-<digits>.mp4|.gif|.log). Throws InputError when the folder cannot be created or locked, naming the process
  // that holds the lock.
  explicit OutputFolder(std::string root);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& root() const { return root_; }
  // the manifest found at construction; nullptr when there was none or it could not be read
  const Manifest* earlier() const { return earlier_ok_ ? &earlier_ : nullptr; }

  // Before the command's first write: manifest.json rewritten with `fields`, "status": "writing"
  // and without the entries of the files `may_write` says this command may write over (they move to
  // "superseded"), so that a kill at any moment leaves a manifest that matches the disk.
  void Begin(const Fields& fields, const std::function<bool(const std::string&)>& may_write);
  // writes root/relative_path (creating folders) and records its size and hash, and `meta`: more
  // already-JSON fields for its manifest entry, such as `"kind": "frame", "view": "iso"` (JsonFields).
  // A path the manifest on disk lists is first taken out of it (the manifest rewritten). Safe to call
  // from another thread than the other methods.
  void Write(const std::string& relative_path, const std::vector<std::uint8_t>& bytes, const std::string& meta = "");
  // Removes the frames of `view` in root/folder that this run did not write or Record: only files
  // named exactly `<view>_NNNNN.png` that the earlier manifest listed (or named superseded). Any
  // other file, a user's, another view's or one no manifest named, is left alone.
  void RemoveStale(const std::string& folder, const std::string& view);
  // manifest.json with `fields` (any "status" or "superseded" among them replaced) and `status`:
  // the files this command wrote or Recorded, and the earlier entries it did not take out, as
  // recorded (never re-hashed: a file damaged since stays listed with its recorded hash, so that
  // checking the manifest finds the damage and --resume redraws it), less files no longer on disk.
  // Written atomically. Throws what WriteFileAtomically throws.
  void WriteManifest(const Fields& fields, const std::string& status = "complete");

  // keeps a file an earlier run wrote and its manifest listed (the caller has checked its size and
  // hash): this run's manifest lists it and RemoveStale spares it
  void Record(const Entry& entry);
  // this command's files, written or Recorded, sorted by path
  std::vector<Entry> entries() const;

 private:
  void WriteManifestLocked(const std::string& status);
  void Unlist(const std::string& path);

  std::string root_;
  int lock_fd_ = -1;
  Manifest earlier_;
  bool earlier_ok_ = false;
  std::set<std::string> earlier_paths_;  // the earlier manifest's files and superseded names
  std::map<std::string, Entry> entries_;  // written or Recorded by this command, by path
  std::map<std::string, Entry> carried_;  // earlier entries still vouched for, not rewritten
  std::set<std::string> superseded_;
  std::set<std::string> on_disk_;  // the paths manifest.json lists now
  Fields fields_;
  mutable std::mutex mutex_;
};

// Whether `relative_path` (under an output folder) is a name unfurl writes: manifest.json,
// contact_sheet.png, frames/<name>_NNNNN.png, figures/<name>.png, plots/<name>.png|.svg,
// data/<name>.csv, video/<name>.mp4|.gif.
bool IsUnfurlOutputName(const std::string& relative_path);

// Whether `name` is `<view>_NNNNN.png`, a frame of that view as render names it.
bool IsFrameOf(const std::string& name, const std::string& view);

// JSON string literal with escapes, quotes included.
std::string JsonString(const std::string& text);

// `"key": value, ...` from already-JSON values, for OutputFolder::Write's meta.
std::string JsonFields(const std::vector<std::pair<std::string, std::string>>& fields);


// A string value of an entry's meta or a manifest field: `"view": "iso"` gives iso. "" when absent.
std::string JsonStringField(const std::string& json, const std::string& key);

// The JSON strings of a raw JSON value, unescaped, in order: an array's items, or an object's keys
// and values in turn (`{"a": "1"}` gives a, 1).
std::vector<std::string> JsonStrings(const std::string& raw);

}  // namespace unfurl
