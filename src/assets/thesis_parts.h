// Parametric CAD parts of the thesis's eight-rib six-bar prototype (ch. 3), built from its
// dimensions, each in the frame of the body it rides on (see docs/frames.md).
#pragma once

#include <string>
#include <vector>

#include "core/mesh.h"

namespace unfurl {

// The dimensions the parts are built from, millimetres and degrees. Defaults are the thesis's.
struct ThesisPartDimensions {
  // six-bar links (thesis Fig. 3.2)
  double L0_mm = 60, L1_mm = 175, L2_mm = 70, L4_mm = 210, L5_mm = 150;
  double C1_mm = 70, C2_mm = 130, C4_mm = 200;
  double gamma_deg = 70;
  // hub and layout (our choices, docs/frames.md): p1 at radius 270, 50 above the plate's top;
  // the rib hinge p6 therefore at radius 270 - C3 = 70 and height 50 + C4 = 250
  int ribs = 8;
  double base_plate_diameter_mm = 560;
  double base_plate_thickness_mm = 12;
  double p1_radius_mm = 270;
  double p1_height_mm = 50;
  double azimuth0_deg = 22.5;  // rib 0's radial plane, from +x toward +y; rib k at + k * 360 / ribs
  // rib: honeycomb panel in its radial plane whose upper edge lies on the paraboloid
  // z = r^2 / (4 f) when deployed
  double focal_length_mm = 1600;
  double rim_radius_mm = 1200;
  double rib_thickness_mm = 20;
  // the seven-bar ring's telescopic slider (thesis §4.2, docs/seven-bar.md): each stage's length
  double ring_stage_length_mm = 80;
  // the rib's upper edge passes this far above its hinge p6 at the root, so the hinge sits
  // inside the panel; its depth tapers linearly from the root to the tip
  double rib_edge_above_hinge_mm = 22;
  double rib_root_depth_mm = 90;
  double rib_tip_depth_mm = 25;
};

// One generated part: `file_stem` names its file in assets/ (e.g. "bell_crank" -> bell_crank.glb).
struct GeneratedPart {
  std::string file_stem;
  // the body it is authored for: hub, bay, bell_crank, link_L2, slider, link_L4, rocker, rib, or
  // the seven-bar ring's ring_cross_a (and _b), ring_housing, ring_stage, ring_rod
  std::string body;
  TriangleMesh mesh;
};

// The rib's upper edge in the rib's frame (origin at the hinge p6, x radially outward, y up), mm:
// deployed, it lies on the paraboloid z = r^2 / (4 f) lifted so that it passes
// rib_edge_above_hinge_mm above the hinge, at hinge radius r0 = p1_radius - C1 - C2.
double RibUpperEdgeY(const ThesisPartDimensions& dims, double x_mm);

// Builds every part. Deterministic; closed, outward-facing triangle meshes.
std::vector<GeneratedPart> BuildThesisParts(const ThesisPartDimensions& dims);

}  // namespace unfurl
