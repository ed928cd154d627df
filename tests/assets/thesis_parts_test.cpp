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
      {"antenna48_bracket", "release_bay"}, {"release_central_pulley", "hub"}};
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

}  // namespace
}  // namespace unfurl
