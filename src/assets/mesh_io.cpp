// Mesh import (any format assimp reads: a whole file or one node's subtree, flattened into one
// mesh) and binary glTF export. The only file of unfurl that includes assimp.
#include "assets/mesh_io.h"

#include <assimp/DefaultIOStream.h>
#include <assimp/DefaultIOSystem.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/commonMetaData.h>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/metadata.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <new>
#include <string_view>
#include <system_error>
#include <utility>

#include "assets/mesh_import_boundary.h"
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

std::string FormatPoint(const Eigen::Vector3f& p) {
  char text[128];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", static_cast<double>(p.x()), static_cast<double>(p.y()),
                static_cast<double>(p.z()));
  return text;
}

std::string MeshLabel(const ImportedMesh& mesh, std::size_t index) {
  return !mesh.name.empty() ? "'" + mesh.name + "'" : std::to_string(index);
}

// whether a mesh's own normals can be drawn: present, finite and not zero
bool UsableNormals(const ImportedMesh& mesh) {
  if (mesh.normals.empty()) return false;
  for (const Eigen::Vector3f& n : mesh.normals) {
    if (!n.allFinite() || n.isZero(0.0f)) return false;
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

// assimp's file access inside the child: only regular files, none larger than the cap, never
// written; what it refuses is listed for the message. assimp's own would open a FIFO and wait
// for a writer forever (a glTF buffer's uri, an OBJ's mtllib).
class RegularFilesOnly : public Assimp::DefaultIOSystem {
 public:
  RegularFilesOnly(std::uint64_t file_cap_bytes, std::vector<std::string>* refused)
      : file_cap_bytes_(file_cap_bytes), refused_(refused) {}

  bool Exists(const char* file) const override {
    struct stat st {};
    return file != nullptr && ::stat(file, &st) == 0 && S_ISREG(st.st_mode);
  }

  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (file == nullptr || mode == nullptr) return nullptr;
    if (std::strpbrk(mode, "wa+") != nullptr) return Refuse(file, "opened for writing");
    // looked at before it is opened (opening some devices acts on them), then the same file again
    // through its descriptor; O_NONBLOCK: a FIFO that a rename slipped in between does not wait
    struct stat before {};
    if (::stat(file, &before) != 0) return nullptr;  // missing: assimp says so in its words
    if (!S_ISREG(before.st_mode)) return Refuse(file, KindOf(before.st_mode));
    const int fd = ::open(file, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) return nullptr;
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_ino != before.st_ino || st.st_dev != before.st_dev) {
      ::close(fd);
      return Refuse(file, "not a regular file");
    }
    if (static_cast<std::uint64_t>(st.st_size) > file_cap_bytes_) {
      ::close(fd);
      return Refuse(file, "larger than " + std::to_string(file_cap_bytes_ >> 20) + " MiB");
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    std::FILE* stream = ::fdopen(fd, "rb");
    if (stream == nullptr) {
      ::close(fd);
      return nullptr;
    }
    return new Stream(stream, file);
  }

 private:
  // DefaultIOStream's constructor from a FILE* is for its friends and heirs
  struct Stream : Assimp::DefaultIOStream {
    Stream(std::FILE* file, const std::string& name) : Assimp::DefaultIOStream(file, name) {}
  };

  static std::string KindOf(mode_t mode) {
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
  }

  Assimp::IOStream* Refuse(const std::string& file, const std::string& why) {
    const std::string refusal = std::filesystem::path(file).filename().string() + " is " + why;
    if (std::find(refused_->begin(), refused_->end(), refusal) == refused_->end()) refused_->push_back(refusal);
    return nullptr;
  }

  std::uint64_t file_cap_bytes_;
  std::vector<std::string>* refused_;
};

// the depth of the tree under `root` (1: the root alone), counted without recursion
std::size_t TreeDepth(const aiNode* root) {
  std::size_t deepest = 0;
  std::vector<std::pair<const aiNode*, std::size_t>> stack = {{root, 1}};
  while (!stack.empty()) {
    const auto [node, depth] = stack.back();
    stack.pop_back();
    deepest = std::max(deepest, depth);
    for (unsigned c = 0; c < node->mNumChildren; ++c) {
      if (node->mChildren[c] != nullptr) stack.emplace_back(node->mChildren[c], depth + 1);
    }
  }
  return deepest;
}

// the import itself, run in the importer's child process: the file parsed by assimp and turned
// into plain data, or the text of its failure
std::string ImportInChild(const std::string& path, std::uint64_t file_cap_bytes) {
  ImportedScene out;
  auto importer = std::make_unique<Assimp::Importer>();
  importer->SetIOHandler(new RegularFilesOnly(file_cap_bytes, &out.refused));
  // read as the file is, then validated (indices in range, counts consistent) before any step
  // uses it; no smoothing, joining or clean-up here: normals depend on the part's crease, so they
  // are made per extraction; points and lines are skipped at extraction rather than removed by
  // assimp, which would fail a file that has only those with its own message instead of ours
  const unsigned steps = aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType;
  // coordinates as the file writes them, in the part's `units`: COLLADA's up axis would otherwise
  // turn them y up (and its unit, below, into metres)
  importer->SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer->ReadFile(path, 0);
  // assimp validates and frees a node tree by recursion, which a deep one would overflow: such a
  // scene is refused before either, and never freed (the child's memory, not the parent's)
  if (scene != nullptr && scene->mRootNode != nullptr && TreeDepth(scene->mRootNode) > kMaxNodeDepth) {
    importer.release();
    return EncodeImportFailure("mesh import failed: node tree deeper than " + std::to_string(kMaxNodeDepth));
  }
  // a file of vertices and no faces fails assimp's validation with a message about its internals
  if (scene != nullptr && !HasFaces(*scene)) {
    return EncodeImportFailure(scene->mNumMeshes == 0 ? "file holds no mesh" : "file holds no triangles");
  }
  if (scene != nullptr) scene = importer->ApplyPostProcessing(steps);
  if (scene == nullptr) {
    std::string refused;
    for (const std::string& r : out.refused) refused += (refused.empty() ? " (" : ", ") + r;
    return EncodeImportFailure("mesh import failed: " + OneLine(importer->GetErrorString()) +
                               (refused.empty() ? "" : refused + "; only regular files are read)"));
  }
  // assimp puts a COLLADA file's <unit> on the root node, which has no transform of its own
  aiString format;
  out.root_is_unit = scene->mMetaData != nullptr && scene->mMetaData->Get(AI_METADATA_SOURCE_FORMAT, format) &&
                     std::string(format.C_Str()).find("Collada") != std::string::npos;

  // the nodes depth first in the file's order, each after its parent
  if (scene->mRootNode != nullptr) {
    std::vector<std::pair<const aiNode*, std::int32_t>> stack = {{scene->mRootNode, -1}};
    while (!stack.empty()) {
      const auto [node, parent] = stack.back();
      stack.pop_back();
      const std::int32_t index = static_cast<std::int32_t>(out.nodes.size());
      ImportedNode& n = out.nodes.emplace_back();
      n.name = node->mName.C_Str();
      n.T_PN = ToEigen(node->mTransformation);
      n.parent = parent;
      n.meshes.assign(node->mMeshes, node->mMeshes + node->mNumMeshes);
      for (unsigned c = node->mNumChildren; c-- > 0;) {
        if (node->mChildren[c] != nullptr) stack.emplace_back(node->mChildren[c], index);
      }
    }
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    ImportedMesh& o = out.meshes.emplace_back();
    if (mesh == nullptr) continue;
    o.name = mesh->mName.C_Str();
    o.triangles = (mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) != 0;
    o.positions.reserve(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      o.positions.emplace_back(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z);
    }
    if (mesh->mNormals != nullptr) {
      o.normals.reserve(mesh->mNumVertices);
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        o.normals.emplace_back(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      o.indices.insert(o.indices.end(), face.mIndices, face.mIndices + 3);
    }
  }
  // assimp's scene is copied out: freed before the answer is encoded, so that the child holds two
  // copies of the mesh at its peak, not three
  importer.reset();
  return EncodeImportedScene(out);
}

}  // namespace

struct MeshFile::Impl {
  std::string path;
  ImportedScene scene;         // as the importer's child process returned it, unchecked
  bool facet_normals = false;  // STL: normals one per facet, so they are generated instead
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
  const std::uint64_t memory =
      memory_bytes != 0 ? memory_bytes : std::min(AvailableMemoryBytes(), kImportMemoryCapBytes);
  PrecheckMeshFile(path, bytes, memory, blame);

  // assimp parses in a child process: whatever it does there ends as an InputError here
  ImportLimits limits;
  limits.memory_bytes = std::max(memory, kImportMemoryFloorBytes);
  const std::uint64_t file_cap = std::min(kImportFileCapBytes, limits.memory_bytes);
  // one child for the run's files, started again after a failure or for another `memory_bytes`
  // (not for the machine's available memory moving a little from one file to the next)
  static std::mutex worker_mutex;
  static std::unique_ptr<IsolatedWorker> worker;
  static std::uint64_t worker_asked = 0;  // the memory_bytes it was started for
  const std::lock_guard<std::mutex> lock(worker_mutex);
  if (!worker || worker_asked != memory_bytes) {
    worker_asked = memory_bytes;
    worker = std::make_unique<IsolatedWorker>(
        [file_cap](const std::string& request) { return ImportInChild(request, file_cap); }, limits);
  }
  // a large file takes longer: 30 s, and a second more for each MiB
  const double time_s = std::round(kImportTimeS + kImportSecondsPerMiB * static_cast<double>(bytes >> 20));
  const std::string answer = worker->Call(path, path, blame, time_s);

  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->facet_normals = LowerExtension(path) == ".stl";
  impl->scene = DecodeImportAnswer(answer, path, blame);  // out of memory there is its SystemError
  // a file the importer could do without (an OBJ's material library) and was refused
  for (const std::string& refused : impl->scene.refused) {
    Warn(blame, path + ": skipped a file it names: " + refused + " (only regular files are read)");
  }
  return std::unique_ptr<MeshFile>(new MeshFile(std::move(impl)));
}

std::vector<std::string> MeshFile::NodeNames() const {
  // the nodes are depth first in the file's order already
  std::vector<std::string> names;
  for (const ImportedNode& node : impl_->scene.nodes) {
    if (!node.name.empty()) names.push_back(node.name);
  }
  return names;
}

TriangleMesh MeshFile::Extract(const MeshSelection& selection, const SourceLoc& blame) const {
  const ImportedScene& scene = impl_->scene;
  const std::string& path = impl_->path;
  const std::string subject = selection.node.empty() ? path : path + ": node '" + selection.node + "'";
  if (scene.nodes.empty()) throw InputError(blame, path + ": file holds no mesh");

  // the subtree taken: the whole file in its root's frame, or one node in its own
  std::size_t top = 0;
  Eigen::Matrix4d T_MT = scene.root_is_unit ? Eigen::Matrix4d::Identity() : scene.nodes[0].T_PN;
  if (!selection.node.empty()) {
    std::vector<std::size_t> named;
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
      if (selection.node == scene.nodes[i].name) named.push_back(i);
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
  std::vector<std::pair<std::size_t, Eigen::Matrix4d>> stack = {{top, T_MT}};
  while (!stack.empty()) {
    const ImportedNode& node = scene.nodes[stack.back().first];
    const Eigen::Matrix4d T_MN = stack.back().second;
    stack.pop_back();
    for (std::size_t c = node.children.size(); c-- > 0;) {
      stack.emplace_back(node.children[c], T_MN * scene.nodes[node.children[c]].T_PN);
    }
    const Eigen::Matrix3d A = T_MN.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = T_MN.topRightCorner<3, 1>();
    // normals transform by the inverse transpose; a mirroring transform flips the winding
    const Eigen::Matrix3d N = A.inverse().transpose();
    const bool flip = A.determinant() < 0;

    for (const std::uint32_t index : node.meshes) {
      if (index >= scene.meshes.size()) {
        throw InputError(blame, path + ": node '" + node.name + "' uses mesh " + std::to_string(index) +
                                    ", but the file has " + std::to_string(scene.meshes.size()) + " meshes");
      }
      const ImportedMesh& mesh = scene.meshes[index];
      ++meshes;
      if (!mesh.triangles || mesh.positions.empty()) continue;

      // the mesh in M, millimetres, as this node places it
      TriangleMesh piece;
      piece.positions_mm.reserve(mesh.positions.size());
      for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const Eigen::Vector3f& p = mesh.positions[v];
        if (!p.allFinite()) {
          throw InputError(blame, path + ": mesh " + MeshLabel(mesh, index) + " vertex " + std::to_string(v) +
                                      " is not finite " + FormatPoint(p));
        }
        const Eigen::Vector3d p_M = selection.mm_per_unit * (A * p.cast<double>() + t);
        piece.positions_mm.push_back(p_M.cast<float>());
      }
      const bool own_normals = !impl_->facet_normals && UsableNormals(mesh);
      if (own_normals) {
        piece.normals.reserve(mesh.normals.size());
        for (const Eigen::Vector3f& n : mesh.normals) {
          const Eigen::Vector3d n_M = N * n.cast<double>();
          const double length = n_M.norm();
          piece.normals.push_back(length > 0 && std::isfinite(length) ? Eigen::Vector3f((n_M / length).cast<float>())
                                                                     : Eigen::Vector3f::UnitZ());
        }
      }
      for (std::size_t f = 0; f < mesh.indices.size() / 3; ++f) {
        const std::uint32_t* face = &mesh.indices[3 * f];
        for (unsigned k = 0; k < 3; ++k) {
          if (face[k] >= mesh.positions.size()) {
            throw InputError(blame, path + ": mesh " + MeshLabel(mesh, index) + " face " + std::to_string(f) +
                                        " uses vertex " + std::to_string(face[k]) + ", but the mesh has " +
                                        std::to_string(mesh.positions.size()) + " vertices");
          }
        }
        piece.indices.push_back(face[0]);
        piece.indices.push_back(face[flip ? 2 : 1]);
        piece.indices.push_back(face[flip ? 1 : 2]);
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
  for (std::size_t m = 0; m < scene.meshes.size() && out.name.empty(); ++m) out.name = scene.meshes[m].name;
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
