// Closed parts of a mesh, found by the edges their triangles share.
#include "render/cull_order.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <array>

namespace unfurl {
namespace {

// union-find over triangles, with path halving
std::uint32_t Find(std::vector<std::uint32_t>& parent, std::uint32_t t) {
  while (parent[t] != t) t = parent[t] = parent[parent[t]];
  return t;
}

}  // namespace

CullOrder OrderForCulling(const TriangleMesh& mesh) {
  const std::size_t triangles = mesh.indices.size() / 3;
  CullOrder out;
  // corner ids by position: the vertices sorted by their coordinates' bits, equal runs one id
  // (a sort, not a hash map: a 430k-triangle mesh's search should not cost more memory than it)
  std::vector<std::uint32_t> id(mesh.positions_mm.size());
  {
    std::vector<std::uint32_t> order(mesh.positions_mm.size());
    std::iota(order.begin(), order.end(), 0u);
    auto bits = [&mesh](std::uint32_t v) {
      std::array<std::uint32_t, 3> b;
      std::memcpy(b.data(), mesh.positions_mm[v].data(), sizeof b);
      return b;
    };
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return bits(a) < bits(b); });
    std::uint32_t next = 0;
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (k > 0 && bits(order[k]) != bits(order[k - 1])) ++next;
      id[order[k]] = next;
    }
  }
  // every directed edge with its triangle, sorted by edge; a triangle with two corners at one
  // position is degenerate
  std::vector<bool> degenerate(triangles, false);
  struct __attribute__((packed)) DirectedEdge {  // 12 bytes: 1.3 M of them for 430k triangles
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
  std::vector<std::uint32_t> parent(triangles);
  std::iota(parent.begin(), parent.end(), 0u);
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
    const std::uint32_t root = Find(parent, static_cast<std::uint32_t>(t));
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
    const std::uint32_t root = Find(parent, static_cast<std::uint32_t>(t));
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
