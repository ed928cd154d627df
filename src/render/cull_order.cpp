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
  // a triangle's number shares its word with a flag below: a mesh too large for that (never
  // seen: 2^31 triangles) is drawn whole
  if (triangles >= (std::size_t{1} << 31)) {
    out.indices = mesh.indices;
    return out;
  }
  // corner ids by position: the vertices sorted by their coordinates' bits, equal runs one id
  // (a sort, not a hash map: a 430k-triangle mesh's search should not cost more memory than it)
  std::vector<std::uint32_t> id(mesh.positions_mm.size());
  {
    struct Corner {
      std::array<std::uint32_t, 3> bits;
      std::uint32_t vertex;
      bool operator<(const Corner& o) const { return bits < o.bits || (bits == o.bits && vertex < o.vertex); }
    };
    std::vector<Corner> corners(mesh.positions_mm.size());
    for (std::size_t v = 0; v < corners.size(); ++v) {
      std::memcpy(corners[v].bits.data(), mesh.positions_mm[v].data(), sizeof corners[v].bits);
      corners[v].vertex = static_cast<std::uint32_t>(v);
    }
    std::sort(corners.begin(), corners.end());
    std::uint32_t next = 0;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      if (k > 0 && corners[k].bits != corners[k - 1].bits) ++next;
      id[corners[k].vertex] = next;
    }
  }
  // every edge of every triangle, by its two corners (lower id first) with the way the triangle
  // runs along it, sorted so that an edge's triangles lie together; a triangle with two corners
  // at one position is degenerate
  std::vector<bool> degenerate(triangles, false);
  struct __attribute__((packed)) EdgeUse {  // 12 bytes: 1.3 M of them for 430k triangles
    std::uint64_t key;        // lower << 32 | higher corner id
    std::uint32_t triangle;   // the triangle, with kForward set when it runs lower to higher
    bool operator<(const EdgeUse& o) const { return key < o.key || (key == o.key && triangle < o.triangle); }
  };
  constexpr std::uint32_t kForward = 1u << 31;
  std::vector<EdgeUse> edges;
  edges.reserve(triangles * 3);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t c[3] = {id[mesh.indices[3 * t]], id[mesh.indices[3 * t + 1]], id[mesh.indices[3 * t + 2]]};
    if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) {
      degenerate[t] = true;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t from = c[k], to = c[(k + 1) % 3];
      const std::uint64_t key = (std::uint64_t{std::min(from, to)} << 32) | std::max(from, to);
      edges.push_back({key, static_cast<std::uint32_t>(t) | (from < to ? kForward : 0u)});
    }
  }
  std::sort(edges.begin(), edges.end());
  // parts: triangles joined through an edge; a triangle is on an open edge unless the edge is met
  // by exactly two triangles running opposite ways along it
  std::vector<std::uint32_t> parent(triangles);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<bool> open_triangle(triangles, false);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t end = i + 1;
    while (end < edges.size() && edges[end].key == edges[i].key) ++end;
    const std::uint32_t first = edges[i].triangle & ~kForward;
    const bool manifold = end - i == 2 && ((edges[i].triangle ^ edges[i + 1].triangle) & kForward) != 0;
    for (std::size_t j = i; j < end; ++j) {
      const std::uint32_t t = edges[j].triangle & ~kForward;
      parent[Find(parent, t)] = Find(parent, first);
      if (!manifold) open_triangle[t] = true;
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
  std::vector<std::uint8_t> group(triangles, 2);
  for (std::size_t t = 0; t < triangles; ++t) {
    if (degenerate[t]) continue;
    const std::uint32_t root = Find(parent, static_cast<std::uint32_t>(t));
    if (part_open[root] || part_volume[root] == 0.0) continue;
    group[t] = part_volume[root] > 0.0 ? 0 : 1;
  }
  out.indices.reserve(mesh.indices.size());
  for (std::uint8_t g = 0; g < 3; ++g) {
    for (std::size_t t = 0; t < triangles; ++t) {
      if (group[t] != g) continue;
      out.indices.insert(out.indices.end(), mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * t),
                         mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
    }
    if (g == 0) out.outward_indices = out.indices.size();
    if (g == 1) out.inward_indices = out.indices.size() - out.outward_indices;
  }
  return out;
}

}  // namespace unfurl
