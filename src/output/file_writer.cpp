// Atomic file output and the manifest.
#include "output/file_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.h"
#include "output/sha256.h"

namespace unfurl {

namespace fs = std::filesystem;

namespace {

bool IsMachineFailure(int error) { return error == ENOSPC || error == EDQUOT || error == EIO || error == ENOMEM; }

[[noreturn]] void ThrowWriteError(const std::string& path, int error) {
  if (IsMachineFailure(error)) throw SystemError(path, std::strerror(error));
  throw InputError(SourceLoc{path, 0, 0}, std::string("cannot write file: ") + std::strerror(error));
}

}  // namespace

void CreateDirectories(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    const std::string why = ec ? ec.message() : "a file of that name is in the way";
    throw InputError(SourceLoc{dir, 0, 0}, "cannot create output folder: " + why);
  }
}

void WriteFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const std::string temp = path + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) ThrowWriteError(path, errno);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      ::unlink(temp.c_str());
      ThrowWriteError(path, error);
    }
    done += static_cast<std::size_t>(n);
  }
  // close reports delayed write errors (NFS, quotas); a failed close leaves no file behind either
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    ThrowWriteError(path, error);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    ThrowWriteError(path, error);
  }
}

OutputFolder::OutputFolder(std::string root) : root_(std::move(root)) { CreateDirectories(root_); }

void OutputFolder::Write(const std::string& relative_path, const std::vector<std::uint8_t>& bytes) {
  const fs::path full = fs::path(root_) / relative_path;
  if (full.has_parent_path()) CreateDirectories(full.parent_path().string());
  WriteFileAtomically(full.string(), bytes);
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) { return e.path == relative_path; }),
                 entries_.end());
  entries_.push_back(Entry{relative_path, bytes.size(), Sha256Hex(bytes)});
}

void OutputFolder::RemoveStale(const std::string& folder, const std::string& prefix) {
  const fs::path dir = fs::path(root_) / folder;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> stale;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string relative = (fs::path(folder) / name).string();
    const bool recorded = std::any_of(entries_.begin(), entries_.end(),
                                      [&](const Entry& e) { return e.path == relative; });
    if (!recorded) stale.push_back(entry.path());
  }
  for (const fs::path& path : stale) fs::remove(path, ec);
}

namespace {

// the paths an earlier manifest.json in `root` lists (our own format: one {"path": ...} a line)
std::vector<std::string> EarlierManifestPaths(const fs::path& root) {
  std::vector<std::string> paths;
  std::FILE* file = std::fopen((root / "manifest.json").string().c_str(), "rb");
  if (file == nullptr) return paths;
  char line[4096];
  const std::string key = "{\"path\": \"";
  while (std::fgets(line, sizeof(line), file) != nullptr) {
    const std::string text = line;
    const std::size_t at = text.find(key);
    if (at == std::string::npos) continue;
    const std::size_t end = text.find('"', at + key.size());
    if (end != std::string::npos) paths.push_back(text.substr(at + key.size(), end - at - key.size()));
  }
  std::fclose(file);
  return paths;
}

std::vector<std::uint8_t> ReadAll(const fs::path& path) {
  std::vector<std::uint8_t> bytes;
  std::FILE* file = std::fopen(path.string().c_str(), "rb");
  if (file == nullptr) return bytes;
  std::uint8_t buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), file)) > 0;) {
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  std::fclose(file);
  return bytes;
}

}  // namespace

void OutputFolder::WriteManifest(const std::vector<std::pair<std::string, std::string>>& fields) {
  // files an earlier command wrote here and this one did not stay listed, hashed afresh from what
  // is on disk now (so `plot` after `render` keeps the frames in the manifest, truthfully)
  std::vector<Entry> sorted = entries_;
  for (const std::string& path : EarlierManifestPaths(root_)) {
    const bool rewritten = std::any_of(entries_.begin(), entries_.end(),
                                       [&](const Entry& e) { return e.path == path; });
    const fs::path full = fs::path(root_) / path;
    std::error_code ec;
    if (rewritten || path.find("..") != std::string::npos || !fs::is_regular_file(full, ec)) continue;
    const std::vector<std::uint8_t> bytes = ReadAll(full);
    sorted.push_back(Entry{path, bytes.size(), Sha256Hex(bytes)});
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const Entry& a, const Entry& b) { return a.path < b.path; });
  std::string json = "{\n";
  for (const auto& [key, value] : fields) json += "  " + JsonString(key) + ": " + value + ",\n";
  json += "  \"files\": [\n";
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    json += "    {\"path\": " + JsonString(sorted[i].path) +
            ", \"bytes\": " + std::to_string(sorted[i].bytes) + ", \"sha256\": \"" +
            sorted[i].sha256 + "\"}" + (i + 1 < sorted.size() ? ",\n" : "\n");
  }
  json += "  ]\n}\n";
  WriteFileAtomically((fs::path(root_) / "manifest.json").string(),
                      std::vector<std::uint8_t>(json.begin(), json.end()));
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

}  // namespace unfurl
