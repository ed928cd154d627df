// Gores between synthetic parabolic ribs: ruled when deployed, pleats of the rest width while
// closing, never through a rib, deterministic; and every input error's message.
#include "reflector/gore_surface.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

#include "reflector/synthetic_antenna.h"

namespace unfurl {
namespace {

const double kFloatUlp = std::numeric_limits<float>::epsilon();

Eigen::Vector3d Vertex(const GoreSurface& s, const GoreInfo& g, int j, int m) {
  return s.mesh.positions_mm[g.first_vertex + j * g.columns + m].cast<double>();
}

// the float rounding of a mesh point: half an ulp of the largest coordinate in each of 3 axes
double PointRoundingMm(const GoreSurface& s) {
  const Eigen::AlignedBox3f box = s.mesh.Bounds();
  const double extent = std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff());
  return std::sqrt(3.0) * 0.5 * kFloatUlp * extent;
}

TEST(GoreSurfaceTest, DeployedGoresAreRuledStraightLinesBetweenTheRibs) {
  const SyntheticAntenna antenna;
  const GoreSurface s = BuildGoreSurface(antenna.Input(0.0));
  ASSERT_EQ(s.gores.size(), 8u);
  const double tol = 2 * PointRoundingMm(s);
  for (const GoreInfo& g : s.gores) {
    EXPECT_LT(g.max_amplitude_mm, 1e-9);
    for (int j = 0; j < g.rows; ++j) {
      const Eigen::Vector3d a = Vertex(s, g, j, 0), b = Vertex(s, g, j, g.columns - 1);
      const Eigen::Vector3d u = (b - a).normalized();
      double previous = -1;
      for (int m = 0; m < g.columns; ++m) {
        const Eigen::Vector3d v = Vertex(s, g, j, m) - a;
        EXPECT_LT((v - v.dot(u) * u).norm(), tol) << "gore " << g.rib_a << " row " << j << " col " << m;
        EXPECT_GT(v.dot(u), previous);
        previous = v.dot(u);
      }
    }
  }
}

TEST(GoreSurfaceTest, GatheredCrossSectionsAreAsLongAsTheRestWidth) {
  const SyntheticAntenna antenna;
  const GoreSurfaceInput deployed = antenna.Input(0.0);
  for (double fold : {kHalfFoldRad, kStowedFoldRad}) {
    const GoreSurfaceInput in = antenna.Input(fold);
    const GoreSurface s = BuildGoreSurface(in);
    for (const GoreInfo& g : s.gores) {
      for (int j = 0; j < g.rows; ++j) {
        const double rest = (deployed.ribs[g.rib_b].p_WE[j] - deployed.ribs[g.rib_a].p_WE[j]).norm();
        const double chord = (in.ribs[g.rib_b].p_WE[j] - in.ribs[g.rib_a].p_WE[j]).norm();
        double length = 0;
        for (int m = 0; m + 1 < g.columns; ++m) length += (Vertex(s, g, j, m + 1) - Vertex(s, g, j, m)).norm();
        // each segment's length is off by at most the rounding of its two ends
        const double tol = 2.0 * (g.columns - 1) * PointRoundingMm(s);
        EXPECT_NEAR(length, std::max(rest, chord), tol) << "fold " << fold << " gore " << g.rib_a << " row " << j;
        if (j == g.rows - 1) {
          EXPECT_LT(chord, rest - 1.0);  // the tips have closed: this is a pleated row
        }
      }
    }
  }
}

TEST(GoreSurfaceTest, PleatCountIsFixedByTheRestWidthAndTheAmplitudeStaysWithinItsLimit) {
  const SyntheticAntenna antenna;
  GoreSurfaceOptions options;
  const double c_tip = 2 * antenna.rim_radius_mm * std::sin(kTestPi / antenna.ribs);  // 918.4 mm
  const int k = PleatCount(c_tip, options.max_pleat_amplitude_mm);
  EXPECT_EQ(k, 19);
  std::size_t vertices = 0;
  for (double fold : {0.0, kHalfFoldRad, kStowedFoldRad}) {
    const GoreSurface s = BuildGoreSurface(antenna.Input(fold), options);
    if (vertices == 0) vertices = s.mesh.vertex_count();
    EXPECT_EQ(s.mesh.vertex_count(), vertices) << "the topology is the same at every closure";
    for (const GoreInfo& g : s.gores) {
      EXPECT_EQ(g.pleats, k);
      EXPECT_EQ(g.columns, k * options.segments_per_pleat + 1);
      EXPECT_LE(g.max_amplitude_mm, options.max_pleat_amplitude_mm);
      if (fold == kStowedFoldRad) {
        EXPECT_GT(g.max_amplitude_mm, 0.8 * options.max_pleat_amplitude_mm);
      }
    }
  }
}

TEST(GoreSurfaceTest, PleatCountIsTheSmallestOddCountThatKeepsTheAmplitude) {
  EXPECT_EQ(PleatCount(50, 25), 1);
  EXPECT_EQ(PleatCount(50.001, 25), 3);
  EXPECT_EQ(PleatCount(100, 25), 3);
  EXPECT_EQ(PleatCount(150.5, 25), 5);
  EXPECT_EQ(PleatCount(0, 25), 1);
}

// Points of the mesh inside a rib's panel: within half_thickness of its plane, over its span and
// below its upper edge (by more than tol, the float rounding) but less than the panel's depth.
// The mesh is attached along the edge, so points near the edge must be above it.
int RibIntrusions(const SyntheticAntenna& antenna, double fold, const GoreSurface& s,
                  double half_thickness, std::string* first) {
  constexpr double kDepth = 90, kTol = 1e-3;  // the 8-rib prototype's root depth, assets/thesis_parts.h
  std::vector<Eigen::Vector3d> probes;
  for (const Eigen::Vector3f& p : s.mesh.positions_mm) probes.push_back(p.cast<double>());
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) c += s.mesh.positions_mm[s.mesh.indices[3 * t + i]].cast<double>() / 3.0;
    probes.push_back(c);
  }
  int count = 0;
  for (int k = 0; k < antenna.ribs; ++k) {
    const Eigen::Isometry3d X_RW = antenna.RibPose(k, fold).inverse();
    for (const Eigen::Vector3d& p_W : probes) {
      const Eigen::Vector3d p_R = X_RW * p_W;
      if (std::abs(p_R.y()) >= half_thickness) continue;
      if (p_R.x() < antenna.hinge_radius_mm || p_R.x() > antenna.rim_radius_mm) continue;
      const double below = antenna.EdgeHeight(p_R.x()) - p_R.z();
      if (below > kTol && below < kDepth) {
        if (count++ == 0 && first) {
          *first = "rib " + std::to_string(k) + " at r " + std::to_string(p_R.x()) + ", y " +
                   std::to_string(p_R.y()) + ", " + std::to_string(below) + " mm below its edge";
        }
      }
    }
  }
  return count;
}

TEST(GoreSurfaceTest, NeverPassesThroughARibAndStaysBetweenItsOwnTwoRibs) {
  SyntheticAntenna eight;
  SyntheticAntenna forty_eight;
  forty_eight.ribs = 48;
  // 48 ribs 20 mm thick need this hinge radius to have room between them when stowed
  // (assets/thesis_parts.h); at 70 mm their stowed tips are 19 mm apart, less than a rib
  forty_eight.hinge_radius_mm = 345;
  for (const SyntheticAntenna& antenna : {eight, forty_eight}) {
    for (double fold : {0.0, kHalfFoldRad, kStowedFoldRad}) {
      const GoreSurface s = BuildGoreSurface(antenna.Input(fold));
      std::string first;
      EXPECT_EQ(RibIntrusions(antenna, fold, s, 10.0, &first), 0)
          << antenna.ribs << " ribs, fold " << fold / kTestDeg << " deg: " << first;
      // every vertex between the planes of its gore's ribs, on their side of the axis
      for (const GoreInfo& g : s.gores) {
        const double phi_a = antenna.Azimuth(g.rib_a), phi_b = antenna.Azimuth(g.rib_b);
        const Eigen::Vector3d n_a(-std::sin(phi_a), std::cos(phi_a), 0), n_b(-std::sin(phi_b), std::cos(phi_b), 0);
        const Eigen::Vector3d mid(std::cos(phi_a) + std::cos(phi_b), std::sin(phi_a) + std::sin(phi_b), 0);
        double worst = 0;
        for (int v = 0; v < g.rows * g.columns; ++v) {
          const Eigen::Vector3d p = s.mesh.positions_mm[g.first_vertex + v].cast<double>();
          worst = std::min({worst, p.dot(n_a), -p.dot(n_b)});
          EXPECT_GT(p.dot(mid), 0);
        }
        EXPECT_GT(worst, -1e-3) << antenna.ribs << " ribs, fold " << fold / kTestDeg << " gore " << g.rib_a;
      }
    }
  }
}

TEST(GoreSurfaceTest, WithoutTheClearanceTheFoldsWouldEnterTheRibs) {
  // the check above is not vacuous: with the end pleats as narrow as the others, the second
  // pleat folds into the panels of the stowed 8-rib antenna
  const SyntheticAntenna antenna;
  GoreSurfaceOptions options;
  options.rib_half_thickness_mm = 0;
  options.rib_clearance_mm = 0;
  const GoreSurface s = BuildGoreSurface(antenna.Input(kStowedFoldRad), options);
  EXPECT_GT(RibIntrusions(antenna, kStowedFoldRad, s, 10.0, nullptr), 100);
}

TEST(GoreSurfaceTest, NormalsAreUnitAndFaceTheFocusSide) {
  const SyntheticAntenna antenna;
  for (double fold : {0.0, kHalfFoldRad, kStowedFoldRad}) {
    const GoreSurface s = BuildGoreSurface(antenna.Input(fold));
    ASSERT_EQ(s.mesh.normals.size(), s.mesh.vertex_count());
    for (std::size_t v = 0; v < s.mesh.vertex_count(); ++v) {
      ASSERT_TRUE(s.mesh.positions_mm[v].allFinite());
      ASSERT_TRUE(s.mesh.normals[v].allFinite());
      EXPECT_NEAR(s.mesh.normals[v].norm(), 1.0f, 1e-5f);
      if (fold == 0.0) {
        EXPECT_GT(s.mesh.normals[v].z(), 0.9f);
      }
    }
    // each gore's area-weighted normal (from the triangles' winding) toward the axis and up
    for (const GoreInfo& g : s.gores) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
        const std::uint32_t i0 = s.mesh.indices[3 * t];
        if (i0 < g.first_vertex || i0 >= g.first_vertex + g.rows * g.columns) continue;
        const Eigen::Vector3d p0 = s.mesh.positions_mm[i0].cast<double>();
        const Eigen::Vector3d p1 = s.mesh.positions_mm[s.mesh.indices[3 * t + 1]].cast<double>();
        const Eigen::Vector3d p2 = s.mesh.positions_mm[s.mesh.indices[3 * t + 2]].cast<double>();
        sum += (p1 - p0).cross(p2 - p0);
      }
      const double phi = 0.5 * (antenna.Azimuth(g.rib_a) + antenna.Azimuth(g.rib_a + 1));
      const Eigen::Vector3d toward_focus(-std::cos(phi), -std::sin(phi), 1.0);
      EXPECT_GT(sum.normalized().dot(toward_focus.normalized()), 0.5) << "fold " << fold << " gore " << g.rib_a;
    }
  }
}

TEST(GoreSurfaceTest, SameInputGivesTheSameBytes) {
  const SyntheticAntenna antenna;
  const GoreSurface a = BuildGoreSurface(antenna.Input(kHalfFoldRad));
  const GoreSurface b = BuildGoreSurface(antenna.Input(kHalfFoldRad));
  ASSERT_EQ(a.mesh.vertex_count(), b.mesh.vertex_count());
  ASSERT_EQ(a.mesh.indices, b.mesh.indices);
  EXPECT_EQ(std::memcmp(a.mesh.positions_mm.data(), b.mesh.positions_mm.data(),
                        a.mesh.vertex_count() * sizeof(Eigen::Vector3f)), 0);
  EXPECT_EQ(std::memcmp(a.mesh.normals.data(), b.mesh.normals.data(),
                        a.mesh.vertex_count() * sizeof(Eigen::Vector3f)), 0);
  EXPECT_EQ(a.mesh.name, "reflector_mesh");
}

TEST(GoreSurfaceTest, AnOpenRingOfTwoRibsHasOneGore) {
  SyntheticAntenna antenna;
  antenna.ribs = 4;  // ribs 0 and 1 of four: 90 degrees apart
  GoreSurfaceInput in = antenna.Input(kHalfFoldRad);
  in.ribs.resize(2);
  in.closed_ring = false;
  const GoreSurface s = BuildGoreSurface(in);
  ASSERT_EQ(s.gores.size(), 1u);
  EXPECT_EQ(s.gores[0].rib_a, 0);
  EXPECT_EQ(s.gores[0].rib_b, 1);
  EXPECT_EQ(s.mesh.vertex_count(), static_cast<std::size_t>(s.gores[0].rows * s.gores[0].columns));
}

std::string ErrorOf(const GoreSurfaceInput& in, const GoreSurfaceOptions& options = {}) {
  try {
    BuildGoreSurface(in, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GoreSurfaceTest, BadInputIsAnInputErrorNamingTheRibAndPoint) {
  const SyntheticAntenna antenna;
  const GoreSurfaceInput good = antenna.Input(0.0);
  GoreSurfaceInput in = good;
  in.loc = SourceLoc{"s.toml", 7, 3};
  in.ribs.resize(2);
  EXPECT_EQ(ErrorOf(in), "s.toml:7:3: error: gore surface: a closed ring needs at least 3 ribs, got 2");
  in.closed_ring = false;
  in.ribs.resize(1);
  EXPECT_EQ(ErrorOf(in), "s.toml:7:3: error: gore surface: an open ring needs at least 2 ribs, got 1");

  in = good;
  in.ribs[3].p_WE.pop_back();
  EXPECT_EQ(ErrorOf(in), "error: gore surface: rib 3 has 8 edge points, rib 0 has 9; every rib needs the same number");
  in = good;
  for (RibEdge& rib : in.ribs) rib.p_WE.resize(1), rib.p_WE_deployed.resize(1);
  EXPECT_EQ(ErrorOf(in), "error: gore surface: rib 0 has 1 edge point; it needs at least 2");
  in = good;
  in.ribs[2].p_WE_deployed.pop_back();
  EXPECT_EQ(ErrorOf(in), "error: gore surface: rib 2 has 8 deployed edge points for 9 edge points");
  in = good;
  in.ribs[1].p_WE[4].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ErrorOf(in), "error: gore surface: rib 1 point 4 is not finite");
  in = good;
  in.ribs[5].p_WE[3] = in.ribs[5].p_WE[2];
  EXPECT_EQ(ErrorOf(in), "error: gore surface: rib 5 points 2 and 3 coincide");
  in = good;
  in.axis_W.setZero();
  EXPECT_EQ(ErrorOf(in), "error: gore surface: the axis needs a finite point and a non-zero direction");
  in = good;
  for (Eigen::Vector3d& p : in.ribs[6].p_WE_deployed) p.head<2>().setZero();
  EXPECT_EQ(ErrorOf(in), "error: gore surface: rib 6 lies on the axis");

  GoreSurfaceOptions options;
  options.max_pleat_amplitude_mm = 0;
  EXPECT_EQ(ErrorOf(good, options), "error: gore surface: max_pleat_amplitude_mm must be a positive number, got 0");
  options = {};
  options.segments_per_pleat = 5;
  EXPECT_EQ(ErrorOf(good, options), "error: gore surface: segments_per_pleat must be even and at least 2, got 5");
  options = {};
  options.rib_clearance_mm = -1;
  EXPECT_EQ(ErrorOf(good, options),
            "error: gore surface: rib_half_thickness_mm and rib_clearance_mm must not be negative, got 10 and -1");
}

}  // namespace
}  // namespace unfurl
