// A render's output folder (render_resume.h): the inputs its manifest records and --resume checks.
#include "app/render_resume.h"

#include <filesystem>
#include <map>

#include "core/error.h"
#include "output/sha256.h"

namespace unfurl {

namespace fs = std::filesystem;

const char* const kResumeKeys[] = {"unfurl", "scene_sha256", "mesh_sha256", "renderer", "size",  "msaa", "fxaa",
                                   "png_level", "deviation", "frames",    "fps",      "video", "views",
                                   nullptr};

std::string MeshFilesField(const SceneDesc& scene) {
  std::map<std::string, std::string> files;
  for (const PartDesc& part : scene.parts) {
    if (!part.resolved_path.empty()) files.emplace(part.resolved_path, "");
  }
  if (!scene.reflector.gore_resolved_path.empty()) files.emplace(scene.reflector.gore_resolved_path, "");
  std::string json;
  for (auto& [path, hash] : files) {
    hash = Sha256Hex(ReadFileBytes(path));
    json += (json.empty() ? "" : ", ") + JsonString(path) + ": " + JsonString(hash);
  }
  return "{" + json + "}";
}

namespace {

// a raw JSON value as a message shows it: a string without its quotes
std::string Shown(const std::string& raw) {
  if (raw.empty()) return "not recorded";
  if (raw.size() >= 2 && raw.front() == '"' && raw.back() == '"') {
    const std::vector<std::string> text = JsonStrings(raw);
    return text.empty() ? raw : text.front();
  }
  return raw;
}

std::map<std::string, std::string> StringPairs(const std::string& raw) {
  const std::vector<std::string> strings = JsonStrings(raw);
  std::map<std::string, std::string> pairs;
  for (std::size_t i = 0; i + 1 < strings.size(); i += 2) pairs[strings[i]] = strings[i + 1];
  return pairs;
}

}  // namespace

void CheckResumeMatches(const Manifest& earlier, const OutputFolder::Fields& now, const std::string& out_dir) {
  auto value_now = [&](const std::string& key) {
    for (const auto& [k, v] : now) {
      if (k == key) return v;
    }
    return std::string();
  };
  const std::string redraw = "; start without --resume to redraw";
  for (const char* const* key = kResumeKeys; *key != nullptr; ++key) {
    const std::string was = earlier.Field(*key), is = value_now(*key);
    if (was == is) continue;
    if (std::string(*key) == "mesh_sha256" && !was.empty()) {
      // name the file that changed
      const std::map<std::string, std::string> before = StringPairs(was), after = StringPairs(is);
      for (const auto& [file, hash] : after) {
        const auto old = before.find(file);
        const std::string old_hash = old == before.end() ? "not recorded" : old->second.substr(0, 12) + "...";
        if (old == before.end() || old->second != hash) {
          throw InputError("--resume: " + out_dir + ": the mesh file " + file + " has changed (sha256 was " + old_hash +
                           ", now " + hash.substr(0, 12) + "...)" + redraw);
        }
      }
      for (const auto& [file, hash] : before) {
        if (after.count(file) == 0) throw InputError("--resume: " + out_dir + ": the mesh file " + file + " is no longer used" + redraw);
      }
    }
    throw InputError("--resume: " + out_dir + ": " + *key + " was " + Shown(was) + ", now " + Shown(is) + redraw);
  }
}

std::vector<OutputFolder::Entry> VerifiedEarlierFiles(const Manifest& manifest, const std::string& root) {
  std::vector<OutputFolder::Entry> good;
  for (const OutputFolder::Entry& e : manifest.files) {
    const fs::path full = fs::path(root) / e.path;
    std::error_code ec;
    if (e.path.find("..") != std::string::npos || fs::symlink_status(full, ec).type() != fs::file_type::regular ||
        fs::file_size(full, ec) != e.bytes) {
      continue;
    }
    if (Sha256Hex(ReadFileBytes(full.string())) == e.sha256) good.push_back(e);
  }
  return good;
}

ManifestOnFailure::~ManifestOnFailure() {
  if (out_ == nullptr || std::uncaught_exceptions() <= exceptions_) return;
  // the error that is unwinding is the one to report: a manifest that cannot be written now (the
  // disk that filled) leaves the one on disk, which Begin made true
  try {
    out_->WriteManifest(*fields_, status_);
  } catch (const std::exception&) {
  }
}

}  // namespace unfurl
