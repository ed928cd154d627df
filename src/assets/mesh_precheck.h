// Checks on a mesh file made before assimp reads it: the sizes a binary STL, PLY or glb header
// declares against the file's own size, and the memory the import will need against what there is.
// A header that claims billions of triangles would otherwise have assimp allocate for them.
#pragma once

#include <cstdint>
#include <string>

#include "core/error.h"

namespace unfurl {

// Bytes of memory this process may still use: the smaller of the system's available memory
// (/proc/meminfo MemAvailable) and what the cgroup's memory.max leaves; UINT64_MAX if unknown.
std::uint64_t AvailableMemoryBytes();

// Checks the file at `path` (a regular file of `file_bytes` bytes, > 0) before it is imported; a zip
// (3MF) counts what its central directory says its entries inflate to.
// Throws InputError at `blame`, naming `path`:
//   "<path>: binary STL header declares N triangles (B bytes) but the file has F bytes: truncated or corrupt"
//   "<path>: PLY header declares N 'vertex', M 'face' elements (at least B bytes) but the file has F bytes after the header: truncated or corrupt"
//   "<path>: PLY header has no end_header line: truncated or corrupt" (in its first MiB)
//   "<path>: binary glTF header declares B bytes but the file has F bytes: truncated or corrupt"
//   "<path>: reading this mesh needs about X of memory, more than the Y available"
// where the memory needed is estimated from the declared counts (or the file size) and compared
// with `memory_bytes`.
void PrecheckMeshFile(const std::string& path, std::uint64_t file_bytes, std::uint64_t memory_bytes,
                      const SourceLoc& blame);

}  // namespace unfurl
