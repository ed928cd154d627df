// A scene's motion sampled as `solve` and `plot` sample it: instants, load, rope and ring, with the
// scene's line blamed when the motion cannot be sampled.
#include "app/scene_sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace unfurl {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace

std::string Fixed(double value, int digits) {
  // a value that rounds to zero prints as 0, never -0
  if (std::abs(value) < 0.5 * std::pow(10.0, -digits)) value = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

// the rope at time t; a routing that fails (a slider past its fixed pulleys, pulleys that touch)
// is blamed on the [rope] table with the instant
RopeState RopeStateAt(const SceneDesc& scene, const AntennaAnimation& animation, double t_s) {
  const RopeState state = RopeAt(RopeLayoutOf(scene), SliderPinRadius(animation.PoseAt(t_s),
                                                                    scene.layout.p1_radius_mm.value));
  if (!state.ok()) {
    throw InputError(scene.rope.loc, "rope cannot be routed at t = " + Fixed(t_s, 3) + " s: " + state.detail);
  }
  return state;
}

// The ring solved at the given instants, with the scene's perturbations (the ring then opened at
// rib 0, docs/seven-bar.md). Throws InputError at the [ring] line for a design that cannot work.
RingRun SolveRing(const SceneDesc& scene, const AntennaAnimation& animation, const std::vector<double>& times) {
  const SevenBarParams& params = *animation.ring();
  const bool perturbed = !scene.ring.perturbations.empty();
  KinematicModel model =
      BuildSevenBar(params, perturbed ? SevenBarTopology::kOpenAtRib0 : SevenBarTopology::kClosedRing,
                    params.stowed_deg);
  for (const RingPerturbationDesc& desc : scene.ring.perturbations) {
    JointPerturbation perturbation;
    perturbation.joint = desc.joint.value;
    perturbation.kind = desc.kind.value == "point_shift" ? PerturbationKind::kPointShift : PerturbationKind::kAxisTilt;
    perturbation.direction_F = desc.direction.value;
    perturbation.amount = desc.amount.value;
    const std::vector<std::string> problems = PerturbJoints({perturbation}, &model);
    if (!problems.empty()) throw InputError(desc.joint.loc, problems.front());
  }
  std::vector<RibDriveSample> drive;
  for (double t : times) {
    const SixBarSolution motion = animation.MotionAt(t);
    drive.push_back({t, 180.0 - motion.pose.rocker_rad / kDeg, -motion.rates.theta0_dot / kDeg});
  }
  RingRun run = RunSevenBar(model, params, drive);
  if (!run.problems.empty()) throw InputError(scene.ring.loc, "seven-bar ring: " + run.problems.front());
  for (const RingSample& sample : run.samples) {
    if (!sample.result.ok()) {
      throw InputError(scene.ring.loc, "seven-bar ring does not close at t = " + Fixed(sample.t_s, 3) +
                                           " s: " + sample.result.detail);
    }
    if (!sample.stroke_faults.empty()) throw InputError(scene.ring.loc, sample.stroke_faults.front());
  }
  if (run.samples.size() < times.size()) {
    throw InputError(scene.ring.loc, "seven-bar ring: the solve stopped after " +
                                         std::to_string(run.samples.size()) + " samples");
  }
  return run;
}

// the scene's [load] as the statics' rib
RibLoad RibLoadOf(const SceneDesc& scene) {
  RibLoad load;
  load.gravity = scene.load.gravity.value;
  load.mass_kg = scene.load.rib_mass_kg.value;
  load.cg_distance_mm = scene.load.rib_cg_mm.value;
  load.cg_angle_rad = scene.load.rib_cg_angle_deg.value * kDeg;
  load.g_m_s2 = scene.load.g_m_s2.value;
  return load;
}

// the instants `solve` and `plot` sample: every [drive] sample_interval_s from the drive's start
std::vector<double> SceneSampleTimes(const SceneDesc& scene, const AntennaAnimation& animation) {
  const double t0 = animation.TimeAt(0.0), t1 = animation.TimeAt(1.0);
  const double step = scene.drive.sample_interval_s.value;
  const int samples = static_cast<int>(std::floor((t1 - t0) / step + 1e-9)) + 1;
  std::vector<double> times;
  for (int i = 0; i < samples; ++i) times.push_back(std::min(t1, t0 + i * step));
  return times;
}

}  // namespace unfurl
