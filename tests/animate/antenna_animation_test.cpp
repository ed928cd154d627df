// Binding the default scene's parts to the six-bar, and framing: the rib on the paraboloid when
// deployed, every scene name known downstream, the camera holding every state.
#include "animate/antenna_animation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "animate/colormap.h"
#include "animate/materials.h"
#include "assets/mesh_io.h"
#include "assets/thesis_parts.h"
#include "scene/scene_parser.h"

namespace unfurl {
namespace {

SceneDesc DefaultScene() { return LoadScene(std::string(UNFURL_SOURCE_DIR) + "/scenes/six_bar.toml"); }

TEST(AntennaAnimationTest, EverySceneNameHasADownstreamMeaning) {
  for (std::string_view name : kMaterialNames) EXPECT_TRUE(BuiltinMaterial(std::string(name))) << name;
  for (std::string_view name : kSixBarBodyNames) EXPECT_TRUE(BodyFromName(std::string(name))) << name;
  for (std::string_view name : kRingBodyNames) EXPECT_TRUE(RingBodyFromName(std::string(name))) << name;
}

TEST(AntennaAnimationTest, PerRibPartsAreInstancedEightTimes) {
  const AntennaAnimation animation(DefaultScene());
  const DrawList list = animation.FrameAt(0.0, Camera{});
  // 7 hub parts once (plate, hub, rib-mount bearings, fixed pulleys, drum, feed horn and struts),
  // 16 per-rib parts (the rib among them) eight times, the rope and the reflector
  EXPECT_EQ(list.items.size(), 7u + 16u * 8u + 2u);
  EXPECT_EQ(list.lights.size(), 3u);
}

// The deployed rib's upper edge must lie on the paraboloid z = r^2 / (4 f) + z0 (f = 1600 mm):
// the scene mounts it 0.5715 deg off the rocker for that. z0 comes from the scene's numbers, not
// from the rib: the hinge p6 stands at p1_height + C4 = 250 mm, at radius p1_radius - C3 = 70 mm,
// and the edge passes 22 mm above it there (thesis_parts.h), so z0 = 272 - 70^2 / 6400 =
// 271.234375 mm (the reflector's vertex_height_mm). Every vertex of the upper edge is checked at
// its own radius. What separates them from the paraboloid, and so the tolerance of 0.02 mm:
//  - the panel's faces stand 10 mm either side of the radial plane, so a face's edge vertex lies
//    at radius sqrt(x^2 + 10^2), where the paraboloid is 10^2 / (4 f) = 0.0156 mm higher;
//  - the mount's 0.5715 deg is rounded to 5e-5 deg: 1e-3 mm of tilt over the rib's 1.1 m;
//  - the mesh stores float positions: 1e-4 mm at a metre.
// (It was 3 mm with the highest vertex in a 30 mm band of radius standing for the edge.)
TEST(AntennaAnimationTest, DeployedRibFollowsTheParaboloid) {
  const AntennaAnimation animation(DefaultScene());
  const DrawList list = animation.FrameAt(animation.TimeAt(1.0), Camera{});
  int ribs = 0;
  for (const DrawItem& item : list.items) {
    if (item.mesh->name != "rib") continue;
    ++ribs;
    // the edge's vertices in the rib's frame M (origin at p6, x along the rib, y up): y is the
    // design's lift above the hinge, ((70 + x)^2 - 70^2) / (4 f) + 22
    const double f = 1600.0, r0 = 70.0, z0 = 250.0 + 22.0 - r0 * r0 / (4 * f);
    double worst = 0, r_min = 1e9, r_max = 0;
    int on_edge = 0;
    for (const Eigen::Vector3f& p_M : item.mesh->positions_mm) {
      const double x = p_M.x();
      if (std::abs(p_M.y() - (((r0 + x) * (r0 + x) - r0 * r0) / (4 * f) + 22.0)) > 0.01) continue;
      const Eigen::Vector3d p_W = item.X_WM * p_M.cast<double>();
      const double r = std::hypot(p_W.x(), p_W.y());
      worst = std::max(worst, std::abs(p_W.z() - (r * r / (4 * f) + z0)));
      r_min = std::min(r_min, r), r_max = std::max(r_max, r);
      ++on_edge;
    }
    EXPECT_LT(worst, 0.02) << "rib " << ribs;
    // the edge runs from the root to the rim, many vertices along it
    EXPECT_GT(on_edge, 100) << "rib " << ribs;
    EXPECT_LT(r_min, 300.0) << "rib " << ribs;
    EXPECT_GT(r_max, 1150.0) << "rib " << ribs;
  }
  EXPECT_EQ(ribs, 8);
}

// the ribs' bounds at a deployment fraction (the feed above them is not a rib)
Eigen::AlignedBox3d RibBounds(const AntennaAnimation& animation, double fraction) {
  Eigen::AlignedBox3d box;
  for (const DrawItem& item : animation.FrameAt(animation.TimeAt(fraction), Camera{}).items) {
    if (item.mesh->name != "rib") continue;
    for (const Eigen::Vector3f& p_M : item.mesh->positions_mm) box.extend(item.X_WM * p_M.cast<double>());
  }
  return box;
}

TEST(AntennaAnimationTest, StowedRibsStandNearlyAxial) {
  const AntennaAnimation animation(DefaultScene());
  const Eigen::AlignedBox3d stowed = RibBounds(animation, 0.0);
  const Eigen::AlignedBox3d deployed = RibBounds(animation, 1.0);
  EXPECT_GT(stowed.sizes().z(), 1000.0);   // ribs up
  EXPECT_LT(stowed.sizes().x(), 1000.0);   // inside a metre
  EXPECT_GT(deployed.sizes().x(), 2200.0); // the 2.4 m aperture
  EXPECT_LT(deployed.sizes().z(), 700.0);
}

// The scene's mounts put the parts where the generator meant them: the feed horn's mouth at the
// ribs' focus, and, deployed, each latch pin's tip 0.5 short of the floor of its slider's seat.
TEST(AntennaAnimationTest, FeedIsAtTheFocusAndTheLatchesSeatWhenDeployed) {
  const AntennaAnimation animation(DefaultScene());
  const DrawList list = animation.FrameAt(animation.TimeAt(1.0), Camera{});
  // per rib, in draw order: the tip of each pin (its lowest bay x) and the floor of each seat
  std::vector<Eigen::Vector3d> tips, floors;
  double mouth = 1e9;
  for (const DrawItem& item : list.items) {
    if (item.mesh->name == "feed_horn") {
      for (const Eigen::Vector3f& p : item.mesh->positions_mm) mouth = std::min(mouth, (item.X_WM * p.cast<double>()).z());
    }
    if (item.mesh->name != "latch_pin" && item.mesh->name != "latch_catch") continue;
    // on the pin's axis (bay y -25, z 8): the pin's innermost point, the seat's outermost (its
    // floor; the cup's back is further in)
    const bool pin = item.mesh->name == "latch_pin";
    Eigen::Vector3f best = Eigen::Vector3f::Zero();
    bool found = false;
    for (const Eigen::Vector3f& p : item.mesh->positions_mm) {
      if (std::hypot(p.y() + 25, p.z() - 8) > 1e-3) continue;
      if (!found || (pin ? p.x() < best.x() : p.x() > best.x())) best = p;
      found = true;
    }
    ASSERT_TRUE(found) << item.mesh->name;
    (pin ? tips : floors).push_back(item.X_WM * best.cast<double>());
  }
  EXPECT_NEAR(mouth, SixBarFocusZ(ThesisPartDimensions{}), 1e-3);
  ASSERT_EQ(tips.size(), 8u);
  ASSERT_EQ(floors.size(), 8u);
  for (std::size_t k = 0; k < tips.size(); ++k) EXPECT_NEAR((tips[k] - floors[k]).norm(), 0.5, 1e-3) << k;
}

TEST(AntennaAnimationTest, CameraLooksFromTheViewsDirectionAtTheAntenna) {
  const SceneDesc scene = DefaultScene();
  const AntennaAnimation animation(scene);
  const Camera camera = animation.FrameView(scene.views[0], 16.0 / 9.0);
  const Eigen::Vector3d back = (camera.p_WEye - camera.p_WTarget).normalized();
  const double kDeg = M_PI / 180.0;
  EXPECT_NEAR(std::asin(back.z()) / kDeg, scene.views[0].elevation_deg.value, 1e-9);
  EXPECT_NEAR(std::atan2(back.y(), back.x()) / kDeg, scene.views[0].azimuth_deg.value, 1e-9);
  // the target is over the hub, within the stowed antenna's height
  EXPECT_LT(std::hypot(camera.p_WTarget.x(), camera.p_WTarget.y()), 400.0);
  EXPECT_GT(camera.near_mm, 0.0);
  EXPECT_GT(camera.far_mm, (camera.p_WEye - camera.p_WTarget).norm());
}

TEST(AntennaAnimationTest, UnknownMeshIsBlamedOnTheSceneLine) {
  SceneDesc scene = DefaultScene();
  scene.parts[3].resolved_path = "/nonexistent/guide.glb";
  scene.parts[3].file.loc = SourceLoc{"s.toml", 42, 8};
  try {
    AntennaAnimation animation(scene);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.toml:42:8: error: /nonexistent/guide.glb: cannot open mesh file");
  }
}

// The reflector hangs on the ribs: deployed, every rib's attachment points lie on the design
// paraboloid in its radial plane; at any instant they move with the rib's rocker.
TEST(AntennaAnimationTest, ReflectorHangsOnTheRibs) {
  const SceneDesc scene = DefaultScene();
  const AntennaAnimation animation(scene);
  ASSERT_TRUE(animation.reflector());
  const ReflectorBinding& reflector = *animation.reflector();
  const GoreSurface& deployed = reflector.deployed();
  ASSERT_EQ(deployed.gores.size(), 8u);
  const double f = scene.reflector.focal_length_mm.value, z0 = scene.reflector.vertex_height_mm.value;
  for (const GoreInfo& gore : deployed.gores) {
    for (int j = 0; j < gore.rows; ++j) {
      const Eigen::Vector3d p =
          deployed.mesh.positions_mm[gore.first_vertex + static_cast<std::uint32_t>(j * gore.columns)].cast<double>();
      const double r = std::hypot(p.x(), p.y());
      EXPECT_NEAR(p.z(), z0 + r * r / (4 * f), 1e-3);
    }
  }
  // at half deployment the first column of each gore is where its rib's rocker has carried it
  const double t = animation.TimeAt(0.5);
  const std::vector<Eigen::Isometry3d> now = animation.RibPosesAt(t);
  const std::vector<Eigen::Isometry3d> then = animation.RibPosesAt(animation.TimeAt(1.0));
  const GoreSurface half = reflector.SurfaceAt(now);
  for (const GoreInfo& gore : half.gores) {
    const std::size_t k = static_cast<std::size_t>(gore.rib_a);
    for (int j = 0; j < gore.rows; j += 7) {
      const std::uint32_t v = gore.first_vertex + static_cast<std::uint32_t>(j * gore.columns);
      const Eigen::Vector3d expected = now[k] * (then[k].inverse() * deployed.mesh.positions_mm[v].cast<double>());
      EXPECT_LT((half.mesh.positions_mm[v].cast<double>() - expected).norm(), 1e-3);
    }
  }
}

// Gore vertices inside any rib's 20 mm panel (assets/thesis_parts.h: upper edge RibUpperEdgeY,
// depth tapering 90 to 25 mm), taken in the frame of the rib part as drawn, at stowed, half and
// deployed.
int GoreVerticesInsideRibs(const SceneDesc& scene) {
  const AntennaAnimation animation(scene);
  const ThesisPartDimensions dims;
  const double x_tip = dims.rim_radius_mm - (dims.p1_radius_mm - dims.C1_mm - dims.C2_mm);
  int inside = 0;
  for (const double fraction : {0.0, 0.5, 1.0}) {
    const DrawList list = animation.FrameAt(animation.TimeAt(fraction), Camera{});
    std::vector<Eigen::Isometry3d> X_MW;
    const TriangleMesh* gores = nullptr;
    for (const DrawItem& item : list.items) {
      if (item.mesh->name == "rib") X_MW.push_back(item.X_WM.inverse());
      if (item.mesh->name == "reflector_mesh") gores = item.mesh;
    }
    EXPECT_EQ(X_MW.size(), 8u);
    if (gores == nullptr) return -1;
    for (const Eigen::Vector3f& p_W : gores->positions_mm) {
      for (const Eigen::Isometry3d& X : X_MW) {
        const Eigen::Vector3d p = X * p_W.cast<double>();
        if (p.x() < 40 || p.x() > x_tip || std::abs(p.z()) > dims.rib_thickness_mm / 2 - 0.5) continue;
        const double depth = dims.rib_root_depth_mm + (dims.rib_tip_depth_mm - dims.rib_root_depth_mm) * p.x() / x_tip;
        const double top = RibUpperEdgeY(dims, p.x());
        if (p.y() < top - 0.5 && p.y() > top - depth + 0.5) ++inside;
      }
    }
  }
  return inside;
}

// The gores never pass through a rib; told the ribs are 2 mm thick, the folds do (the check can
// fail).
TEST(AntennaAnimationTest, GoresStayOutOfTheRibs) {
  SceneDesc scene = DefaultScene();
  EXPECT_EQ(GoreVerticesInsideRibs(scene), 0);
  scene.reflector.rib_half_thickness_mm.value = 1.0;
  EXPECT_GT(GoreVerticesInsideRibs(scene), 100);
}

// Coloured by its deviation, each vertex takes viridis at its axial deviation over the scale's
// top: the deployed gores are darkest (0) on the ribs and yellow at the peak between their tips.
TEST(AntennaAnimationTest, ReflectorColouredByDeviation) {
  AntennaAnimation animation(DefaultScene());
  EXPECT_TRUE(animation.ReflectorMeshAt(animation.TimeAt(1.0))->colors_linear.empty());
  animation.SetColorByDeviation(true);
  const std::shared_ptr<const TriangleMesh> mesh = animation.ReflectorMeshAt(animation.TimeAt(1.0));
  ASSERT_EQ(mesh->colors_linear.size(), mesh->positions_mm.size());
  const std::vector<double> dz = AxialDeviationPerVertex(*mesh, animation.reflector()->design());
  const double range = animation.reflector()->deviation_range_mm();
  EXPECT_NEAR(range, *std::max_element(dz.begin(), dz.end()), 1e-6);  // the deployed peak
  for (std::size_t v = 0; v < dz.size(); v += 97) {
    EXPECT_LT((mesh->colors_linear[v] - DeviationColor(dz[v] / range)).norm(), 1e-6);
  }
  EXPECT_LT((DeviationColor(0) - SrgbToLinear(Eigen::Vector3d(0.267, 0.005, 0.329))).norm(), 1e-6);
  EXPECT_LT((DeviationColor(1) - SrgbToLinear(Eigen::Vector3d(0.993, 0.906, 0.144))).norm(), 1e-6);
}

// A user's own gore (one deployed gore from CAD, here every 5th row and column of the generated
// gore 0 lifted 2 mm off it, written as .glb) is bound to the gore grid: deployed it is drawn as
// given on gore 0 and turned 45 degrees on to each next gore; at stowed each of its vertices is
// where its grid vertex has gone, 2 mm off the pleated surface along its normal.
TEST(AntennaAnimationTest, UsersGoreIsBoundToTheGoresAndDeformedWithThem) {
  SceneDesc scene = DefaultScene();
  const AntennaAnimation generated(scene);
  const GoreSurface& deployed = generated.reflector()->deployed();
  const GoreInfo& g0 = deployed.gores[0];
  TriangleMesh gore;
  gore.name = "cad_gore";
  std::vector<std::pair<int, int>> grid;  // the (row, column) each user vertex was taken from
  for (int j = 0; j < g0.rows; j += 5) {
    for (int m = 0; m < g0.columns; m += 5) {
      const std::uint32_t v = g0.first_vertex + static_cast<std::uint32_t>(j * g0.columns + m);
      gore.positions_mm.push_back(deployed.mesh.positions_mm[v] + 2.0f * deployed.mesh.normals[v]);
      gore.normals.push_back(deployed.mesh.normals[v]);
      grid.emplace_back(j, m);
    }
  }
  const int cols = (g0.columns + 4) / 5, rows = (g0.rows + 4) / 5;
  for (int j = 0; j + 1 < rows; ++j) {
    for (int m = 0; m + 1 < cols; ++m) {
      const std::uint32_t a = static_cast<std::uint32_t>(j * cols + m);
      gore.indices.insert(gore.indices.end(), {a, a + 1, a + 1 + static_cast<std::uint32_t>(cols), a,
                                               a + 1 + static_cast<std::uint32_t>(cols), a + static_cast<std::uint32_t>(cols)});
    }
  }
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_scratch" / "users_gore";
  std::filesystem::create_directories(dir);
  const std::vector<std::uint8_t> glb = ExportGlb(gore);
  std::ofstream((dir / "gore.glb").string(), std::ios::binary)
      .write(reinterpret_cast<const char*>(glb.data()), static_cast<std::streamsize>(glb.size()));
  scene.reflector.gore_file.value = "gore.glb";
  scene.reflector.gore_resolved_path = (dir / "gore.glb").string();
  const AntennaAnimation animation(scene);
  ASSERT_TRUE(animation.reflector()->bound_gore());
  EXPECT_EQ(animation.reflector()->bound_gore()->outside, 0);
  EXPECT_NEAR(animation.reflector()->bound_gore()->max_offset_mm, 2.0, 1e-3);

  const TriangleMesh& drawn = animation.reflector()->deployed_drawn();
  const std::size_t n = gore.positions_mm.size();
  ASSERT_EQ(drawn.positions_mm.size(), 8 * n);
  for (std::size_t k = 0; k < 8; ++k) {
    const Eigen::AngleAxisd turn(static_cast<double>(k) * M_PI / 4, Eigen::Vector3d::UnitZ());
    for (std::size_t v = 0; v < n; ++v) {
      const Eigen::Vector3d expected = turn * gore.positions_mm[v].cast<double>();
      // to 0.05 mm: the 2 mm lift projects back along the patch's interpolated normal, not the vertex's
      ASSERT_LT((drawn.positions_mm[k * n + v].cast<double>() - expected).norm(), 0.05) << k << " " << v;
    }
  }
  // stowed: each vertex rides with its grid vertex, 2 mm along that vertex's normal
  const std::vector<Eigen::Isometry3d> stowed = animation.RibPosesAt(animation.TimeAt(0.0));
  const GoreSurface now = animation.reflector()->SurfaceAt(stowed);
  const TriangleMesh moved = animation.reflector()->DrawnMeshAt(stowed);
  for (std::size_t k = 0; k < 8; ++k) {
    const GoreInfo& g = now.gores[k];
    for (std::size_t v = 0; v < n; ++v) {
      const std::uint32_t w = g.first_vertex + static_cast<std::uint32_t>(grid[v].first * g.columns + grid[v].second);
      const Eigen::Vector3f expected = now.mesh.positions_mm[w] + 2.0f * now.mesh.normals[w];
      ASSERT_LT((moved.positions_mm[k * n + v] - expected).norm(), 0.05) << k << " " << v;
    }
  }
}

// The rope drawn round the pulleys is the rope-pulley model's loop: its length matches the loop
// length to the arcs' chords (10 degree steps: 0.13 % short on the wraps), in the rope's plane.
TEST(AntennaAnimationTest, RopeIsDrawnAsTheModelsLoop) {
  const SceneDesc scene = DefaultScene();
  const AntennaAnimation animation(scene);
  for (const double fraction : {0.0, 0.5, 1.0}) {
    const SixBarPose pose = animation.PoseAt(animation.TimeAt(fraction));
    const RopeState rope = RopeAt(RopeLayoutOf(scene), SliderPinRadius(pose, scene.layout.p1_radius_mm.value));
    ASSERT_TRUE(rope.ok()) << rope.detail;
    const std::vector<Eigen::Vector3d> path = RopeLoopPath(rope, 25.0);
    double length = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      length += (path[(i + 1) % path.size()] - path[i]).norm();
      EXPECT_EQ(path[i].z(), 25.0);
    }
    EXPECT_LT(length, rope.loop_length_mm + 1e-6);
    EXPECT_GT(length, rope.loop_length_mm - 0.0013 * rope.wrap_length_mm - 1e-6) << fraction;
    bool drawn = false;
    for (const DrawItem& item : animation.FrameAt(animation.TimeAt(fraction), Camera{}).items) {
      drawn = drawn || (item.mesh->name == "rope" && item.frame_mesh != nullptr);
    }
    EXPECT_TRUE(drawn);
  }
}

// The caption's "% deployed" is how far the ribs have opened, not the share of the time: 0 and 1
// at the drive's ends and rising with the rocker; a released rib is fully open (latched) well
// before the run ends.
TEST(AntennaAnimationTest, DeployedFractionFollowsTheRibs) {
  const AntennaAnimation six(DefaultScene());
  EXPECT_NEAR(six.DeployedFraction(six.TimeAt(0.0)), 0.0, 1e-12);
  EXPECT_NEAR(six.DeployedFraction(six.TimeAt(1.0)), 1.0, 1e-12);
  const SixBarPose a = six.PoseAt(six.TimeAt(0.0)), h = six.PoseAt(six.TimeAt(0.5)), b = six.PoseAt(six.TimeAt(1.0));
  EXPECT_NEAR(six.DeployedFraction(six.TimeAt(0.5)), (h.rocker_rad - a.rocker_rad) / (b.rocker_rad - a.rocker_rad), 1e-12);
  const AntennaAnimation fixture(LoadScene(std::string(UNFURL_SOURCE_DIR) + "/scenes/two_rib_fixture.toml"));
  EXPECT_NEAR(fixture.DeployedFraction(0.0), 0.0, 1e-9);   // held stowed at release
  EXPECT_NEAR(fixture.DeployedFraction(15.0), 1.0, 1e-9);  // latched at 12.5 s
  const double mid = fixture.DeployedFraction(6.0);
  EXPECT_GT(mid, 0.05);
  EXPECT_LT(mid, 0.95);
}

// An orthographic view holds every vertex of every instant inside the picture, and the widest
// spread fills 94 % of it, whichever is the limit.
TEST(AntennaAnimationTest, OrthographicViewFramesTheAntenna) {
  SceneDesc scene = DefaultScene();
  ViewDesc view = scene.views[0];
  view.azimuth_deg.value = -90;
  view.elevation_deg.value = 0;
  view.projection.value = "orthographic";
  const AntennaAnimation animation(scene);
  const double aspect = 16.0 / 9.0;
  const Camera camera = animation.FrameView(view, aspect);
  ASSERT_TRUE(camera.orthographic);
  const Eigen::Vector3d back = (camera.p_WEye - camera.p_WTarget).normalized();
  EXPECT_LT((back - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  const Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(back).normalized();
  const Eigen::Vector3d up = back.cross(right);
  double x = 0, y = 0;
  for (const double fraction : {0.0, 0.5, 1.0}) {
    for (const DrawItem& item : animation.FrameAt(animation.TimeAt(fraction), camera).items) {
      for (const Eigen::Vector3f& p_M : item.mesh->positions_mm) {
        const Eigen::Vector3d c = item.X_WM * p_M.cast<double>() - camera.p_WTarget;
        x = std::max(x, std::abs(c.dot(right)) / (camera.ortho_half_height_mm * aspect));
        y = std::max(y, std::abs(c.dot(up)) / camera.ortho_half_height_mm);
        ASSERT_GT((camera.p_WEye - camera.p_WTarget).norm() - c.dot(back), camera.near_mm);  // in front
      }
    }
  }
  EXPECT_LE(std::max(x, y), 0.94 + 1e-9);
  EXPECT_GT(std::max(x, y), 0.90);  // the sampled instants are the framing's own but three
}

// A view placed by hand puts the eye and target exactly where the scene says, with near and far
// round everything drawn.
TEST(AntennaAnimationTest, ViewPlacedByHandIsWhereTheSceneSays) {
  SceneDesc scene = DefaultScene();
  ViewDesc view = scene.views[0];
  view.has_position = true;
  view.position_mm.value = Eigen::Vector3d(900, -1400, 700);
  view.target_mm.value = Eigen::Vector3d(0, 0, 250);
  const AntennaAnimation animation(scene);
  const Camera camera = animation.FrameView(view, 16.0 / 9.0);
  EXPECT_EQ(camera.p_WEye, view.position_mm.value);
  EXPECT_EQ(camera.p_WTarget, view.target_mm.value);
  EXPECT_FALSE(camera.orthographic);
  EXPECT_GT(camera.near_mm, 0.0);
  EXPECT_GT(camera.far_mm, 1600.0);
}

}  // namespace
}  // namespace unfurl
