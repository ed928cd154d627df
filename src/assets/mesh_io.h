// Reading and writing part meshes through assimp: the one place assimp is included.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh.h"

namespace unfurl {

// Reads every mesh of every node of a file assimp can read, flattened into one mesh in the file's
// root frame (node transforms applied), triangulated, normals generated where missing.
// Units are taken as millimetres. Throws InputError at `blame` (the scene line that named the file):
//   "<blame>: error: <path>: cannot open mesh file" or
//   "<blame>: error: <path>: mesh import failed: <assimp's text>" or "...: file holds no triangles".
TriangleMesh ImportMesh(const std::string& path, const SourceLoc& blame);

// Encodes one mesh as binary glTF 2.0 (.glb) with assimp's exporter. Deterministic bytes.
// Throws SystemError if assimp's exporter fails.
std::vector<std::uint8_t> ExportGlb(const TriangleMesh& mesh);

}  // namespace unfurl
