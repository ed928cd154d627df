// The knit mesh between neighbouring ribs as one triangle mesh: taut ruled ("flat") gores when
// deployed, gathered into pleats while the ribs close (docs/surface-accuracy.md, "Gores").
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh.h"

namespace unfurl {

// One rib's upper edge, where the mesh is attached: points in W (mm) from the hub end to the tip,
// the first and last being the mesh's attachment ends. Point j of every rib is the same place
// along the rib (a button, or a point between buttons).
struct RibEdge {
  std::vector<Eigen::Vector3d> p_WE;           // now
  std::vector<Eigen::Vector3d> p_WE_deployed;  // the same points with the antenna deployed
};

struct GoreSurfaceInput {
  // in azimuth order around the axis (either sense); each rib lies in a plane through the axis
  std::vector<RibEdge> ribs;
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();    // a point on the antenna's axis, mm
  Eigen::Vector3d axis_W = Eigen::Vector3d::UnitZ();  // the axis toward the focus (normalized here)
  bool closed_ring = true;  // a gore between the last rib and the first too
  SourceLoc loc;            // blamed in error messages
};

struct GoreSurfaceOptions {
  // the largest distance of a gathered cross-section from its chord, at any closure: it sets the
  // pleat count, so that the folds of a stowed antenna stay within its envelope (our choice:
  // 25 mm, against the 134 mm from the axis to the stowed 8-rib tip row; docs/surface-accuracy.md)
  double max_pleat_amplitude_mm = 25;
  int segments_per_pleat = 6;          // even, >= 2: each pleat's crest is a vertex
  double rib_half_thickness_mm = 10;   // the ribs are 20 mm panels (assets/thesis_parts.h)
  double rib_clearance_mm = 2;         // folds toward a rib's panel stay this much clear of it
  std::string mesh_name = "reflector_mesh";
};

// Where one gore's vertices are in the mesh, and how it was gathered.
struct GoreInfo {
  int rib_a = 0, rib_b = 0;  // from rib a (column 0) to rib b (the last column)
  int pleats = 1;            // k, odd, the same along the gore and at every closure
  int columns = 0;           // vertices across: k * segments_per_pleat + 1
  int rows = 0;              // vertices along: the ribs' edge points
  std::uint32_t first_vertex = 0;  // vertex (row j, column m) is first_vertex + j * columns + m
  double max_amplitude_mm = 0;     // largest distance of a cross-section vertex from its chord
};

struct GoreSurface {
  TriangleMesh mesh;  // all gores, in W; normals smooth within a gore, toward the focus side
  std::vector<GoreInfo> gores;
};

// The smallest odd k with k >= c_max / (2 a_max): k pleats of a cross-section c_max wide at rest,
// however far it closes, stay within a_max of its chord. Precondition: a_max > 0.
int PleatCount(double max_rest_width_mm, double max_amplitude_mm);

// Builds the gores between neighbouring ribs. Row j of the gore between ribs a and b joins
// p_a,j to p_b,j. Its rest width c is the deployed chord |p_b,j - p_a,j|; with the chord now d:
// - d >= c: a straight line (the gore is taut and ruled);
// - d < c: a wave of k half-sine pleats whose polyline is exactly c long, crests alternating to
//   the focus side and away from it, the first and last to the focus side (over the ribs' upper
//   edges), the others starting clear of the ribs' panels.
// Deterministic: the same input gives the same bytes. Throws InputError (at input.loc) for fewer
// than 2 ribs (3 for a closed ring), ribs with different or fewer than 2 points, deployed points
// that do not match, non-finite points, coincident neighbouring points, a zero axis, a rib on
// the axis, or options out of range.
GoreSurface BuildGoreSurface(const GoreSurfaceInput& input, const GoreSurfaceOptions& options = {});

}  // namespace unfurl
