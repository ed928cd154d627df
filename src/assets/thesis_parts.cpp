// The thesis's six-bar prototype (ch. 3, Figs. 3.2 and 3.4-3.6) and its torsion-spring release
// (ch. 5) as parametric parts, each in its body's frame (docs/frames.md). Sizes not given by the
// thesis are ours and named below.
#include "assets/thesis_parts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>

#include "assets/mesh_builder.h"
#include "assets/outline.h"

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kTurn = 48;  // arc segments per full turn: 7.5 degrees, well under the crease angle

// pins and the holes they pass through
constexpr double kPinRadius = 5.0;
constexpr double kHoleRadius = 5.3;
constexpr int kPinSegments = 24;

// the layers of docs/frames.md, along the bay's z
constexpr double kRockerZ0 = 10, kRockerZ1 = 18;
constexpr double kCouplerZ0 = 20, kCouplerZ1 = 28;
constexpr double kCrankZ0 = 30, kCrankZ1 = 38;
constexpr double kRodZ0 = 40, kRodZ1 = 48;
constexpr double kSliderZ = 44;
constexpr double kSliderZ0 = kRodZ0 - 6, kSliderZ1 = kRodZ1 + 6;  // the slider block's faces

// the hub's column: slim enough that a rib's root (within kRibRootRadius of its hinge, 70 mm
// from the axis) swings clear of it, and of the neighbouring bays' clevis cheeks
constexpr double kColumnRadius = 40;
constexpr double kRibRootRadius = 24.5;

const Eigen::Isometry3d kIdentity = Eigen::Isometry3d::Identity();

double Rad(double deg) { return deg * kPi / 180.0; }

// A frame in a radial plane at `azimuth_rad`: origin at (radius, height) of that plane,
// x = e_r, y = e_z, z = x cross y = -e_theta (the bay frame's axes, docs/frames.md).
Eigen::Isometry3d RadialFrame(double azimuth_rad, double radius_mm, double height_mm) {
  const Eigen::Vector3d e_r(std::cos(azimuth_rad), std::sin(azimuth_rad), 0);
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = e_r;
  X.linear().col(1) = e_z;
  X.linear().col(2) = e_r.cross(e_z);
  X.translation() = radius_mm * e_r + height_mm * e_z;
  return X;
}

Ring Hole(const Eigen::Vector2d& center_mm) {
  return Reversed(CircleRing(center_mm, kHoleRadius, kPinSegments));
}

void AddPin(const Eigen::Vector2d& center_mm, double z0_mm, double z1_mm,
            const Eigen::Isometry3d& X_ML, MeshBuilder* builder) {
  builder->AddCylinder(center_mm, kPinRadius, z0_mm, z1_mm, kPinSegments, X_ML);
}

// a plate rounded round the point `top` with `radius_mm`, standing on the line y = bottom_y
// between x0 and x1 (a clevis cheek, a bracket)
Outline Tombstone(const Eigen::Vector2d& top, double radius_mm, double bottom_y, double x0,
                  double x1) {
  Ring points = CircleRing(top, radius_mm, kTurn);
  points.emplace_back(x0, bottom_y);
  points.emplace_back(x1, bottom_y);
  Outline outline;
  outline.outer = ConvexHull(points);
  return outline;
}

// a straight link from its origin joint to (length, 0) with a hole at each joint
Outline StraightLink(double length_mm, double half_width_mm, double r0_mm, double r1_mm) {
  Outline outline;
  outline.outer = LinkRing(length_mm, half_width_mm, r0_mm, r1_mm, kTurn);
  outline.holes = {Hole({0, 0}), Hole({length_mm, 0})};
  return outline;
}

// body hub, frame W: the base plate, top face at z = 0
TriangleMesh BasePlate(const ThesisPartDimensions& d) {
  const double r = d.base_plate_diameter_mm / 2;
  Outline plate;
  plate.outer = CircleRing({0, 0}, r, 128);
  // bolt holes midway between bays, clear of the bays' guides and crank mounts
  for (int k = 0; k < d.ribs; ++k) {
    const double a = Rad(d.azimuth0_deg) + kPi * (2 * k - 1) / d.ribs;
    plate.holes.push_back(Reversed(CircleRing((r - 25) * Eigen::Vector2d(std::cos(a), std::sin(a)),
                                              6, kPinSegments)));
  }
  MeshBuilder b;
  b.AddPrism(plate, -d.base_plate_thickness_mm, 0, kIdentity);
  return b.Build("base_plate");
}

// body hub, frame W: the central column and a clevis at each rib's hinge p6
TriangleMesh Hub(const ThesisPartDimensions& d, double azimuth0_rad) {
  const double r6 = d.p1_radius_mm - d.C1_mm - d.C2_mm;
  const double h6 = d.p1_height_mm + d.C4_mm;
  const double half_t = d.rib_thickness_mm / 2;
  MeshBuilder b;
  // flange on the plate, column, cap
  b.AddCylinder({0, 0}, kColumnRadius + 20, 0, 10, 64, kIdentity);
  b.AddCylinder({0, 0}, kColumnRadius, 0, h6 + 30, 64, kIdentity);
  b.AddCylinder({0, 0}, kColumnRadius + 4, h6 + 30, h6 + 38, 64, kIdentity);
  // each clevis straddles the rib panel and the rocker beside it (z from -half_t to kRockerZ1);
  // the cheeks run back into the column and hold the hinge pin
  const double cheek_r = 14;
  const double inner_x = -(r6 - 28);  // 28 mm from the axis: inside the column
  for (int k = 0; k < d.ribs; ++k) {
    const Eigen::Isometry3d X_WH = RadialFrame(azimuth0_rad + 2 * kPi * k / d.ribs, r6, h6);
    Outline cheek;
    cheek.outer = {{inner_x, -cheek_r}};
    AppendArc({0, 0}, cheek_r, -kPi / 2, kPi / 2, kTurn, &cheek.outer);
    cheek.outer.emplace_back(inner_x, cheek_r);
    b.AddPrism(cheek, -half_t - 6, -half_t - 1, X_WH);
    b.AddPrism(cheek, kRockerZ1 + 1, kRockerZ1 + 6, X_WH);
    AddPin({0, 0}, -half_t - 7, kRockerZ1 + 7, X_WH, &b);
  }
  return b.Build("hub");
}

// body bay, origin p1: a clevis bracket on the plate holding the bell crank's pivot pin
TriangleMesh CrankMount(const ThesisPartDimensions& d) {
  const double plate_y = -d.p1_height_mm;
  MeshBuilder b;
  // a foot on the plate, kept inside the plate's rim (p1 is 10 mm inside it)
  b.AddBox({-24, plate_y, kCrankZ0 - 12}, {4, plate_y + 10, kCrankZ1 + 12}, kIdentity);
  const Outline cheek = Tombstone({0, 0}, 10, plate_y + 8, -20, 4);
  b.AddPrism(cheek, kCrankZ0 - 10, kCrankZ0 - 1, kIdentity);
  b.AddPrism(cheek, kCrankZ1 + 1, kCrankZ1 + 10, kIdentity);
  AddPin({0, 0}, kCrankZ0 - 11, kCrankZ1 + 11, kIdentity, &b);
  return b.Build("crank_mount");
}

// body bay, origin p1: the slider's rail, radially along the plate under the slider's layer.
// The slider's pin p3 moves outward from bay x = -(L0 + L2) (stowed, -130) to about -59
// (deployed); the rail covers that travel plus the slider block's 50 mm.
TriangleMesh LinearGuide(const ThesisPartDimensions& d) {
  const double plate_y = -d.p1_height_mm;
  const double x_in = -(d.L0_mm + d.L2_mm) - 52;
  MeshBuilder b;
  b.AddBox({x_in, plate_y, kSliderZ - 16}, {-28, plate_y + 4, kSliderZ + 16}, kIdentity);
  b.AddBox({x_in + 4, plate_y + 4, kSliderZ - 8}, {-32, plate_y + 14, kSliderZ + 8}, kIdentity);
  return b.Build("linear_guide");
}

// body slider, origin p3: a block riding on the rail with a fork round the rod's end. Its
// cheeks are 5 thick, so that the block ends 54 off the bay plane, clear of the fixed pulleys'
// flanges (34 round centres 89.7 off the plane, docs/rope-pulley.md) when deployed.
TriangleMesh Slider(const ThesisPartDimensions& d) {
  const double rail_top_y = -d.p1_height_mm + 14;
  MeshBuilder b;
  b.AddBox({-25, rail_top_y, kSliderZ0}, {25, -12, kSliderZ1}, kIdentity);
  const Outline cheek = Tombstone({0, 0}, 11, -14, -11, 11);
  b.AddPrism(cheek, kSliderZ0, kRodZ0 - 1, kIdentity);
  b.AddPrism(cheek, kRodZ1 + 1, kSliderZ1, kIdentity);
  AddPin({0, 0}, kSliderZ0 - 1, kSliderZ1 + 1, kIdentity, &b);
  return b.Build("slider");
}

// body bell_crank, origin p1: one plate, the L0 arm along x to p2 and the L1 arm at -gamma to p4
TriangleMesh BellCrank(const ThesisPartDimensions& d) {
  const double b_rad = -Rad(d.gamma_deg);
  const Eigen::Vector2d p4 = d.L1_mm * Eigen::Vector2d(std::cos(b_rad), std::sin(b_rad));
  Outline crank;
  crank.outer = TwoArmRing(0, d.L0_mm, b_rad, d.L1_mm, 7, 14, 11, kTurn);
  crank.holes = {Hole({0, 0}), Hole({d.L0_mm, 0}), Hole(p4)};
  MeshBuilder b;
  b.AddPrism(crank, kCrankZ0, kCrankZ1, kIdentity);
  return b.Build("bell_crank");
}

// body link_L2, origin p2: the slider-crank's connecting rod, with the pin it shares with the crank
TriangleMesh LinkL2(const ThesisPartDimensions& d) {
  MeshBuilder b;
  b.AddPrism(StraightLink(d.L2_mm, 7, 11, 11), kRodZ0, kRodZ1, kIdentity);
  AddPin({0, 0}, kCrankZ0 - 1, kRodZ1 + 1, kIdentity, &b);
  return b.Build("link_L2");
}

// body link_L4, origin p4: the four-bar's coupler, with the pin it shares with the crank at p4
TriangleMesh LinkL4(const ThesisPartDimensions& d) {
  MeshBuilder b;
  b.AddPrism(StraightLink(d.L4_mm, 8, 11, 11), kCouplerZ0, kCouplerZ1, kIdentity);
  AddPin({0, 0}, kCouplerZ0 - 1, kCrankZ1 + 1, kIdentity, &b);
  return b.Build("link_L4");
}

// the rocker's bolts through the rib's inserts (§3.4), along the rocker clear of its bosses
constexpr std::array<double, 2> kRibBoltX = {45, 100};
constexpr double kRibBoltRadius = 3, kRibBoltHoleRadius = 3.2;

// body rocker, origin p6: the four-bar's output link, with the pin it shares with the coupler at
// p5 and the holes of the bolts that hold the rib
TriangleMesh Rocker(const ThesisPartDimensions& d) {
  Outline rocker = StraightLink(d.L5_mm, 9, 12, 11);
  for (const double x : kRibBoltX) {
    rocker.holes.push_back(Reversed(CircleRing({x, 0}, kRibBoltHoleRadius, kPinSegments)));
  }
  MeshBuilder b;
  b.AddPrism(rocker, kRockerZ0, kRockerZ1, kIdentity);
  AddPin({d.L5_mm, 0}, kRockerZ0 + 0.5, kCouplerZ1 + 1, kIdentity, &b);
  return b.Build("rocker");
}

// body rib, origin p6: the honeycomb panel, its upper edge on the paraboloid when deployed, its
// root rounded about the hinge, a bonded insert (boss) at the hinge and the hole at its centre of
// gravity that the zero-gravity fixture hangs it from (thesis §3.5)
TriangleMesh Rib(const ThesisPartDimensions& d) {
  const double r0 = d.p1_radius_mm - d.C1_mm - d.C2_mm;
  const double x_tip = d.rim_radius_mm - r0;
  const double half_t = d.rib_thickness_mm / 2;
  auto depth = [&](double x) {
    return d.rib_root_depth_mm + (d.rib_tip_depth_mm - d.rib_root_depth_mm) * x / x_tip;
  };
  auto lower = [&](double x) { return RibUpperEdgeY(d, x) - depth(x); };

  // where the upper edge meets the root's arc about the hinge
  double lo = -kRibRootRadius, hi = 0;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    const double y = RibUpperEdgeY(d, mid);
    (mid * mid + y * y > kRibRootRadius * kRibRootRadius ? lo : hi) = mid;
  }
  const double x_root = hi;
  const double chamfer_x = 35;
  const double step = 10;

  // counter-clockwise: lower edge outward, tip, upper edge inward, root arc, chamfer
  Outline panel;
  Ring& ring = panel.outer;
  ring.emplace_back(chamfer_x, lower(chamfer_x));
  for (double x = std::floor(chamfer_x / step + 1) * step; x < x_tip - 1; x += step) {
    ring.emplace_back(x, lower(x));
  }
  ring.emplace_back(x_tip, lower(x_tip));
  ring.emplace_back(x_tip, RibUpperEdgeY(d, x_tip));
  for (double x = std::floor((x_tip - 1) / step) * step; x > x_root + 1; x -= step) {
    ring.emplace_back(x, RibUpperEdgeY(d, x));
  }
  ring.emplace_back(x_root, RibUpperEdgeY(d, x_root));
  AppendArc({0, 0}, kRibRootRadius, std::atan2(RibUpperEdgeY(d, x_root), x_root), Rad(250), kTurn,
            &ring);
  const double x_cg = 0.37 * x_tip;
  panel.holes = {Hole({0, 0}), Reversed(CircleRing({x_cg, lower(x_cg) + depth(x_cg) / 2}, 8, 32))};

  MeshBuilder b;
  b.AddPrism(panel, -half_t, half_t, kIdentity);
  // the insert stands proud on the -z face only: the rocker lies flat on the +z face
  Outline insert;
  insert.outer = CircleRing({0, 0}, 14, kTurn);
  insert.holes = {Hole({0, 0})};
  b.AddPrism(insert, -half_t - 0.8, half_t - 0.5, kIdentity);
  return b.Build("rib");
}

// The seven-bar ring's parts (thesis §4.2: "90 degree parts", base for mounting the linear
// guide, slider mounting part, revolute pins in aluminium 6061-T6; linear guide and slider in
// stainless steel), in the frames of docs/seven-bar.md: a spider's x along its first axis (u1 or
// u4) and y along n; the housing's and rod's x along the leg d (from A to B), y along n. Each U
// joint is a spider whose trunnions turn in two 90-degree parts: one bonded to the rib, its ears
// either side of the spider along u1, and one on the leg, its ears either side along n. Ears on
// the rib stand |u1| 6.5..10.5 from the centre and reach 6 from the u1 axis, ears on the leg
// |n| 6.5..10.5 and 4.5 from the n axis, so neither pair can meet the other at any angle.
const Eigen::Isometry3d kZToX(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()));
const Eigen::Isometry3d kZToY(Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX()));
// an outline drawn in a frame's (x, z) plane and extruded along its y: L's (x, y, z) is M's (x, -z, y)
const Eigen::Isometry3d kXZPlane(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()));

constexpr double kSpiderHalf = 4.5;       // the spider's cube
constexpr double kTrunnionRadius = 2.5;   // its four revolute pins
constexpr double kEarIn = 6.5, kEarOut = 10.5;
// where the guide starts past A and the rod ends short of B along the leg (the telescope's
// stages are spread between these; animate/antenna_animation.cpp draws them so)
constexpr double kRingStageInset = 15;

// ears either side of the joint along y, |y| from kEarIn to kEarOut, drawn in the (x, z) plane
// of the joint's frame J (placed in M by X_MJ), each with the trunnion's hole at J's origin
void AddEarPair(Outline ear, const Eigen::Isometry3d& X_MJ, MeshBuilder* builder) {
  ear.holes.push_back(Reversed(CircleRing({0, 0}, kTrunnionRadius + 0.1, kPinSegments)));
  builder->AddPrism(ear, -kEarOut, -kEarIn, X_MJ * kXZPlane);
  builder->AddPrism(ear, kEarIn, kEarOut, X_MJ * kXZPlane);
}

// body ring_cross_a or ring_cross_b: the universal joint's spider (the revolute pins), a cube with
// trunnions along x (u1 or u4), reaching 1 mm past the rib's ears, and along y (n), 1.5 mm past the
// leg's
TriangleMesh RingSpider() {
  MeshBuilder b;
  b.AddBox(Eigen::Vector3d::Constant(-kSpiderHalf), Eigen::Vector3d::Constant(kSpiderHalf), kIdentity);
  b.AddCylinder({0, 0}, kTrunnionRadius, -kEarOut - 1, kEarOut + 1, kPinSegments, kZToX);
  b.AddCylinder({0, 0}, kTrunnionRadius, -kEarOut - 1.5, kEarOut + 1.5, kPinSegments, kZToY);
  return b.Build("ring_spider");
}

// body rocker (the ring's rib frame, docs/seven-bar.md): the 90-degree part on the rib at loop
// k's A, ring_mount_distance_mm along the rocker and ring_mount_offset_mm off the panel's -z face
// side: a plate bonded to the face (0.5 mm into it) and two ears holding the u1 trunnions. Turned
// 180 degrees about x it is the part at B on the +z face (the part is symmetric in y).
TriangleMesh RingRibBracket(const ThesisPartDimensions& d) {
  const double x_a = d.ring_mount_distance_mm, z_a = -d.ring_mount_offset_mm;
  const double face = -d.rib_thickness_mm / 2;
  MeshBuilder b;
  b.AddBox({x_a - 12, -kEarOut - 0.5, face - 4.5}, {x_a + 12, kEarOut + 0.5, face + 0.5}, kIdentity);
  // each ear round the trunnion at A, reaching into the plate
  const Eigen::Isometry3d X_MA(Eigen::Translation3d(x_a, 0, z_a));
  AddEarPair(Tombstone({0, 0}, 6, face - 4 - z_a, -8, 8), X_MA, &b);
  return b.Build("ring_rib_bracket");
}

// body ring_housing or (turned 180 degrees about y) ring_rod: the 90-degree part on the leg, ears
// round the spider's n trunnions joined by a base square to the leg
TriangleMesh RingYoke() {
  Outline ear;
  Ring hull = CircleRing({0, 0}, 4.5, kTurn);
  hull.emplace_back(10, -4.5);
  hull.emplace_back(10, 4.5);
  ear.outer = ConvexHull(hull);
  MeshBuilder b;
  AddEarPair(ear, kIdentity, &b);
  b.AddBox({8.5, -kEarOut, -4.2}, {11.5, kEarOut, 4.2}, kIdentity);
  return b.Build("ring_yoke");
}

// a square tube along x from x0 to x1: outer and inner half-widths
void AddSquareTube(double outer_mm, double inner_mm, double x0_mm, double x1_mm, MeshBuilder* b) {
  Outline tube;
  tube.outer = RectangleRing({-outer_mm, -outer_mm}, {outer_mm, outer_mm});
  tube.holes = {Reversed(RectangleRing({-inner_mm, -inner_mm}, {inner_mm, inner_mm}))};
  b->AddPrism(tube, x0_mm, x1_mm, kZToX);
}

// body ring_housing: the base for mounting the linear guide, a plate on the yoke's base with a
// collar round the guide
TriangleMesh RingGuideBase() {
  MeshBuilder b;
  b.AddBox({11.3, -9.5, -9.5}, {15.5, 9.5, 9.5}, kIdentity);
  AddSquareTube(9, 7.05, 15.3, 19, &b);
  return b.Build("ring_guide_base");
}

// body ring_housing: the linear guide, a square tube from kRingStageInset past A along the leg
TriangleMesh RingHousing(const ThesisPartDimensions& d) {
  MeshBuilder b;
  AddSquareTube(7, 5.7, kRingStageInset, kRingStageInset + d.ring_stage_length_mm, &b);
  return b.Build("ring_housing");
}

// the telescope's middle stages, drawn between guide and rod (they carry no joint of their own)
TriangleMesh RingStage(const ThesisPartDimensions& d) {
  MeshBuilder b;
  AddSquareTube(5.5, 4.3, 0, d.ring_stage_length_mm, &b);
  return b.Build("ring_stage");
}

// body ring_rod: the slider's last stage, from kRingStageInset short of B back along the leg
TriangleMesh RingRod(const ThesisPartDimensions& d) {
  MeshBuilder b;
  b.AddCylinder({0, 0}, 4, -kRingStageInset - d.ring_stage_length_mm, -kRingStageInset + 1, 24, kZToX);
  return b.Build("ring_rod");
}

// body ring_rod: the slider mounting part, a plate between the rod and the yoke at B, bolted at
// its corners outside the stages' section
TriangleMesh RingSliderMount() {
  MeshBuilder b;
  b.AddBox({-15.5, -9.5, -9.5}, {-11.3, 9.5, 9.5}, kIdentity);
  for (const double y : {-7.8, 7.8}) {
    for (const double z : {-7.8, 7.8}) b.AddCylinder({-z, y}, 1.6, -16.5, -15.3, 12, kZToX);
  }
  return b.Build("ring_slider_mount");
}

// ---- chapter 5: the torsion-spring release (two-rib fixture, 48-rib antenna) ----
//
// Frames. Rib parts (body release_rib) are authored in the rib-hinge frame H: origin on the
// hinge axis, x radially outward along the deployed rib, y up (the antenna axis), z = x cross y
// (the hinge axis, -e_theta). The rib turns about z: deployed as authored, stowed +90 degrees.
// Per-rib fixed parts (body release_bay) use H's axes, unrotated. Hub parts (body hub) are in W,
// z up, origin at the top centre of the fixture's base plate or of the antenna's hub drum; each
// hinge sits at radius release_hinge_radius_mm (60) and release_hinge_height_mm (80) above it.
//
// Layers along H's z (the hinge axis), mm:
//   bracket cheek -14 .. -8 | aluminium rib -6 .. 6 (honeycomb rib -10 .. 10) |
//   spring wire 8 .. 20 (rib arm at z 9, fixed arm at z 19) | bracket cheek 22 .. 28

constexpr double kGridMm = 4096.0;  // MeshBuilder's grid
constexpr double kMandrelRadius = 10;       // under the 22 mm the wound coil allows (docs §2)
constexpr double kMandrelBoreRadius = 10.2;
constexpr double kAlRibBossRadius = 21;
constexpr double kBracketCheekZ0 = -14, kBracketCheekZ1 = -8;
constexpr double kBracketCheek2Z0 = 22, kBracketCheek2Z1 = 28;
// the spring's wind-up at deployed (docs/torsion-spring.md §2, free_angle_deg = -35)
constexpr double kSpringWindAtDeployedDeg = 35;
// the fixed arm's direction in H, nearly straight down along the bracket to its stop pin
constexpr double kSpringFixedArmDeg = -85;
constexpr int kSpringAround = 16;   // tube segments round the wire
constexpr int kSpringPerTurn = 32;  // 11.25 degrees per step keeps the spring under 5000 triangles

// A mesh gathered from MeshBuilder solids and from swept and turned surfaces, vertices snapped
// and merged as MeshBuilder does.
class PartMesh {
 public:
  std::uint32_t Vertex(const Eigen::Vector3d& p_M, const Eigen::Vector3d& n_M) {
    const Eigen::Vector3d n = n_M.normalized();
    const std::array<float, 6> key = {Snap(p_M.x()), Snap(p_M.y()), Snap(p_M.z()),
                                      static_cast<float>(n.x()), static_cast<float>(n.y()),
                                      static_cast<float>(n.z())};
    const auto found = index_of_.find(key);
    if (found != index_of_.end()) return found->second;
    const std::uint32_t index = static_cast<std::uint32_t>(mesh_.positions_mm.size());
    index_of_.emplace(key, index);
    mesh_.positions_mm.emplace_back(key[0], key[1], key[2]);
    mesh_.normals.emplace_back(key[3], key[4], key[5]);
    return index;
  }
  void Triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
  }
  void Add(const TriangleMesh& mesh) {
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
      const std::uint32_t v = mesh.indices[i];
      mesh_.indices.push_back(Vertex(mesh.positions_mm[v].cast<double>(), mesh.normals[v].cast<double>()));
    }
  }
  TriangleMesh Build(const std::string& name) const {
    TriangleMesh mesh = mesh_;
    mesh.name = name;
    return mesh;
  }

 private:
  static float Snap(double v) { return static_cast<float>(std::round(v * kGridMm) / kGridMm); }
  std::map<std::array<float, 6>, std::uint32_t> index_of_;
  TriangleMesh mesh_;
};

// A solid of revolution about L's z axis: `profile` is a closed counter-clockwise polygon in the
// (r, z) half-plane with r > 0, or r = 0 where it meets the axis (a solid: a pin, a button).
// Flat along the profile, smooth round the axis.
void AddLathe(const std::vector<Eigen::Vector2d>& profile_rz, int segments,
              const Eigen::Isometry3d& X_ML, PartMesh* mesh) {
  const Eigen::Matrix3d R_ML = X_ML.linear();
  const std::size_t n = profile_rz.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& q0 = profile_rz[i];
    const Eigen::Vector2d& q1 = profile_rz[(i + 1) % n];
    const Eigen::Vector2d d = (q1 - q0).normalized();
    const Eigen::Vector2d normal(d.y(), -d.x());  // right of the direction: outward
    auto vertex = [&](const Eigen::Vector2d& q, int j) {
      const double a = 2 * kPi * (j % segments) / segments;
      const Eigen::Vector3d p_L(q.x() * std::cos(a), q.x() * std::sin(a), q.y());
      const Eigen::Vector3d n_L(normal.x() * std::cos(a), normal.x() * std::sin(a), normal.y());
      return mesh->Vertex(X_ML * p_L, R_ML * n_L);
    };
    for (int j = 0; j < segments; ++j) {
      if (q0.x() > 0 && q1.x() > 0) {
        const std::uint32_t a = vertex(q0, j), b = vertex(q1, j);
        const std::uint32_t c = vertex(q1, j + 1), e = vertex(q0, j + 1);
        mesh->Triangle(a, e, c);
        mesh->Triangle(a, c, b);
      } else if (q0.x() > 0) {  // q1 on the axis: the quad is a triangle
        mesh->Triangle(vertex(q0, j), vertex(q0, j + 1), vertex(q1, j + 1));
      } else if (q1.x() > 0) {  // q0 on the axis
        mesh->Triangle(vertex(q0, j), vertex(q1, j + 1), vertex(q1, j));
      }
    }
  }
}

// A tube of `radius_mm` swept along the polyline `path` (frame M), its rings square to the mean
// of the neighbouring segments' directions and turned by parallel transport, its ends capped flat.
void AddTube(const std::vector<Eigen::Vector3d>& path, double radius_mm, int around,
             PartMesh* mesh) {
  const std::size_t n = path.size();
  std::vector<Eigen::Vector3d> tangent(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d in = i > 0 ? Eigen::Vector3d((path[i] - path[i - 1]).normalized())
                                     : Eigen::Vector3d::Zero();
    const Eigen::Vector3d out = i + 1 < n ? Eigen::Vector3d((path[i + 1] - path[i]).normalized())
                                          : Eigen::Vector3d::Zero();
    tangent[i] = (in + out).normalized();
  }
  // a start direction square to the first tangent, then parallel transport
  Eigen::Vector3d u = std::abs(tangent[0].z()) < 0.9 ? Eigen::Vector3d::UnitZ()
                                                     : Eigen::Vector3d::UnitX();
  std::vector<std::vector<Eigen::Vector3d>> offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    u = (u - u.dot(tangent[i]) * tangent[i]).normalized();
    const Eigen::Vector3d v = tangent[i].cross(u);
    for (int k = 0; k < around; ++k) {
      const double a = 2 * kPi * k / around;
      offsets[i].push_back(std::cos(a) * u + std::sin(a) * v);
    }
  }
  auto side = [&](std::size_t i, int k) {
    const Eigen::Vector3d& o = offsets[i][k % around];
    return mesh->Vertex(path[i] + radius_mm * o, o);
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (int k = 0; k < around; ++k) {
      const std::uint32_t a = side(i, k), b = side(i, k + 1);
      const std::uint32_t c = side(i + 1, k + 1), e = side(i + 1, k);
      mesh->Triangle(a, b, c);
      mesh->Triangle(a, c, e);
    }
  }
  // flat caps: a fan round each end's centre
  for (const std::size_t i : {std::size_t{0}, n - 1}) {
    const Eigen::Vector3d normal = i == 0 ? Eigen::Vector3d(-tangent[i]) : tangent[i];
    const std::uint32_t centre = mesh->Vertex(path[i], normal);
    for (int k = 0; k < around; ++k) {
      const std::uint32_t a = mesh->Vertex(path[i] + radius_mm * offsets[i][k], normal);
      const std::uint32_t b =
          mesh->Vertex(path[i] + radius_mm * offsets[i][(k + 1) % around], normal);
      if (i == 0) {
        mesh->Triangle(centre, b, a);
      } else {
        mesh->Triangle(centre, a, b);
      }
    }
  }
}

// a pose whose z axis runs from `from` toward `to`, origin at `from`
Eigen::Isometry3d AlongSegment(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), to - from).toRotationMatrix();
  X.translation() = from;
  return X;
}

// the spring's coil: the first (rib-arm) end's centreline sits 2 mm clear of the rib's +z face
double SpringZ0(const ThesisPartDimensions& d) {
  return d.release_al_rib_thickness_mm / 2 + 2 + d.spring_wire_diameter_mm / 2;
}

// the rib arm's direction in H with the rib deployed, radians: wound kSpringWindAtDeployedDeg
// past its free direction (docs/torsion-spring.md §2), which puts it along the rib (0 degrees),
// on the rib's spring pin
double SpringRibArmDeployedRad(const ThesisPartDimensions& d) {
  return Rad(kSpringFixedArmDeg + d.spring_free_arm_angle_deg + kSpringWindAtDeployedDeg);
}

// body release_rib, frame H: the aluminium rib link from the hinge to its splice with the
// honeycomb rib (§5 item 1): a bossed root with the mandrel's bore, a pocketed web (item 4), the
// pin the spring's rib arm bears on through its Teflon bush (item 5, §5.4), and a splice block
// with cheeks that clamp the honeycomb rib's root
TriangleMesh ReleaseAlRib(const ThesisPartDimensions& d) {
  const double length = d.release_al_rib_length_mm;
  const double half_t = d.release_al_rib_thickness_mm / 2;
  const double e = d.release_edge_above_hinge_mm;
  auto up = [&](double x) { return ReleaseRibUpperEdgeY(d, x); };
  // the lower edge is tangent to the boss under the hinge and deepens to the honeycomb's root
  const double root_depth = e + kAlRibBossRadius;
  auto depth = [&](double x) {
    return root_depth + (d.release_honeycomb_root_depth_mm - root_depth) * x / length;
  };
  auto lower = [&](double x) { return up(x) - depth(x); };

  // where the upper edge meets the boss
  double lo = -kAlRibBossRadius, hi = 0;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    const double y = up(mid);
    (mid * mid + y * y > kAlRibBossRadius * kAlRibBossRadius ? lo : hi) = mid;
  }
  const double x_root = hi;
  const double step = 10;

  // counter-clockwise: lower edge outward, tip, upper edge inward, the boss round the hinge
  Outline link;
  Ring& ring = link.outer;
  for (double x = step; x < length - 1; x += step) ring.emplace_back(x, lower(x));
  ring.emplace_back(length, lower(length));
  ring.emplace_back(length, up(length));
  for (double x = std::floor((length - 1) / step) * step; x > x_root + 1; x -= step) {
    ring.emplace_back(x, up(x));
  }
  AppendArc({0, 0}, kAlRibBossRadius, std::atan2(up(x_root), x_root), Rad(270), kTurn, &ring);
  link.holes.push_back(Reversed(CircleRing({0, 0}, kMandrelBoreRadius, kPinSegments)));

  // pockets through the flanges, each closed by a thin web on the mid-plane (mass, §5 item 4)
  const double flange = 3.5, stiffener = 6.0, web_half_t = 1.5;
  const double x0 = 56, x1 = length - 30;
  const int pockets = 4;
  const double w = (x1 - x0 - (pockets - 1) * stiffener) / pockets;
  std::vector<Outline> webs;
  for (int k = 0; k < pockets; ++k) {
    const double xa = x0 + k * (w + stiffener), xb = xa + w;
    Outline web;
    web.outer = {{xa, lower(xa) + flange}, {xb, lower(xb) + flange},
                 {xb, up(xb) - flange}, {xa, up(xa) - flange}};
    link.holes.push_back(Reversed(web.outer));
    webs.push_back(web);
  }

  MeshBuilder b;
  b.AddPrism(link, -half_t, half_t, kIdentity);
  for (const Outline& web : webs) b.AddPrism(web, -web_half_t, web_half_t, kIdentity);

  // the spring pin under the rib arm's Teflon bush (radius 3, 33..43 mm along the arm), on the
  // side the wound arm presses toward: clockwise of it, away from the coil's axis
  const double coil_r = d.spring_mean_diameter_mm / 2;
  const double pin_r = 3;
  const double a = SpringRibArmDeployedRad(d);
  const Eigen::Vector2d arm_dir(std::cos(a), std::sin(a));
  const Eigen::Vector2d arm_right(arm_dir.y(), -arm_dir.x());  // the coil's side of the arm
  const Eigen::Vector2d pin = coil_r * arm_right + 38 * arm_dir + (3 + pin_r) * arm_right;
  b.AddCylinder(pin, pin_r, half_t - 1, SpringZ0(d) + 3, kPinSegments, kIdentity);
  // that is near the link's lower edge: a tab under the edge carries the pin. Its top runs 1 mm
  // inside the link (solids that only touched would share faces), which counts 0.2 cm^3 twice
  const double tab_x0 = pin.x() - 10, tab_x1 = pin.x() + 10;
  const double tab_bottom = pin.y() - pin_r - 2.5;
  if (pin.y() - pin_r < lower(pin.x()) + 1.0) {
    Outline tab;
    tab.outer = {{tab_x0, tab_bottom}, {tab_x1, tab_bottom}, {tab_x1, lower(tab_x1) + 1},
                 {tab_x0, lower(tab_x0) + 1}};
    b.AddPrism(tab, -half_t, half_t, kIdentity);
  }

  // splice: a block as wide as the cheeks at the link's end, and the cheeks on the honeycomb's
  // faces (starting 1 mm inside the block, so no edge of one lies on an edge of the other)
  const double cheek_t = 2.0;
  const double half_hc = d.rib_thickness_mm / 2;
  auto band = [&](double xa, double xb) {
    Outline o;
    o.outer.emplace_back(xa, lower(xa));
    // samples 5 mm on from xa: the cheek's never coincide with the block's
    const int n = static_cast<int>(std::ceil((xb - xa) / 5 - 0.1)) - 1;
    for (int i = 1; i <= n; ++i) o.outer.emplace_back(xa + 5 * i, lower(xa + 5 * i));
    o.outer.emplace_back(xb, lower(xb));
    o.outer.emplace_back(xb, up(xb));
    for (int i = n; i >= 1; --i) o.outer.emplace_back(xa + 5 * i, up(xa + 5 * i));
    o.outer.emplace_back(xa, up(xa));
    return o;
  };
  b.AddPrism(band(length - 8, length), -half_hc - cheek_t, half_hc + cheek_t, kIdentity);
  const Outline cheek = band(length - 1, length + 25);
  b.AddPrism(cheek, half_hc, half_hc + cheek_t, kIdentity);
  b.AddPrism(cheek, -half_hc - cheek_t, -half_hc, kIdentity);
  return b.Build("release_al_rib");
}

// body release_rib, frame H: the honeycomb rib from the splice to the rim, 20 mm panel, its upper
// edge on the paraboloid when deployed, with the aluminium mesh-mounting buttons of §5.5 every
// mesh_button_pitch_mm along it, standing proud of both faces
TriangleMesh ReleaseHoneycombRib(const ThesisPartDimensions& d) {
  const double x0 = d.release_al_rib_length_mm;
  const double x_tip = d.rim_radius_mm - d.release_hinge_radius_mm;
  const double half_t = d.rib_thickness_mm / 2;
  auto up = [&](double x) { return ReleaseRibUpperEdgeY(d, x); };
  auto lower = [&](double x) {
    const double s = (x - x0) / (x_tip - x0);
    return up(x) - (d.release_honeycomb_root_depth_mm +
                    (d.release_honeycomb_tip_depth_mm - d.release_honeycomb_root_depth_mm) * s);
  };
  const double step = 10;
  Outline panel;
  Ring& ring = panel.outer;
  ring.emplace_back(x0, lower(x0));
  for (double x = std::floor(x0 / step + 1) * step; x < x_tip - 1; x += step) {
    ring.emplace_back(x, lower(x));
  }
  ring.emplace_back(x_tip, lower(x_tip));
  ring.emplace_back(x_tip, up(x_tip));
  for (double x = std::ceil(x_tip / step - 1) * step; x > x0 + 1; x -= step) ring.emplace_back(x, up(x));
  ring.emplace_back(x0, up(x0));

  MeshBuilder b;
  b.AddPrism(panel, -half_t, half_t, kIdentity);
  const double button_r = 6, button_below_edge = 8, button_proud = 2;
  for (double x = x0 + 50; x < x_tip - 2 * button_r; x += d.mesh_button_pitch_mm) {
    b.AddCylinder({x, up(x) - button_below_edge}, button_r, -half_t - button_proud,
                  half_t + button_proud, kPinSegments, kIdentity);
  }
  return b.Build("release_honeycomb_rib");
}

// The spring's wire centreline in H, free state: the rib arm's tip, the coil about z from
// z = SpringZ0 rising by the pitch each turn, and the fixed arm's tip. Both arms are straight and
// tangent to the coil, in the planes of its ends; the fixed arm points at kSpringFixedArmDeg and
// the rib arm spring_free_arm_angle_deg counter-clockwise of it. The coil runs clockwise (seen
// from +z) from the rib arm to the fixed arm, so that the rib's load, which turns the rib arm
// counter-clockwise, winds the coil up and closes it (docs/torsion-spring.md §2), as a torsion
// spring should be loaded.
std::vector<Eigen::Vector3d> SpringCentreline(const ThesisPartDimensions& d) {
  const double coil_r = d.spring_mean_diameter_mm / 2;
  const double turns = SpringBodyTurns(d);
  const double pitch = (d.spring_body_length_mm - d.spring_wire_diameter_mm) / turns;
  const double z0 = SpringZ0(d);
  const double rib_arm = Rad(kSpringFixedArmDeg + d.spring_free_arm_angle_deg);
  // the rib arm leaves the coil's start backwards along the helix's tangent, which at azimuth phi
  // of a clockwise helix points at phi - 90 degrees
  const double phi0 = rib_arm - kPi / 2;
  auto helix = [&](double phi) {
    return Eigen::Vector3d(coil_r * std::cos(phi), coil_r * std::sin(phi),
                           z0 + pitch * (phi0 - phi) / (2 * kPi));
  };
  std::vector<Eigen::Vector3d> path;
  path.push_back(helix(phi0) +
                 d.spring_arm_length_mm * Eigen::Vector3d(std::cos(rib_arm), std::sin(rib_arm), 0));
  const int steps = static_cast<int>(std::ceil(turns * kSpringPerTurn - 1e-9));
  for (int i = 0; i <= steps; ++i) path.push_back(helix(phi0 - 2 * kPi * turns * i / steps));
  const double fixed_arm = phi0 - 2 * kPi * turns - kPi / 2;
  path.push_back(path.back() + d.spring_arm_length_mm *
                                   Eigen::Vector3d(std::cos(fixed_arm), std::sin(fixed_arm), 0));
  return path;
}

// body release_bay, frame H: the torsion spring of §5.2 as wound (free state, arms
// spring_free_arm_angle_deg apart), its fixed arm where the bracket's stop pin holds it. A rigid
// mesh cannot wind: installed, the rib arm lies kSpringWindAtDeployedDeg further round (along
// the deployed rib, on its pin), and 90 degrees more when stowed.
TriangleMesh TorsionSpring(const ThesisPartDimensions& d) {
  PartMesh mesh;
  AddTube(SpringCentreline(d), d.spring_wire_diameter_mm / 2, kSpringAround, &mesh);
  return mesh.Build("torsion_spring");
}

// body release_rib, frame H: the Teflon bush on the rib arm's end (§5.4), a sleeve round the
// wire where it bears on the rib's pin, drawn with the rib deployed
TriangleMesh TeflonBush(const ThesisPartDimensions& d) {
  const double coil_r = d.spring_mean_diameter_mm / 2;
  const double a = SpringRibArmDeployedRad(d);
  const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0);
  // the arm's start on the coil, tangent there; the sleeve's axis along the arm
  const Eigen::Vector3d start =
      coil_r * Eigen::Vector3d(std::cos(a - kPi / 2), std::sin(a - kPi / 2), 0) +
      SpringZ0(d) * Eigen::Vector3d::UnitZ();
  PartMesh mesh;
  const double r_in = d.spring_wire_diameter_mm / 2 + 0.05;
  AddLathe({{r_in, 33}, {3, 33}, {3, 43}, {r_in, 43}}, kPinSegments, AlongSegment(start, start + dir),
           &mesh);
  return mesh.Build("teflon_bush");
}

// body release_bay, frame H: the rib bracket, a clevis on the plate (or hub drum) at y =
// -release_hinge_height_mm: a foot, two cheeks straddling rib and spring, the hinge pin, the
// spring's mandrel, the stop pin the fixed arm bears on, and a stub for the spar (§5 item 2)
TriangleMesh ReleaseBracket(const ThesisPartDimensions& d, bool spar_stub) {
  const double floor_y = -d.release_hinge_height_mm;
  MeshBuilder b;
  b.AddBox({-30, floor_y, kBracketCheekZ0}, {30, floor_y + 10, kBracketCheek2Z1}, kIdentity);
  const Outline cheek = Tombstone({0, 0}, 16, floor_y + 8, -22, 22);
  b.AddPrism(cheek, kBracketCheekZ0, kBracketCheekZ1, kIdentity);
  b.AddPrism(cheek, kBracketCheek2Z0, kBracketCheek2Z1, kIdentity);
  b.AddCylinder({0, 0}, kPinRadius, kBracketCheekZ0 - 2, kBracketCheek2Z1 + 2, kPinSegments, kIdentity);
  b.AddCylinder({0, 0}, kMandrelRadius, kBracketCheekZ1 - 0.5, kBracketCheek2Z0 + 0.5, 32, kIdentity);
  // the stop pin on the counter-clockwise side of the fixed arm, 8 mm from its tip: the wound
  // spring drives that arm counter-clockwise
  const std::vector<Eigen::Vector3d> path = SpringCentreline(d);
  const Eigen::Vector2d tip = path.back().head<2>();
  const Eigen::Vector2d dir = (path.back() - path[path.size() - 2]).head<2>().normalized();
  const Eigen::Vector2d ccw_side(-dir.y(), dir.x());
  const double stop_r = 3;
  const Eigen::Vector2d stop = tip - 8 * dir +
                               (d.spring_wire_diameter_mm / 2 + stop_r) * ccw_side;
  b.AddCylinder(stop, stop_r, path.back().z() - 3, kBracketCheek2Z0 + 0.5, kPinSegments, kIdentity);
  // the spar's stub off the outer cheek
  if (spar_stub) {
    b.AddBox({-10, floor_y + 18, kBracketCheekZ0 - 20}, {10, floor_y + 38, kBracketCheekZ0 + 0.5},
             kIdentity);
  }
  return b.Build(spar_stub ? "release_bracket" : "antenna48_bracket");
}

// body hub, frame W: the two-rib fixture's stainless base plate (§5.3), top face at z = 0, the
// ribs' bays at azimuths 0 and 180 degrees along its length, corner bolt holes
TriangleMesh FixtureBasePlate(const ThesisPartDimensions& d) {
  const double hx = d.fixture_plate_length_mm / 2, hy = d.fixture_plate_width_mm / 2;
  Outline plate;
  plate.outer = RectangleRing({-hx, -hy}, {hx, hy});
  // each hole's ring turned by its own fraction of a step, so that no two holes have points in
  // line along x or y (the triangulation's hole bridges then never pass through a vertex)
  int k = 0;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const Eigen::Vector2d c(sx * (hx - 25), sy * (hy - 25));
      const double phase = (k++ + 0.5) / 4 * 2 * kPi / kPinSegments;
      Ring hole;
      for (int i = 0; i < kPinSegments; ++i) {
        const double a = phase + 2 * kPi * i / kPinSegments;
        hole.push_back(c + 6 * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      plate.holes.push_back(Reversed(hole));
    }
  }
  MeshBuilder b;
  b.AddPrism(plate, -d.fixture_plate_thickness_mm, 0, kIdentity);
  return b.Build("fixture_base_plate");
}

// body hub, frame W: the pulley at the plate's centre (§5.3), a grooved wheel turning about W's
// y axis with its centre on the antenna axis pulley_above_hinge_mm above the hinges (the ideal
// pulley of docs/torsion-spring.md §4), on an axle from a post beside the ropes' plane y = 0
TriangleMesh FixturePulley(const ThesisPartDimensions& d) {
  const double z_c = d.release_hinge_height_mm + d.pulley_above_hinge_mm;
  const double post_y = -20, wheel_r = 20;
  MeshBuilder b;
  b.AddCylinder({0, post_y}, 30, 0, 8, 48, kIdentity);
  b.AddCylinder({0, post_y}, 8, 7, z_c + 12, 32, kIdentity);
  const Eigen::Isometry3d X_WA = Eigen::Translation3d(0, 0, z_c) * kZToY;
  b.AddCylinder({0, 0}, 4, post_y + 1, 9, kPinSegments, X_WA);  // axle: W y from -19 to 9
  PartMesh mesh;
  mesh.Add(b.Build("fixture_pulley"));
  AddLathe({{4.2, -6}, {wheel_r, -6}, {wheel_r, -5}, {wheel_r - 4, 0}, {wheel_r, 5}, {wheel_r, 6},
            {4.2, 6}},
           48, X_WA, &mesh);
  return mesh.Build("fixture_pulley");
}

// body hub, frame W: the 48-rib antenna's hub drum (§5.6), its top at z = 0 where the brackets
// stand at the hinge radius (their feet reach 30 mm either side), with a bore for the feed's cable
TriangleMesh ReleaseHub(const ThesisPartDimensions& d) {
  Outline drum;
  drum.outer = CircleRing({0, 0}, d.release_hinge_radius_mm + 40, 192);
  drum.holes = {Reversed(CircleRing({0, 0}, 15, 32))};
  MeshBuilder b;
  b.AddPrism(drum, -40, 0, kIdentity);
  return b.Build("release_hub");
}

// body hub, frame W: the 48-rib antenna's central pulley (§5.6, the fixture's pulley of §5.3 for
// 48 ropes): a column on the axis and a rounded collar whose crown is the ideal pulley of
// docs/torsion-spring.md §4, pulley_above_hinge_mm above the hinges, that every rope passes over
TriangleMesh ReleaseCentralPulley(const ThesisPartDimensions& d) {
  const double z_c = d.release_hinge_height_mm + d.pulley_above_hinge_mm;
  PartMesh mesh;
  AddLathe({{16, 0}, {34, 0}, {34, 8}, {20, 8}, {20, z_c - 14}, {26, z_c - 8}, {27, z_c - 2},
            {24, z_c + 4}, {18, z_c + 7}, {16, z_c + 7}},
           48, kIdentity, &mesh);
  return mesh.Build("release_central_pulley");
}

// The paraboloid's vertex height in W: the ch. 5 upper edge, through the point
// release_edge_above_hinge_mm above the hinge, continued to the axis.
double ReleaseVertexZ(const ThesisPartDimensions& d) {
  const double r0 = d.release_hinge_radius_mm;
  return d.release_hinge_height_mm + d.release_edge_above_hinge_mm -
         r0 * r0 / (4 * d.focal_length_mm);
}

// body hub, frame W: the feed (Fig. 5.9), a conical horn 120 mm across with its mouth facing the
// dish in the focal plane z = vertex + f and a waveguide flange above its throat. Its supports
// are a part of their own (feed_struts.glb, for the six-bar antenna's hub): the four struts this
// part had ran inside the horn and through its wall at the throat.
TriangleMesh FeedHorn(const ThesisPartDimensions& d) {
  const double z_f = ReleaseVertexZ(d) + d.focal_length_mm;
  const double z_t = z_f + 150, z_w = z_t + 25;
  PartMesh mesh;
  AddLathe({{57, z_f}, {60, z_f}, {24, z_t}, {30, z_t}, {30, z_w}, {16, z_w}, {16, z_t}}, 48,
           kIdentity, &mesh);
  return mesh.Build("feed_horn");
}

// ---- parts added for the three antennas (issue 5): rib hardware, pulleys, latch, buttons, feed
// support, spar. Sizes not given by the thesis are ours, named where they are chosen. ----

// a hexagonal nut's outline about the origin: across the corners 2 * corner_r, with a bore
Outline HexNut(double corner_r_mm, double bore_r_mm) {
  Outline nut;
  nut.outer = CircleRing({0, 0}, corner_r_mm, 6);
  nut.holes = {Reversed(CircleRing({0, 0}, bore_r_mm, kPinSegments))};
  return nut;
}

// A grooved wheel's profile in the (r, z) half-plane of its axle: bore, flanges `flange_r` at
// z = +-half_width, and a V groove whose bottom, at z = 0, is the rope's pitch radius.
std::vector<Eigen::Vector2d> GroovedWheel(double bore_r, double pitch_r, double flange_r,
                                          double half_width) {
  const double land = half_width - (flange_r - pitch_r) - 0.5;
  return {{bore_r, -half_width}, {flange_r, -half_width}, {flange_r, -land - (flange_r - pitch_r)},
          {pitch_r, 0},          {flange_r, land + (flange_r - pitch_r)}, {flange_r, half_width},
          {bore_r, half_width}};
}

// body rocker, frame p6 (the rocker's): the inserts bonded into the rib's honeycomb panel where
// the rocker bolts on (§3.4: "rib inserts are used for mounting the parabolic rib to the central
// hub rib mount and the connecting link"; the hinge's insert is the boss of rib.glb). Each is a
// bush through the panel with a flange proud of the -z face; the bolt passes its bore.
TriangleMesh RibInserts(const ThesisPartDimensions& d) {
  const double half_t = d.rib_thickness_mm / 2;
  PartMesh mesh;
  for (const double x : kRibBoltX) {
    AddLathe({{kRibBoltHoleRadius, -half_t - 1.2}, {9, -half_t - 1.2}, {9, -half_t + 0.4},
              {6, -half_t + 0.4}, {6, half_t - 0.5}, {kRibBoltHoleRadius, half_t - 0.5}},
             kPinSegments, Eigen::Isometry3d(Eigen::Translation3d(x, 0, 0)), &mesh);
  }
  return mesh.Build("rib_inserts");
}

// body rocker, frame p6: the M6 bolts that hold the rib to the rocker through its inserts, pan
// heads on the rocker's +z face (under the coupler's layer at z = 20) and nuts on the inserts'
// flanges
TriangleMesh RibBolts(const ThesisPartDimensions& d) {
  const double flange_z = -d.rib_thickness_mm / 2 - 1.2;
  PartMesh mesh;
  MeshBuilder b;
  for (const double x : kRibBoltX) {
    const Eigen::Isometry3d X_MB(Eigen::Translation3d(x, 0, 0));
    AddLathe({{0, kRockerZ1}, {5, kRockerZ1}, {5, kRockerZ1 + 1.2}, {3.8, kRockerZ1 + 1.8},
              {0, kRockerZ1 + 1.8}},
             kPinSegments, X_MB, &mesh);
    b.AddCylinder({x, 0}, kRibBoltRadius, flange_z - 4, kRockerZ1 + 0.2, kPinSegments, kIdentity);
    b.AddPrism(HexNut(5.5, kRibBoltRadius + 0.05), flange_z - 3.4, flange_z, X_MB);
  }
  mesh.Add(b.Build("rib_bolts"));
  return mesh.Build("rib_bolts");
}

// body hub, frame W: the rib mounts' bearings (§3.4: "rib mount which has bearing on its hole"),
// a flanged bearing in each cheek of each hinge clevis of hub.glb, round the hinge pin
TriangleMesh RibMountBearings(const ThesisPartDimensions& d, double azimuth0_rad) {
  const double r6 = d.p1_radius_mm - d.C1_mm - d.C2_mm;
  const double h6 = d.p1_height_mm + d.C4_mm;
  const double cheek_out = d.rib_thickness_mm / 2 + 6;  // hub.glb's -z cheek: -16 .. -11
  PartMesh mesh;
  for (int k = 0; k < d.ribs; ++k) {
    const Eigen::Isometry3d X_WH = RadialFrame(azimuth0_rad + 2 * kPi * k / d.ribs, r6, h6);
    AddLathe({{kPinRadius, -cheek_out - 2}, {9, -cheek_out - 2}, {9, -cheek_out + 0.2},
              {kPinRadius, -cheek_out + 0.2}},
             kPinSegments, X_WH, &mesh);
    AddLathe({{kPinRadius, kRockerZ1 + 5.8}, {9, kRockerZ1 + 5.8}, {9, kRockerZ1 + 8},
              {kPinRadius, kRockerZ1 + 8}},
             kPinSegments, X_WH, &mesh);
  }
  return mesh.Build("rib_mount");
}

// The aluminium mesh-mounting buttons of §5.5 (Figs 5.7-5.8) at `centres` (x, y) of a rib panel
// `thickness_mm` thick about z = 0: a shank through the panel and a head 7 in radius, 3 proud of
// each face, over which the mesh's stitched cloth is buttoned.
TriangleMesh MeshButtons(const std::vector<Eigen::Vector2d>& centres, double thickness_mm,
                         const std::string& name) {
  const double h = thickness_mm / 2;
  PartMesh mesh;
  for (const Eigen::Vector2d& c : centres) {
    AddLathe({{0, -h - 3}, {6.4, -h - 3}, {7, -h - 2.4}, {7, -h + 0.5}, {4, -h + 0.5},
              {4, h - 0.5}, {7, h - 0.5}, {7, h + 2.4}, {6.4, h + 3}, {0, h + 3}},
             kPinSegments, Eigen::Isometry3d(Eigen::Translation3d(c.x(), c.y(), 0)), &mesh);
  }
  return mesh.Build(name);
}

// the buttons' centres: 8 below the upper edge, every mesh_button_pitch_mm from x_first while a
// head stays 2 inside the tip
template <typename Edge>
std::vector<Eigen::Vector2d> ButtonCentres(const ThesisPartDimensions& d, double x_first,
                                           double x_tip, Edge upper_edge_y) {
  std::vector<Eigen::Vector2d> centres;
  for (double x = x_first; x < x_tip - 2 * 6; x += d.mesh_button_pitch_mm) {
    centres.emplace_back(x, upper_edge_y(x) - 8);
  }
  return centres;
}

// body rib (the rib's frame, mounted on the rocker as rib.glb): the six-bar rib's mesh buttons,
// from 200 along the rib (past the rocker's end and its pin at 150) to the rim
TriangleMesh SixBarMeshButtons(const ThesisPartDimensions& d) {
  const double x_tip = d.rim_radius_mm - (d.p1_radius_mm - d.C1_mm - d.C2_mm);
  return MeshButtons(ButtonCentres(d, 200, x_tip, [&](double x) { return RibUpperEdgeY(d, x); }),
                     d.rib_thickness_mm, "mesh_buttons");
}

// body release_rib, frame H: the ch. 5 honeycomb rib's mesh buttons, at the places the honeycomb
// rib's own buttons stand (50 past the splice, then every pitch), each enclosing one
TriangleMesh ReleaseMeshButtons(const ThesisPartDimensions& d) {
  const double x_tip = d.rim_radius_mm - d.release_hinge_radius_mm;
  return MeshButtons(ButtonCentres(d, d.release_al_rib_length_mm + 50, x_tip,
                                   [&](double x) { return ReleaseRibUpperEdgeY(d, x); }),
                     d.rib_thickness_mm, "release_mesh_buttons");
}

// the slider pulley's axle on the slider (frame p3): on the radial line (bay z = 0) at the rope's
// height, along bay y
double RopeY(const ThesisPartDimensions& d) { return d.rope_height_mm - d.p1_height_mm; }

// body slider, origin p3: the slider pulley (§3.4; docs/rope-pulley.md's S_k) with its axle on
// the radial line below the slider pin (slider_pulley_offset_mm 0), its groove at the rope's
// plane, on an arm from the slider block's -z face that runs above the plate under the wheel
TriangleMesh SliderPulley(const ThesisPartDimensions& d) {
  const double y_r = RopeY(d);
  const double arm_y0 = -d.p1_height_mm + 14;  // on the rail's top, as the block
  const double r_p = d.slider_pulley_radius_mm;
  MeshBuilder b;
  Outline arm;
  arm.outer = ConvexHull([&] {
    Ring points = CircleRing({0, 0}, 14, kTurn);
    points.emplace_back(-14, kSliderZ0 + 1);
    points.emplace_back(14, kSliderZ0 + 1);
    return points;
  }());
  // the arm in the slider's (x, z) plane, 4 thick
  b.AddPrism(arm, -(arm_y0 + 4), -arm_y0, kXZPlane);
  const Eigen::Isometry3d X_MA = Eigen::Translation3d(0, y_r, 0) * kZToY;  // the axle, along y
  b.AddCylinder({0, 0}, 2.5, arm_y0 + 1 - y_r, 7.5, kPinSegments, X_MA);
  b.AddCylinder({0, 0}, 5, arm_y0 + 3.8 - y_r, -5.8, kPinSegments, X_MA);  // spacer
  b.AddCylinder({0, 0}, 4.5, 6.2, 8.2, kPinSegments, X_MA);                 // head
  PartMesh mesh;
  mesh.Add(b.Build("slider_pulley"));
  AddLathe(GroovedWheel(2.6, r_p, r_p + 3, 6), 48, X_MA, &mesh);
  return mesh.Build("slider_pulley");
}

// body hub, frame W: the fixed pulleys F_k of the rope-pulley base (docs/rope-pulley.md) at
// rope_fixed_radius_mm halfway between the bays, each turning on a stud in a pulley mount on the
// plate ("pulley which is mounted on the central hub using pulley mount", §3.4). F_0, between
// ribs 0 and 1, is the motor's drum (`drum`: that station alone, else the others), with flanges
// 18 apart to store the 825 mm of rope it winds (4.4 turns). Flanges reach 4 past the pitch
// radius: the deployed slider blocks of the bays either side stop 35.66 from a pulley's centre.
TriangleMesh FixedPulleys(const ThesisPartDimensions& d, double azimuth0_rad, bool drum) {
  const double z_r = d.rope_height_mm;
  const double r_p = d.fixed_pulley_radius_mm;
  const double half_width = drum ? 11 : 6;
  PartMesh mesh;
  MeshBuilder b;
  for (int k = drum ? 0 : 1; k < (drum ? 1 : d.ribs); ++k) {
    const double a = azimuth0_rad + 2 * kPi * (k + 0.5) / d.ribs;
    const Eigen::Vector2d c = d.rope_fixed_radius_mm * Eigen::Vector2d(std::cos(a), std::sin(a));
    const Eigen::Isometry3d X_WP(Eigen::Translation3d(c.x(), c.y(), z_r));
    if (drum) {
      AddLathe({{4.2, -half_width}, {r_p + 4, -half_width}, {r_p + 4, -half_width + 2},
                {r_p, -half_width + 2}, {r_p, half_width - 2}, {r_p + 4, half_width - 2},
                {r_p + 4, half_width}, {4.2, half_width}},
               48, X_WP, &mesh);
    } else {
      AddLathe(GroovedWheel(4.2, r_p, r_p + 4, half_width), 32, X_WP, &mesh);
    }
    b.AddCylinder(c, 11, -0.5, z_r - half_width - 0.2, kPinSegments, kIdentity);  // the mount
    b.AddCylinder(c, 4, z_r - half_width - 1, z_r + half_width + 2.5, 12, kIdentity);
    b.AddCylinder(c, 6.5, z_r + half_width + 0.2, z_r + half_width + 2.5, 12, kIdentity);
  }
  const std::string name = drum ? "rope_drum" : "fixed_pulleys";
  mesh.Add(b.Build(name));
  return mesh.Build(name);
}

// the latch pin's axis in the bay frame: 25 above the plate, 8 off the bay plane toward +z, on
// the -z side of the slider block, between the slider pulley's arm and the crank mount's foot
double LatchAxisY(const ThesisPartDimensions& d) { return 25 - d.p1_height_mm; }
constexpr double kLatchAxisZ = 8;
// the pin's tip, this far outward of the slider pin p3 when the slider is latched
constexpr double kLatchTipPastP3 = 23;
// the pin's mount: its upright from bay x -20 to -12, where the nut bears
constexpr double kLatchUprightX0 = -20, kLatchUprightX1 = -12;

Eigen::Isometry3d LatchAxis(const ThesisPartDimensions& d) {
  return Eigen::Translation3d(0, LatchAxisY(d), kLatchAxisZ) * kZToX;
}

// body bay, origin p1: the latch pin mount on the base plate (§3.4.1, Fig. 3.7; aluminium
// 6061): a foot and an upright whose bore takes the pin's thread, outward of the latched slider
TriangleMesh LatchMount(const ThesisPartDimensions& d) {
  const double plate_y = -d.p1_height_mm;
  const double y = LatchAxisY(d);
  MeshBuilder b;
  b.AddBox({-28, plate_y, kLatchAxisZ - 9}, {-6, plate_y + 5, kLatchAxisZ + 9}, kIdentity);
  // the upright in the (-z, y) plane of kZToX, a tombstone round the bore
  Outline upright = Tombstone({-kLatchAxisZ, y}, 9, plate_y + 4, -kLatchAxisZ - 9, -kLatchAxisZ + 9);
  upright.holes = {Reversed(CircleRing({-kLatchAxisZ, y}, 4.3, kPinSegments))};
  b.AddPrism(upright, kLatchUprightX0, kLatchUprightX1, kZToX);
  return b.Build("latch_mount");
}

// body bay, origin p1: the brass latch pin (§3.4.1): a taper at the slider end, 8 long from 4 to 10
// across, a collar that bears on the mount, and an M8 thread through the mount for its nut
TriangleMesh LatchPin(const ThesisPartDimensions& d) {
  const double tip = LatchedSliderX(d) + kLatchTipPastP3;
  PartMesh mesh;
  AddLathe({{0, tip}, {2, tip}, {5, tip + 8}, {5, kLatchUprightX0 - 2}, {7, kLatchUprightX0 - 2},
            {7, kLatchUprightX0}, {4, kLatchUprightX0}, {4, kLatchUprightX1 + 9}, {0, kLatchUprightX1 + 9}},
           kPinSegments, LatchAxis(d), &mesh);
  return mesh.Build("latch_pin");
}

// body bay, origin p1: the latch pin's nut on the mount's far face (§3.4.1)
TriangleMesh LatchNut(const ThesisPartDimensions& d) {
  MeshBuilder b;
  b.AddPrism(HexNut(7.5, 4.05), kLatchUprightX1, kLatchUprightX1 + 6.5, LatchAxis(d));
  return b.Build("latch_nut");
}

// body slider, origin p3: the provision on the slider that the pin's taper fits when the slider
// reaches its latched place (§3.4.1; aluminium 6061): a cup with a conical seat 0.2 wider than
// the taper, on a plate from the slider block's -z face
TriangleMesh LatchCatch(const ThesisPartDimensions& d) {
  const double tip = kLatchTipPastP3;  // where the pin's tip stands when latched
  const double seat_out = 30;
  const double y = LatchAxisY(d);
  PartMesh mesh;
  AddLathe({{0, 18}, {9, 18}, {9, seat_out}, {2.2 + 3 * (seat_out - tip) / 8, seat_out},
            {2.2, tip}, {2.2, tip - 0.5}, {0, tip - 0.5}},
           kPinSegments, Eigen::Translation3d(0, y, kLatchAxisZ) * kZToX, &mesh);
  MeshBuilder b;
  b.AddBox({18.5, y - 8, kLatchAxisZ - 6}, {22, y + 8, kSliderZ0 + 1}, kIdentity);
  mesh.Add(b.Build("latch_catch"));
  return mesh.Build("latch_catch");
}

// body hub, frame W: the six-bar antenna's feed support, four aluminium struts from the hub
// column's cap (lugs at radius 34, halfway between bays) to a ring clamped round the feed horn's
// mouth at the six-bar's focus. The horn is feed_horn.glb, whose mouth stands at ReleaseVertexZ + f:
// a scene lifts it by SixBarFocusZ - (ReleaseVertexZ + f). The struts lean out to pass the
// horn's mouth (radius 60), their axes within radius 66, inside the stowed ribs' upper edges.
// four struts from feet at foot_r on the surface z = foot_z to a ring clamped round the feed
// horn's mouth (in the focal plane z_f), the first at azimuth a0 and the others a quarter turn on
TriangleMesh FeedStrutsTo(double z_f, double foot_r, double foot_z, double a0, const std::string& name) {
  // the horn's outside runs from radius 60 at the mouth to 24 at 150 above it (FeedHorn)
  auto horn_r = [&](double z) { return 60 - 36 * (z - z_f) / 150; };
  PartMesh mesh;
  AddLathe({{horn_r(z_f + 3) - 0.05, z_f + 3}, {72, z_f + 3}, {72, z_f + 11},
            {horn_r(z_f + 11) - 0.05, z_f + 11}},
           96, kIdentity, &mesh);
  MeshBuilder b;
  for (int k = 0; k < 4; ++k) {
    const double a = a0 + kPi / 2 * k;
    const Eigen::Vector3d e_r(std::cos(a), std::sin(a), 0);
    const Eigen::Vector3d foot = foot_r * e_r + (foot_z + 3) * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d top = 66 * e_r + (z_f + 7) * Eigen::Vector3d::UnitZ();
    b.AddCylinder((foot_r * e_r).head<2>(), 7, foot_z - 0.5, foot_z + 6, 32, kIdentity);
    b.AddCylinder({0, 0}, 5, 0, (top - foot).norm(), 16, AlongSegment(foot, top));
  }
  mesh.Add(b.Build(name));
  return mesh.Build(name);
}

TriangleMesh FeedStruts(const ThesisPartDimensions& d, double azimuth0_rad) {
  const double cap_top = d.p1_height_mm + d.C4_mm + 38;  // hub.glb's cap
  return FeedStrutsTo(SixBarFocusZ(d), 34, cap_top, azimuth0_rad + kPi / d.ribs, "feed_struts");
}

// body hub, frame W: the 48-rib antenna's feed struts, from the hub drum's top 150 mm out (clear
// of the central pulley and of the stowed ribs, 287 mm out and more) at 45 + 90 k degrees, where
// no rib stands (ribs at 3.75 + 7.5 k), to the horn at the focus of its paraboloid
TriangleMesh FeedStruts48(const ThesisPartDimensions& d48) {
  return FeedStrutsTo(ReleaseVertexZ(d48) + d48.focal_length_mm, 150, 0, kPi / 4, "antenna48_feed_struts");
}

// body release_bay, frame H: the spar of the two-rib fixture (§5 item 2: "provision for mounting
// the spar at central hub"; the thesis gives no drawing). Our reading: a square aluminium tube,
// 24 across, sleeved over the bracket's spar stub and running along the hinge axis (-z, toward
// the neighbouring rib's side) spar_length_mm, where a post and foot tie it to the plate.
TriangleMesh Spar(const ThesisPartDimensions& d) {
  const double floor_y = -d.release_hinge_height_mm;
  const double y_c = floor_y + 28;  // the stub's centre (ReleaseBracket)
  const double z0 = -28, z1 = z0 - d.spar_length_mm;
  MeshBuilder b;
  Outline tube;
  tube.outer = RectangleRing({-12, y_c - 12}, {12, y_c + 12});
  tube.holes = {Reversed(RectangleRing({-10.2, y_c - 10.2}, {10.2, y_c + 10.2}))};
  b.AddPrism(tube, z1, z0, kIdentity);
  b.AddBox({-10, floor_y + 2, z1 + 1}, {10, y_c - 11, z1 + 21}, kIdentity);
  b.AddBox({-18, floor_y, z1 - 7}, {18, floor_y + 5, z1 + 29}, kIdentity);
  return b.Build("spar");
}


}  // namespace

double ReleaseRibUpperEdgeY(const ThesisPartDimensions& dims, double x_mm) {
  const double r0 = dims.release_hinge_radius_mm;
  const double r = r0 + x_mm;
  return (r * r - r0 * r0) / (4 * dims.focal_length_mm) + dims.release_edge_above_hinge_mm;
}

double SpringBodyTurns(const ThesisPartDimensions& dims) {
  // tangential arms leave a clockwise coil's ends with the fixed arm at the rib arm's direction
  // - 180 - 360 N (mod 360); the first N at or past nominal that puts the rib arm the free arm
  // angle counter-clockwise of the fixed arm: 360 N = free - 180 (mod 360)
  const double fraction = std::fmod(dims.spring_free_arm_angle_deg - 180 + 720, 360.0) / 360;
  double turns = std::floor(dims.spring_turns) + fraction;
  if (turns < dims.spring_turns) turns += 1;
  return turns;
}

double SixBarFocusZ(const ThesisPartDimensions& dims) {
  const double r0 = dims.p1_radius_mm - dims.C1_mm - dims.C2_mm;
  return dims.p1_height_mm + dims.C4_mm + RibUpperEdgeY(dims, 0) - r0 * r0 / (4 * dims.focal_length_mm) +
         dims.focal_length_mm;
}

double LatchedSliderX(const ThesisPartDimensions& dims) {
  const double theta1 = Rad(dims.latch_theta1_deg);
  const double sin_theta2 = dims.L0_mm * std::sin(theta1) / dims.L2_mm;
  return -(dims.L0_mm * std::cos(theta1) + dims.L2_mm * std::sqrt(1 - sin_theta2 * sin_theta2));
}

double RibUpperEdgeY(const ThesisPartDimensions& dims, double x_mm) {
  const double r0 = dims.p1_radius_mm - dims.C1_mm - dims.C2_mm;
  const double r = r0 + x_mm;
  return (r * r - r0 * r0) / (4 * dims.focal_length_mm) + dims.rib_edge_above_hinge_mm;
}

std::vector<GeneratedPart> BuildThesisParts(const ThesisPartDimensions& dims) {
  const double azimuth0_rad = Rad(dims.azimuth0_deg);
  std::vector<GeneratedPart> parts;
  parts.push_back({"base_plate", "hub", BasePlate(dims)});
  parts.push_back({"hub", "hub", Hub(dims, azimuth0_rad)});
  parts.push_back({"crank_mount", "bay", CrankMount(dims)});
  parts.push_back({"linear_guide", "bay", LinearGuide(dims)});
  parts.push_back({"slider", "slider", Slider(dims)});
  parts.push_back({"bell_crank", "bell_crank", BellCrank(dims)});
  parts.push_back({"link_L2", "link_L2", LinkL2(dims)});
  parts.push_back({"link_L4", "link_L4", LinkL4(dims)});
  parts.push_back({"rocker", "rocker", Rocker(dims)});
  parts.push_back({"rib", "rib", Rib(dims)});
  parts.push_back({"ring_spider", "ring_cross_a", RingSpider()});
  parts.push_back({"ring_housing", "ring_housing", RingHousing(dims)});
  parts.push_back({"ring_stage", "ring_stage", RingStage(dims)});
  parts.push_back({"ring_rod", "ring_rod", RingRod(dims)});
  // chapter 5: the torsion-spring release, fixture and 48-rib antenna
  parts.push_back({"release_al_rib", "release_rib", ReleaseAlRib(dims)});
  parts.push_back({"release_honeycomb_rib", "release_rib", ReleaseHoneycombRib(dims)});
  parts.push_back({"torsion_spring", "release_bay", TorsionSpring(dims)});
  parts.push_back({"teflon_bush", "release_rib", TeflonBush(dims)});
  parts.push_back({"release_bracket", "release_bay", ReleaseBracket(dims, true)});
  parts.push_back({"fixture_base_plate", "hub", FixtureBasePlate(dims)});
  parts.push_back({"fixture_pulley", "hub", FixturePulley(dims)});
  // the 48-rib antenna (§5.6): the same rib about its own hinge radius, its hub, pulley and feed
  ThesisPartDimensions d48 = dims;
  d48.release_hinge_radius_mm = dims.release48_hinge_radius_mm;
  TriangleMesh al_rib = ReleaseAlRib(d48), honeycomb_rib = ReleaseHoneycombRib(d48);
  al_rib.name = "antenna48_al_rib";
  honeycomb_rib.name = "antenna48_honeycomb_rib";
  parts.push_back({"antenna48_al_rib", "release_rib", al_rib});
  parts.push_back({"antenna48_honeycomb_rib", "release_rib", honeycomb_rib});
  // side by side, 48 bays leave no room for the fixture's spar stub
  parts.push_back({"antenna48_bracket", "release_bay", ReleaseBracket(d48, false)});
  parts.push_back({"release_hub", "hub", ReleaseHub(d48)});
  parts.push_back({"release_central_pulley", "hub", ReleaseCentralPulley(d48)});
  parts.push_back({"feed_horn", "hub", FeedHorn(d48)});
  parts.push_back({"antenna48_feed_struts", "hub", FeedStruts48(d48)});
  // parts added for the three antennas (issue 5)
  parts.push_back({"rib_inserts", "rocker", RibInserts(dims)});
  parts.push_back({"rib_bolts", "rocker", RibBolts(dims)});
  parts.push_back({"rib_mount", "hub", RibMountBearings(dims, azimuth0_rad)});
  parts.push_back({"mesh_buttons", "rib", SixBarMeshButtons(dims)});
  parts.push_back({"slider_pulley", "slider", SliderPulley(dims)});
  parts.push_back({"fixed_pulleys", "hub", FixedPulleys(dims, azimuth0_rad, false)});
  parts.push_back({"rope_drum", "hub", FixedPulleys(dims, azimuth0_rad, true)});
  parts.push_back({"latch_mount", "bay", LatchMount(dims)});
  parts.push_back({"latch_pin", "bay", LatchPin(dims)});
  parts.push_back({"latch_nut", "bay", LatchNut(dims)});
  parts.push_back({"latch_catch", "slider", LatchCatch(dims)});
  parts.push_back({"feed_struts", "hub", FeedStruts(dims, azimuth0_rad)});
  parts.push_back({"ring_rib_bracket", "rocker", RingRibBracket(dims)});
  parts.push_back({"ring_yoke", "ring_housing", RingYoke()});
  parts.push_back({"ring_guide_base", "ring_housing", RingGuideBase()});
  parts.push_back({"ring_slider_mount", "ring_rod", RingSliderMount()});
  parts.push_back({"release_mesh_buttons", "release_rib", ReleaseMeshButtons(dims)});
  parts.push_back({"spar", "release_bay", Spar(dims)});
  return parts;
}

}  // namespace unfurl
