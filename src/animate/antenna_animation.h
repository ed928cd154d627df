// The one place where the mechanism's bodies meet the parts' meshes: binds every part of a scene
// to its body, solves the six-bar at any time and composes the draw list for a frame.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "animate/camera_path.h"
#include "animate/draw_list.h"
#include "animate/reflector_binding.h"
#include "mechanism/antenna_layout.h"
#include "mechanism/drive.h"
#include "mechanism/rope_pulley.h"
#include "mechanism/seven_bar_ring.h"
#include "mechanism/torsion_release.h"
#include "mechanism/six_bar.h"
#include "scene/scene_desc.h"

namespace unfurl {

// The seven-bar ring's bodies a part can ride on, one set a loop (docs/seven-bar.md). kStage is
// the telescopic slider's middle stages, drawn evenly between housing and rod.
enum class RingBody { kCrossA, kHousing, kStage, kRod, kCrossB };
std::optional<RingBody> RingBodyFromName(const std::string& name);

// A part ready to draw: its mesh (loaded once per file), body and mount X_BM.
struct BoundPart {
  std::string name;
  bool on_ring = false;          // rides on ring_body of every loop, not on a six-bar body
  RingBody ring_body = RingBody::kHousing;
  // rides on a torsion-spring rib's hinge frame: fixed ("release_bay") or turning with the rib
  bool on_release = false;
  bool turns_with_rib = false;
  bool wound_spring = false;  // release_spring: the mesh twisted by the rib's wind-up each frame
  BodyId body = BodyId::kHub;
  const TriangleMesh* mesh = nullptr;
  Eigen::Isometry3d X_BM = Eigen::Isometry3d::Identity();
  Material material;
};

// The scene's [rope] as the rope-pulley module's layout, placed like the six-bars.
RopeLayout RopeLayoutOf(const SceneDesc& scene);

// The rope loop as drawn: around each pulley on its wrap and straight between, in the rope's plane
// at `height_mm` above the base plate's top, world mm. The state must be ok().
std::vector<Eigen::Vector3d> RopeLoopPath(const RopeState& state, double height_mm);

// A key, a fill and a rim light placed relative to the camera, so every view reads its shapes.
std::vector<DirectionalLight> StudioLights(const Camera& camera);

// Where the torsion-spring rib's mass properties came from: its meshes ([release] rib_mass_parts)
// or the scene's numbers; an open mesh falls back to the numbers, with the warning kept here.
struct RibMassOrigin {
  bool from_meshes = false;
  std::string fallback_warning;  // empty unless a named mesh could not give mass properties
};

class AntennaAnimation {
 public:
  // Binds the scene's parts (reading each mesh file once) and checks that the linkage closes over
  // the whole drive. Throws InputError naming the scene line at fault: an unknown body or material,
  // a mesh that cannot be read, or "linkage cannot close at t = ... s: <which joints>".
  explicit AntennaAnimation(const SceneDesc& scene);

  const SceneDesc& scene() const { return scene_; }
  const std::vector<BoundPart>& parts() const { return parts_; }
  const SixBarGeometry& geometry() const { return geometry_; }
  const DriveMotion& drive() const { return drive_; }

  // time of a deployment fraction: 0 stowed (drive start), 1 deployed (drive end), 0.5 halfway
  double TimeAt(double fraction) const { return drive_.TimeAt(fraction); }
  // the six-bar's joints and rates at time t (the constructor has checked that it closes, with
  // finite rates, over the whole drive)
  SixBarSolution MotionAt(double t_s) const;
  SixBarPose PoseAt(double t_s) const;
  // the interval of theta1 over which the linkage closes, holding the drive's start
  const Theta1Interval& feasible_theta1() const { return interval_; }
  // the seven-bar ring's design, placed on this six-bar's hinges and swinging with its rockers;
  // only when the scene has a [ring] table
  const std::optional<SevenBarParams>& ring() const { return ring_; }
  // the torsion-spring release, simulated once over [0, t_end] (mechanism type "torsion_spring")
  const std::optional<ReleaseResult>& release() const { return release_; }
  const ReleaseFixture& release_fixture() const { return fixture_; }
  const RibMassOrigin& rib_mass_origin() const { return rib_mass_origin_; }
  // each rib's elevation at time t, deg, interpolated between the simulation's samples
  std::vector<double> ReleaseAnglesAt(double t_s) const;
  // each rib's state at time t: angle, rope length and tension interpolated between the
  // simulation's samples, the rest from the nearer sample
  std::vector<RibSample> ReleaseStateAt(double t_s) const;

  // how far the ribs have opened at time t, 0 stowed to 1 deployed: the rocker's (and rib's) angle
  // from its value at the drive's start to its value at the end, or for a torsion-spring scene
  // the ribs' mean elevation from stowed_deg to deployed_deg. Not the share of the time: a
  // released rib opens in the first part of the run and latches.
  double DeployedFraction(double t_s) const;
  // each rib body's pose at time t, in azimuth order: the six-bar's rocker (which carries the
  // rib), or the torsion-spring rib's turned hinge frame
  std::vector<Eigen::Isometry3d> RibPosesAt(double t_s) const;
  // the knit mesh between the ribs, when the scene has a [reflector] table
  const std::optional<ReflectorBinding>& reflector() const { return reflector_; }
  // the reflector's mesh at time t as drawn: coloured by its axial deviation when the scene (or
  // SetColorByDeviation) asks; empty when there is no reflector
  std::shared_ptr<const TriangleMesh> ReflectorMeshAt(double t_s) const;
  bool color_by_deviation() const { return color_by_deviation_; }
  void SetColorByDeviation(bool on) { color_by_deviation_ = on && reflector_.has_value(); }

  // the whole frame at time t seen by `camera`: items, studio lights and the scene's background
  DrawList FrameAt(double t_s, const Camera& camera) const;
  // the frame as `view` draws it: FrameAt's items less those its show / hide and ribs leave out
  DrawList ViewFrameAt(const ViewDesc& view, double t_s, const Camera& camera) const;
  // whether `view` draws `item` (an item of FrameAt's list), and the thing called `name` (a
  // [[part]]'s name, "reflector" or "ropes") on some rib
  bool ViewShows(const ViewDesc& view, const DrawItem& item) const;
  static bool ViewShowsName(const ViewDesc& view, const std::string& name);
  // world bounds of everything drawn at time t, mm
  Eigen::AlignedBox3d BoundsAt(double t_s) const;
  // a camera for `view` that frames the antenna at stowed, half and deployed alike, so a sequence
  // keeps one steady camera while the antenna fills most of the picture
  // With reserve_right > 0 that fraction of the picture's width, at its right, is left free
  // (for a colour bar) and the antenna is framed in the rest.
  Camera FrameView(const ViewDesc& view, double aspect, double reserve_right = 0.0) const;
  // `view`'s camera at every instant: FrameView's for a view that does not move, else its orbit,
  // dolly or keyframes framed once over the whole animation (camera_path.h). Throws InputError at
  // the view's line when a placed camera path enters the antenna's bounding box.
  ViewCamera CameraFor(const ViewDesc& view, double aspect, double reserve_right = 0.0) const;

  // the [[label]]s `view` shows, with their anchors at time t, W mm; a label on a part (or part
  // instance) the view does not draw is left out
  struct LabelAnchor {
    std::string text;
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  };
  std::vector<LabelAnchor> LabelAnchorsAt(const ViewDesc& view, double t_s) const;

  // the legend: the scene's [[legend]] entries, or else every material drawn (parts in scene
  // order, then rope and reflector), each once, with its swatch colour (sRGB 0..1); with a view,
  // only the materials of what it draws
  struct LegendItem {
    std::string text;
    Eigen::Vector3d color_srgb = Eigen::Vector3d::Ones();
  };
  std::vector<LegendItem> LegendItems(const ViewDesc* view = nullptr) const;

 private:
  // throws InputError naming the scene line when the drive leaves the feasible interval or meets a
  // toggle or dead centre at any of kClosureSamples instants
  void CheckDriveStaysFeasible();
  // every vertex of what `view`'s camera frames (its frame_on, or all it draws) at the view's
  // frame_at instants or five of the deployment, W mm; with `everything`, all it draws at both
  std::vector<Eigen::Vector3d> FramingPoints(const ViewDesc& view, bool everything = false) const;
  static std::vector<double> FramingFractions(const ViewDesc& view);
  // whether the scene's part k is drawn once per rib (or ring loop) rather than once
  bool PartIsPerRib(int k) const;
  // builds the release fixture from [release] and [layout] and simulates it; throws InputError at
  // the [release] line when the simulation refuses the design
  void SimulateReleaseScene();
  // the rib's mass, centre of mass and inertia about its hinge: from the meshes [release]
  // rib_mass_parts names at their densities, or from its numbers. Throws InputError for a name
  // that is no part on release_rib; warns (core/warning.h) and falls back for an open mesh.
  RibMassOrigin ReleaseRibBody(RibBody* body) const;
  void SetUpSixBar();
  void SetUpReflector();
  void AddReflectorItem(double t_s, DrawList* list) const;
  void SetUpRing();
  void BindParts();
  DrawList ReleaseFrameAt(double t_s, const Camera& camera) const;
  // the items of a part on a ring body, one set a loop
  void AddRingItems(const BoundPart& part, const std::vector<SevenBarLoopPose>& loops, DrawList* list) const;

  SceneDesc scene_;
  SixBarGeometry geometry_;
  DriveMotion drive_;
  BayLayout layout_;
  Theta1Interval interval_;
  std::optional<SevenBarParams> ring_;
  ReleaseFixture fixture_;
  std::optional<ReleaseResult> release_;
  RibMassOrigin rib_mass_origin_;
  std::optional<ReflectorBinding> reflector_;
  bool color_by_deviation_ = false;
  std::map<std::string, std::unique_ptr<TriangleMesh>> meshes_;  // by resolved path
  std::vector<BoundPart> parts_;
  // per [[label]] on the reflector, the deployed mesh's vertex nearest its point_mm
  std::map<std::size_t, std::size_t> reflector_label_vertex_;
};

}  // namespace unfurl
