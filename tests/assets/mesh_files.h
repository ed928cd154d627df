// Small mesh files written by the tests themselves, in the formats users export from CAD: STL
// (ASCII and binary), OBJ, PLY (ASCII and binary) and binary glTF with named nodes (tests only).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace unfurl::testing {

inline void WriteBytes(const std::string& path, const std::string& bytes) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

template <typename T>
void Append(std::string* bytes, const T& value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes->append(raw, sizeof(T));
}

// %.9g: every float's exact value
inline std::string Number(float x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(x));
  return text;
}

inline std::string Point(const Eigen::Vector3f& p) {
  return Number(p.x()) + " " + Number(p.y()) + " " + Number(p.z());
}

inline Eigen::Vector3f FaceNormal(const TriangleMesh& mesh, std::size_t t) {
  const Eigen::Vector3f& a = mesh.positions_mm[mesh.indices[3 * t]];
  const Eigen::Vector3f& b = mesh.positions_mm[mesh.indices[3 * t + 1]];
  const Eigen::Vector3f& c = mesh.positions_mm[mesh.indices[3 * t + 2]];
  return (b - a).cross(c - a).normalized();
}

// A box [0, size]^3 with its eight corners shared, no normals, faces counter-clockwise outside.
inline TriangleMesh Cube(float size) {
  TriangleMesh m;
  m.name = "cube";
  for (int i = 0; i < 8; ++i) {
    m.positions_mm.emplace_back(size * static_cast<float>(i & 1), size * static_cast<float>((i >> 1) & 1),
                                size * static_cast<float>((i >> 2) & 1));
  }
  m.indices = {0, 2, 3, 0, 3, 1,  4, 5, 7, 4, 7, 6,  0, 1, 5, 0, 5, 4,
               2, 6, 7, 2, 7, 3,  0, 4, 6, 0, 6, 2,  1, 3, 7, 1, 7, 5};
  return m;
}

// A closed cylinder about z, radius r from z = 0 to h, `segments` facets round, shared vertices
// (two rings and two cap centres), no normals.
inline TriangleMesh Cylinder(float r, float h, int segments) {
  TriangleMesh m;
  m.name = "cylinder";
  const double kTwoPi = 6.283185307179586;
  for (int ring = 0; ring < 2; ++ring) {
    for (int i = 0; i < segments; ++i) {
      const double a = kTwoPi * i / segments;
      m.positions_mm.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)),
                                  ring == 0 ? 0.0f : h);
    }
  }
  const auto n = static_cast<std::uint32_t>(segments);
  m.positions_mm.emplace_back(0.0f, 0.0f, 0.0f);
  m.positions_mm.emplace_back(0.0f, 0.0f, h);
  const std::uint32_t bottom = 2 * n;
  const std::uint32_t top = 2 * n + 1;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    m.indices.insert(m.indices.end(), {i, j, n + j, i, n + j, n + i});  // the wall
    m.indices.insert(m.indices.end(), {bottom, j, i});
    m.indices.insert(m.indices.end(), {top, n + i, n + j});
  }
  return m;
}

// Binary STL: an 80-byte header that does not start with "solid", the count, 50 bytes a facet.
inline std::string StlBinary(const TriangleMesh& mesh) {
  std::string bytes = "unfurl test binary STL";
  bytes.resize(80, ' ');
  Append(&bytes, static_cast<std::uint32_t>(mesh.triangle_count()));
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3f n = FaceNormal(mesh, t);
    for (int i = 0; i < 3; ++i) Append(&bytes, n[i]);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& p = mesh.positions_mm[mesh.indices[3 * t + static_cast<std::size_t>(k)]];
      for (int i = 0; i < 3; ++i) Append(&bytes, p[i]);
    }
    Append(&bytes, static_cast<std::uint16_t>(0));
  }
  return bytes;
}

inline std::string StlAscii(const TriangleMesh& mesh) {
  std::string text = "solid " + mesh.name + "\n";
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    text += "  facet normal " + Point(FaceNormal(mesh, t)) + "\n    outer loop\n";
    for (std::size_t k = 0; k < 3; ++k) text += "      vertex " + Point(mesh.positions_mm[mesh.indices[3 * t + k]]) + "\n";
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid " + mesh.name + "\n";
}

// OBJ with shared vertices; with `normals`, a "vn" a vertex as well
inline std::string Obj(const TriangleMesh& mesh, bool normals = false) {
  std::string text = "# unfurl test\no " + mesh.name + "\n";
  for (const Eigen::Vector3f& p : mesh.positions_mm) text += "v " + Point(p) + "\n";
  if (normals) {
    for (const Eigen::Vector3f& n : mesh.normals) text += "vn " + Point(n) + "\n";
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    text += "f";
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string i = std::to_string(mesh.indices[3 * t + k] + 1);
      text += " " + (normals ? i + "//" + i : i);
    }
    text += "\n";
  }
  return text;
}

inline std::string Ply(const TriangleMesh& mesh, bool binary) {
  std::string bytes = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                      " 1.0\nelement vertex " + std::to_string(mesh.vertex_count()) +
                      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                      std::to_string(mesh.triangle_count()) +
                      "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Eigen::Vector3f& p : mesh.positions_mm) {
    if (binary) {
      for (int i = 0; i < 3; ++i) Append(&bytes, p[i]);
    } else {
      bytes += Point(p) + "\n";
    }
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (binary) Append(&bytes, static_cast<std::uint8_t>(3));
    if (!binary) bytes += "3";
    for (std::size_t k = 0; k < 3; ++k) {
      if (binary) {
        Append(&bytes, static_cast<std::int32_t>(mesh.indices[3 * t + k]));
      } else {
        bytes += " " + std::to_string(mesh.indices[3 * t + k]);
      }
    }
    if (!binary) bytes += "\n";
  }
  return bytes;
}

// Binary glTF 2.0 built a mesh and a node at a time: each mesh's primitives (positions and
// indices, normals where given) become one aiMesh each, so a node with a two-primitive mesh holds
// two meshes.
class GlbBuilder {
 public:
  // a mesh of one primitive a TriangleMesh; returns its index
  int AddMesh(const std::string& name, const std::vector<TriangleMesh>& primitives) {
    std::string json = "{\"name\":\"" + name + "\",\"primitives\":[";
    for (std::size_t i = 0; i < primitives.size(); ++i) {
      const TriangleMesh& p = primitives[i];
      const int position = Accessor(Floats(p.positions_mm), static_cast<int>(p.vertex_count()), 5126, "VEC3", &p);
      std::string attributes = "\"POSITION\":" + std::to_string(position);
      if (!p.normals.empty()) {
        attributes += ",\"NORMAL\":" + std::to_string(Accessor(Floats(p.normals), static_cast<int>(p.vertex_count()), 5126, "VEC3", nullptr));
      }
      std::string indices;
      for (std::uint32_t index : p.indices) Append(&indices, index);
      const int index_accessor = Accessor(indices, static_cast<int>(p.indices.size()), 5125, "SCALAR", nullptr);
      json += std::string(i ? "," : "") + "{\"attributes\":{" + attributes + "},\"indices\":" +
              std::to_string(index_accessor) + "}";
    }
    meshes_.push_back(json + "]}");
    return static_cast<int>(meshes_.size()) - 1;
  }

  // a node; `extra` is more of its JSON ("\"translation\":[1,2,3]", "\"mesh\":0", "\"children\":[1]")
  int AddNode(const std::string& name, const std::string& extra) {
    nodes_.push_back("{\"name\":\"" + name + "\"" + (extra.empty() ? "" : "," + extra) + "}");
    return static_cast<int>(nodes_.size()) - 1;
  }

  std::string Build(int scene_root) const {
    std::string bin = bin_;
    std::string json = "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[" +
                       std::to_string(scene_root) + "]}],\"nodes\":[" + Join(nodes_) + "]";
    if (!meshes_.empty()) {
      json += ",\"meshes\":[" + Join(meshes_) + "],\"accessors\":[" + Join(accessors_) + "],\"bufferViews\":[" +
              Join(views_) + "],\"buffers\":[{\"byteLength\":" + std::to_string(bin.size()) + "}]";
    }
    json += "}";
    json.resize((json.size() + 3) / 4 * 4, ' ');
    std::string bytes;
    Append(&bytes, std::uint32_t{0x46546C67});
    Append(&bytes, std::uint32_t{2});
    const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
    Append(&bytes, static_cast<std::uint32_t>(total));
    Append(&bytes, static_cast<std::uint32_t>(json.size()));
    Append(&bytes, std::uint32_t{0x4E4F534A});
    bytes += json;
    if (!bin.empty()) {
      Append(&bytes, static_cast<std::uint32_t>(bin.size()));
      Append(&bytes, std::uint32_t{0x004E4942});
      bytes += bin;
    }
    return bytes;
  }

 private:
  static std::string Floats(const std::vector<Eigen::Vector3f>& vectors) {
    std::string bytes;
    for (const Eigen::Vector3f& v : vectors) {
      for (int i = 0; i < 3; ++i) Append(&bytes, v[i]);
    }
    return bytes;
  }

  static std::string Join(const std::vector<std::string>& items) {
    std::string s;
    for (const std::string& item : items) s += (s.empty() ? "" : ",") + item;
    return s;
  }

  // a buffer view of `data` and an accessor on it; positions need their bounds
  int Accessor(const std::string& data, int count, int component, const std::string& type, const TriangleMesh* bounds) {
    views_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(bin_.size()) + ",\"byteLength\":" +
                     std::to_string(data.size()) + "}");
    bin_ += data;
    bin_.resize((bin_.size() + 3) / 4 * 4, '\0');
    std::string accessor = "{\"bufferView\":" + std::to_string(views_.size() - 1) + ",\"componentType\":" +
                           std::to_string(component) + ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"";
    if (bounds != nullptr) {
      const Eigen::AlignedBox3f box = bounds->Bounds();
      accessor += ",\"min\":[" + Number(box.min().x()) + "," + Number(box.min().y()) + "," + Number(box.min().z()) +
                  "],\"max\":[" + Number(box.max().x()) + "," + Number(box.max().y()) + "," + Number(box.max().z()) + "]";
    }
    accessors_.push_back(accessor + "}");
    return static_cast<int>(accessors_.size()) - 1;
  }

  std::string bin_;
  std::vector<std::string> meshes_, nodes_, accessors_, views_;
};

}  // namespace unfurl::testing
