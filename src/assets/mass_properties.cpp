// Mass properties by the divergence theorem: the mesh is a sum of signed tetrahedra from a
// reference point, each integrated in closed form (docs/torsion-spring.md, "Rib bodies").
#include "assets/mass_properties.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

namespace unfurl {
namespace {

// 1 g/cm^3 = 1e-3 kg / 1e3 mm^3
constexpr double kKgPerMm3PerGCm3 = 1e-6;

MassProperties Failed(MassStatus status, const std::string& warning) {
  MassProperties props;
  props.status = status;
  props.warning = warning;
  return props;
}

std::string Quote(const TriangleMesh& mesh) { return "mesh '" + mesh.name + "'"; }

}  // namespace

MassProperties ComputeMassProperties(const TriangleMesh& mesh, double density_g_cm3) {
  if (!(density_g_cm3 > 0) || !std::isfinite(density_g_cm3)) {
    std::ostringstream msg;
    msg << Quote(mesh) << ": density_g_cm3 must be positive, got " << density_g_cm3;
    return Failed(MassStatus::kBadDensity, msg.str());
  }
  const std::size_t triangles = mesh.triangle_count();
  if (triangles == 0 || mesh.indices.size() % 3 != 0) {
    return Failed(MassStatus::kEmpty, Quote(mesh) + ": no triangles, mass properties not valid");
  }
  for (std::uint32_t index : mesh.indices) {
    if (index >= mesh.positions_mm.size()) {
      return Failed(MassStatus::kEmpty, Quote(mesh) + ": a triangle index is out of range");
    }
  }

  // join vertices by exact position: flat-shaded meshes repeat a corner once per face
  std::map<std::array<float, 3>, std::uint32_t> welded_of;
  std::vector<std::uint32_t> weld(mesh.positions_mm.size());
  for (std::size_t v = 0; v < mesh.positions_mm.size(); ++v) {
    const Eigen::Vector3f& p = mesh.positions_mm[v];
    const std::array<float, 3> key{p.x(), p.y(), p.z()};
    const std::uint32_t next = static_cast<std::uint32_t>(welded_of.size());
    weld[v] = welded_of.emplace(key, next).first->second;
  }

  // every undirected edge must be used by exactly two triangles, once in each direction
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::array<int, 2>> uses;  // {a->b, b->a}
  for (std::size_t t = 0; t < triangles; ++t) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = weld[mesh.indices[3 * t + e]];
      const std::uint32_t b = weld[mesh.indices[3 * t + (e + 1) % 3]];
      if (a == b) continue;  // a degenerate triangle's collapsed edge
      std::array<int, 2>& count = uses[{std::min(a, b), std::max(a, b)}];
      ++count[a < b ? 0 : 1];
    }
  }
  int bad_edges = 0, misoriented = 0;
  for (const auto& [edge, count] : uses) {
    if (count[0] + count[1] != 2) {
      ++bad_edges;
    } else if (count[0] != 1) {
      ++misoriented;
    }
  }
  if (bad_edges > 0) {
    std::ostringstream msg;
    msg << Quote(mesh) << ": not closed: " << bad_edges
        << " edges not shared by exactly two triangles; mass properties not valid, use the given "
           "mass, centre of mass and inertia";
    MassProperties props = Failed(MassStatus::kOpenMesh, msg.str());
    props.bad_edges = bad_edges;
    return props;
  }
  if (misoriented > 0) {
    std::ostringstream msg;
    msg << Quote(mesh) << ": " << misoriented
        << " edges join triangles wound in opposite senses; mass properties not valid, use the "
           "given mass, centre of mass and inertia";
    return Failed(MassStatus::kInconsistent, msg.str());
  }

  // signed tetrahedra from a reference point inside the bounds (less cancellation than the
  // origin): volume det/6, first moment det/24 (a+b+c), second moment
  // det/120 (sum_i x_i x_i^T + (sum_i x_i)(sum_i x_i)^T) over the three vertices
  const Eigen::Vector3d p_ref = mesh.Bounds().center().cast<double>();
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of r r^T about p_ref
  for (std::size_t t = 0; t < triangles; ++t) {
    const Eigen::Vector3d a = mesh.positions_mm[mesh.indices[3 * t]].cast<double>() - p_ref;
    const Eigen::Vector3d b = mesh.positions_mm[mesh.indices[3 * t + 1]].cast<double>() - p_ref;
    const Eigen::Vector3d c = mesh.positions_mm[mesh.indices[3 * t + 2]].cast<double>() - p_ref;
    const double det = a.dot(b.cross(c));
    const Eigen::Vector3d sum = a + b + c;
    volume += det / 6.0;
    first += det / 24.0 * sum;
    const Eigen::Matrix3d outer =
        a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose();
    second += det / 120.0 * outer;
  }
  // a closed mesh's volume scale: a relative threshold, so tiny parts still pass
  const double extent = mesh.Bounds().diagonal().cast<double>().norm();
  if (!(volume > 1e-12 * extent * extent * extent)) {
    std::ostringstream msg;
    msg << Quote(mesh) << ": encloses " << volume
        << " mm^3 (zero, or inside out); mass properties not valid, use the given values";
    return Failed(MassStatus::kZeroVolume, msg.str());
  }

  MassProperties props;
  props.volume_mm3 = volume;
  const double density_kg_mm3 = density_g_cm3 * kKgPerMm3PerGCm3;
  props.mass_kg = density_kg_mm3 * volume;
  const Eigen::Vector3d p_refCm = first / volume;
  props.p_MCm_mm = p_ref + p_refCm;
  // second moment about Cm, then I = tr(S) 1 - S
  const Eigen::Matrix3d second_Cm = second - volume * p_refCm * p_refCm.transpose();
  props.I_Cm_kgmm2 =
      density_kg_mm3 * (second_Cm.trace() * Eigen::Matrix3d::Identity() - second_Cm);
  return props;
}

Eigen::Matrix3d InertiaAboutPoint(const MassProperties& props, const Eigen::Vector3d& p_MP_mm) {
  const Eigen::Vector3d d = p_MP_mm - props.p_MCm_mm;
  const Eigen::Matrix3d shift = d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose();
  return props.I_Cm_kgmm2 + props.mass_kg * shift;
}

double InertiaAboutAxis(const MassProperties& props, const Eigen::Vector3d& p_MP_mm,
                        const Eigen::Vector3d& axis_M) {
  const Eigen::Vector3d n = axis_M.normalized();
  return n.dot(InertiaAboutPoint(props, p_MP_mm) * n);
}

}  // namespace unfurl
