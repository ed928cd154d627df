// Atomic file output and the manifest.
#include "output/file_writer.h"

#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "output/folder_lock.h"
#include "output/sha256.h"

namespace unfurl {

namespace fs = std::filesystem;

namespace {

bool IsMachineFailure(int error) { return error == ENOSPC || error == EDQUOT || error == EIO || error == ENOMEM; }

[[noreturn]] void ThrowWriteError(const std::string& path, int error) {
  if (IsMachineFailure(error)) throw SystemError(path, std::strerror(error));
  throw InputError(SourceLoc{path, 0, 0}, std::string("cannot write file: ") + std::strerror(error));
}

// "a FIFO", "a folder", ... for messages
std::string KindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "a special file";
}

// whether a regular file is at `path` (false: nothing is); anything else there is refused
bool RegularOrNothing(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return false;  // ENOENT; other errors surface at open or rename
  if (S_ISREG(st.st_mode)) return true;
  throw InputError(SourceLoc{path, 0, 0}, KindOf(st.st_mode) + " is in the way: unfurl replaces only regular files");
}

// writes all of `bytes` to `fd`; 0 or the errno of the failure
int WriteAll(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) {
        // a descriptor someone else made non-blocking (a pipe on standard output): wait for room
        pollfd wait_for{fd, POLLOUT, 0};
        ::poll(&wait_for, 1, -1);
        continue;
      }
      return errno;
    }
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

// fsync, where the file system can: EINVAL and EROFS mean it cannot sync this file, not a failure
int Sync(int fd) {
  if (::fsync(fd) == 0 || errno == EINVAL || errno == EROFS) return 0;
  return errno;
}

// the rename in `path`'s folder made durable: its folder's entry fsync'ed
void SyncFolder(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // a folder we may write but not read: the file is in place, only not synced
  const int error = Sync(fd);
  ::close(fd);
  if (error != 0) throw SystemError(path, std::strerror(error));
}

// creates "<path>.tmp-<pid>" afresh: O_EXCL, so a leftover of that name (a killed run's, or a FIFO
// or link someone put there) is never written through; a leftover is unlinked once
int OpenTemporary(const std::string& temp) {
  for (int attempt = 0;; ++attempt) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0 || errno != EEXIST || attempt == 1) return fd;
    if (::unlink(temp.c_str()) != 0) return -1;
  }
}

// the descriptor of this process that `path` names through /proc/<pid>/fd/N (as /dev/stdout,
// /dev/fd/N and /proc/self/fd/N do), following up to 40 links; -1 when it names none
int OwnDescriptor(const std::string& path) {
  const std::string own = "/proc/" + std::to_string(::getpid()) + "/fd";
  std::string current = path;
  for (int hop = 0; hop < 40; ++hop) {
    const fs::path p(current);
    const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
    const std::string name = p.filename().string();
    char real[PATH_MAX];
    if (::realpath(dir.c_str(), real) != nullptr && own == real && !name.empty() && name.size() < 9 &&
        name.find_first_not_of("0123456789") == std::string::npos) {
      return std::stoi(name);
    }
    char target[PATH_MAX];
    const ssize_t n = ::readlink(current.c_str(), target, sizeof target - 1);
    if (n < 0) return -1;
    target[n] = '\0';
    current = target[0] == '/' ? std::string(target) : dir + "/" + target;
  }
  return -1;
}

void WriteToDescriptor(const std::string& path, int fd, const std::vector<std::uint8_t>& bytes) {
  // what stdio holds for that descriptor goes first
  if (fd == 1) std::fflush(stdout);
  if (fd == 2) std::fflush(stderr);
  if (const int error = WriteAll(fd, bytes); error != 0) ThrowWriteError(path, error);
}

// an existing character device or FIFO: opened and written, never replaced. A FIFO no one reads
// would block open(2) for ever, so it is opened non-blocking first: ENXIO means no reader.
void WriteThrough(const std::string& path, mode_t mode, const std::vector<std::uint8_t>& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENXIO && S_ISFIFO(mode)) {
      throw InputError(SourceLoc{path, 0, 0}, "a FIFO with no reader (start the process that reads it first)");
    }
    ThrowWriteError(path, errno);
  }
  struct stat st;
  const int flags = ::fcntl(fd, F_GETFL);
  if (::fstat(fd, &st) != 0 || !(S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) || flags < 0 ||
      ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    ::close(fd);
    throw InputError(SourceLoc{path, 0, 0}, "changed while unfurl opened it; not written");
  }
  const int error = WriteAll(fd, bytes);
  ::close(fd);
  if (error != 0) ThrowWriteError(path, error);
}

}  // namespace

void CreateDirectories(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec && IsMachineFailure(ec.value())) throw SystemError(dir, "cannot create output folder: " + ec.message());
  if (ec || !fs::is_directory(dir)) {
    const std::string why = ec ? ec.message() : "a file of that name is in the way";
    throw InputError(SourceLoc{dir, 0, 0}, "cannot create output folder: " + why);
  }
}

void WriteFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  RegularOrNothing(path);
  const std::string temp = path + ".tmp-" + std::to_string(::getpid());
  const int fd = OpenTemporary(temp);
  if (fd < 0) ThrowWriteError(path, errno);
  auto fail = [&](int error) {
    ::unlink(temp.c_str());
    ThrowWriteError(path, error);
  };
  // the bytes on the disk before the name: without the fsync a power cut after the rename can
  // leave the final name with no data (ext4, xfs); close reports delayed write errors (NFS, quotas)
  int error = WriteAll(fd, bytes);
  if (error == 0) error = Sync(fd);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail(error);
  // rename only over a regular file or nothing. Where nothing is there, RENAME_NOREPLACE closes
  // the race with a FIFO or link made meanwhile. Over a regular file a residual race remains
  // between the lstat and the rename (no system call renames "only over a regular file"): another
  // process with write access to the folder would have to swap a node in at that instant, and even
  // then rename only unlinks that name: it never writes through a device, FIFO or link, and the
  // device itself is untouched. unfurl's own runs into one folder are kept apart by its lock.
  for (int attempt = 0;; ++attempt) {
    bool replacing = false;
    try {
      replacing = RegularOrNothing(path);
    } catch (const InputError&) {
      ::unlink(temp.c_str());
      throw;
    }
    int renamed = replacing ? ::rename(temp.c_str(), path.c_str())
                            : ::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE);
    if (renamed != 0 && !replacing && (errno == EINVAL || errno == ENOSYS)) {
      renamed = ::rename(temp.c_str(), path.c_str());  // a file system without RENAME_NOREPLACE
    }
    if (renamed == 0) break;
    if (errno != EEXIST || attempt == 1) fail(errno);
  }
  // the new name on the disk too
  SyncFolder(path);
}

bool NamesStandardOutput(const std::string& path) { return path == "-" || OwnDescriptor(path) == 1; }

WrittenTo WriteOutputFile(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const int own = path == "-" ? 1 : OwnDescriptor(path);
  if (own >= 0) {
    WriteToDescriptor(path, own, bytes);
    return own == 1 ? WrittenTo::kStdout : WrittenTo::kThrough;
  }
  struct stat link, st;
  const bool is_link = ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode);
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ELOOP) {
      throw InputError(SourceLoc{path, 0, 0}, "a symbolic link that loops (too many levels of symbolic links)");
    }
    if (errno == ENOENT && is_link) {
      char target[PATH_MAX];
      const ssize_t n = ::readlink(path.c_str(), target, sizeof target - 1);
      target[n < 0 ? 0 : n] = '\0';
      throw InputError(SourceLoc{path, 0, 0}, std::string("a symbolic link to '") + target + "', which does not exist");
    }
    WriteFileAtomically(path, bytes);  // nothing there yet, or a folder that is missing: its message
    return WrittenTo::kFile;
  }
  if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
    WriteThrough(path, st.st_mode, bytes);
    return WrittenTo::kThrough;
  }
  if (!S_ISREG(st.st_mode)) {
    const std::string what = is_link ? "a symbolic link to " + KindOf(st.st_mode) : KindOf(st.st_mode);
    throw InputError(SourceLoc{path, 0, 0}, what + ": unfurl writes a regular file, a character device or a FIFO");
  }
  if (!is_link) {
    WriteFileAtomically(path, bytes);
    return WrittenTo::kFile;
  }
  // a link to a regular file: its final target is replaced, beside it, and the link stays
  char target[PATH_MAX];
  if (::realpath(path.c_str(), target) == nullptr) ThrowWriteError(path, errno);
  WriteFileAtomically(target, bytes);
  return WrittenTo::kFile;
}

std::vector<std::uint8_t> ReadFileBytes(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw InputError(SourceLoc{path, 0, 0}, std::string("cannot read: ") + std::strerror(errno));
  std::vector<std::uint8_t> bytes;
  std::uint8_t buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), file)) > 0;) bytes.insert(bytes.end(), buffer, buffer + n);
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw InputError(SourceLoc{path, 0, 0}, "cannot read: read error");
  return bytes;
}

namespace {

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// a regular file, not followed through a symlink
bool IsRegularFile(const fs::path& path) {
  std::error_code ec;
  return fs::symlink_status(path, ec).type() == fs::file_type::regular;
}

// the folders of an output folder that unfurl writes files into ("" is the folder itself)
const char* const kOutputFolders[] = {"", "frames", "figures", "plots", "data", "video"};

// `<base>.tmp-<digits>` (WriteFileAtomically's temporary name): base, or "" when not
std::string TemporaryBase(const std::string& name) {
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0 || at + 5 == name.size()) return "";
  if (name.find_first_not_of("0123456789", at + 5) != std::string::npos) return "";
  return name.substr(0, at);
}

// ffmpeg's output and log while render makes a video: video/.video-<pid>.mp4|.gif|.log (video.cpp)
bool IsVideoTemporary(const std::string& folder, const std::string& name) {
  if (folder != "video" || name.rfind(".video-", 0) != 0) return false;
  const std::size_t dot = name.find('.', 7);
  if (dot == std::string::npos || dot == 7 || name.find_first_not_of("0123456789", 7) != dot) return false;
  const std::string extension = name.substr(dot);
  return extension == ".mp4" || extension == ".gif" || extension == ".log";
}

}  // namespace

bool IsFrameOf(const std::string& name, const std::string& view) {
  // <view>_NNNNN.png: FrameName's %05d, and frame indices stay below 100000
  const std::size_t n = view.size();
  if (view.empty() || name.size() != n + 10 || name.compare(0, n, view) != 0 || name[n] != '_') return false;
  if (name.compare(n + 6, 4, ".png") != 0) return false;
  for (std::size_t i = n + 1; i < n + 6; ++i) {
    if (name[i] < '0' || name[i] > '9') return false;
  }
  return true;
}

bool IsUnfurlOutputName(const std::string& relative_path) {
  if (relative_path == "manifest.json" || relative_path == "contact_sheet.png") return true;
  // the contact sheet's further pages, contact_sheet_2.png ... (ContactSheetName)
  if (relative_path.rfind("contact_sheet_", 0) == 0 && EndsWith(relative_path, ".png")) {
    const std::string page = relative_path.substr(14, relative_path.size() - 18);
    return !page.empty() && page.find_first_not_of("0123456789") == std::string::npos;
  }
  const std::size_t slash = relative_path.find('/');
  if (slash == std::string::npos || relative_path.find('/', slash + 1) != std::string::npos) return false;
  const std::string folder = relative_path.substr(0, slash), name = relative_path.substr(slash + 1);
  auto stem_and = [&](std::initializer_list<const char*> extensions) {
    for (const char* extension : extensions) {
      if (EndsWith(name, extension) && name.size() > std::strlen(extension)) return true;
    }
    return false;
  };
  if (folder == "frames") {
    const std::size_t underscore = name.rfind('_');
    return underscore != std::string::npos && underscore > 0 && IsFrameOf(name, name.substr(0, underscore));
  }
  if (folder == "figures") return stem_and({".png"});
  if (folder == "plots") return stem_and({".png", ".svg"});
  if (folder == "data") return stem_and({".csv"});
  if (folder == "video") return stem_and({".mp4", ".gif"});
  return false;
}

OutputFolder::OutputFolder(std::string root) : root_(std::move(root)) {
  CreateDirectories(root_);
  lock_fd_ = LockFolder(root_);
  // the earlier manifest, read under the lock; one we cannot read is replaced, not trusted
  const fs::path manifest = fs::path(root_) / "manifest.json";
  if (IsRegularFile(manifest)) {
    try {
      earlier_ = ReadManifest(manifest.string());
      earlier_ok_ = true;
    } catch (const InputError&) {
      earlier_ = Manifest{};
    }
  }
  for (const Entry& e : earlier_.files) {
    if (e.path.find("..") != std::string::npos) continue;  // never outside the folder
    earlier_paths_.insert(e.path);
    carried_[e.path] = e;
    on_disk_.insert(e.path);
  }
  for (const std::string& path : JsonStrings(earlier_.Field("superseded"))) {
    if (path.find("..") != std::string::npos) continue;
    earlier_paths_.insert(path);
    superseded_.insert(path);
  }
  fields_ = earlier_.fields;
  // the temporaries of a run killed before its rename: only names unfurl writes
  for (const char* folder : kOutputFolders) {
    const fs::path dir = fs::path(root_) / folder;
    std::error_code ec;
    if (fs::symlink_status(dir, ec).type() != fs::file_type::directory) continue;
    std::vector<fs::path> temporaries;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (!IsRegularFile(entry.path())) continue;
      if (IsVideoTemporary(folder, name)) {
        temporaries.push_back(entry.path());
        continue;
      }
      const std::string base = TemporaryBase(name);
      if (base.empty()) continue;
      const std::string relative = *folder == '\0' ? base : std::string(folder) + "/" + base;
      if (IsUnfurlOutputName(relative) || earlier_paths_.count(relative) > 0) temporaries.push_back(entry.path());
    }
    for (const fs::path& path : temporaries) fs::remove(path, ec);
  }
}

OutputFolder::~OutputFolder() { UnlockFolder(lock_fd_); }

void OutputFolder::Begin(const Fields& fields, const std::function<bool(const std::string&)>& may_write) {
  std::lock_guard<std::mutex> lock(mutex_);
  fields_ = fields;
  for (auto it = carried_.begin(); it != carried_.end();) {
    if (may_write(it->first)) {
      superseded_.insert(it->first);
      it = carried_.erase(it);
    } else {
      ++it;
    }
  }
  WriteManifestLocked("writing");
}

// takes `path` out of the manifest on disk (rewriting it) before its file is replaced or removed
void OutputFolder::Unlist(const std::string& path) {
  const bool listed = on_disk_.count(path) > 0;
  const bool unfurls = entries_.erase(path) + carried_.erase(path) > 0 || earlier_paths_.count(path) > 0;
  if (unfurls) superseded_.insert(path);
  if (listed) WriteManifestLocked("writing");
}

void OutputFolder::Write(const std::string& relative_path, const std::vector<std::uint8_t>& bytes,
                         const std::string& meta) {
  std::lock_guard<std::mutex> lock(mutex_);
  Unlist(relative_path);
  const fs::path full = fs::path(root_) / relative_path;
  if (full.has_parent_path()) CreateDirectories(full.parent_path().string());
  WriteFileAtomically(full.string(), bytes);
  superseded_.erase(relative_path);
  entries_[relative_path] = Entry{relative_path, bytes.size(), Sha256Hex(bytes), meta};
}

void OutputFolder::Record(const Entry& entry) {
  std::lock_guard<std::mutex> lock(mutex_);
  carried_.erase(entry.path);
  superseded_.erase(entry.path);
  entries_[entry.path] = entry;
}

std::vector<OutputFolder::Entry> OutputFolder::entries() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Entry> list;
  for (const auto& [path, e] : entries_) list.push_back(e);
  return list;
}

void OutputFolder::RemoveStale(const std::string& folder, const std::string& view) {
  std::lock_guard<std::mutex> lock(mutex_);
  const fs::path dir = fs::path(root_) / folder;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<std::string> stale;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string relative = (fs::path(folder) / name).string();
    // unfurl's name for a frame of this view, and a manifest here said unfurl wrote it
    if (!IsFrameOf(name, view) || earlier_paths_.count(relative) == 0 || !IsRegularFile(entry.path())) continue;
    if (entries_.count(relative) == 0) stale.push_back(relative);
  }
  for (const std::string& relative : stale) {
    Unlist(relative);
    fs::remove(fs::path(root_) / relative, ec);
    superseded_.erase(relative);
  }
}

void OutputFolder::WriteManifest(const Fields& fields, const std::string& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  fields_ = fields;
  WriteManifestLocked(status);
}

void OutputFolder::WriteManifestLocked(const std::string& status) {
  // this command's files, and the earlier ones it left alone as they were recorded (a file
  // deleted since is dropped: a manifest lists what is on disk)
  std::vector<Entry> sorted;
  for (const auto& [path, e] : entries_) sorted.push_back(e);
  for (const auto& [path, e] : carried_) {
    if (IsRegularFile(fs::path(root_) / path)) sorted.push_back(e);
  }
  std::sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) { return a.path < b.path; });
  std::string superseded;
  for (const std::string& path : superseded_) {
    if (!IsRegularFile(fs::path(root_) / path)) continue;
    superseded += (superseded.empty() ? "" : ", ") + JsonString(path);
  }
  std::string json = "{\n";
  for (const auto& [key, value] : fields_) {
    if (key != "status" && key != "superseded") json += "  " + JsonString(key) + ": " + value + ",\n";
  }
  json += "  \"status\": " + JsonString(status) + ",\n";
  if (!superseded.empty()) json += "  \"superseded\": [" + superseded + "],\n";
  json += "  \"files\": [\n";
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    json += "    {\"path\": " + JsonString(sorted[i].path) +
            ", \"bytes\": " + std::to_string(sorted[i].bytes) + ", \"sha256\": \"" +
            sorted[i].sha256 + "\"" + (sorted[i].meta.empty() ? "" : ", " + sorted[i].meta) + "}" +
            (i + 1 < sorted.size() ? ",\n" : "\n");
  }
  json += "  ]\n}\n";
  // what the old manifest listed is true until the rename; after it, what this one lists
  WriteFileAtomically((fs::path(root_) / "manifest.json").string(),
                      std::vector<std::uint8_t>(json.begin(), json.end()));
  on_disk_.clear();
  for (const Entry& e : sorted) on_disk_.insert(e.path);
}

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}


std::string JsonFields(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string out;
  for (const auto& [key, value] : fields) out += (out.empty() ? "" : ", ") + JsonString(key) + ": " + value;
  return out;
}

namespace {

// the end of the JSON string starting at `open` (its opening quote), or npos
std::size_t StringEnd(const std::string& text, std::size_t open) {
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    if (text[i] == '\\') {
      ++i;
    } else if (text[i] == '"') {
      return i;
    }
  }
  return std::string::npos;
}

std::string Unescape(const std::string& quoted) {
  std::string out;
  for (std::size_t i = 1; i + 1 < quoted.size(); ++i) {
    if (quoted[i] == '\\' && i + 2 < quoted.size()) {
      const char c = quoted[++i];
      out += c == 'n' ? '\n' : c == 't' ? '\t' : c;
    } else {
      out += quoted[i];
    }
  }
  return out;
}

}  // namespace

std::string JsonStringField(const std::string& json, const std::string& key) {
  const std::string needle = JsonString(key) + ": \"";
  const std::size_t at = json.find(needle);
  if (at == std::string::npos) return "";
  const std::size_t open = at + needle.size() - 1;
  const std::size_t end = StringEnd(json, open);
  return end == std::string::npos ? "" : Unescape(json.substr(open, end - open + 1));
}

std::vector<std::string> JsonStrings(const std::string& raw) {
  std::vector<std::string> strings;
  for (std::size_t at = raw.find('"'); at != std::string::npos; ) {
    const std::size_t end = StringEnd(raw, at);
    if (end == std::string::npos) break;
    strings.push_back(Unescape(raw.substr(at, end - at + 1)));
    at = raw.find('"', end + 1);
  }
  return strings;
}

std::string Manifest::Field(const std::string& key) const {
  for (const auto& [k, v] : fields) {
    if (k == key) return v;
  }
  return "";
}

Manifest ReadManifest(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw InputError(SourceLoc{path, 0, 0}, std::string("cannot read manifest: ") + std::strerror(errno));
  std::string text;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) text.append(buffer, n);
  std::fclose(file);
  Manifest manifest;
  bool in_files = false, closed = false;
  int line_number = 0;
  std::size_t start = 0;
  auto fail = [&](const std::string& why) {
    throw InputError(SourceLoc{path, line_number, 0}, "not an unfurl manifest: " + why);
  };
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    const std::string body = line.substr(first);
    if (line_number == 1) {
      if (body != "{") fail("it does not start with '{'");
      continue;
    }
    if (!in_files) {
      if (body == "\"files\": [") {
        in_files = true;
        continue;
      }
      if (body == "}") break;
      if (body.empty() || body[0] != '"') fail("expected a field");
      const std::size_t key_end = StringEnd(body, 0);
      if (key_end == std::string::npos || body.compare(key_end + 1, 2, ": ") != 0) fail("expected \"key\": value");
      std::string value = body.substr(key_end + 3);
      if (!value.empty() && value.back() == ',') value.pop_back();
      manifest.fields.emplace_back(Unescape(body.substr(0, key_end + 1)), value);
      continue;
    }
    if (body == "]") {
      closed = true;
      in_files = false;
      continue;
    }
    std::string entry = body;
    if (!entry.empty() && entry.back() == ',') entry.pop_back();
    if (entry.size() < 2 || entry.front() != '{' || entry.back() != '}') fail("expected one file entry a line");
    entry = entry.substr(1, entry.size() - 2);
    OutputFolder::Entry e;
    e.path = JsonStringField(entry, "path");
    e.sha256 = JsonStringField(entry, "sha256");
    const std::size_t bytes_at = entry.find("\"bytes\": ");
    const std::size_t sha_at = entry.find("\"sha256\": \"");
    if (e.path.empty() || e.sha256.size() != 64 || bytes_at == std::string::npos || sha_at == std::string::npos) {
      fail("a file entry needs path, bytes and sha256");
    }
    e.bytes = static_cast<std::size_t>(std::strtoull(entry.c_str() + bytes_at + 9, nullptr, 10));
    const std::size_t after_sha = sha_at + 11 + 64 + 1;  // past the hash's closing quote
    if (after_sha < entry.size()) {
      if (entry.compare(after_sha, 2, ", ") != 0) fail("a file entry's fields are not comma-separated");
      e.meta = entry.substr(after_sha + 2);
    }
    manifest.files.push_back(e);
  }
  if (!closed) fail("no \"files\" list");
  return manifest;
}

}  // namespace unfurl
