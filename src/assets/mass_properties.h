// Mass, centre of mass and inertia tensor of a closed triangle mesh by the divergence theorem,
// for the rib bodies of the torsion-spring release (thesis §5.2, issue 4 item 1).
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/mesh.h"

namespace unfurl {

enum class MassStatus {
  kOk,
  kBadDensity,     // density not positive and finite
  kEmpty,          // no triangles, or an index out of range
  kOpenMesh,       // an edge not shared by exactly two triangles: no enclosed volume
  kInconsistent,   // closed, but neighbouring triangles wound in opposite senses
  kZeroVolume,     // closed and consistent, but encloses no volume (or is inside out)
};

// The outcome as a value. Only when ok() are the numbers valid; otherwise they are zero and
// `warning` says why, so that the caller falls back to given values (the scene's mass, centre of
// mass and inertia), never to a wrong inertia silently.
struct MassProperties {
  MassStatus status = MassStatus::kOk;
  std::string warning;           // empty when ok: "mesh 'rib': not closed: 4 edges ..."
  double volume_mm3 = 0;
  double mass_kg = 0;
  Eigen::Vector3d p_MCm_mm = Eigen::Vector3d::Zero();  // centre of mass Cm in the mesh frame M
  // inertia tensor about Cm, axes of M, kg mm^2 (I = integral of rho (|r|^2 1 - r r^T) dV)
  Eigen::Matrix3d I_Cm_kgmm2 = Eigen::Matrix3d::Zero();
  int bad_edges = 0;             // edges not shared by exactly two triangles (kOpenMesh)
  bool ok() const { return status == MassStatus::kOk; }
};

// Mass properties of `mesh` (positions in mm, frame M) of uniform density `density_g_cm3`
// (g/cm^3; aluminium 6061: 2.7, thesis §3.4.2) -> kg, mm, kg mm^2. Vertices are joined by exact
// position before the edges are counted, so a mesh split for flat shading (MeshBuilder) still
// counts as closed. An outward-facing closed mesh has positive volume; an inside-out one is
// kZeroVolume. Never throws.
MassProperties ComputeMassProperties(const TriangleMesh& mesh, double density_g_cm3);

// Parallel-axis shift: the inertia tensor about a point P from the one about the centre of mass,
// I_P = I_Cm + m (|d|^2 1 - d d^T), d = p_MP - p_MCm (mm). kg mm^2.
Eigen::Matrix3d InertiaAboutPoint(const MassProperties& props, const Eigen::Vector3d& p_MP_mm);

// Moment of inertia about the axis through p_MP_mm along `axis_M` (any length > 0), kg mm^2:
// n^T I_P n. For a rib, the hinge axis (thesis §5.2: the rib turns about its hinge at the hub).
double InertiaAboutAxis(const MassProperties& props, const Eigen::Vector3d& p_MP_mm,
                        const Eigen::Vector3d& axis_M);

}  // namespace unfurl
