// Mass properties against the closed forms of a box (mass, centre, inertia, parallel axis), and
// the open or inside-out mesh reported with its warning text (issue 4 item 1).
#include "assets/mass_properties.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "assets/mesh_builder.h"
#include "assets/thesis_parts.h"

namespace unfurl {
namespace {

constexpr double kAluminiumGCm3 = 2.7;  // thesis §3.4.2

// an a x b x c box from p_min, eight shared corners, twelve outward triangles
TriangleMesh SharedCornerBox(const Eigen::Vector3d& p_min, double a_mm, double b_mm, double c_mm) {
  TriangleMesh mesh;
  mesh.name = "box";
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = p_min + Eigen::Vector3d((k & 1) ? a_mm : 0, (k & 2) ? b_mm : 0,
                                                      (k & 4) ? c_mm : 0);
    mesh.positions_mm.push_back(p.cast<float>());
    mesh.normals.push_back(Eigen::Vector3f::UnitZ());
  }
  // faces -x, +x, -y, +y, -z, +z, each as two counter-clockwise triangles seen from outside
  const std::uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    for (std::uint32_t i : {q[0], q[1], q[2], q[0], q[2], q[3]}) mesh.indices.push_back(i);
  }
  return mesh;
}

TEST(MassProperties, BoxMatchesClosedForm) {
  // roughly a rib link, mm; sizes exact in float (the mesh stores float), so 1e-9 holds
  const double a = 240.5, b = 20.25, c = 16;
  const Eigen::Vector3d p_min(10, -5, 3);
  const MassProperties props = ComputeMassProperties(SharedCornerBox(p_min, a, b, c),
                                                     kAluminiumGCm3);
  ASSERT_TRUE(props.ok()) << props.warning;
  EXPECT_TRUE(props.warning.empty());
  const double volume = a * b * c;
  const double mass = kAluminiumGCm3 * 1e-6 * volume;
  EXPECT_NEAR(props.volume_mm3, volume, 1e-9 * volume);
  EXPECT_NEAR(props.mass_kg, mass, 1e-9 * mass);
  const Eigen::Vector3d centre = p_min + 0.5 * Eigen::Vector3d(a, b, c);
  EXPECT_LT((props.p_MCm_mm - centre).norm(), 1e-6);
  // I = m (b^2 + c^2) / 12 etc. about the centre, no products of inertia
  const Eigen::Vector3d expected(mass * (b * b + c * c) / 12, mass * (a * a + c * c) / 12,
                                 mass * (a * a + b * b) / 12);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double want = i == j ? expected(i) : 0.0;
      EXPECT_NEAR(props.I_Cm_kgmm2(i, j), want, 1e-6 * expected.maxCoeff()) << i << "," << j;
    }
  }
  // parallel axis: a hinge along z through the centre of the box's -x face,
  // I = m (a^2 + b^2) / 12 + m (a / 2)^2
  const Eigen::Vector3d p_hinge(p_min.x(), centre.y(), centre.z());
  const double hinge = InertiaAboutAxis(props, p_hinge, Eigen::Vector3d(0, 0, 2));
  const double hinge_expected = mass * (a * a + b * b) / 12 + mass * a * a / 4;
  EXPECT_NEAR(hinge, hinge_expected, 1e-6 * hinge_expected);
  // the full tensor about a corner has the products of inertia -m x y etc.
  const Eigen::Matrix3d I_corner = InertiaAboutPoint(props, p_min);
  EXPECT_NEAR(I_corner(0, 1), -mass * (a / 2) * (b / 2), 1e-6 * hinge_expected);
  EXPECT_NEAR(I_corner(2, 2), mass * (a * a + b * b) / 3, 1e-6 * hinge_expected);
}

TEST(MassProperties, FlatShadedBoxFromMeshBuilderIsClosed) {
  // MeshBuilder splits every corner three ways (one normal per face); welding joins them again
  MeshBuilder builder;
  const Eigen::Isometry3d X_ML(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  builder.AddBox(Eigen::Vector3d(-50, -10, -8), Eigen::Vector3d(50, 10, 8), X_ML);
  const MassProperties props = ComputeMassProperties(builder.Build("rotated box"), 2.7);
  ASSERT_TRUE(props.ok()) << props.warning;
  // Build() snaps corners to a 1/4096 mm grid: up to 1.2e-4 mm a face on a 16 mm side, so 1e-4
  const double mass = 2.7e-6 * 100 * 20 * 16;
  EXPECT_NEAR(props.mass_kg, mass, 1e-4 * mass);
  // rotated: the principal moments are still the box's; compare invariants
  const double trace = mass * 2 * (100.0 * 100 + 20 * 20 + 16 * 16) / 12;
  EXPECT_NEAR(props.I_Cm_kgmm2.trace(), trace, 1e-4 * trace);
  EXPECT_LT((props.I_Cm_kgmm2 - props.I_Cm_kgmm2.transpose()).norm(), 1e-9 * trace);
}

TEST(MassProperties, ThesisRibLinkEquivalentMass) {
  // a check of scale, not of the thesis's CAD: an aluminium bar with the rib link's 214 g and
  // its centre of gravity 120.4 mm from the hinge (§5.2) is 240.8 mm long; at 2.7 g/cm^3 its
  // section is 214 / (2.7e-3 * 240.8) = 329.1 mm^2
  const double length = 2 * 120.4, section = 214.0 / (2.7e-3 * length);
  const double side = std::sqrt(section);
  const MassProperties props =
      ComputeMassProperties(SharedCornerBox(Eigen::Vector3d(0, -side / 2, -side / 2), length,
                                            side, side), kAluminiumGCm3);
  ASSERT_TRUE(props.ok());
  EXPECT_NEAR(props.mass_kg, 0.214, 1e-6);
  EXPECT_NEAR(props.p_MCm_mm.x(), 120.4, 1e-5);
  // about the hinge at x = 0: m L^2 / 3 + m side^2 / 12 = 4136.3 + 5.9 kg mm^2
  const double hinge = InertiaAboutAxis(props, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(hinge, 0.214 * (length * length / 3 + side * side / 12), 1e-3);
}

TEST(MassProperties, GeneratedThesisPartsAreClosed) {
  for (const GeneratedPart& part : BuildThesisParts(ThesisPartDimensions{})) {
    const MassProperties props = ComputeMassProperties(part.mesh, kAluminiumGCm3);
    EXPECT_TRUE(props.ok()) << part.file_stem << ": " << props.warning;
    EXPECT_GT(props.mass_kg, 0) << part.file_stem;
  }
}

TEST(MassProperties, OpenMeshIsReportedNotComputed) {
  TriangleMesh mesh = SharedCornerBox(Eigen::Vector3d::Zero(), 10, 20, 30);
  mesh.indices.resize(mesh.indices.size() - 3);  // drop one triangle of the +z face
  const MassProperties props = ComputeMassProperties(mesh, kAluminiumGCm3);
  EXPECT_EQ(props.status, MassStatus::kOpenMesh);
  EXPECT_FALSE(props.ok());
  EXPECT_EQ(props.bad_edges, 3);
  EXPECT_EQ(props.mass_kg, 0);
  EXPECT_TRUE(props.I_Cm_kgmm2.isZero());
  EXPECT_EQ(props.warning,
            "mesh 'box': not closed: 3 edges not shared by exactly two triangles; mass "
            "properties not valid, use the given mass, centre of mass and inertia");
}

TEST(MassProperties, BadInputsGiveTheirMessages) {
  const TriangleMesh box = SharedCornerBox(Eigen::Vector3d::Zero(), 10, 20, 30);
  EXPECT_EQ(ComputeMassProperties(box, 0).warning,
            "mesh 'box': density_g_cm3 must be positive, got 0");
  TriangleMesh empty;
  empty.name = "none";
  EXPECT_EQ(ComputeMassProperties(empty, 2.7).warning,
            "mesh 'none': no triangles, mass properties not valid");
  // inside out: every triangle reversed
  TriangleMesh inside_out = box;
  for (std::size_t t = 0; t < inside_out.triangle_count(); ++t) {
    std::swap(inside_out.indices[3 * t + 1], inside_out.indices[3 * t + 2]);
  }
  const MassProperties reversed = ComputeMassProperties(inside_out, 2.7);
  EXPECT_EQ(reversed.status, MassStatus::kZeroVolume);
  EXPECT_EQ(reversed.warning,
            "mesh 'box': encloses -6000 mm^3 (zero, or inside out); mass properties not valid, "
            "use the given values");
  // one face flipped: closed, but inconsistently wound
  TriangleMesh flipped = box;
  std::swap(flipped.indices[1], flipped.indices[2]);
  std::swap(flipped.indices[4], flipped.indices[5]);
  const MassProperties mixed = ComputeMassProperties(flipped, 2.7);
  EXPECT_EQ(mixed.status, MassStatus::kInconsistent);
  EXPECT_EQ(mixed.warning,
            "mesh 'box': 4 edges join triangles wound in opposite senses; mass properties not "
            "valid, use the given mass, centre of mass and inertia");
}

}  // namespace
}  // namespace unfurl
