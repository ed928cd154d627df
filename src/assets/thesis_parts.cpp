// The thesis's six-bar prototype (ch. 3, Figs. 3.2 and 3.4-3.6) as parametric parts, each in
// its body's frame (docs/frames.md). Sizes not given by the thesis are ours and named below.
#include "assets/thesis_parts.h"

#include <cmath>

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

// body slider, origin p3: a block riding on the rail with a fork round the rod's end
TriangleMesh Slider(const ThesisPartDimensions& d) {
  const double rail_top_y = -d.p1_height_mm + 14;
  MeshBuilder b;
  b.AddBox({-25, rail_top_y, kRodZ0 - 10}, {25, -12, kRodZ1 + 10}, kIdentity);
  const Outline cheek = Tombstone({0, 0}, 11, -14, -11, 11);
  b.AddPrism(cheek, kRodZ0 - 10, kRodZ0 - 1, kIdentity);
  b.AddPrism(cheek, kRodZ1 + 1, kRodZ1 + 10, kIdentity);
  AddPin({0, 0}, kRodZ0 - 11, kRodZ1 + 11, kIdentity, &b);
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

// body rocker, origin p6: the four-bar's output link, with the pin it shares with the coupler at p5
TriangleMesh Rocker(const ThesisPartDimensions& d) {
  MeshBuilder b;
  b.AddPrism(StraightLink(d.L5_mm, 9, 12, 11), kRockerZ0, kRockerZ1, kIdentity);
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

// The seven-bar ring's parts (thesis §4.2: "90 degree parts", linear guide, slider, revolute pins),
// in the frames of docs/seven-bar.md: x along the joint's first axis or the leg, y along n.
const Eigen::Isometry3d kZToX(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()));
const Eigen::Isometry3d kZToY(Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitX()));

// body ring_cross_a or ring_cross_b: the universal joint's spider, its pins along x (u1 or u4)
// and y (n), centred on the joint
TriangleMesh RingSpider() {
  MeshBuilder b;
  b.AddBox({-6, -6, -6}, {6, 6, 6}, kIdentity);
  b.AddCylinder({0, 0}, 3.5, -16, 16, 24, kZToX);
  b.AddCylinder({0, 0}, 3.5, -13, 13, 24, kZToY);
  return b.Build("ring_spider");
}

// body ring_housing: the slider's guide, from the spider at A along the leg
TriangleMesh RingHousing(const ThesisPartDimensions& d) {
  MeshBuilder b;
  b.AddBox({-4, -9, -7}, {4, 9, 7}, kIdentity);  // the yoke around the spider's n pin
  b.AddBox({4, -7, -7}, {6 + d.ring_stage_length_mm, 7, 7}, kIdentity);
  return b.Build("ring_housing");
}

// the telescope's middle stages, drawn between housing and rod (they carry no joint of their own)
TriangleMesh RingStage(const ThesisPartDimensions& d) {
  MeshBuilder b;
  b.AddBox({0, -5.5, -5.5}, {d.ring_stage_length_mm, 5.5, 5.5}, kIdentity);
  return b.Build("ring_stage");
}

// body ring_rod: the slider's last stage, from the spider at B back along the leg
TriangleMesh RingRod(const ThesisPartDimensions& d) {
  MeshBuilder b;
  b.AddBox({-4, -9, -7}, {4, 9, 7}, kIdentity);
  b.AddCylinder({0, 0}, 4, -6 - d.ring_stage_length_mm, -4, 24, kZToX);
  return b.Build("ring_rod");
}

}  // namespace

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
  return parts;
}

}  // namespace unfurl
