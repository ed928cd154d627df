// Degenerate triangles out, creased normals in: the clean-up every imported mesh goes through.
#include "assets/mesh_normals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;

// a position's exact bits, -0 folded into +0 so that the two weld
struct PositionKey {
  std::array<std::uint32_t, 3> bits;
  bool operator==(const PositionKey& other) const { return bits == other.bits; }
};

struct PositionKeyHash {
  std::size_t operator()(const PositionKey& key) const {
    std::size_t h = 1469598103934665603ull;
    for (std::uint32_t b : key.bits) h = (h ^ b) * 1099511628211ull;
    return h;
  }
};

PositionKey KeyOf(const Eigen::Vector3f& p) {
  PositionKey key;
  for (int i = 0; i < 3; ++i) {
    const float x = p[i] + 0.0f;
    std::memcpy(&key.bits[static_cast<std::size_t>(i)], &x, sizeof x);
  }
  return key;
}

// the angle of the triangle at corner a, between the edges to b and c
double CornerAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = b - a;
  const Eigen::Vector3d v = c - a;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// one output vertex at a welded position: the faces around it that it averages
struct Group {
  std::vector<std::uint32_t> slots;  // into the position's incidence list
  std::uint32_t index = 0;           // the output vertex
};

// a face normal to 2^-24, so that the faces of a fan in one plane are known to agree
using Direction = std::array<std::int64_t, 3>;

Direction DirectionOf(const Eigen::Vector3d& n) {
  const double kScale = 16777216.0;
  return {std::llround(n.x() * kScale), std::llround(n.y() * kScale), std::llround(n.z() * kScale)};
}

}  // namespace

std::size_t DropDegenerateTriangles(TriangleMesh* mesh) {
  std::vector<std::uint32_t> kept;
  kept.reserve(mesh->indices.size());
  std::size_t dropped = 0;
  for (std::size_t t = 0; t < mesh->triangle_count(); ++t) {
    const std::uint32_t i0 = mesh->indices[3 * t];
    const std::uint32_t i1 = mesh->indices[3 * t + 1];
    const std::uint32_t i2 = mesh->indices[3 * t + 2];
    const Eigen::Vector3d a = mesh->positions_mm[i0].cast<double>();
    const Eigen::Vector3d b = mesh->positions_mm[i1].cast<double>();
    const Eigen::Vector3d c = mesh->positions_mm[i2].cast<double>();
    // zero area relative to the triangle's size, so that the test does not depend on the units
    const double longest_sq =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    const double area2 = (b - a).cross(c - a).norm();
    if (i0 == i1 || i1 == i2 || i2 == i0 || !(area2 > 1e-12 * longest_sq)) {
      ++dropped;
      continue;
    }
    kept.insert(kept.end(), {i0, i1, i2});
  }
  mesh->indices = std::move(kept);
  return dropped;
}

TriangleMesh WithCreasedNormals(const TriangleMesh& mesh, double crease_deg) {
  // weld corners at the same position, so that the faces around a point are known
  std::vector<std::uint32_t> weld(mesh.vertex_count());
  std::unordered_map<PositionKey, std::uint32_t, PositionKeyHash> id_of;
  id_of.reserve(mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const auto inserted =
        id_of.emplace(KeyOf(mesh.positions_mm[v]), static_cast<std::uint32_t>(id_of.size()));
    weld[v] = inserted.first->second;
  }
  const std::size_t points = id_of.size();
  const std::size_t triangles = mesh.triangle_count();

  // each face's unit normal and its angle at each corner
  std::vector<Eigen::Vector3d> face_normal(triangles);
  std::vector<std::array<double, 3>> corner_angle(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    std::array<Eigen::Vector3d, 3> p;
    for (std::size_t k = 0; k < 3; ++k) p[k] = mesh.positions_mm[mesh.indices[3 * t + k]].cast<double>();
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    const double length = n.norm();
    face_normal[t] = length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < 3; ++k) corner_angle[t][k] = CornerAngle(p[k], p[(k + 1) % 3], p[(k + 2) % 3]);
  }

  // the corners at each point, as (triangle, corner) in triangle order
  std::vector<std::uint32_t> first(points + 1, 0);
  for (std::uint32_t index : mesh.indices) ++first[weld[index] + 1];
  for (std::size_t i = 0; i < points; ++i) first[i + 1] += first[i];
  std::vector<std::uint32_t> corners(mesh.indices.size());
  std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
  for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
    corners[fill[weld[mesh.indices[c]]]++] = static_cast<std::uint32_t>(c);
  }

  // a corner averages the faces around its point within the crease of its own face; corners that
  // average the same faces share one vertex
  const double cos_crease = crease_deg >= 180.0 ? -2.0 : std::cos(crease_deg * kPi / 180.0) - 1e-6;
  std::vector<std::vector<Group>> groups(points);
  // the directions already met at each point and their group: a fan of many faces in one plane
  // (a CAD cap) is then averaged once, not once a face
  std::vector<std::vector<std::pair<Direction, std::size_t>>> met(points);
  TriangleMesh out;
  out.name = mesh.name;
  out.indices.reserve(mesh.indices.size());
  std::vector<std::uint32_t> slots;
  for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
    const std::size_t t = c / 3;
    const std::uint32_t point = weld[mesh.indices[c]];
    std::vector<Group>& here = groups[point];
    const Direction direction = DirectionOf(face_normal[t]);
    const auto known = std::find_if(met[point].begin(), met[point].end(),
                                    [&](const std::pair<Direction, std::size_t>& m) { return m.first == direction; });
    if (known != met[point].end()) {
      out.indices.push_back(here[known->second].index);
      continue;
    }
    slots.clear();
    for (std::uint32_t s = first[point]; s < first[point + 1]; ++s) {
      if (face_normal[t].dot(face_normal[corners[s] / 3]) >= cos_crease) slots.push_back(s - first[point]);
    }
    auto found = std::find_if(here.begin(), here.end(), [&](const Group& g) { return g.slots == slots; });
    if (found == here.end()) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t s : slots) {
        const std::uint32_t corner = corners[first[point] + s];
        sum += corner_angle[corner / 3][corner % 3] * face_normal[corner / 3];
      }
      const double length = sum.norm();
      Eigen::Vector3d n = length > 1e-12 ? Eigen::Vector3d(sum / length) : face_normal[t];
      if (n.squaredNorm() == 0.0) n = Eigen::Vector3d::UnitZ();
      here.push_back(Group{slots, static_cast<std::uint32_t>(out.positions_mm.size())});
      found = here.end() - 1;
      out.positions_mm.push_back(mesh.positions_mm[mesh.indices[c]]);
      out.normals.push_back(n.cast<float>());
    }
    met[point].emplace_back(direction, static_cast<std::size_t>(found - here.begin()));
    out.indices.push_back(found->index);
  }
  return out;
}

}  // namespace unfurl
