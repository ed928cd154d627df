// Mesh import (any format assimp reads: a whole file or one node's subtree, flattened into one
// mesh) and binary glTF export. The only file of unfurl that includes assimp.
#include "assets/mesh_io.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/commonMetaData.h>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/metadata.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <string_view>
#include <system_error>
#include <utility>

#include "assets/mesh_normals.h"
#include "assets/mesh_precheck.h"
#include "core/suggest.h"
#include "core/warning.h"

namespace unfurl {
namespace {

// how many of a file's node names a "no node named" message lists
constexpr std::size_t kListedNodes = 20;

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

// assimp's text on one line of readable length (a parse error quotes the file from where it failed)
std::string OneLine(std::string text) {
  constexpr std::size_t kMaxChars = 240;
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (text.size() > kMaxChars) text = text.substr(0, kMaxChars) + "...";
  return text.empty() ? "unknown error" : text;
}

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// the nodes of the tree under `node`, depth first in the file's order
void CollectNodes(const aiNode& node, std::vector<const aiNode*>* out) {
  std::vector<const aiNode*> stack = {&node};
  while (!stack.empty()) {
    const aiNode* n = stack.back();
    stack.pop_back();
    out->push_back(n);
    for (unsigned c = n->mNumChildren; c-- > 0;) {
      if (n->mChildren[c] != nullptr) stack.push_back(n->mChildren[c]);
    }
  }
}

std::string FormatPoint(const aiVector3D& p) {
  char text[128];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", static_cast<double>(p.x), static_cast<double>(p.y),
                static_cast<double>(p.z));
  return text;
}

std::string MeshLabel(const aiMesh& mesh, unsigned index) {
  return mesh.mName.length > 0 ? "'" + std::string(mesh.mName.C_Str()) + "'" : std::to_string(index);
}

// whether a mesh's own normals can be drawn: present, finite and not zero
bool UsableNormals(const aiMesh& mesh) {
  if (mesh.mNormals == nullptr) return false;
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D& n = mesh.mNormals[v];
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) return false;
    if (n.x == 0 && n.y == 0 && n.z == 0) return false;
  }
  return true;
}

// whether any mesh of the scene has a face
bool HasFaces(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    if (scene.mMeshes[m] != nullptr && scene.mMeshes[m]->mNumFaces > 0) return true;
  }
  return false;
}

}  // namespace

struct MeshFile::Impl {
  std::string path;
  Assimp::Importer importer;
  const aiScene* scene = nullptr;  // owned by the importer
  bool facet_normals = false;      // STL: normals one per facet, so they are generated instead
  bool root_is_unit = false;       // COLLADA: the root's transform converts to metres: left out
};

MeshFile::MeshFile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MeshFile::~MeshFile() = default;

const std::string& MeshFile::path() const { return impl_->path; }

std::unique_ptr<MeshFile> MeshFile::Read(const std::string& path, const SourceLoc& blame,
                                         std::uint64_t memory_bytes) {
  // a file we cannot read is our message, not assimp's
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(path, ec);
  if (!regular || !std::ifstream(path, std::ios::binary).good()) {
    throw InputError(blame, path + ": cannot open mesh file");
  }
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(blame, path + ": cannot open mesh file");
  if (bytes == 0) throw InputError(blame, path + ": mesh file is empty");
  // refuse what assimp would allocate beyond the file or the machine before it does
  PrecheckMeshFile(path, bytes, memory_bytes != 0 ? memory_bytes : AvailableMemoryBytes(), blame);

  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->facet_normals = LowerExtension(path) == ".stl";
  // read as the file is, then validated (indices in range, counts consistent) before any step
  // uses it; no smoothing, joining or clean-up here: normals depend on the part's crease, so they
  // are made per extraction; points and lines are skipped at extraction rather than removed by
  // assimp, which would fail a file that has only those with its own message instead of ours
  const unsigned steps = aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType;
  // coordinates as the file writes them, in the part's `units`: COLLADA's up axis would otherwise
  // turn them y up (and its unit, below, into metres)
  impl->importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  try {
    impl->scene = impl->importer.ReadFile(path, 0);
    // a file of vertices and no faces fails assimp's validation with a message about its internals
    if (impl->scene != nullptr && !HasFaces(*impl->scene)) {
      throw InputError(blame, path + (impl->scene->mNumMeshes == 0 ? ": file holds no mesh" : ": file holds no triangles"));
    }
    if (impl->scene != nullptr) impl->scene = impl->importer.ApplyPostProcessing(steps);
  } catch (const std::bad_alloc&) {
    throw SystemError(path, "out of memory reading the mesh");
  }
  if (impl->scene == nullptr) {
    throw InputError(blame, path + ": mesh import failed: " + OneLine(impl->importer.GetErrorString()));
  }
  // assimp puts a COLLADA file's <unit> on the root node, which has no transform of its own
  aiString format;
  impl->root_is_unit = impl->scene->mMetaData != nullptr &&
                       impl->scene->mMetaData->Get(AI_METADATA_SOURCE_FORMAT, format) &&
                       std::string(format.C_Str()).find("Collada") != std::string::npos;
  return std::unique_ptr<MeshFile>(new MeshFile(std::move(impl)));
}

std::vector<std::string> MeshFile::NodeNames() const {
  std::vector<std::string> names;
  if (impl_->scene->mRootNode == nullptr) return names;
  std::vector<const aiNode*> nodes;
  CollectNodes(*impl_->scene->mRootNode, &nodes);
  for (const aiNode* node : nodes) {
    if (node->mName.length > 0) names.emplace_back(node->mName.C_Str());
  }
  return names;
}

TriangleMesh MeshFile::Extract(const MeshSelection& selection, const SourceLoc& blame) const {
  const aiScene& scene = *impl_->scene;
  const std::string& path = impl_->path;
  const std::string subject = selection.node.empty() ? path : path + ": node '" + selection.node + "'";
  if (scene.mRootNode == nullptr) throw InputError(blame, path + ": file holds no mesh");

  // the subtree taken: the whole file in its root's frame, or one node in its own
  const aiNode* top = scene.mRootNode;
  Eigen::Matrix4d T_MT = impl_->root_is_unit ? Eigen::Matrix4d::Identity() : ToEigen(top->mTransformation);
  if (!selection.node.empty()) {
    std::vector<const aiNode*> nodes;
    CollectNodes(*scene.mRootNode, &nodes);
    std::vector<const aiNode*> named;
    for (const aiNode* node : nodes) {
      if (selection.node == node->mName.C_Str()) named.push_back(node);
    }
    if (named.empty()) {
      std::vector<std::string> names;
      for (const std::string& name : NodeNames()) {
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
      }
      const std::vector<std::string_view> candidates(names.begin(), names.end());
      std::string listed;
      for (std::size_t i = 0; i < names.size() && i < kListedNodes; ++i) {
        listed += (i == 0 ? "" : ", ") + names[i];
      }
      if (names.size() > kListedNodes) listed += " and " + std::to_string(names.size() - kListedNodes) + " more";
      throw InputError(selection.node_loc, path + ": no node named '" + selection.node + "'" +
                                               DidYouMean(selection.node, candidates) +
                                               (names.empty() ? " (the file's nodes have no names)"
                                                              : " (the file's nodes: " + listed + ")"));
    }
    if (named.size() > 1) {
      throw InputError(selection.node_loc, path + ": " + std::to_string(named.size()) + " nodes are named '" +
                                               selection.node + "'; 'node' must pick one");
    }
    top = named.front();
    T_MT = Eigen::Matrix4d::Identity();
  }

  TriangleMesh out;
  std::size_t meshes = 0;
  std::size_t triangles = 0;
  std::size_t dropped = 0;
  // depth first, each node's pose in M carried down with it
  std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack = {{top, T_MT}};
  while (!stack.empty()) {
    const aiNode& node = *stack.back().first;
    const Eigen::Matrix4d T_MN = stack.back().second;
    stack.pop_back();
    for (unsigned c = node.mNumChildren; c-- > 0;) {
      if (node.mChildren[c] != nullptr) {
        stack.emplace_back(node.mChildren[c], T_MN * ToEigen(node.mChildren[c]->mTransformation));
      }
    }
    const Eigen::Matrix3d A = T_MN.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = T_MN.topRightCorner<3, 1>();
    // normals transform by the inverse transpose; a mirroring transform flips the winding
    const Eigen::Matrix3d N = A.inverse().transpose();
    const bool flip = A.determinant() < 0;

    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
      const unsigned index = node.mMeshes[m];
      if (index >= scene.mNumMeshes || scene.mMeshes[index] == nullptr) {
        throw InputError(blame, path + ": node '" + node.mName.C_Str() + "' uses mesh " + std::to_string(index) +
                                    ", but the file has " + std::to_string(scene.mNumMeshes) + " meshes");
      }
      const aiMesh& mesh = *scene.mMeshes[index];
      ++meshes;
      if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || mesh.mNumVertices == 0) continue;

      // the mesh in M, millimetres, as this node places it
      TriangleMesh piece;
      piece.positions_mm.reserve(mesh.mNumVertices);
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D& p = mesh.mVertices[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
          throw InputError(blame, path + ": mesh " + MeshLabel(mesh, index) + " vertex " + std::to_string(v) +
                                      " is not finite " + FormatPoint(p));
        }
        const Eigen::Vector3d p_M = selection.mm_per_unit * (A * Eigen::Vector3d(p.x, p.y, p.z) + t);
        piece.positions_mm.push_back(p_M.cast<float>());
      }
      const bool own_normals = !impl_->facet_normals && UsableNormals(mesh);
      if (own_normals) {
        piece.normals.reserve(mesh.mNumVertices);
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
          const aiVector3D& n = mesh.mNormals[v];
          const Eigen::Vector3d n_M = N * Eigen::Vector3d(n.x, n.y, n.z);
          const double length = n_M.norm();
          piece.normals.push_back(length > 0 && std::isfinite(length) ? Eigen::Vector3f((n_M / length).cast<float>())
                                                                     : Eigen::Vector3f::UnitZ());
        }
      }
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;
        for (unsigned k = 0; k < 3; ++k) {
          if (face.mIndices[k] >= mesh.mNumVertices) {
            throw InputError(blame, path + ": mesh " + MeshLabel(mesh, index) + " face " + std::to_string(f) +
                                        " uses vertex " + std::to_string(face.mIndices[k]) + ", but the mesh has " +
                                        std::to_string(mesh.mNumVertices) + " vertices");
          }
        }
        piece.indices.push_back(face.mIndices[0]);
        piece.indices.push_back(face.mIndices[flip ? 2 : 1]);
        piece.indices.push_back(face.mIndices[flip ? 1 : 2]);
      }
      triangles += piece.triangle_count();
      dropped += DropDegenerateTriangles(&piece);
      if (!own_normals) piece = WithCreasedNormals(piece, selection.crease_deg);

      // appended after what the other meshes gave
      if (out.vertex_count() + piece.vertex_count() > std::numeric_limits<std::uint32_t>::max()) {
        throw InputError(blame, subject + ": more than 2^32 vertices");
      }
      const std::uint32_t base = static_cast<std::uint32_t>(out.vertex_count());
      out.positions_mm.insert(out.positions_mm.end(), piece.positions_mm.begin(), piece.positions_mm.end());
      out.normals.insert(out.normals.end(), piece.normals.begin(), piece.normals.end());
      for (std::uint32_t i : piece.indices) out.indices.push_back(base + i);
    }
  }

  if (meshes == 0) {
    if (selection.node.empty()) throw InputError(blame, path + ": file holds no mesh");
    throw InputError(selection.node_loc, subject + " holds no mesh");
  }
  if (out.indices.empty()) {
    const std::string what = selection.node.empty() ? path + ": file" : subject;
    throw InputError(blame, what + " holds no triangles" +
                                (dropped > 0 ? " (all " + std::to_string(dropped) + " are degenerate)" : ""));
  }
  if (dropped > 0) {
    Warn(blame, subject + ": dropped " + std::to_string(dropped) + " degenerate triangle" +
                    (dropped == 1 ? "" : "s") + " (zero area or a repeated vertex) of " + std::to_string(triangles));
  }

  // named after the node taken, else the file's first named mesh, else the file
  out.name = selection.node;
  for (unsigned m = 0; m < scene.mNumMeshes && out.name.empty(); ++m) {
    out.name = scene.mMeshes[m]->mName.C_Str();
  }
  if (out.name.empty()) out.name = std::filesystem::path(path).stem().string();
  return out;
}

TriangleMesh ImportMesh(const std::string& path, const SourceLoc& blame, const MeshSelection& selection) {
  return MeshFile::Read(path, blame)->Extract(selection, blame);
}

std::vector<std::uint8_t> ExportGlb(const TriangleMesh& mesh) {
  // one mesh, one material, one root node; the scene owns and frees all of them
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mRootNode->mName.Set(mesh.name.empty() ? "part" : mesh.name);
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};

  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1];
  scene->mMaterials[0] = new aiMaterial();
  const aiString material_name("default");
  scene->mMaterials[0]->AddProperty(&material_name, AI_MATKEY_NAME);

  auto* out = new aiMesh();
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh*[1]{out};
  out->mName.Set(mesh.name);
  out->mMaterialIndex = 0;
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mNumVertices = static_cast<unsigned>(mesh.vertex_count());
  out->mVertices = new aiVector3D[out->mNumVertices];
  out->mNormals = new aiVector3D[out->mNumVertices];
  for (unsigned v = 0; v < out->mNumVertices; ++v) {
    const Eigen::Vector3f& p = mesh.positions_mm[v];
    const Eigen::Vector3f& n = mesh.normals[v];
    out->mVertices[v] = aiVector3D(p.x(), p.y(), p.z());
    out->mNormals[v] = aiVector3D(n.x(), n.y(), n.z());
  }
  out->mNumFaces = static_cast<unsigned>(mesh.triangle_count());
  out->mFaces = new aiFace[out->mNumFaces];
  for (unsigned f = 0; f < out->mNumFaces; ++f) {
    aiFace& face = out->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3]{mesh.indices[3 * f], mesh.indices[3 * f + 1],
                                    mesh.indices[3 * f + 2]};
  }

  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), "glb2");
  if (blob == nullptr) {
    throw SystemError(mesh.name.empty() ? "glb export" : mesh.name,
                      std::string("glb export failed: ") + exporter.GetErrorString());
  }
  const auto* bytes = static_cast<const std::uint8_t*>(blob->data);
  return std::vector<std::uint8_t>(bytes, bytes + blob->size);
}

}  // namespace unfurl
