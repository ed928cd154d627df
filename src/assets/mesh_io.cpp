// Mesh import (any format assimp reads, flattened into one mesh) and binary glTF export.
// The only file of unfurl that includes assimp.
#include "assets/mesh_io.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <system_error>

namespace unfurl {
namespace {

// CAD faces meeting at more than this angle keep their own normals when a file has none
constexpr float kImportCreaseDeg = 30.0f;

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

// appends the triangles of every mesh under `node`, in the root's frame
void AppendNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& T_RP,
                TriangleMesh* out) {
  const Eigen::Matrix4d T_RN = T_RP * ToEigen(node.mTransformation);
  const Eigen::Matrix3d A = T_RN.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = T_RN.topRightCorner<3, 1>();
  // normals transform by the inverse transpose; a mirroring transform flips the winding
  const Eigen::Matrix3d N = A.inverse().transpose();
  const bool flip = A.determinant() < 0;

  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || mesh.mNumVertices == 0) continue;
    const std::uint32_t base = static_cast<std::uint32_t>(out->positions_mm.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Vector3d p_R = A * Eigen::Vector3d(p.x, p.y, p.z) + t;
      out->positions_mm.push_back(p_R.cast<float>());
      Eigen::Vector3d n_R = Eigen::Vector3d::UnitZ();
      if (mesh.mNormals != nullptr) {
        const aiVector3D& n = mesh.mNormals[v];
        const Eigen::Vector3d n_N(n.x, n.y, n.z);
        n_R = N * n_N;
        const double length = n_R.norm();
        n_R = length > 0 && std::isfinite(length) ? Eigen::Vector3d(n_R / length)
                                                  : Eigen::Vector3d::UnitZ();
      }
      out->normals.push_back(n_R.cast<float>());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out->indices.push_back(base + face.mIndices[0]);
      out->indices.push_back(base + face.mIndices[flip ? 2 : 1]);
      out->indices.push_back(base + face.mIndices[flip ? 1 : 2]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    AppendNode(scene, *node.mChildren[c], T_RN, out);
  }
}

}  // namespace

TriangleMesh ImportMesh(const std::string& path, const SourceLoc& blame) {
  // a file we cannot read is our message, not assimp's
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(path, ec);
  if (!regular || !std::ifstream(path, std::ios::binary).good()) {
    throw InputError(blame, path + ": cannot open mesh file");
  }

  Assimp::Importer importer;
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, kImportCreaseDeg);
  // points and lines are skipped below rather than removed by assimp, which would fail a file
  // that has only those with its own message instead of ours
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_GenSmoothNormals | aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr) {
    const std::string text = importer.GetErrorString();
    throw InputError(blame, path + ": mesh import failed: " + (text.empty() ? "unknown error" : text));
  }

  TriangleMesh mesh;
  if (scene->mRootNode != nullptr) {
    AppendNode(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), &mesh);
  }
  if (mesh.indices.empty()) throw InputError(blame, path + ": file holds no triangles");
  for (unsigned m = 0; m < scene->mNumMeshes && mesh.name.empty(); ++m) {
    mesh.name = scene->mMeshes[m]->mName.C_Str();
  }
  if (mesh.name.empty()) mesh.name = std::filesystem::path(path).stem().string();
  return mesh;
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
