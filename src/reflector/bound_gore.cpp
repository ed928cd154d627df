// Binding a user's gore mesh to the gore grid and deforming it (bound_gore.h).
#include "reflector/bound_gore.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace unfurl {

namespace {

// The grid of one gore: rows along the ribs, columns across, positions and normals.
struct Grid {
  const GoreSurface* surface = nullptr;
  GoreInfo info;
  Eigen::Vector3d P(int j, int m) const {
    return surface->mesh.positions_mm[info.first_vertex + static_cast<std::uint32_t>(j * info.columns + m)].cast<double>();
  }
  Eigen::Vector3d N(int j, int m) const {
    return surface->mesh.normals[info.first_vertex + static_cast<std::uint32_t>(j * info.columns + m)].cast<double>();
  }
  // bilinear in the cell holding (row, column), clamped to the grid
  void Eval(double row, double column, Eigen::Vector3d* p, Eigen::Vector3d* n, Eigen::Vector3d* d_row,
            Eigen::Vector3d* d_column) const {
    const int j = std::clamp(static_cast<int>(std::floor(row)), 0, info.rows - 2);
    const int m = std::clamp(static_cast<int>(std::floor(column)), 0, info.columns - 2);
    const double a = row - j, b = column - m;
    const Eigen::Vector3d p00 = P(j, m), p01 = P(j, m + 1), p10 = P(j + 1, m), p11 = P(j + 1, m + 1);
    *p = (1 - a) * ((1 - b) * p00 + b * p01) + a * ((1 - b) * p10 + b * p11);
    if (d_row != nullptr) *d_row = (1 - b) * (p10 - p00) + b * (p11 - p01);
    if (d_column != nullptr) *d_column = (1 - a) * (p01 - p00) + a * (p11 - p10);
    if (n != nullptr) {
      *n = ((1 - a) * ((1 - b) * N(j, m) + b * N(j, m + 1)) + a * ((1 - b) * N(j + 1, m) + b * N(j + 1, m + 1)))
               .normalized();
    }
  }
};

Grid GridOf(const GoreSurface& surface, int gore) {
  Grid g;
  g.surface = &surface;
  g.info = surface.gores[static_cast<std::size_t>(gore)];
  return g;
}

}  // namespace

BoundGore BindGoreMesh(const TriangleMesh& gore_W, const GoreSurface& deployed, int gore_index,
                       const SourceLoc& loc) {
  if (gore_W.positions_mm.empty() || gore_W.indices.empty()) throw InputError(loc, "the gore mesh has no triangles");
  if (gore_index < 0 || gore_index >= static_cast<int>(deployed.gores.size())) {
    throw InputError(loc, "gore " + std::to_string(gore_index) + " is not one of the " +
                              std::to_string(deployed.gores.size()) + " gores");
  }
  const Grid grid = GridOf(deployed, gore_index);
  BoundGore bound;
  bound.mesh = gore_W;
  for (std::size_t v = 0; v < gore_W.positions_mm.size(); ++v) {
    const Eigen::Vector3d p = gore_W.positions_mm[v].cast<double>();
    if (!p.allFinite()) throw InputError(loc, "the gore mesh's vertex " + std::to_string(v) + " is not finite");
    // start from the nearest grid vertex, then Gauss-Newton on the bilinear patches
    double best = std::numeric_limits<double>::infinity();
    double row = 0, column = 0;
    for (int j = 0; j < grid.info.rows; ++j) {
      for (int m = 0; m < grid.info.columns; ++m) {
        const double d = (grid.P(j, m) - p).squaredNorm();
        if (d < best) best = d, row = j, column = m;
      }
    }
    for (int iteration = 0; iteration < 20; ++iteration) {
      Eigen::Vector3d s, dr, dc;
      grid.Eval(row, column, &s, nullptr, &dr, &dc);
      Eigen::Matrix<double, 3, 2> J;
      J.col(0) = dr;
      J.col(1) = dc;
      const Eigen::Vector2d step = (J.transpose() * J).ldlt().solve(J.transpose() * (p - s));
      row = std::clamp(row + step.x(), 0.0, grid.info.rows - 1.0);
      column = std::clamp(column + step.y(), 0.0, grid.info.columns - 1.0);
      if (step.norm() < 1e-10) break;
    }
    Eigen::Vector3d s, n;
    grid.Eval(row, column, &s, &n, nullptr, nullptr);
    const Eigen::Vector3d off = p - s;
    const double offset = off.dot(n);
    // what the normal offset does not explain lies beyond the grid's edge
    if ((off - offset * n).norm() > 1.0) ++bound.outside;
    bound.coords.push_back({row, column, offset});
    bound.max_offset_mm = std::max(bound.max_offset_mm, std::abs(offset));
  }
  return bound;
}

TriangleMesh DeformBoundGore(const BoundGore& bound, const GoreSurface& now) {
  TriangleMesh out;
  out.name = bound.mesh.name.empty() ? "reflector_gore" : bound.mesh.name;
  const std::size_t n = bound.coords.size();
  for (std::size_t g = 0; g < now.gores.size(); ++g) {
    const Grid grid = GridOf(now, static_cast<int>(g));
    const std::uint32_t base = static_cast<std::uint32_t>(out.positions_mm.size());
    for (const GoreCoord& c : bound.coords) {
      Eigen::Vector3d s, normal;
      grid.Eval(c.row, c.column, &s, &normal, nullptr, nullptr);
      out.positions_mm.push_back((s + c.offset_mm * normal).cast<float>());
    }
    for (const std::uint32_t i : bound.mesh.indices) out.indices.push_back(base + i);
  }
  // area-weighted normals of the deformed triangles (a vertex in none keeps the user's)
  std::vector<Eigen::Vector3d> sum(out.positions_mm.size(), Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3) {
    const std::uint32_t a = out.indices[t], b = out.indices[t + 1], c = out.indices[t + 2];
    const Eigen::Vector3d e = (out.positions_mm[b] - out.positions_mm[a]).cast<double>();
    const Eigen::Vector3d f = (out.positions_mm[c] - out.positions_mm[a]).cast<double>();
    const Eigen::Vector3d face = e.cross(f);
    sum[a] += face, sum[b] += face, sum[c] += face;
  }
  for (std::size_t v = 0; v < sum.size(); ++v) {
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    if (sum[v].norm() > 1e-12) {
      normal = sum[v].normalized();
    } else if (!bound.mesh.normals.empty()) {
      normal = bound.mesh.normals[v % n].cast<double>();
    }
    out.normals.push_back(normal.cast<float>());
  }
  return out;
}

}  // namespace unfurl
