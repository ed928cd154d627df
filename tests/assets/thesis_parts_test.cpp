// Tests of the thesis's parametric parts: closed, outward meshes in the frames and sizes of
// docs/frames.md and thesis Fig. 3.2.
#include "assets/thesis_parts.h"

#include <gtest/gtest.h>

#include "assets/mass_properties.h"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Point = std::array<float, 3>;

Point Key(const Eigen::Vector3f& p) { return {p.x(), p.y(), p.z()}; }

const GeneratedPart& Part(const std::vector<GeneratedPart>& parts, const std::string& stem) {
  for (const GeneratedPart& part : parts) {
    if (part.file_stem == stem) return part;
  }
  ADD_FAILURE() << "no part " << stem;
  return parts.front();
}

// signed volume by the divergence theorem: positive when the triangles face outward
double SignedVolume(const TriangleMesh& mesh) {
  double v = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d a = mesh.positions_mm[mesh.indices[3 * t]].cast<double>();
    const Eigen::Vector3d b = mesh.positions_mm[mesh.indices[3 * t + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions_mm[mesh.indices[3 * t + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6;
  }
  return v;
}

TEST(ThesisParts, BuildsTheListedPartsForTheirBodies) {
  const std::vector<GeneratedPart> parts = BuildThesisParts(ThesisPartDimensions{});
  const std::map<std::string, std::string> expected = {
      {"base_plate", "hub"},   {"hub", "hub"},       {"crank_mount", "bay"},
      {"linear_guide", "bay"}, {"slider", "slider"}, {"bell_crank", "bell_crank"},
      {"link_L2", "link_L2"},  {"link_L4", "link_L4"}, {"rocker", "rocker"},
      {"rib", "rib"},          {"ring_spider", "ring_cross_a"}, {"ring_housing", "ring_housing"},
      {"ring_stage", "ring_stage"}, {"ring_rod", "ring_rod"},
      // chapter 5: torsion-spring release
      {"release_al_rib", "release_rib"}, {"release_honeycomb_rib", "release_rib"},
      {"torsion_spring", "release_bay"}, {"teflon_bush", "release_rib"},
      {"release_bracket", "release_bay"}, {"fixture_base_plate", "hub"},
      {"fixture_pulley", "hub"},        {"release_hub", "hub"},
      {"feed_horn", "hub"},
      // the 48-rib antenna of §5.6
      {"antenna48_al_rib", "release_rib"}, {"antenna48_honeycomb_rib", "release_rib"},
      {"antenna48_bracket", "release_bay"}, {"release_central_pulley", "hub"},
      {"antenna48_feed_struts", "hub"},
      // the parts added for the three antennas
      {"rib_inserts", "rocker"}, {"rib_bolts", "rocker"}, {"rib_mount", "hub"},
      {"mesh_buttons", "rib"}, {"slider_pulley", "slider"}, {"fixed_pulleys", "hub"},
      {"rope_drum", "hub"}, {"latch_mount", "bay"}, {"latch_pin", "bay"}, {"latch_nut", "bay"},
      {"latch_catch", "slider"}, {"feed_struts", "hub"}, {"ring_rib_bracket", "rocker"},
      {"ring_yoke", "ring_housing"}, {"ring_guide_base", "ring_housing"},
      {"ring_slider_mount", "ring_rod"}, {"release_mesh_buttons", "release_rib"},
      {"spar", "release_bay"}};
  std::map<std::string, std::string> got;
  for (const GeneratedPart& part : parts) got[part.file_stem] = part.body;
  EXPECT_EQ(got, expected);
  for (const GeneratedPart& part : parts) {
    SCOPED_TRACE(part.file_stem);
    EXPECT_EQ(part.mesh.name, part.file_stem);
    EXPECT_GE(part.mesh.triangle_count(), 12u);  // a box at least
    EXPECT_LT(part.mesh.triangle_count(), 5000u);
  }
}

TEST(ThesisParts, MeshesAreClosedAndOutward) {
  for (const GeneratedPart& part : BuildThesisParts(ThesisPartDimensions{})) {
    SCOPED_TRACE(part.file_stem);
    const TriangleMesh& m = part.mesh;
    ASSERT_EQ(m.normals.size(), m.positions_mm.size());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    // every directed edge, by position, is matched by exactly one edge running the other way
    std::map<std::pair<Point, Point>, int> directed;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const Point a = Key(m.positions_mm[m.indices[3 * t + k]]);
        const Point b = Key(m.positions_mm[m.indices[3 * t + (k + 1) % 3]]);
        ASSERT_NE(a, b) << "degenerate triangle " << t;
        ++directed[{a, b}];
      }
    }
    int bad = 0;
    for (const auto& [edge, count] : directed) {
      const auto back = directed.find({edge.second, edge.first});
      if (count != 1 || back == directed.end() || back->second != 1) ++bad;
    }
    EXPECT_EQ(bad, 0);
    EXPECT_GT(SignedVolume(m), 0);
    for (const Eigen::Vector3f& n : m.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
  }
}

TEST(ThesisParts, FlatFacesHaveSplitVertices) {
  // a triangle's vertex normals agree with its face normal: no smoothing across a sharp edge
  for (const GeneratedPart& part : BuildThesisParts(ThesisPartDimensions{})) {
    SCOPED_TRACE(part.file_stem);
    const TriangleMesh& m = part.mesh;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      const Eigen::Vector3f& a = m.positions_mm[m.indices[3 * t]];
      const Eigen::Vector3f& b = m.positions_mm[m.indices[3 * t + 1]];
      const Eigen::Vector3f& c = m.positions_mm[m.indices[3 * t + 2]];
      const Eigen::Vector3f face = (b - a).cross(c - a).normalized();
      for (int k = 0; k < 3; ++k) {
        ASSERT_GT(m.normals[m.indices[3 * t + k]].dot(face), std::cos(16.0 * kPi / 180))
            << "triangle " << t;
      }
    }
  }
}

TEST(ThesisParts, BasePlateIs560AcrossWithItsTopAtZero) {
  const ThesisPartDimensions dims;
  const Eigen::AlignedBox3f box = Part(BuildThesisParts(dims), "base_plate").mesh.Bounds();
  EXPECT_NEAR(box.max().x() - box.min().x(), 560.0, 1e-3);
  EXPECT_NEAR(box.max().y() - box.min().y(), 560.0, 1e-3);
  EXPECT_NEAR(box.max().z(), 0.0, 1e-6);
  EXPECT_NEAR(box.min().z(), -12.0, 1e-6);
}

TEST(ThesisParts, BellCrankArmsEndInBossesAtL0AndL1) {
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& crank = Part(parts, "bell_crank").mesh;
  const double g = dims.gamma_deg * kPi / 180;
  // the L1 arm's pin hole is centred L1 from the origin at -gamma (bay frame mirrors the thesis)
  const std::vector<Eigen::Vector2d> joints = {
      {0, 0}, {dims.L0_mm, 0}, dims.L1_mm * Eigen::Vector2d(std::cos(-g), std::sin(-g))};
  for (const Eigen::Vector2d& joint : joints) {
    SCOPED_TRACE(joint.transpose());
    // the hole's rim: the vertices nearest the joint, all at one radius
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int count = 0;
    double r_min = 1e9, r_max = 0;
    for (const Eigen::Vector3f& p : crank.positions_mm) {
      const double r = (p.head<2>().cast<double>() - joint).norm();
      if (r > 8) continue;
      sum += p.head<2>().cast<double>();
      ++count;
      r_min = std::min(r_min, r);
      r_max = std::max(r_max, r);
    }
    ASSERT_GT(count, 8);
    EXPECT_LT((sum / count - joint).norm(), 1e-3);
    EXPECT_NEAR(r_min, r_max, 1e-3);
    EXPECT_GT(r_min, 5.0);  // a pin of radius 5 passes
    // and a boss round it: material reaches past the hole in every direction
    double boss = 0;
    for (const Eigen::Vector3f& p : crank.positions_mm) {
      const double r = (p.head<2>().cast<double>() - joint).norm();
      if (r < 16) boss = std::max(boss, r);
    }
    EXPECT_GT(boss, 10.0);
  }
  const Eigen::AlignedBox3f box = crank.Bounds();
  EXPECT_NEAR(box.min().z(), 30.0, 1e-6);
  EXPECT_NEAR(box.max().z(), 38.0, 1e-6);
}

TEST(ThesisParts, LinksSpanTheirLengthsInTheirLayers) {
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  struct Expect {
    const char* stem;
    double length_mm, z0, z1;
  };
  for (const Expect& e : {Expect{"link_L2", dims.L2_mm, 40, 48}, Expect{"link_L4", dims.L4_mm, 20, 28},
                          Expect{"rocker", dims.L5_mm, 10, 18}}) {
    SCOPED_TRACE(e.stem);
    const TriangleMesh& m = Part(parts, e.stem).mesh;
    // the bar's vertices (not its pin's) lie in its layer, and its holes are at 0 and length
    int in_layer = 0;
    double far_hole = 0;
    for (const Eigen::Vector3f& p : m.positions_mm) {
      if (p.z() == static_cast<float>(e.z0) || p.z() == static_cast<float>(e.z1)) ++in_layer;
      const double r = (p.head<2>().cast<double>() - Eigen::Vector2d(e.length_mm, 0)).norm();
      if (std::abs(r - 5.3) < 1e-3) far_hole = std::max(far_hole, r);
    }
    EXPECT_GT(in_layer, 50);
    EXPECT_NEAR(far_hole, 5.3, 1e-3);
  }
}

TEST(ThesisParts, RibUpperEdgeFollowsTheParabola) {
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& rib = Part(parts, "rib").mesh;
  const double r0 = dims.p1_radius_mm - dims.C1_mm - dims.C2_mm;
  ASSERT_NEAR(r0, 70.0, 1e-12);
  for (double x : {100.0, 500.0, 1000.0}) {
    SCOPED_TRACE(x);
    double top = -1e9;
    for (const Eigen::Vector3f& p : rib.positions_mm) {
      if (std::abs(p.x() - x) < 1e-3) top = std::max(top, static_cast<double>(p.y()));
    }
    const double parabola = ((r0 + x) * (r0 + x) - r0 * r0) / (4 * dims.focal_length_mm) +
                            dims.rib_edge_above_hinge_mm;
    EXPECT_NEAR(top, parabola, 1.0);
    EXPECT_NEAR(top, RibUpperEdgeY(dims, x), 1e-3);
  }
  // the panel is 20 thick about z = 0, reaches the rim and holds its hinge at the origin
  const Eigen::AlignedBox3f box = rib.Bounds();
  EXPECT_NEAR(box.max().z(), 10.0, 1e-6);
  EXPECT_NEAR(box.max().x(), dims.rim_radius_mm - r0, 1e-3);
  EXPECT_LT(box.min().x(), -15.0);
  EXPECT_GT(box.min().x(), -25.0);
  EXPECT_LT(box.min().y(), -60.0);
}

TEST(ThesisParts, RibRootSwingsClearOfTheColumn) {
  // every rib vertex near the root stays within 25 mm of the hinge, so at any swing it keeps
  // 70 - 25 = 45 mm from the axis, outside the hub's column (radius 40)
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& rib = Part(parts, "rib").mesh;
  for (const Eigen::Vector3f& p : rib.positions_mm) {
    if (p.x() < 0) {
      EXPECT_LT(p.head<2>().norm(), 25.0f) << p.transpose();
    }
  }
}

TEST(ThesisParts, HubHoldsEachRibHingeAtItsAzimuth) {
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& hub = Part(parts, "hub").mesh;
  const double r6 = dims.p1_radius_mm - dims.C1_mm - dims.C2_mm;
  const double h6 = dims.p1_height_mm + dims.C4_mm;
  for (int k = 0; k < dims.ribs; ++k) {
    SCOPED_TRACE(k);
    const double a = (dims.azimuth0_deg + 360.0 * k / dims.ribs) * kPi / 180;
    const Eigen::Vector3d e_r(std::cos(a), std::sin(a), 0);
    const Eigen::Vector3d e_theta(-std::sin(a), std::cos(a), 0);
    // the hinge pin's axis runs along e_theta through p6: its rim vertices are 5 mm from it
    int rim = 0;
    for (const Eigen::Vector3f& p : hub.positions_mm) {
      const Eigen::Vector3d d = p.cast<double>() - (r6 * e_r + h6 * Eigen::Vector3d::UnitZ());
      const double off_axis = (d - d.dot(e_theta) * e_theta).norm();
      if (std::abs(off_axis - 5.0) < 1e-3 && std::abs(d.dot(e_theta)) < 30) ++rim;
    }
    EXPECT_GE(rim, 48);  // two rims of 24
  }
}

TEST(ThesisParts, SliderAndGuideShareTheLayerAndTheRailTop) {
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const Eigen::AlignedBox3f slider = Part(parts, "slider").mesh.Bounds();
  const Eigen::AlignedBox3f guide = Part(parts, "linear_guide").mesh.Bounds();
  EXPECT_NEAR((slider.min().z() + slider.max().z()) / 2, 44.0, 1e-4);
  EXPECT_NEAR((guide.min().z() + guide.max().z()) / 2, 44.0, 1e-4);
  EXPECT_NEAR(slider.min().y(), guide.max().y(), 1e-4);  // the slider sits on the rail
  EXPECT_NEAR(guide.min().y(), -dims.p1_height_mm, 1e-4);
  // the rail carries the block (±25 mm) over p3's travel, bay x from -130 to -59
  EXPECT_LT(guide.min().x(), -130.0 - 25.0);
  EXPECT_GT(guide.max().x(), -59.0 + 25.0);
}

TEST(ThesisParts, TorsionSpringIsAHelixOfTheThesisWireCoilAndArms) {
  // §5.2: wire 2, mean coil 27.5, body 12 long, arms 45 at 50 degrees in the free state. The
  // coil's centreline starts at z = 9 (2 mm clear of the 12 mm rib) at azimuth -125 degrees (the
  // rib arm at -35, tangent there) and rises one pitch a turn clockwise over SpringBodyTurns turns
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& spring = Part(parts, "torsion_spring").mesh;
  const double coil_r = 13.75, z0 = 9, phi0 = -125 * kPi / 180;
  const double turns = SpringBodyTurns(dims);
  EXPECT_NEAR(turns, 4 + 230.0 / 360, 1e-12);
  const double pitch = 10 / turns;
  int body = 0;
  for (const Eigen::Vector3f& p : spring.positions_mm) {
    if (p.z() < z0 + 1.5 || p.z() > z0 + 10 - 1.5) continue;  // the coil between the arms' planes
    ++body;
    const double rho = p.head<2>().cast<double>().norm();
    const double psi = std::atan2(p.y(), p.x());
    // the helix's centreline at this azimuth, on the nearest turn
    const double base = z0 + pitch * (phi0 - psi) / (2 * kPi);
    const double z_c = base + pitch * std::round((p.z() - base) / pitch);
    EXPECT_NEAR(std::hypot(rho - coil_r, p.z() - z_c), 1.0, 0.05) << p.transpose();
  }
  EXPECT_GT(body, 1000);
  // the arms' tips: tangent arms of 45 from a coil of radius 13.75 end 47.05 from the axis, at
  // atan(13.75 / 45) behind (rib arm, its root clockwise of it) or ahead of (fixed arm) the
  // arm's own direction
  Eigen::Vector2d tip_rib = Eigen::Vector2d::Zero(), tip_fixed = Eigen::Vector2d::Zero();
  int n_rib = 0, n_fixed = 0;
  for (const Eigen::Vector3f& p : spring.positions_mm) {
    if (p.head<2>().norm() < 44) continue;
    if (p.z() < z0 + 5) {
      tip_rib += p.head<2>().cast<double>();
      ++n_rib;
    } else {
      tip_fixed += p.head<2>().cast<double>();
      ++n_fixed;
    }
  }
  ASSERT_GT(n_rib, 16);
  ASSERT_GT(n_fixed, 16);
  tip_rib /= n_rib;
  tip_fixed /= n_fixed;
  EXPECT_NEAR(tip_rib.norm(), std::hypot(45.0, coil_r), 1e-3);
  EXPECT_NEAR(tip_fixed.norm(), std::hypot(45.0, coil_r), 1e-3);
  const double lead = std::atan2(coil_r, 45.0);
  const double rib_arm = std::atan2(tip_rib.y(), tip_rib.x()) + lead;
  const double fixed_arm = std::atan2(tip_fixed.y(), tip_fixed.x()) - lead;
  EXPECT_NEAR((rib_arm - fixed_arm) * 180 / kPi, 50.0, 0.01);
  EXPECT_NEAR(fixed_arm * 180 / kPi, -85.0, 0.01);
  // the wire stays within its layer: 8 to 20 along the hinge axis
  const Eigen::AlignedBox3f box = spring.Bounds();
  EXPECT_NEAR(box.min().z(), 8.0, 0.02);
  EXPECT_NEAR(box.max().z(), 20.0, 0.02);
}

TEST(ThesisParts, HoneycombRibEdgeFollowsTheParabolaFromTheSpliceToTheRim) {
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& rib = Part(parts, "release_honeycomb_rib").mesh;
  const double r0 = dims.release_hinge_radius_mm;
  for (double x : {300.0, 600.0, 1000.0}) {
    SCOPED_TRACE(x);
    double top = -1e9;
    for (const Eigen::Vector3f& p : rib.positions_mm) {
      if (std::abs(p.x() - x) < 1e-3) top = std::max(top, static_cast<double>(p.y()));
    }
    const double parabola = ((r0 + x) * (r0 + x) - r0 * r0) / (4 * dims.focal_length_mm) +
                            dims.release_edge_above_hinge_mm;
    EXPECT_NEAR(top, parabola, 1e-3);
    EXPECT_NEAR(top, ReleaseRibUpperEdgeY(dims, x), 1e-3);
  }
  // from the aluminium rib's end to the rim; the 20 mm panel with buttons 2 mm proud each side
  const Eigen::AlignedBox3f box = rib.Bounds();
  EXPECT_NEAR(box.min().x(), 250.0, 1e-3);
  EXPECT_NEAR(box.max().x(), dims.rim_radius_mm - r0, 1e-3);
  EXPECT_NEAR(box.max().z(), 12.0, 1e-6);
}

TEST(ThesisParts, AluminiumRibHasTheThesisMassAndCentreOfGravity) {
  // §5.2: 214 g with its CG 120.4 mm from the hinge; aluminium 6061 at 2.7 g/cm^3 (§3.4.2)
  const std::vector<GeneratedPart> parts = BuildThesisParts(ThesisPartDimensions{});
  const TriangleMesh& rib = Part(parts, "release_al_rib").mesh;
  const MassProperties props = ComputeMassProperties(rib, 2.7);
  ASSERT_TRUE(props.ok()) << props.warning;
  EXPECT_NEAR(props.mass_kg, 0.214, 0.02 * 0.214);
  EXPECT_NEAR(props.p_MCm_mm.head<2>().norm(), 120.4, 2.5);
}

TEST(ThesisParts, FixtureBasePlateIs700By300WithItsTopAtZero) {
  const std::vector<GeneratedPart> parts = BuildThesisParts(ThesisPartDimensions{});
  const Eigen::AlignedBox3f box = Part(parts, "fixture_base_plate").mesh.Bounds();
  EXPECT_NEAR(box.max().x() - box.min().x(), 700.0, 1e-3);
  EXPECT_NEAR(box.max().y() - box.min().y(), 300.0, 1e-3);
  EXPECT_NEAR(box.max().z(), 0.0, 1e-6);
  EXPECT_NEAR(box.min().z(), -10.0, 1e-6);
}

// The 48-rib antenna's parts are sized for its hinge radius: the ribs reach the rim from there,
// the hub drum carries the brackets' feet (30 mm either side of the hinge), and the feed's mouth
// is in the focal plane of the paraboloid through the ribs' edges.
TEST(ThesisParts, AntennaFortyEightFitsItsHingeRadius) {
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  auto bounds = [&](const std::string& stem) {
    for (const GeneratedPart& part : parts) {
      if (part.file_stem == stem) return part.mesh.Bounds();
    }
    ADD_FAILURE() << "no part " << stem;
    return Eigen::AlignedBox3f();
  };
  const double r0 = dims.release48_hinge_radius_mm;
  EXPECT_NEAR(bounds("antenna48_honeycomb_rib").max().x(), dims.rim_radius_mm - r0, 1.0);
  EXPECT_NEAR(bounds("release_honeycomb_rib").max().x(), dims.rim_radius_mm - dims.release_hinge_radius_mm, 1.0);
  // the drum reaches past the brackets' outer feet
  EXPECT_GE(bounds("release_hub").max().x(), r0 + 30);
  EXPECT_NEAR(bounds("release_hub").max().z(), 0.0, 1e-4);
  // 48 bays side by side: the bracket's width along the hinge axis fits its share of the circle
  // at the hinge and at its feet' inner ends, where the bays are closest
  const Eigen::AlignedBox3f bracket = bounds("antenna48_bracket");
  EXPECT_LT(bracket.max().z() - bracket.min().z(), 2 * kPi * r0 / 48);
  float foot_z_min = 1e9f, foot_z_max = -1e9f;
  for (const GeneratedPart& part : parts) {
    if (part.file_stem != "antenna48_bracket") continue;
    for (const Eigen::Vector3f& p : part.mesh.positions_mm) {
      if (p.x() < -29) foot_z_min = std::min(foot_z_min, p.z()), foot_z_max = std::max(foot_z_max, p.z());
    }
  }
  EXPECT_LT(foot_z_max - foot_z_min, 2 * kPi * (r0 + bracket.min().x()) / 48);
  EXPECT_LT(bracket.min().x(), -29.0f);
  // the feed's mouth in the focal plane: vertex (the edge's paraboloid continued to the axis) + f
  const double vertex_z = dims.release_hinge_height_mm + dims.release_edge_above_hinge_mm - r0 * r0 / (4 * dims.focal_length_mm);
  for (const GeneratedPart& part : parts) {
    if (part.file_stem != "feed_horn") continue;
    double mouth_z = 1e9;  // the lowest point of the horn, above the struts' feet
    for (const Eigen::Vector3f& p : part.mesh.positions_mm) {
      if (p.head<2>().norm() > 50 && p.z() > 500) mouth_z = std::min(mouth_z, static_cast<double>(p.z()));
    }
    EXPECT_NEAR(mouth_z, vertex_z + dims.focal_length_mm, 1e-3);
  }
}

// ---- the parts added for the three antennas ----

// the vertices of `mesh` within `r_mm` of the line through p along unit d, and their distances
std::vector<double> DistancesFromAxis(const TriangleMesh& mesh, const Eigen::Vector3d& p,
                                      const Eigen::Vector3d& d, double r_mm) {
  std::vector<double> out;
  for (const Eigen::Vector3f& v : mesh.positions_mm) {
    const Eigen::Vector3d q = v.cast<double>() - p;
    const double off = (q - q.dot(d) * d).norm();
    if (off < r_mm) out.push_back(off);
  }
  return out;
}

int CountNear(const std::vector<double>& values, double target) {
  int n = 0;
  for (const double v : values) n += std::abs(v - target) < 1e-3;
  return n;
}

TEST(ThesisParts, RibInsertsAndBoltsHoldTheRockerToThePanel) {
  // §3.4: the rocker bolts to the 20 mm panel through bonded inserts, at x = 45 and 100 along it
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& rocker = Part(parts, "rocker").mesh;
  const TriangleMesh& inserts = Part(parts, "rib_inserts").mesh;
  const TriangleMesh& bolts = Part(parts, "rib_bolts").mesh;
  for (const double x : {45.0, 100.0}) {
    SCOPED_TRACE(x);
    const Eigen::Vector3d axis_p(x, 0, 0), axis_d = Eigen::Vector3d::UnitZ();
    EXPECT_GE(CountNear(DistancesFromAxis(rocker, axis_p, axis_d, 4), 3.2), 48);   // its hole
    EXPECT_GE(CountNear(DistancesFromAxis(inserts, axis_p, axis_d, 4), 3.2), 48);  // the bore
    EXPECT_GE(CountNear(DistancesFromAxis(inserts, axis_p, axis_d, 10), 9.0), 48); // the flange
    EXPECT_GE(CountNear(DistancesFromAxis(bolts, axis_p, axis_d, 3.5), 3.0), 48);  // the shank
  }
  // the inserts' flanges stand 1.2 proud of the panel's -z face; the bolts' heads lie on the
  // rocker's face (z 18) under the coupler's layer (20), their nuts on the flanges
  const Eigen::AlignedBox3f in_box = inserts.Bounds(), bolt_box = bolts.Bounds();
  EXPECT_NEAR(in_box.min().z(), -dims.rib_thickness_mm / 2 - 1.2, 1e-4);
  EXPECT_LT(in_box.max().z(), dims.rib_thickness_mm / 2);
  EXPECT_NEAR(bolt_box.max().z(), 19.8, 1e-4);
  EXPECT_NEAR(bolt_box.min().z(), -15.2, 1e-4);
  // all of it within the rocker's width
  EXPECT_LT(std::max(std::abs(bolt_box.min().y()), bolt_box.max().y()), 9.0f + 1e-4f);
  EXPECT_LT(std::max(std::abs(in_box.min().y()), in_box.max().y()), 9.0f + 1e-4f);
}

TEST(ThesisParts, RibMountBearingsRingEveryHingePin) {
  // §3.4: "rib mount which has bearing on its hole": a bearing in each clevis cheek of hub.glb
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& bearings = Part(parts, "rib_mount").mesh;
  const double r6 = 70, h6 = 250;
  for (int k = 0; k < dims.ribs; ++k) {
    SCOPED_TRACE(k);
    const double a = (dims.azimuth0_deg + 360.0 * k / dims.ribs) * kPi / 180;
    const Eigen::Vector3d p6(r6 * std::cos(a), r6 * std::sin(a), h6);
    const Eigen::Vector3d e_theta(-std::sin(a), std::cos(a), 0);
    // each bore is the pin's radius: 2 bearings x 2 rims x 24 segments, each point twice (the
    // flat face's normal and the bore's)
    int bore = 0;
    for (const Eigen::Vector3f& v : bearings.positions_mm) {
      const Eigen::Vector3d q = v.cast<double>() - p6;
      const double along = -q.dot(e_theta);  // the hinge frame's z = -e_theta
      if (std::abs((q + along * e_theta).norm() - 5.0) < 1e-3) {
        ++bore;
        EXPECT_TRUE((along >= -18 - 1e-3 && along <= -15.8 + 1e-3) || (along >= 23.8 - 1e-3 && along <= 26 + 1e-3))
            << along;
      }
    }
    EXPECT_EQ(bore, 192);
  }
}

TEST(ThesisParts, MeshButtonsStandBelowTheUpperEdgeAtThePitch) {
  // §5.5: buttons every mesh_button_pitch_mm along the rib's upper edge, 8 below it, heads 7 in
  // radius proud 3 of both faces; on the six-bar rib from 200 (past the rocker) to the rim
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& buttons = Part(parts, "mesh_buttons").mesh;
  int caps = 0;
  for (double x = 200; x < 1130 - 12; x += dims.mesh_button_pitch_mm) {
    SCOPED_TRACE(x);
    const Eigen::Vector3d c(x, RibUpperEdgeY(dims, x) - 8, 0);
    const std::vector<double> r = DistancesFromAxis(buttons, c, Eigen::Vector3d::UnitZ(), 7.5);
    EXPECT_EQ(CountNear(r, 0.0), 2);  // the two caps' centres
    EXPECT_GE(CountNear(r, 7.0), 48);
    caps += 2;
  }
  EXPECT_EQ(caps, 14);  // seven buttons
  // under the edge: at the tip the edge's slope 0.37 leaves 8 cos(atan 0.37) - 7 = 0.5 mm
  for (const Eigen::Vector3f& p : buttons.positions_mm) {
    EXPECT_LT(p.y(), RibUpperEdgeY(dims, p.x()) - 0.5) << p.transpose();
  }
  const Eigen::AlignedBox3f box = buttons.Bounds();
  EXPECT_NEAR(box.max().z(), dims.rib_thickness_mm / 2 + 3, 1e-4);
  EXPECT_NEAR(box.min().z(), -dims.rib_thickness_mm / 2 - 3, 1e-4);
  EXPECT_NEAR(box.min().x(), 193, 1e-3);
}

TEST(ThesisParts, ReleaseMeshButtonsEncloseTheHoneycombRibsOwn) {
  // the ch. 5 buttons as a part of their own, where the honeycomb rib's buttons stand: every
  // honeycomb vertex proud of the panel lies inside one of them
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& honeycomb = Part(parts, "release_honeycomb_rib").mesh;
  const TriangleMesh& buttons = Part(parts, "release_mesh_buttons").mesh;
  std::vector<Eigen::Vector2d> centres;
  for (double x = 300; x < 1140 - 12; x += dims.mesh_button_pitch_mm) {
    centres.emplace_back(x, ReleaseRibUpperEdgeY(dims, x) - 8);
    const std::vector<double> r = DistancesFromAxis(
        buttons, Eigen::Vector3d(x, centres.back().y(), 0), Eigen::Vector3d::UnitZ(), 7.5);
    EXPECT_EQ(CountNear(r, 0.0), 2) << x;
  }
  EXPECT_EQ(centres.size(), 6u);
  int proud = 0;
  for (const Eigen::Vector3f& p : honeycomb.positions_mm) {
    if (std::abs(p.z()) <= dims.rib_thickness_mm / 2) continue;
    ++proud;
    double nearest = 1e9;
    for (const Eigen::Vector2d& c : centres) nearest = std::min(nearest, (p.head<2>().cast<double>() - c).norm());
    EXPECT_LT(nearest, 7.0) << p.transpose();
    EXPECT_LT(std::abs(p.z()), dims.rib_thickness_mm / 2 + 3);
  }
  EXPECT_GT(proud, 0);
}

TEST(ThesisParts, SliderPulleyGrooveIsOnTheRadialLineAtTheRopesPlane) {
  // docs/rope-pulley.md: the slider pulley's axle on the rib's radial line (bay z = 0) at the
  // slider pin's radius, its pitch radius 10 in the rope's plane 25 above the plate (slider y -25)
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& pulley = Part(parts, "slider_pulley").mesh;
  const std::vector<double> r =
      DistancesFromAxis(pulley, Eigen::Vector3d(0, -25, 0), Eigen::Vector3d::UnitY(), 20);
  double groove = 1e9;
  for (const Eigen::Vector3f& p : pulley.positions_mm) {
    if (std::abs(p.y() + 25) < 1e-4) groove = std::min(groove, static_cast<double>(std::hypot(p.x(), p.z())));
  }
  EXPECT_NEAR(groove, dims.slider_pulley_radius_mm, 1e-3);
  EXPECT_GE(CountNear(r, 13.0), 96);  // the flanges
  // from the rail's top (the block's bottom) into the slider block's -z face, no further
  const Eigen::AlignedBox3f box = pulley.Bounds();
  EXPECT_NEAR(box.min().y(), -dims.p1_height_mm + 14, 1e-4);
  EXPECT_NEAR(box.max().z(), 35, 1e-4);
  const Eigen::AlignedBox3f slider = Part(parts, "slider").mesh.Bounds();
  EXPECT_LT(box.max().z(), slider.min().z() + 3);
}

TEST(ThesisParts, FixedPulleysStandHalfwayBetweenTheBaysAtTheRopeRadius) {
  // docs/rope-pulley.md: F_k at R_f = 234.3, azimuth 22.5 + 45 (k + 0.5) degrees, pitch radius 30
  // in the rope's plane z = 25; F_0 the motor's drum, its barrel 30 in radius from z 16 to 34
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& pulleys = Part(parts, "fixed_pulleys").mesh;
  const TriangleMesh& drum = Part(parts, "rope_drum").mesh;
  for (int k = 0; k < dims.ribs; ++k) {
    SCOPED_TRACE(k);
    const double a = (dims.azimuth0_deg + 45 * (k + 0.5)) * kPi / 180;
    const Eigen::Vector3d c(234.3 * std::cos(a), 234.3 * std::sin(a), 25);
    const TriangleMesh& mesh = k == 0 ? drum : pulleys;
    const std::vector<double> r = DistancesFromAxis(mesh, c, Eigen::Vector3d::UnitZ(), 40);
    double groove = 1e9, flange = 0;
    for (const Eigen::Vector3f& p : mesh.positions_mm) {
      const double d = std::hypot(p.x() - c.x(), p.y() - c.y());
      if (d > 40) continue;
      flange = std::max(flange, d);
      if (std::abs(p.z() - 25) < 1e-4) groove = std::min(groove, d);
    }
    EXPECT_GE(CountNear(r, 30.0), 32);
    if (k > 0) {
      EXPECT_NEAR(groove, 30, 1e-3);
    }
    EXPECT_NEAR(flange, 34, 1e-3);
    // the deployed slider block's face (below its pin) is 54 off its bay plane; the pulley's
    // centre is R_f sin(22.5 deg) = 89.66 off both neighbouring planes: its flange stays clear
    double block_face = 0;
    for (const Eigen::Vector3f& p : Part(parts, "slider").mesh.positions_mm) {
      if (p.y() < -20) block_face = std::max(block_face, static_cast<double>(p.z()));
    }
    EXPECT_NEAR(block_face, 54, 1e-4);
    EXPECT_GT(234.3 * std::sin(kPi / 8) - flange - block_face, 1.6) << flange;
  }
  EXPECT_EQ(pulleys.Bounds().min().z(), -0.5f);  // the mounts stand on the plate
}

TEST(ThesisParts, LatchPinTaperSeatsInTheSliderCatchWhenDeployed) {
  // §3.4.1: the brass pin's taper fits the provision on the slider at the slider's deployed
  // place, theta1 = 72 deg: p3 at bay x = -(60 cos 72 + 70 cos(asin(60 sin 72 / 70))) = -59.0844
  // (docs/frames.md: r_s = 210.9156 = 270 - 59.0844)
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const double x3 = LatchedSliderX(dims);
  EXPECT_NEAR(x3, -59.0844, 1e-4);
  const TriangleMesh& pin = Part(parts, "latch_pin").mesh;
  const TriangleMesh& catch_part = Part(parts, "latch_catch").mesh;
  const Eigen::Vector3d axis_p(0, -25, 8), axis_d = Eigen::Vector3d::UnitX();
  // the pin: taper from 4 across at its tip to 10 over 8 mm, then the collar and the thread
  const Eigen::AlignedBox3f pin_box = pin.Bounds();
  const double tip = pin_box.min().x();
  EXPECT_NEAR(tip, x3 + 23, 1e-3);
  EXPECT_NEAR(pin_box.max().x(), -3, 1e-4);
  auto pin_r = [&](double x) { return 2 + 3 * (x - tip) / 8; };
  // the catch, moved with the slider to x3: its seat's floor 0.5 past the tip, its cone 0.2 wider
  int seat = 0;
  for (const Eigen::Vector3f& v : catch_part.positions_mm) {
    const Eigen::Vector3d q = v.cast<double>() + Eigen::Vector3d(x3, 0, 0) - axis_p;
    const double r = (q - q.dot(axis_d) * axis_d).norm();
    const double x = q.x();
    if (r < 5.5 && x > tip + 1e-3) {
      ++seat;
      EXPECT_NEAR(r - pin_r(x), 0.2, 1e-3) << x;
    }
    if (r < 1e-4 && x > 0) {
      EXPECT_NEAR(x - tip, -0.5, 1e-3);  // the seat's floor
    }
  }
  EXPECT_GE(seat, 48);
  // the mount stands on the plate beside the crank mount's foot, the nut on its far face
  const Eigen::AlignedBox3f mount = Part(parts, "latch_mount").mesh.Bounds();
  const Eigen::AlignedBox3f crank_mount = Part(parts, "crank_mount").mesh.Bounds();
  EXPECT_NEAR(mount.min().y(), -dims.p1_height_mm, 1e-4);
  EXPECT_LT(mount.max().z(), crank_mount.min().z());
  double upright_face = -1e9;  // the upright above the foot, whose far face the nut bears on
  for (const Eigen::Vector3f& p : Part(parts, "latch_mount").mesh.positions_mm) {
    if (p.y() > -dims.p1_height_mm + 6) upright_face = std::max(upright_face, static_cast<double>(p.x()));
  }
  const Eigen::AlignedBox3f nut = Part(parts, "latch_nut").mesh.Bounds();
  EXPECT_NEAR(nut.min().x(), upright_face, 1e-4);
  EXPECT_LT(nut.max().x(), pin_box.max().x());
}

TEST(ThesisParts, FeedStrutsHoldTheHornsMouthAtTheSixBarFocus) {
  // the six-bar's paraboloid passes 22 above the hinge at radius 70, height 250: vertex at
  // 272 - 70^2 / 6400, focus f = 1600 above; scenes lift feed_horn.glb (made at the 48-rib
  // antenna's focus) by 195.484375 to it
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const double z_f = SixBarFocusZ(dims);
  EXPECT_DOUBLE_EQ(z_f, 272 - 4900.0 / 6400 + 1600);
  const TriangleMesh& horn = Part(parts, "feed_horn").mesh;
  EXPECT_NEAR(z_f - horn.Bounds().min().z(), 195.484375, 1e-4);  // scenes/six_bar.toml
  const TriangleMesh& struts = Part(parts, "feed_struts").mesh;
  const Eigen::AlignedBox3f box = struts.Bounds();
  EXPECT_NEAR(box.min().z(), 287.5, 1e-4);  // the lugs, in hub.glb's cap (top at 288)
  EXPECT_NEAR(box.max().z(), z_f + 11, 1e-3);
  for (const Eigen::Vector3f& p : struts.positions_mm) {
    const double r = p.head<2>().norm();
    EXPECT_LT(r, 72 + 1e-3);
    // clear of the horn's outside (radius 60 at the mouth, 24 at 150 above), but for the ring's
    // 0.05 mm grip
    if (p.z() >= z_f && p.z() <= z_f + 150) {
      EXPECT_GT(r, 60 - 36 * (p.z() - z_f) / 150 - 0.051);
    }
    if (p.z() > z_f - 100 && p.z() < z_f) {
      EXPECT_GT(r, 60) << p.transpose();
    }
  }
}

TEST(ThesisParts, RingJointPartsHoldTheSpidersTrunnions) {
  // the U joint at A (400 along the rocker, 25 off the panel's mid-plane): the rib's 90-degree
  // part holds the trunnions along its y (u1), the leg's along n; the spider reaches through both
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  // the trunnions' holes, 2.6 in radius round an axis along y, in two ears with two faces each
  auto holes = [&](const char* stem, const Eigen::Vector3d& centre) {
    return CountNear(DistancesFromAxis(Part(parts, stem).mesh, centre, Eigen::Vector3d::UnitY(), 3), 2.6);
  };
  EXPECT_GE(holes("ring_rib_bracket", Eigen::Vector3d(400, 0, -25)), 96);
  EXPECT_GE(holes("ring_yoke", Eigen::Vector3d::Zero()), 96);
  const Eigen::AlignedBox3f b = Part(parts, "ring_rib_bracket").mesh.Bounds();
  const Eigen::AlignedBox3f s = Part(parts, "ring_spider").mesh.Bounds();
  EXPECT_NEAR(b.max().z(), -dims.rib_thickness_mm / 2 + 0.5, 1e-4);  // bonded 0.5 into the face
  EXPECT_NEAR(b.max().y(), 11, 1e-4);
  EXPECT_NEAR(s.max().x(), 11.5, 1e-4);  // past the rib's ears (6.5 .. 10.5)
  EXPECT_NEAR(s.max().y(), 12, 1e-4);    // past the leg's
  // the panel holds the plate: at x 388 .. 412 the rib's lower edge is below y = -11 (the rib
  // is mounted 0.5715 deg below the rocker)
  const double tilt = 0.5715 * kPi / 180;
  for (const double x : {388.0, 412.0}) {
    const double lower = RibUpperEdgeY(dims, x) - (90 - 65 * x / 1130);
    EXPECT_LT(lower * std::cos(tilt) - x * std::sin(tilt), -11) << x;
  }
}

TEST(ThesisParts, RingTelescopeFoldsBetweenTheJointsWhenStowed) {
  // stowed, the leg is 2 [(70 + 400 cos 76.683) sin 22.5 - 25 cos 22.5] = 77.90 mm
  // (docs/seven-bar.md); the guide from 15 past A and the rod to 15 short of B must pass each
  // other's ends: the guide's end short of the slider mount, the rod's past the guide base
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const double beta = 76.682868 * kPi / 180;
  const double leg = 2 * ((70 + 400 * std::cos(beta)) * std::sin(kPi / 8) - 25 * std::cos(kPi / 8));
  EXPECT_NEAR(leg, 77.90, 0.01);
  const Eigen::AlignedBox3f guide = Part(parts, "ring_housing").mesh.Bounds();
  const Eigen::AlignedBox3f base = Part(parts, "ring_guide_base").mesh.Bounds();
  const Eigen::AlignedBox3f rod = Part(parts, "ring_rod").mesh.Bounds();
  const Eigen::AlignedBox3f mount = Part(parts, "ring_slider_mount").mesh.Bounds();
  EXPECT_LT(guide.max().x(), leg + mount.min().x());
  EXPECT_GT(leg + rod.min().x(), base.max().x());
  EXPECT_NEAR(guide.max().x() - guide.min().x(), dims.ring_stage_length_mm, 1e-4);
}

TEST(ThesisParts, SparSleevesTheBracketsSparStub) {
  // the stub: x -10 .. 10, 18 .. 38 above the floor, off the outer cheek along -z
  const ThesisPartDimensions dims;
  const std::vector<GeneratedPart> parts = BuildThesisParts(dims);
  const TriangleMesh& bracket = Part(parts, "release_bracket").mesh;
  const TriangleMesh& spar = Part(parts, "spar").mesh;
  const double floor_y = -dims.release_hinge_height_mm;
  int stub = 0;
  for (const Eigen::Vector3f& p : bracket.positions_mm) {
    if (p.z() > -30) continue;  // the stub's end, inside the sleeve
    ++stub;
    EXPECT_LT(std::abs(p.x()), 10.2);
    EXPECT_LT(std::abs(p.y() - (floor_y + 28)), 10.2);
  }
  EXPECT_EQ(stub, 12);  // the stub's end face: 4 corners, each with 3 faces' normals
  const Eigen::AlignedBox3f box = spar.Bounds();
  EXPECT_NEAR(box.max().z(), -28, 1e-4);
  EXPECT_NEAR(box.min().z(), -28 - dims.spar_length_mm - 7, 1e-4);
  EXPECT_NEAR(box.min().y(), floor_y, 1e-4);  // its foot on the plate
}

}  // namespace
}  // namespace unfurl
