// Parametric CAD parts of the thesis's eight-rib six-bar prototype (ch. 3), its seven-bar ring
// (ch. 4) and its torsion-spring release (ch. 5: two-rib fixture, 48-rib antenna), built from its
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
  // the seven-bar ring's telescopic slider (thesis §4.2, docs/seven-bar.md): each stage's length,
  // short enough that the telescope folds between the joints' parts when the ribs are stowed
  double ring_stage_length_mm = 40;
  // the rib's upper edge passes this far above its hinge p6 at the root, so the hinge sits
  // inside the panel; its depth tapers linearly from the root to the tip
  double rib_edge_above_hinge_mm = 22;
  double rib_root_depth_mm = 90;
  double rib_tip_depth_mm = 25;

  // ch. 5 torsion-spring release (thesis §5.1-5.6, docs/torsion-spring.md). Each rib turns about
  // its hinge at this radius and height above the plate's (or hub drum's) top, our choice
  // matching the rope geometry of docs/torsion-spring.md §4. Note: 48 bays of about 45 mm
  // along the hinge axis need a hinge radius of about 345 mm; at 60 mm neighbouring bays overlap.
  double release_hinge_radius_mm = 60;
  double release_hinge_height_mm = 80;
  int release_ribs = 48;              // the antenna of §5.6; the fixture of §5.1 has two
  // the 48-rib antenna's hinges (§5.6): the bracket without the fixture's spar stub is 46 mm along
  // the hinge axis at its pins and 42 mm at its feet, 30 mm inside the hinge; 48 of them side by
  // side need 2 pi r / 48 >= 46 and 2 pi (r - 30) / 48 >= 42, so r >= 352 mm; we take 360
  // (47.1 and 43.2 mm). Its ribs (antenna48_*) are the fixture's rib shape about this hinge
  // radius, and its hub drum and feed are sized for it
  double release48_hinge_radius_mm = 360;
  // the upper edge (on the paraboloid when deployed) passes this far above the hinge at the root
  double release_edge_above_hinge_mm = 16;
  // the aluminium rib link (§5 item 1): hinge to its splice with the honeycomb rib
  double release_al_rib_length_mm = 250;
  double release_al_rib_thickness_mm = 12;
  // the honeycomb rib from the splice to the rim: depth tapers from root to tip
  double release_honeycomb_root_depth_mm = 30;
  double release_honeycomb_tip_depth_mm = 20;
  double mesh_button_pitch_mm = 150;  // §5.5 aluminium buttons along the upper edge
  // the torsion spring (§5.2): wire, mean coil, body length, straight arms, free arm angle
  double spring_wire_diameter_mm = 2;
  double spring_mean_diameter_mm = 27.5;
  double spring_body_length_mm = 12;
  double spring_arm_length_mm = 45;
  double spring_free_arm_angle_deg = 50;
  double spring_turns = 4;  // nominal; the body is wound to the turn that gives the arm angle
  // the two-rib fixture (§5.3): stainless base plate, ribs at azimuths 0 and 180 degrees
  double fixture_plate_length_mm = 700;
  double fixture_plate_width_mm = 300;
  double fixture_plate_thickness_mm = 10;
  // the ideal pulley on the axis this far above the hinges (docs/torsion-spring.md §4)
  double pulley_above_hinge_mm = 250;

  // the six-bar's rope-pulley base (thesis §3.4, App. A.2; docs/rope-pulley.md and the [rope]
  // table of scenes/six_bar.toml): fixed pulleys (one of them the motor's drum) at this radius
  // halfway between the bays, pitch radii, and the rope's plane above the plate's top
  double rope_fixed_radius_mm = 234.3;
  double fixed_pulley_radius_mm = 30;
  double slider_pulley_radius_mm = 10;
  double rope_height_mm = 25;
  // the latch (§3.4.1) holds the slider where the drive ends: theta1 = 9 deg/s * 8 s (App. A.3)
  double latch_theta1_deg = 72;
  // the seven-bar ring's universal joints (docs/seven-bar.md, the [ring] table of
  // scenes/seven_bar.toml) on the rib, in the rocker's frame: along it and off the panel's
  // mid-plane, far enough that the joint's 90-degree parts clear the 20 mm panel
  double ring_mount_distance_mm = 400;
  double ring_mount_offset_mm = 25;
  // the spar of the two-rib fixture (§5 item 2): a tube from each bracket's spar stub
  double spar_length_mm = 90;
};

// One generated part: `file_stem` names its file in assets/ (e.g. "bell_crank" -> bell_crank.glb).
struct GeneratedPart {
  std::string file_stem;
  // the body it is authored for: hub, bay, bell_crank, link_L2, slider, link_L4, rocker, rib (the
  // rib's own frame, mounted on the rocker as the scenes mount rib.glb), or
  // the seven-bar ring's ring_cross_a (and _b), ring_housing, ring_stage, ring_rod; for the
  // ch. 5 torsion-spring release release_rib (turning about the rib hinge, frame H),
  // release_bay (fixed, one per rib, frame H unrotated) and hub (frame W)
  std::string body;
  TriangleMesh mesh;
};

// The rib's upper edge in the rib's frame (origin at the hinge p6, x radially outward, y up), mm:
// deployed, it lies on the paraboloid z = r^2 / (4 f) lifted so that it passes
// rib_edge_above_hinge_mm above the hinge, at hinge radius r0 = p1_radius - C1 - C2.
double RibUpperEdgeY(const ThesisPartDimensions& dims, double x_mm);

// The ch. 5 rib's upper edge in the rib-hinge frame H (origin at the hinge, x radially outward
// along the deployed rib, y up, z = x cross y the hinge axis), mm: the paraboloid
// z = r^2 / (4 f) through a point release_edge_above_hinge_mm above the hinge at hinge radius
// r0 = release_hinge_radius_mm (the formula of RibUpperEdgeY at that hinge).
double ReleaseRibUpperEdgeY(const ThesisPartDimensions& dims, double x_mm);

// The six-bar's focus in W, mm: the paraboloid of RibUpperEdgeY continued to the axis, plus f.
double SixBarFocusZ(const ThesisPartDimensions& dims);

// The slider pin p3's deployed bay x, mm (negative, inside p1): the slider-crank at
// latch_theta1_deg, x = -(L0 cos theta1 + L2 cos theta2), L2 sin theta2 = L0 sin theta1 (thesis
// eq. 3.1 in the bay frame, docs/frames.md).
double LatchedSliderX(const ThesisPartDimensions& dims);

// The ch. 5 torsion spring's body turns: the nominal turns wound on to the nearest turn count at
// which tangential arms stand spring_free_arm_angle_deg apart (4 + 130/360 by default).
double SpringBodyTurns(const ThesisPartDimensions& dims);

// Builds every part. Deterministic; closed, outward-facing triangle meshes.
std::vector<GeneratedPart> BuildThesisParts(const ThesisPartDimensions& dims);

}  // namespace unfurl
