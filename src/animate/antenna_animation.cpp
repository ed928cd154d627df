// Binding parts to the six-bar's bodies, and framing the antenna for a view.
#include "animate/antenna_animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "animate/colormap.h"
#include "animate/materials.h"
#include "animate/rope_mesh.h"
#include "animate/spring_twist.h"
#include "assets/mass_properties.h"
#include "assets/mesh_io.h"
#include "core/count_text.h"
#include "core/warning.h"
#include "assets/mesh_cache.h"

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// how many steps of the drive the constructor solves to prove the linkage closes throughout
constexpr int kClosureSamples = 2000;
// where the ring's guide starts past A and its rod ends short of B along the leg: the ring parts'
// ends past the universal joints' 90-degree parts (assets/thesis_parts.cpp, kRingStageInset)
constexpr double kRingStageInsetMm = 15.0;

// X_BM = translate * Rz(c) * Ry(b) * Rx(a) for rotate_deg = (a, b, c)
Eigen::Isometry3d MountTransform(const PartDesc& part) {
  const Eigen::Vector3d& r = part.rotate_deg.value;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(part.translate_mm.value);
  X.rotate(Eigen::AngleAxisd(r.z() * kDeg, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(r.y() * kDeg, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(r.x() * kDeg, Eigen::Vector3d::UnitX()));
  return X;
}

SixBarGeometry GeometryOf(const SixBarDesc& m) {
  SixBarGeometry g;
  g.L0_mm = m.L0_mm.value;
  g.L1_mm = m.L1_mm.value;
  g.L2_mm = m.L2_mm.value;
  g.L4_mm = m.L4_mm.value;
  g.L5_mm = m.L5_mm.value;
  g.C1_mm = m.C1_mm.value;
  g.C2_mm = m.C2_mm.value;
  g.C4_mm = m.C4_mm.value;
  g.gamma_rad = m.gamma_deg.value * kDeg;
  g.branch = m.branch.value == "crossed" ? AssemblyBranch::kCrossed : AssemblyBranch::kOpen;
  return g;
}

// the eight corners of a box, for bounds under a rigid transform
void ExtendTransformed(Eigen::AlignedBox3d& box, const Eigen::AlignedBox3f& local,
                       const Eigen::Isometry3d& X) {
  if (local.isEmpty()) return;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f corner = local.corner(static_cast<Eigen::AlignedBox3f::CornerType>(i));
    box.extend(X * corner.cast<double>());
  }
}

}  // namespace

AntennaAnimation::AntennaAnimation(const SceneDesc& scene) : scene_(scene) {
  geometry_ = GeometryOf(scene_.mechanism);
  if (scene_.mechanism.type.value == "torsion_spring") {
    // the parts first: the rib's mass may come from its meshes
    BindParts();
    SimulateReleaseScene();
  } else {
    SetUpSixBar();
    BindParts();
  }
  SetUpReflector();
  // a camera path placed by hand must keep out of the antenna: checked here, so that `check`
  // and every command refuse the scene before writing anything
  for (const ViewDesc& view : scene_.views) {
    if (!view.keyframes.empty() && view.keyframes.front().has_position) CameraFor(view, 16.0 / 9.0);
  }
  // each reflector label follows the mesh vertex nearest its point when deployed
  for (std::size_t i = 0; i < scene_.labels.size() && reflector_; ++i) {
    if (scene_.labels[i].part.value != "reflector") continue;
    const std::shared_ptr<const TriangleMesh> mesh = ReflectorMeshAt(TimeAt(1.0));
    std::size_t best = 0;
    double best_d = 1e300;
    for (std::size_t v = 0; v < mesh->positions_mm.size(); ++v) {
      const double d = (mesh->positions_mm[v].cast<double>() - scene_.labels[i].point_mm.value).squaredNorm();
      if (d < best_d) best_d = d, best = v;
    }
    reflector_label_vertex_[i] = best;
  }
}

double AntennaAnimation::DeployedFraction(double t_s) const {
  if (release_) {
    const double stowed = scene_.release.stowed_deg.value, deployed = scene_.release.deployed_deg.value;
    double sum = 0;
    const std::vector<double> angles = ReleaseAnglesAt(t_s);
    for (const double a : angles) sum += (stowed - a) / (stowed - deployed);
    return angles.empty() ? 1.0 : std::clamp(sum / static_cast<double>(angles.size()), 0.0, 1.0);
  }
  const double r0 = PoseAt(TimeAt(0.0)).rocker_rad, r1 = PoseAt(TimeAt(1.0)).rocker_rad;
  if (!(std::abs(r1 - r0) > 1e-12)) return 1.0;
  return std::clamp((PoseAt(t_s).rocker_rad - r0) / (r1 - r0), 0.0, 1.0);
}

std::vector<Eigen::Isometry3d> AntennaAnimation::RibPosesAt(double t_s) const {
  std::vector<Eigen::Isometry3d> poses;
  if (release_) {
    const std::vector<double> angles_deg = ReleaseAnglesAt(t_s);
    for (int k = 0; k < layout_.ribs; ++k) {
      Eigen::Isometry3d X_WH = BayFrame(layout_, k);
      X_WH.rotate(Eigen::AngleAxisd(angles_deg[static_cast<std::size_t>(k)] * kDeg, Eigen::Vector3d::UnitZ()));
      poses.push_back(X_WH);
    }
    return poses;
  }
  const std::vector<RibBodyPoses> ribs = PlaceSixBars(PoseAt(t_s), layout_);
  for (const RibBodyPoses& rib : ribs) poses.push_back(rib[static_cast<int>(BodyId::kRocker)]);  // the rib rides on the rocker
  return poses;
}

void AntennaAnimation::SetUpReflector() {
  if (!scene_.reflector.present) return;
  const std::optional<Material> material = BuiltinMaterial(scene_.reflector.material.value);
  if (!material) {
    throw InputError(scene_.reflector.material.loc, "unknown material '" + scene_.reflector.material.value + "'");
  }
  // deployed: the six-bar at the drive's end, each torsion-spring rib at its latch angle
  std::vector<Eigen::Isometry3d> deployed;
  if (release_) {
    for (int k = 0; k < layout_.ribs; ++k) {
      Eigen::Isometry3d X_WH = BayFrame(layout_, k);
      X_WH.rotate(Eigen::AngleAxisd(scene_.release.deployed_deg.value * kDeg, Eigen::Vector3d::UnitZ()));
      deployed.push_back(X_WH);
    }
  } else {
    deployed = RibPosesAt(TimeAt(1.0));
  }
  reflector_.emplace(scene_.reflector, deployed);
  color_by_deviation_ = scene_.reflector.color_by_deviation.value;
}

std::shared_ptr<const TriangleMesh> AntennaAnimation::ReflectorMeshAt(double t_s) const {
  if (!reflector_) return nullptr;
  auto mesh = std::make_shared<TriangleMesh>(reflector_->DrawnMeshAt(RibPosesAt(t_s)));
  if (color_by_deviation_) {
    const std::vector<double> dz = AxialDeviationPerVertex(*mesh, reflector_->design());
    mesh->colors_linear.reserve(dz.size());
    for (const double d : dz) mesh->colors_linear.push_back(DeviationColor(d / reflector_->deviation_range_mm()));
  }
  return mesh;
}

void AntennaAnimation::AddReflectorItem(double t_s, DrawList* list) const {
  if (!reflector_) return;
  DrawItem item;
  item.frame_mesh = ReflectorMeshAt(t_s);
  item.mesh = item.frame_mesh.get();
  item.material = *BuiltinMaterial(scene_.reflector.material.value);
  item.part = DrawItem::kReflectorItem;
  // coloured by deviation: opaque and unlit, so the colours read as the scale says
  if (color_by_deviation_) {
    item.material.opacity = 1.0f;
    item.material.metallic = 0.0f;
    item.material.unlit = true;
    list->ambient_occlusion = false;  // occlusion would darken the colours off the colour bar
  }
  list->items.push_back(item);
}

RibMassOrigin AntennaAnimation::ReleaseRibBody(RibBody* body) const {
  const ReleaseDesc& d = scene_.release;
  body->mass_kg = d.rib_mass_kg.value;
  body->cg_distance_mm = d.rib_cg_mm.value;
  body->cg_angle_deg = 0;
  body->inertia_kgmm2 = d.rib_inertia_kgmm2.value;
  RibMassOrigin origin;
  const std::vector<std::string>& names = d.rib_mass_parts.value;
  if (names.empty()) return origin;
  // sum the named parts' mass properties in the hinge frame H: mass, first moment, and the
  // moment of inertia about the hinge axis H z through H's origin
  double mass = 0, inertia = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto part = std::find_if(parts_.begin(), parts_.end(), [&](const BoundPart& p) { return p.name == names[i]; });
    if (part == parts_.end() || !part->turns_with_rib) {
      std::vector<std::string> candidates;
      for (const BoundPart& p : parts_) {
        if (p.turns_with_rib) candidates.push_back("'" + p.name + "'");
      }
      std::string list;
      for (const std::string& c : candidates) list += (list.empty() ? "" : ", ") + c;
      throw InputError(d.rib_mass_parts.loc, "'rib_mass_parts': no part '" + names[i] + "' on body release_rib" +
                                                 (list.empty() ? std::string(" (there is none)") : " (there are " + list + ")"));
    }
    const MassProperties props = ComputeMassProperties(*part->mesh, d.rib_densities_g_cm3.value[i]);
    if (!props.ok()) {
      Warn(d.rib_mass_parts.loc, "part '" + names[i] + "': " + props.warning +
                                     "; the rib's mass falls back to rib_mass_kg, rib_cg_mm and rib_inertia_kgmm2");
      origin.fallback_warning = props.warning;
      return origin;
    }
    const Eigen::Isometry3d X_MH = part->X_BM.inverse();
    mass += props.mass_kg;
    moment += props.mass_kg * (part->X_BM * props.p_MCm_mm);
    inertia += InertiaAboutAxis(props, X_MH.translation(), X_MH.linear() * Eigen::Vector3d::UnitZ());
  }
  const Eigen::Vector3d p_HCm = moment / mass;
  body->mass_kg = mass;
  body->cg_distance_mm = p_HCm.head<2>().norm();
  body->cg_angle_deg = std::atan2(p_HCm.y(), p_HCm.x()) / kDeg;
  body->inertia_kgmm2 = inertia;
  origin.from_meshes = true;
  return origin;
}

void AntennaAnimation::SimulateReleaseScene() {
  const ReleaseDesc& d = scene_.release;
  layout_.ribs = scene_.layout.ribs.value;
  layout_.p1_radius_mm = d.hinge_radius_mm.value;
  layout_.p1_height_mm = d.hinge_height_mm.value;
  layout_.azimuth0_rad = scene_.layout.azimuth0_deg.value * kDeg;
  ReleaseFixture& f = fixture_;
  f.ribs.assign(static_cast<std::size_t>(layout_.ribs), ReleaseRib{});
  RibBody body;
  rib_mass_origin_ = ReleaseRibBody(&body);
  for (int k = 0; k < layout_.ribs; ++k) {
    ReleaseRib& rib = f.ribs[static_cast<std::size_t>(k)];
    rib.azimuth_deg = scene_.layout.azimuth0_deg.value + 360.0 * k / layout_.ribs;
    rib.body = body;
    rib.spring.wire_diameter_mm = d.spring_wire_mm.value;
    rib.spring.mean_coil_diameter_mm = d.spring_coil_mm.value;
    rib.spring.turns = d.spring_turns.value;
    rib.spring.arm1_length_mm = rib.spring.arm2_length_mm = d.spring_arm_mm.value;
    rib.spring.free_angle_deg = d.spring_free_angle_deg.value;
    rib.spring.youngs_modulus_MPa = d.spring_E_MPa.value;
    rib.stowed_deg = d.stowed_deg.value;
    rib.deployed_deg = d.deployed_deg.value;
    rib.damping_Nmm_s_rad = d.damping_Nmm_s_rad.value;
    rib.friction_Nmm = d.friction_Nmm.value;
    const std::vector<double>& offsets = d.rope_offsets_mm.value;
    if (static_cast<std::size_t>(k) < offsets.size()) rib.rope_offset_mm = offsets[static_cast<std::size_t>(k)];
  }
  if (d.rope_offsets_mm.value.size() > f.ribs.size()) {
    throw InputError(d.rope_offsets_mm.loc, "'rope_offsets_mm' has " + std::to_string(d.rope_offsets_mm.value.size()) +
                                                " values for " + CountText(static_cast<long long>(f.ribs.size()), "rib"));
  }
  f.rope.attach_mm = d.rope_attach_mm.value;
  f.rope.hinge_radius_mm = d.hinge_radius_mm.value;
  f.rope.pulley_height_mm = d.pulley_height_mm.value;
  f.rope.EA_N = d.rope_EA_N.value;
  f.rope.breaking_load_N = d.rope_breaking_N.value;
  f.motor.kind = d.motor.value == "constant"    ? PayOutKind::kConstant
                 : d.motor.value == "trapezoid" ? PayOutKind::kTrapezoid
                                                : PayOutKind::kStepper;
  f.motor.speed_mm_s = d.motor_speed_mm_s.value;
  f.motor.accel_mm_s2 = d.motor_accel_mm_s2.value;
  f.motor.total_mm = d.motor_total_mm.value;
  f.motor.drum_radius_mm = d.drum_radius_mm.value;
  f.motor.step_deg = d.step_deg.value;
  f.motor.pulse_hz = d.pulse_hz.value;
  f.gravity_on = d.gravity.value;
  f.settings.t_release_s = d.t_release_s.value;
  f.settings.t_end_s = d.t_end_s.value;
  f.settings.sample_dt_s = d.sample_dt_s.value;
  ReleaseResult result = SimulateRelease(f);
  if (!result.ok()) throw InputError(d.loc, "torsion-spring release: " + result.message);
  release_ = std::move(result);
  drive_.t_start_s = 0.0;
  drive_.t_end_s = d.t_end_s.value;
}

std::vector<RibSample> AntennaAnimation::ReleaseStateAt(double t_s) const {
  const std::vector<ReleaseSample>& samples = release_->samples;
  const double dt = fixture_.settings.sample_dt_s;
  const double index = std::clamp(t_s / dt, 0.0, static_cast<double>(samples.size() - 1));
  const std::size_t i0 = static_cast<std::size_t>(std::floor(index));
  const std::size_t i1 = std::min(i0 + 1, samples.size() - 1);
  const double w = index - static_cast<double>(i0);
  std::vector<RibSample> ribs;
  for (std::size_t k = 0; k < samples[i0].ribs.size(); ++k) {
    const RibSample& a = samples[i0].ribs[k];
    const RibSample& b = samples[i1].ribs[k];
    RibSample rib = w < 0.5 ? a : b;
    rib.angle_deg = (1.0 - w) * a.angle_deg + w * b.angle_deg;
    rib.rope_free_mm = (1.0 - w) * a.rope_free_mm + w * b.rope_free_mm;
    rib.rope_N = (1.0 - w) * a.rope_N + w * b.rope_N;
    ribs.push_back(rib);
  }
  return ribs;
}

std::vector<double> AntennaAnimation::ReleaseAnglesAt(double t_s) const {
  std::vector<double> angles;
  for (const RibSample& rib : ReleaseStateAt(t_s)) angles.push_back(rib.angle_deg);
  return angles;
}

void AntennaAnimation::SetUpSixBar() {
  const DriveDesc& d = scene_.drive;
  if (d.driver.value == "x") {
    drive_.coordinate = DriveCoordinate::kSliderX;
    drive_.start = d.x_start_mm.value;
    drive_.rate = d.x_rate_mm_s.value;
  } else {
    drive_.coordinate = DriveCoordinate::kTheta1;
    drive_.start = d.theta1_start_deg.value * kDeg;
    drive_.rate = d.theta1_rate_deg_s.value * kDeg;
  }
  drive_.t_start_s = d.t_start_s.value;
  drive_.t_end_s = d.t_end_s.value;
  drive_.profile = d.profile.value == "trapezoid" ? DriveProfile::kTrapezoid
                   : d.profile.value == "s_curve" ? DriveProfile::kSCurve
                   : d.profile.value == "stepper" ? DriveProfile::kStepper
                                                  : DriveProfile::kConstant;
  drive_.accel_fraction = d.accel_fraction.value;
  drive_.steps = d.steps.value;
  drive_.hold_stowed_s = d.hold_stowed_s.value;
  drive_.hold_deployed_s = d.hold_deployed_s.value;
  layout_.ribs = scene_.layout.ribs.value;
  layout_.p1_radius_mm = scene_.layout.p1_radius_mm.value;
  layout_.p1_height_mm = scene_.layout.p1_height_mm.value;
  layout_.azimuth0_rad = scene_.layout.azimuth0_deg.value * kDeg;
  CheckDriveStaysFeasible();
  SetUpRing();
}

void AntennaAnimation::SetUpRing() {
  // the seven-bar ring hinges where p6 is and swings with the rocker: its rib angle above the
  // radial line is 180 deg - rocker (docs/frames.md)
  if (scene_.ring.present) {
    SevenBarParams p;
    p.ribs = layout_.ribs;
    p.azimuth0_deg = scene_.layout.azimuth0_deg.value;
    p.hinge_radius_mm = layout_.p1_radius_mm - geometry_.C3_mm();
    p.hinge_height_mm = layout_.p1_height_mm + geometry_.C4_mm;
    p.mount_distance_mm = scene_.ring.mount_distance_mm.value;
    p.mount_height_mm = scene_.ring.mount_height_mm.value;
    p.mount_offset_mm = scene_.ring.mount_offset_mm.value;
    p.stroke_min_mm = scene_.ring.stroke_min_mm.value;
    p.stroke_max_mm = scene_.ring.stroke_max_mm.value;
    p.stowed_deg = 180.0 - PoseAt(TimeAt(0.0)).rocker_rad / kDeg;
    p.deployed_deg = 180.0 - PoseAt(TimeAt(1.0)).rocker_rad / kDeg;
    p.duration_s = TimeAt(1.0) - TimeAt(0.0);
    const std::vector<std::string> problems = CheckSevenBarParams(p);
    if (!problems.empty()) throw InputError(scene_.ring.loc, problems.front());
    ring_ = p;
  }
}

void AntennaAnimation::BindParts() {
  // bind each part; each file is parsed once however many parts name it, and each (file, node,
  // units, crease) flattened once
  MeshCache files;
  for (const PartDesc& desc : scene_.parts) {
    BoundPart part;
    part.name = desc.name.value;
    const std::optional<BodyId> body = BodyFromName(desc.body.value);
    const std::optional<RingBody> ring_body = RingBodyFromName(desc.body.value);
    part.on_release = desc.body.value == "release_bay" || desc.body.value == "release_rib" ||
                      desc.body.value == "release_spring";
    part.turns_with_rib = desc.body.value == "release_rib";
    part.wound_spring = desc.body.value == "release_spring";
    // the parser refuses a release body in a six-bar scene, naming its line
    UNFURL_CHECK(!part.on_release || scene_.mechanism.type.value == "torsion_spring");
    if (!body && !ring_body && !part.on_release) {
      throw InputError(desc.body.loc, "unknown body '" + desc.body.value + "'");
    }
    if (ring_body && !ring_) {
      throw InputError(desc.body.loc, "body '" + desc.body.value + "' needs a [ring] table");
    }
    part.on_ring = ring_body.has_value();
    if (ring_body) part.ring_body = *ring_body;
    if (body) part.body = *body;
    const MeshRequest request{desc.resolved_path, desc.file.loc,
                              {desc.node.value, desc.node.loc, desc.mm_per_unit, desc.crease_deg.value}};
    std::unique_ptr<TriangleMesh>& mesh = meshes_[request.Key()];
    if (!mesh) mesh = std::make_unique<TriangleMesh>(files.Build(request));
    part.mesh = mesh.get();
    part.X_BM = MountTransform(desc);
    const std::optional<Material> material = BuiltinMaterial(desc.material.value);
    if (!material) {
      throw InputError(desc.material.loc, "unknown material '" + desc.material.value + "'");
    }
    part.material = *material;
    if (desc.has_color) part.material.base_color_linear = SrgbToLinear(desc.color.value);
    parts_.push_back(part);
  }
}

void AntennaAnimation::CheckDriveStaysFeasible() {
  const DriveDesc& d = scene_.drive;
  // a crank drive: the feasible interval in closed form, and the instant the drive leaves it
  if (drive_.coordinate == DriveCoordinate::kTheta1) {
    const double theta1_start = drive_.ValueAt(drive_.t_start_s);
    interval_ = FeasibleTheta1(geometry_, theta1_start);
    if (interval_.never) throw InputError(scene_.mechanism.loc, "linkage never closes: " + interval_.detail);
    if (!interval_.exists) {
      char when[64];
      std::snprintf(when, sizeof(when), "linkage cannot close at t = %.3f s: ", drive_.t_start_s);
      throw InputError(scene_.mechanism.loc, when + interval_.detail);
    }
    const double theta1_end = drive_.ValueAt(drive_.t_end_s);
    const double bound = theta1_end > theta1_start ? interval_.hi_rad : interval_.lo_rad;
    const bool leaves = theta1_end > theta1_start ? theta1_end >= bound : theta1_end <= bound;
    if (!interval_.full_turn && leaves) {
      // the profile is monotone: the first instant at the bound, by bisection over the move
      double t_lo = drive_.t_start_s, t_hi = drive_.t_end_s;
      for (int i = 0; i < 80; ++i) {
        const double t_mid = 0.5 * (t_lo + t_hi);
        const double v = drive_.ValueAt(t_mid);
        ((theta1_end > theta1_start) ? v >= bound : v <= bound) ? t_hi = t_mid : t_lo = t_mid;
      }
      const double t_exit = t_hi;
      char text[256];
      std::snprintf(text, sizeof(text),
                    "the drive leaves the feasible interval theta1 in [%.3f, %.3f] deg at t = %.3f s "
                    "(theta1 = %.3f deg; it ends at %.3f deg): ",
                    interval_.lo_rad / kDeg, interval_.hi_rad / kDeg, t_exit, bound / kDeg,
                    theta1_end / kDeg);
      throw InputError(d.t_end_s.loc,
                       text + (theta1_end > theta1_start ? interval_.hi_limit : interval_.lo_limit));
    }
  }
  // every instant of the drive, not only the frames rendered, must close and have finite rates
  for (int i = 0; i <= kClosureSamples; ++i) {
    const double t = drive_.TimeAt(static_cast<double>(i) / kClosureSamples);
    const SixBarSolution solution = SolveDriven(geometry_, drive_, t);
    if (!solution.ok()) {
      char when[64];
      std::snprintf(when, sizeof(when), "linkage cannot follow the drive at t = %.3f s: ", t);
      throw InputError(drive_.coordinate == DriveCoordinate::kTheta1 ? scene_.mechanism.loc : d.x_start_mm.loc,
                       when + solution.detail);
    }
  }
  if (drive_.coordinate == DriveCoordinate::kSliderX) {
    interval_ = FeasibleTheta1(geometry_, SolveDriven(geometry_, drive_, drive_.t_start_s).pose.theta1_rad);
  }
}

SixBarSolution AntennaAnimation::MotionAt(double t_s) const { return SolveDriven(geometry_, drive_, t_s); }

SixBarPose AntennaAnimation::PoseAt(double t_s) const { return MotionAt(t_s).pose; }

std::optional<RingBody> RingBodyFromName(const std::string& name) {
  const std::pair<const char*, RingBody> names[] = {{"ring_cross_a", RingBody::kCrossA},
                                                    {"ring_housing", RingBody::kHousing},
                                                    {"ring_stage", RingBody::kStage},
                                                    {"ring_rod", RingBody::kRod},
                                                    {"ring_cross_b", RingBody::kCrossB}};
  for (const auto& [text, body] : names) {
    if (name == text) return body;
  }
  return std::nullopt;
}

void AntennaAnimation::AddRingItems(const BoundPart& part, const std::vector<SevenBarLoopPose>& loops,
                                    DrawList* list) const {
  const int stages = scene_.ring.telescope_stages.value;
  const double stage_mm = scene_.ring.stage_length_mm.value;
  for (const SevenBarLoopPose& loop : loops) {
    DrawItem item;
    item.mesh = part.mesh;
    item.material = part.material;
    item.part = static_cast<int>(&part - parts_.data());
    item.instance = static_cast<int>(&loop - loops.data());
    switch (part.ring_body) {
      case RingBody::kCrossA: item.X_WM = loop.X_W_cross_a * part.X_BM; break;
      case RingBody::kHousing: item.X_WM = loop.X_W_housing * part.X_BM; break;
      case RingBody::kRod: item.X_WM = loop.X_W_rod * part.X_BM; break;
      case RingBody::kCrossB: item.X_WM = loop.X_W_cross_b * part.X_BM; break;
      case RingBody::kStage: {
        // the middle stages, evenly between the guide's (starting kRingStageInsetMm from A) and the
        // rod's (ending kRingStageInsetMm short of B), so neighbours overlap however long the leg
        const double travel = loop.leg_length_mm - 2.0 * kRingStageInsetMm - stage_mm;
        for (int j = 1; j + 1 < stages; ++j) {
          DrawItem stage = item;
          stage.X_WM = Eigen::Translation3d((kRingStageInsetMm + travel * j / (stages - 1)) * loop.d_W) *
                       loop.X_W_housing * part.X_BM;
          list->items.push_back(stage);
        }
        continue;
      }
    }
    list->items.push_back(item);
  }
}

// the ropes' cotton cord: off-white and matte
Material CottonRope() { return *BuiltinMaterial("cotton_rope"); }

RopeLayout RopeLayoutOf(const SceneDesc& scene) {
  RopeLayout rope;
  rope.ribs = scene.layout.ribs.value;
  rope.azimuth0_rad = scene.layout.azimuth0_deg.value * kDeg;
  rope.fixed_radius_mm = scene.rope.fixed_radius_mm.value;
  rope.fixed_pulley_radius_mm = scene.rope.fixed_pulley_radius_mm.value;
  rope.slider_pulley_radius_mm = scene.rope.slider_pulley_radius_mm.value;
  rope.slider_pulley_offset_mm = scene.rope.slider_pulley_offset_mm.value;
  rope.drum_radius_mm = scene.rope.drum_radius_mm.value;
  return rope;
}

std::vector<Eigen::Vector3d> RopeLoopPath(const RopeState& state, double height_mm) {
  std::vector<Eigen::Vector3d> path;
  const std::size_t n = state.pulleys.size();
  for (std::size_t i = 0; i < n; ++i) {
    // on pulley i from where span i - 1 arrives to where span i leaves, in the pulley's sense
    const RopePulley& pulley = state.pulleys[i];
    const Eigen::Vector2d arrive = state.spans[(i + n - 1) % n].p_W_arrive_mm - pulley.p_WC_mm;
    const double a0 = std::atan2(arrive.y(), arrive.x());
    const double sweep = (pulley.sense == WrapSense::kCounterClockwise ? 1.0 : -1.0) * state.wrap_rad[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / (10.0 * kDeg))));
    for (int k = 0; k <= steps; ++k) {
      const double a = a0 + sweep * k / steps;
      const Eigen::Vector2d p = pulley.p_WC_mm + pulley.radius_mm * Eigen::Vector2d(std::cos(a), std::sin(a));
      path.emplace_back(p.x(), p.y(), height_mm);
    }
  }
  return path;
}

std::vector<DirectionalLight> StudioLights(const Camera& camera) {
  const Eigen::Vector3d back = (camera.p_WEye - camera.p_WTarget).normalized();
  // an up along the line of sight borrows another axis, as the renderer's camera does
  Eigen::Vector3d up = camera.up_W;
  if (up.cross(back).norm() < 1e-9 * std::max(up.norm(), 1.0)) {
    up = std::abs(back.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  }
  const Eigen::Vector3d right = up.cross(back).normalized();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  auto light = [](const Eigen::Vector3d& toward, float intensity) {
    DirectionalLight l;
    l.direction_W = toward.normalized().cast<float>();
    l.intensity = intensity;
    return l;
  };
  // key from the upper left, casting the shadows; soft fill from the right; rim from behind
  return {light(-0.55 * right + 0.55 * back + 0.85 * z, 2.6f),
          light(0.80 * right + 0.45 * back + 0.15 * z, 0.7f),
          light(0.25 * right - 0.85 * back + 0.45 * z, 0.9f)};
}

DrawList AntennaAnimation::FrameAt(double t_s, const Camera& camera) const {
  if (release_) return ReleaseFrameAt(t_s, camera);
  const SixBarPose pose = PoseAt(t_s);
  const std::vector<RibBodyPoses> ribs = PlaceSixBars(pose, layout_);
  // the ring's loops in their symmetric closed form (the nominal ring keeps every rib in step)
  std::vector<SevenBarLoopPose> loops;
  if (ring_) {
    for (int k = 0; k < ring_->ribs; ++k) loops.push_back(SymmetricLoopPose(*ring_, k, kPi - pose.rocker_rad));
  }
  DrawList list;
  for (const BoundPart& part : parts_) {
    if (part.on_ring) {
      AddRingItems(part, loops, &list);
      continue;
    }
    const int body = static_cast<int>(part.body);
    const int instances = IsPerRib(part.body) ? layout_.ribs : 1;
    for (int k = 0; k < instances; ++k) {
      DrawItem item;
      item.mesh = part.mesh;
      item.X_WM = ribs[static_cast<std::size_t>(k)][body] * part.X_BM;
      item.material = part.material;
      item.part = static_cast<int>(&part - parts_.data());
      item.instance = k;
      list.items.push_back(item);
    }
  }
  // the rope round the slider and fixed pulleys and the drum (thesis App. A.2), when routed
  if (scene_.rope.present) {
    const RopeState rope = RopeAt(RopeLayoutOf(scene_), SliderPinRadius(pose, layout_.p1_radius_mm));
    if (rope.ok()) {
      DrawItem item;
      item.frame_mesh = std::make_shared<const TriangleMesh>(
          TubeMesh(RopeLoopPath(rope, RopeLayout{}.rope_height_mm), 1.0, Eigen::Vector3d::UnitZ(), true, "rope"));
      item.mesh = item.frame_mesh.get();
      item.material = CottonRope();
      item.part = DrawItem::kRopeItem;
      list.items.push_back(item);
    }
  }
  AddReflectorItem(t_s, &list);
  list.camera = camera;
  list.lights = StudioLights(camera);
  list.background_top_linear = SrgbToLinear(scene_.render.background_top.value);
  list.background_bottom_linear = SrgbToLinear(scene_.render.background_bottom.value);
  return list;
}

DrawList AntennaAnimation::ReleaseFrameAt(double t_s, const Camera& camera) const {
  const std::vector<RibSample> ribs = ReleaseStateAt(t_s);
  std::vector<double> angles_deg;
  for (const RibSample& rib : ribs) angles_deg.push_back(rib.angle_deg);
  DrawList list;
  // each rib's cotton rope (1.5 mm cord), from its eye on the rib to the top of the central
  // pulley, in the rib's radial plane; hanging when slack
  const Material cotton = CottonRope();
  for (int k = 0; k < layout_.ribs; ++k) {
    const Eigen::Isometry3d X_WH = BayFrame(layout_, k);
    const double theta = angles_deg[static_cast<std::size_t>(k)] * kDeg;
    const Eigen::Vector3d p_HA(fixture_.rope.attach_mm * std::cos(theta), fixture_.rope.attach_mm * std::sin(theta), 0);
    const Eigen::Vector3d p_HP(-fixture_.rope.hinge_radius_mm, fixture_.rope.pulley_height_mm, 0);
    DrawItem rope;
    rope.frame_mesh = std::make_shared<const TriangleMesh>(
        RopeMesh(X_WH * p_HA, X_WH * p_HP, ribs[static_cast<std::size_t>(k)].rope_free_mm,
                 -Eigen::Vector3d::UnitZ(), 0.75));
    rope.mesh = rope.frame_mesh.get();
    rope.material = cotton;
    rope.part = DrawItem::kRopeItem;
    rope.instance = k;
    list.items.push_back(rope);
  }
  for (const BoundPart& part : parts_) {
    const int instances = part.on_release ? layout_.ribs : 1;
    // the wound spring: one twisted mesh per distinct elevation (ribs in step share it)
    std::map<double, std::shared_ptr<const TriangleMesh>> wound;
    for (int k = 0; k < instances; ++k) {
      DrawItem item;
      item.mesh = part.mesh;
      item.material = part.material;
      item.part = static_cast<int>(&part - parts_.data());
      item.instance = k;
      if (part.wound_spring) {
        const double angle = angles_deg[static_cast<std::size_t>(k)];
        std::shared_ptr<const TriangleMesh>& mesh = wound[angle];
        if (!mesh) {
          // authored free: its rib arm at the spring's free angle; wound by the rib's elevation past it
          const double wind = (angle - scene_.release.spring_free_angle_deg.value) * kDeg;
          mesh = std::make_shared<const TriangleMesh>(TwistSpring(*part.mesh, scene_.release.spring_wire_mm.value, wind));
        }
        item.frame_mesh = mesh;
        item.mesh = mesh.get();
      }
      if (part.on_release) {
        // the hinge frame of rib k (x radial, y up, z the hinge axis), turned by its elevation
        Eigen::Isometry3d X_WH = BayFrame(layout_, k);
        if (part.turns_with_rib) {
          X_WH.rotate(Eigen::AngleAxisd(angles_deg[static_cast<std::size_t>(k)] * kDeg, Eigen::Vector3d::UnitZ()));
        }
        item.X_WM = X_WH * part.X_BM;
      } else {
        item.X_WM = part.X_BM;
      }
      list.items.push_back(item);
    }
  }
  AddReflectorItem(t_s, &list);
  list.camera = camera;
  list.lights = StudioLights(camera);
  list.background_top_linear = SrgbToLinear(scene_.render.background_top.value);
  list.background_bottom_linear = SrgbToLinear(scene_.render.background_bottom.value);
  return list;
}

bool AntennaAnimation::ViewShowsName(const ViewDesc& view, const std::string& name) {
  auto named = [&](const std::vector<Param<std::string>>& list) {
    return std::any_of(list.begin(), list.end(), [&](const Param<std::string>& p) { return p.value == name; });
  };
  if (!view.show.empty()) return named(view.show);
  return !named(view.hide);
}

bool AntennaAnimation::PartIsPerRib(int k) const {
  if (k < 0 || static_cast<std::size_t>(k) >= parts_.size()) return false;
  const BoundPart& part = parts_[static_cast<std::size_t>(k)];
  if (part.on_ring || part.on_release) return true;
  return !release_ && IsPerRib(part.body);
}

bool AntennaAnimation::ViewShows(const ViewDesc& view, const DrawItem& item) const {
  std::string name;
  bool per_rib = false;
  if (item.part >= 0 && static_cast<std::size_t>(item.part) < scene_.parts.size()) {
    name = scene_.parts[static_cast<std::size_t>(item.part)].name.value;
    per_rib = PartIsPerRib(item.part);
  } else if (item.part == DrawItem::kReflectorItem) {
    name = "reflector";
  } else if (item.part == DrawItem::kRopeItem) {
    name = "ropes";
    per_rib = release_.has_value();  // the six-bar's one loop passes every rib
  }
  if (!name.empty() && !ViewShowsName(view, name)) return false;
  if (!per_rib) return true;
  auto listed = [](const std::vector<Param<int>>& list, int k) {
    return std::any_of(list.begin(), list.end(), [&](const Param<int>& p) { return p.value == k; });
  };
  // the name's own instances, rib or loop, come first
  const bool loop = item.part >= 0 && parts_[static_cast<std::size_t>(item.part)].on_ring;
  for (const ViewDesc::PartRibs& entry : view.ribs_of) {
    if (entry.name.value == name) return listed(entry.ribs, item.instance);
  }
  if (view.ribs.empty()) return true;
  if (std::any_of(view.every_rib.begin(), view.every_rib.end(), [&](const Param<std::string>& p) { return p.value == name; })) {
    return true;
  }
  auto chosen = [&](int rib) { return listed(view.ribs, rib); };
  // a ring loop k runs from rib k to rib k + 1: drawn where both its ribs are
  if (loop) return chosen(item.instance) && chosen((item.instance + 1) % layout_.ribs);
  return chosen(item.instance);
}

DrawList AntennaAnimation::ViewFrameAt(const ViewDesc& view, double t_s, const Camera& camera) const {
  DrawList list = FrameAt(t_s, camera);
  if (view.show.empty() && view.hide.empty() && view.ribs.empty() && view.ribs_of.empty()) return list;
  list.items.erase(std::remove_if(list.items.begin(), list.items.end(),
                                  [&](const DrawItem& item) { return !ViewShows(view, item); }),
                   list.items.end());
  return list;
}

Eigen::AlignedBox3d AntennaAnimation::BoundsAt(double t_s) const {
  Eigen::AlignedBox3d box;
  for (const DrawItem& item : FrameAt(t_s, Camera{}).items) ExtendTransformed(box, item.mesh->Bounds(), item.X_WM);
  return box;
}

namespace {

// An orthographic camera looking along -back that holds every point: the picture's half-height
// the larger of the points' spread up and across (over the aspect of the part kept free), centred
// on them, then turned so that the free part is on the left; the eye behind every point.
Camera FrameOrthographic(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& back,
                         const Eigen::Vector3d& right, const Eigen::Vector3d& up, double aspect_full,
                         double keep, double fill) {
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300, z_min = 1e300, z_max = -1e300;
  for (const Eigen::Vector3d& p : points) {
    x_min = std::min(x_min, p.dot(right)), x_max = std::max(x_max, p.dot(right));
    y_min = std::min(y_min, p.dot(up)), y_max = std::max(y_max, p.dot(up));
    z_min = std::min(z_min, p.dot(back)), z_max = std::max(z_max, p.dot(back));
  }
  const double half_height =
      std::max({0.5 * (y_max - y_min), 0.5 * (x_max - x_min) / (aspect_full * keep), 1.0}) / fill;
  const double depth = std::max(z_max - z_min, 1.0);
  Camera camera;
  camera.orthographic = true;
  camera.ortho_half_height_mm = half_height;
  camera.p_WTarget = 0.5 * (x_min + x_max) * right + 0.5 * (y_min + y_max) * up + 0.5 * (z_min + z_max) * back +
                     (1.0 - keep) * half_height * aspect_full * right;
  camera.p_WEye = camera.p_WTarget + depth * back;  // half the depth behind the nearest point
  camera.up_W = Eigen::Vector3d::UnitZ();
  camera.near_mm = 0.25 * depth;
  camera.far_mm = 1.75 * depth;
  return camera;
}

}  // namespace

std::vector<double> AntennaAnimation::FramingFractions(const ViewDesc& view) {
  if (view.frame_at.empty()) return {0.0, 0.25, 0.5, 0.75, 1.0};
  std::vector<double> fractions;
  for (const Param<double>& at : view.frame_at) fractions.push_back(at.value);
  return fractions;
}

std::vector<Eigen::Vector3d> AntennaAnimation::FramingPoints(const ViewDesc& view, bool everything) const {
  ViewDesc subject = view;
  if (!everything && !view.frame_on.empty()) {
    subject.show = view.frame_on;
    subject.hide.clear();
  }
  // everything drawn is held at the five instants too, so that a figure at another instant keeps
  // its parts within the clipping planes
  std::vector<double> fractions = FramingFractions(view);
  if (everything && !view.frame_at.empty()) fractions.insert(fractions.end(), {0.0, 0.25, 0.5, 0.75, 1.0});
  std::vector<Eigen::Vector3d> points;
  for (double fraction : fractions) {
    for (const DrawItem& item : ViewFrameAt(subject, TimeAt(fraction), Camera{}).items) {
      for (const Eigen::Vector3f& p_M : item.mesh->positions_mm) {
        points.push_back(item.X_WM * p_M.cast<double>());
      }
    }
  }
  return points;
}

namespace {

// Whether p_M lies inside the closed triangle mesh m: the parity of the crossings of a ray from it
// along a fixed, slightly skew direction (no edge or vertex hit exactly in practice).
bool InsideMesh(const TriangleMesh& m, const Eigen::Vector3f& p_M) {
  const Eigen::AlignedBox3f box = m.Bounds();
  if (box.isEmpty() || !box.contains(p_M)) return false;
  const Eigen::Vector3f d = Eigen::Vector3f(1.0f, 0.0123f, 0.0071f).normalized();
  int crossings = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Eigen::Vector3f& a = m.positions_mm[m.indices[t]];
    const Eigen::Vector3f e1 = m.positions_mm[m.indices[t + 1]] - a, e2 = m.positions_mm[m.indices[t + 2]] - a;
    const Eigen::Vector3f h = d.cross(e2);
    const float det = e1.dot(h);
    if (std::abs(det) < 1e-12f) continue;
    const Eigen::Vector3f s = p_M - a;
    const float u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3f q = s.cross(e1);
    const float v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace

ViewCamera AntennaAnimation::CameraFor(const ViewDesc& view, double aspect, double reserve_right) const {
  if (!HasCameraPath(view)) {
    // a camera placed by hand must not sit inside a part (its picture would be the part's inside)
    // at stowed, half or deployed; a close-up among the parts is fine
    if (view.has_position && view.projection.value != "orthographic") {
      for (const double fraction : {0.0, 0.5, 1.0}) {
        const double t = TimeAt(fraction);
        for (const DrawItem& item : ViewFrameAt(view, t, Camera{}).items) {
          if (item.mesh == nullptr || item.frame_mesh != nullptr || item.part < 0 ||
              static_cast<std::size_t>(item.part) >= scene_.parts.size()) {
            continue;
          }
          const Eigen::Vector3f p_M = (item.X_WM.inverse() * view.position_mm.value).cast<float>();
          if (!InsideMesh(*item.mesh, p_M)) continue;
          char when[48];
          std::snprintf(when, sizeof when, "%.3f", t);
          throw InputError(view.position_mm.loc, "view '" + view.name.value + "': the camera is inside part '" +
                                                     scene_.parts[static_cast<std::size_t>(item.part)].name.value +
                                                     "' at t = " + when + " s; move position_mm out of it");
        }
      }
    }
    const Camera fixed = FrameView(view, aspect, reserve_right);
    CheckViewCamera(view, TimeAt(0.0), fixed);
    return ViewCamera(fixed);
  }
  return ViewCamera(view, TimeAt(0.0), TimeAt(1.0), FramingPoints(view), aspect, reserve_right);
}

std::vector<AntennaAnimation::LabelAnchor> AntennaAnimation::LabelAnchorsAt(const ViewDesc& view, double t_s) const {
  std::vector<LabelAnchor> anchors;
  std::optional<DrawList> list;
  for (std::size_t i = 0; i < scene_.labels.size(); ++i) {
    const LabelDesc& label = scene_.labels[i];
    const std::vector<std::string>& views = label.views.value;
    if (!views.empty() && std::find(views.begin(), views.end(), view.name.value) == views.end()) continue;
    LabelAnchor anchor;
    anchor.text = label.text.value;
    if (label.part.value.empty()) {
      anchor.p_W = label.point_mm.value;
      anchors.push_back(anchor);
      continue;
    }
    if (!list) list = ViewFrameAt(view, t_s, Camera{});
    if (label.part.value == "reflector") {
      if (!ViewShowsName(view, "reflector")) continue;
      const std::shared_ptr<const TriangleMesh> mesh = ReflectorMeshAt(t_s);
      const auto vertex = reflector_label_vertex_.find(i);
      if (!mesh || vertex == reflector_label_vertex_.end() || vertex->second >= mesh->positions_mm.size()) continue;
      anchor.p_W = mesh->positions_mm[vertex->second].cast<double>();
      anchors.push_back(anchor);
      continue;
    }
    int part = -1;
    for (std::size_t k = 0; k < scene_.parts.size(); ++k) {
      if (scene_.parts[k].name.value == label.part.value) part = static_cast<int>(k);
    }
    // the instance of the label's rib, or the part's only one; none where the view leaves it out
    const DrawItem* found = nullptr;
    for (const DrawItem& item : list->items) {
      if (item.part != part) continue;
      if (item.instance == label.rib.value || !PartIsPerRib(part)) {
        found = &item;
        break;
      }
    }
    if (found == nullptr) continue;
    const Eigen::Vector3d p_M =
        label.has_point ? label.point_mm.value : found->mesh->Bounds().center().cast<double>();
    anchor.p_W = found->X_WM * p_M;
    anchors.push_back(anchor);
  }
  return anchors;
}

std::vector<AntennaAnimation::LegendItem> AntennaAnimation::LegendItems(const ViewDesc* view) const {
  auto drawn = [&](const std::string& name) { return view == nullptr || ViewShowsName(*view, name); };
  std::vector<LegendItem> items;
  if (!scene_.legend.empty()) {
    for (const LegendEntryDesc& entry : scene_.legend) items.push_back({entry.text.value, entry.color.value});
    return items;
  }
  auto add = [&](const std::string& text, const Eigen::Vector3d& srgb) {
    for (const LegendItem& item : items) {
      if (item.text == text) return;
    }
    items.push_back({text, srgb});
  };
  for (const PartDesc& part : scene_.parts) {
    if (!drawn(part.name.value)) continue;
    const std::string name = MaterialDisplayName(part.material.value);
    if (part.has_color) {
      add(name + " (" + part.name.value + ")", part.color.value);
    } else {
      add(name, LinearToSrgb(BuiltinMaterial(part.material.value)->base_color_linear));
    }
  }
  if ((scene_.rope.present || release_) && drawn("ropes")) add("cotton rope", Eigen::Vector3d(0.86, 0.81, 0.70));
  if (reflector_ && !color_by_deviation_ && drawn("reflector")) {
    add(MaterialDisplayName(scene_.reflector.material.value),
        LinearToSrgb(BuiltinMaterial(scene_.reflector.material.value)->base_color_linear));
  }
  return items;
}

Camera AntennaAnimation::FrameView(const ViewDesc& view, double aspect_full, double reserve_right) const {
  // frame in the part of the picture left free, then turn the camera so that part is on the left
  const double keep = 1.0 - std::clamp(reserve_right, 0.0, 0.5);
  const double aspect = aspect_full * keep;
  std::vector<Eigen::Vector3d> points = FramingPoints(view);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  if (points.empty()) {
    box.extend(Eigen::Vector3d(-500, -500, 0)).extend(Eigen::Vector3d(500, 500, 500));
    for (int i = 0; i < 8; ++i) points.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  }

  const double azimuth = view.azimuth_deg.value * kDeg;
  const double elevation = view.elevation_deg.value * kDeg;
  Eigen::Vector3d back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                       std::sin(elevation));
  Eigen::Vector3d up_hint = Eigen::Vector3d::UnitZ();
  if (view.has_position) {
    back = (view.position_mm.value - view.target_mm.value).normalized();
    up_hint = view.up.value.normalized();
  }
  const Eigen::Vector3d right = up_hint.cross(back).normalized();
  const Eigen::Vector3d up = back.cross(right);
  constexpr double kFill = 0.94;  // the widest point reaches 94 % of the half-width or half-height
  if (view.projection.value == "orthographic") {
    Camera camera = FrameOrthographic(points, back, right, up, aspect_full, keep, kFill);
    camera.up_W = up_hint;
    return camera;
  }
  if (view.has_position) {
    // placed by hand: exactly there, near and far round what it sees
    Camera camera;
    camera.p_WEye = view.position_mm.value;
    camera.p_WTarget = view.target_mm.value;
    camera.up_W = up_hint;
    camera.fov_y_deg = view.fov_deg.value;
    double nearest = 1e300, farthest = 0;
    for (const Eigen::Vector3d& p : points) {
      const double depth = (camera.p_WEye - p).dot(back);
      nearest = std::min(nearest, depth), farthest = std::max(farthest, depth);
    }
    camera.near_mm = std::max(1.0, 0.8 * nearest);
    camera.far_mm = std::max(camera.near_mm * 2, 1.2 * farthest);
    return camera;
  }
  const double tan_y = std::tan(0.5 * view.fov_deg.value * kDeg);
  const double tan_x = tan_y * aspect;

  // the nearest distance at which every point is inside the frustum, then re-aim at the middle of
  // what the camera sees; three rounds centre the picture to well under a pixel's worth
  Eigen::Vector3d target = box.center();
  double distance = 0;
  for (int round = 0; round < 3; ++round) {
    distance = 0;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d c = p - target;
      distance = std::max(distance, c.dot(back) + std::abs(c.dot(right)) / (tan_x * kFill));
      distance = std::max(distance, c.dot(back) + std::abs(c.dot(up)) / (tan_y * kFill));
    }
    double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d c = p - target;
      const double depth = distance - c.dot(back);
      x_min = std::min(x_min, c.dot(right) / depth), x_max = std::max(x_max, c.dot(right) / depth);
      y_min = std::min(y_min, c.dot(up) / depth), y_max = std::max(y_max, c.dot(up) / depth);
    }
    target += distance * (0.5 * (x_min + x_max) * right + 0.5 * (y_min + y_max) * up);
  }
  // the free part's centre sits (1 - keep) / 2 of the full width left of the picture's centre:
  // aim that far to the right of it
  const double full_tan_x = std::tan(0.5 * view.fov_deg.value * kDeg) * aspect_full;
  target += distance * (1.0 - keep) * full_tan_x * right;
  Camera camera;
  camera.p_WTarget = target;
  camera.p_WEye = target + distance * back;
  camera.up_W = Eigen::Vector3d::UnitZ();
  camera.fov_y_deg = view.fov_deg.value;
  const double radius = 0.5 * box.diagonal().norm() + (box.center() - target).norm();
  camera.near_mm = std::max(1.0, distance - radius * 1.2);
  camera.far_mm = distance + radius * 1.2;
  if (!view.frame_on.empty()) {
    // framed on some of what it draws: near and far round everything in front of the eye, so
    // the rest runs out of the picture rather than being cut by the clipping planes
    double nearest = 1e300, farthest = 0;
    for (const Eigen::Vector3d& p : FramingPoints(view, true)) {
      const double depth = (camera.p_WEye - p).dot(back);
      if (depth <= 0) continue;
      nearest = std::min(nearest, depth), farthest = std::max(farthest, depth);
    }
    camera.near_mm = std::max(1.0, std::min(camera.near_mm, 0.8 * nearest));
    camera.far_mm = std::max({camera.far_mm, 1.2 * farthest, camera.near_mm * 2});
  }
  return camera;
}

}  // namespace unfurl
