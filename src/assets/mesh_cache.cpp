// The run's parsed mesh files, and the key that tells two parts' meshes apart.
#include "assets/mesh_cache.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace unfurl {

std::string MeshRequest::Key() const {
  // the strings with their lengths, so no path and node run into another pair; %a: the exact
  // doubles, so that 25.4 and 25.400000001 are different meshes
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, "%a %a", selection.mm_per_unit, selection.crease_deg);
  return std::to_string(path.size()) + ":" + path + std::to_string(selection.node.size()) + ":" +
         selection.node + numbers;
}

TriangleMesh MeshCache::Build(const MeshRequest& request) {
  std::error_code ec;
  std::string canonical = std::filesystem::weakly_canonical(request.path, ec).string();
  if (ec) canonical = request.path;
  std::unique_ptr<MeshFile>& file = files_[canonical];
  if (!file) {
    try {
      file = MeshFile::Read(request.path, request.file_loc, memory_bytes_);
    } catch (...) {
      files_.erase(canonical);
      throw;
    }
  }
  return file->Extract(request.selection, request.file_loc);
}

}  // namespace unfurl
