// Closed parts of a mesh, found by the edges their triangles share.
#include "render/cull_order.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace unfurl {
namespace {

// corners joined by the bits of their position
struct PositionKey {
  std::uint32_t bits[3];
  bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

std::size_t Find(std::vector<std::size_t>& parent, std::size_t t) {
  while (parent[t] != t) t = parent[t] = parent[parent[t]];
  return t;
}

}  // namespace

CullOrder OrderForCulling(const TriangleMesh& mesh) {
  const std::size_t triangles = mesh.indices.size() / 3;
  CullOrder out;
  // corner ids by position
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> id_of;
  id_of.reserve(mesh.positions_mm.size());
  std::vector<std::uint32_t> id(mesh.positions_mm.size());
  for (std::size_t v = 0; v < mesh.positions_mm.size(); ++v) {
    PositionKey key;
    std::memcpy(key.bits, mesh.positions_mm[v].data(), sizeof key.bits);
    id[v] = id_of.emplace(key, static_cast<std::uint32_t>(id_of.size())).first->second;
  }
  // every directed edge with its triangle, sorted by edge; a triangle with two corners at one
  // position is degenerate
  std::vector<bool> degenerate(triangles, false);
  struct DirectedEdge {
    std::uint64_t key;  // from << 32 | to
    std::uint32_t triangle;
    bool operator<(const DirectedEdge& o) const { return key < o.key || (key == o.key && triangle < o.triangle); }
  };
  std::vector<DirectedEdge> edges;
  edges.reserve(triangles * 3);
  auto edge_key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t c[3] = {id[mesh.indices[3 * t]], id[mesh.indices[3 * t + 1]], id[mesh.indices[3 * t + 2]]};
    if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) {
      degenerate[t] = true;
      continue;
    }
    for (int k = 0; k < 3; ++k) edges.push_back({edge_key(c[k], c[(k + 1) % 3]), static_cast<std::uint32_t>(t)});
  }
  std::sort(edges.begin(), edges.end());
  // parts: triangles joined through an edge either way; a triangle is on an open edge when its
  // edge is not met exactly once each way
  std::vector<std::size_t> parent(triangles);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  std::vector<bool> open_triangle(triangles, false);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t end = i + 1;
    while (end < edges.size() && edges[end].key == edges[i].key) ++end;
    const std::uint64_t reverse_key = edge_key(static_cast<std::uint32_t>(edges[i].key & 0xffffffffu),
                                               static_cast<std::uint32_t>(edges[i].key >> 32));
    const auto reverse = std::lower_bound(edges.begin(), edges.end(), DirectedEdge{reverse_key, 0});
    std::size_t reverse_count = 0;
    for (auto r = reverse; r != edges.end() && r->key == reverse_key; ++r) {
      ++reverse_count;
      parent[Find(parent, r->triangle)] = Find(parent, edges[i].triangle);
    }
    const bool manifold = end - i == 1 && reverse_count == 1;
    for (std::size_t j = i; j < end; ++j) {
      parent[Find(parent, edges[j].triangle)] = Find(parent, edges[i].triangle);
      if (!manifold) open_triangle[edges[j].triangle] = true;
    }
    i = end;
  }
  // per part: open or not, and the enclosed volume's sign (sum of the signed tetrahedra)
  std::vector<bool> part_open(triangles, false);
  std::vector<double> part_volume(triangles, 0.0);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::size_t root = Find(parent, t);
    if (degenerate[t]) continue;
    if (open_triangle[t]) part_open[root] = true;
    const Eigen::Vector3d a = mesh.positions_mm[mesh.indices[3 * t]].cast<double>();
    const Eigen::Vector3d b = mesh.positions_mm[mesh.indices[3 * t + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions_mm[mesh.indices[3 * t + 2]].cast<double>();
    part_volume[root] += a.dot(b.cross(c)) / 6.0;
  }
  // 0: closed outward, 1: closed inward, 2: the rest
  auto group = [&](std::size_t t) {
    if (degenerate[t]) return 2;
    const std::size_t root = Find(parent, t);
    if (part_open[root] || part_volume[root] == 0.0) return 2;
    return part_volume[root] > 0.0 ? 0 : 1;
  };
  out.indices.reserve(mesh.indices.size());
  for (int g = 0; g < 3; ++g) {
    for (std::size_t t = 0; t < triangles; ++t) {
      if (group(t) != g) continue;
      out.indices.insert(out.indices.end(), mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * t),
                         mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
    }
    if (g == 0) out.outward_indices = out.indices.size();
    if (g == 1) out.inward_indices = out.indices.size() - out.outward_indices;
  }
  return out;
}

}  // namespace unfurl
