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

DataTable SceneData(const SceneDesc& scene, const AntennaAnimation& animation, const std::vector<double>& times,
                    bool rates_from_inside) {
  DataTable table;
  auto add = [&](const std::string& name, int digits) {
    table.columns.push_back(name);
    table.digits.push_back(digits);
  };
  if (animation.release()) {
    const ReleaseResult* release = &*animation.release();
    add("t_s", 6);
    add("payout_mm", 6);
    const std::size_t ribs = release->samples.front().ribs.size();
    for (std::size_t i = 0; i < ribs; ++i) {
      const std::string r = std::to_string(i);
      for (const std::string& c : {"rib" + r + "_deg", "rib" + r + "_rate_deg_s", "rope" + r + "_N",
                                   "spring" + r + "_Nmm", "energy" + r + "_Nmm"}) {
        add(c, 6);
      }
      add("latched" + r, 0);
    }
    for (const ReleaseSample& sample : release->samples) {
      std::vector<double> row = {sample.t_s, sample.payout_mm};
      for (const RibSample& rib : sample.ribs) {
        for (double v : {rib.angle_deg, rib.rate_deg_s, rib.rope_N, rib.spring_Nmm, rib.energy_Nmm}) {
          if (!std::isfinite(v)) throw SystemError("solve", "a non-finite value in the release at t = " + Fixed(sample.t_s, 3));
          row.push_back(v);
        }
        row.push_back(rib.latched ? 1.0 : 0.0);
      }
      table.rows.push_back(std::move(row));
    }
    return table;
  }
  for (const char* c : {"t_s", "theta1_deg", "theta2_deg", "theta3_deg", "theta0_deg", "x_mm", "x_dot_mm_s",
                        "x_ddot_mm_s2", "theta0_dot_deg_s", "theta0_ddot_deg_s2", "transmission_deg", "p2_x_mm",
                        "p2_y_mm", "p3_x_mm", "p3_y_mm", "p4_x_mm", "p4_y_mm", "p5_x_mm", "p5_y_mm", "p6_x_mm",
                        "p6_y_mm", "rocker_deg", "rib_moment_Nmm", "crank_torque_Nmm"}) {
    add(c, 6);
  }
  // the slider's holding force is unbounded at the dead centre, where a crank drive may start
  const bool slider_drive = scene.drive.driver.value == "x";
  if (slider_drive) add("slider_force_N", 6);
  if (scene.rope.present) {
    add("rope_loop_mm", 6);
    add("rope_speed_mm_s", 6);
  }
  // the seven-bar ring, solved at the same instants, warm-started sample to sample
  RingRun ring;
  if (scene.ring.present) {
    ring = SolveRing(scene, animation, times);
    const RingSample& first = ring.samples.front();
    for (std::size_t k = 0; k < first.rib_deg.size(); ++k) {
      add(k < static_cast<std::size_t>(scene.layout.ribs.value) ? "ring_rib" + std::to_string(k) + "_deg"
                                                                 : std::string("ring_closure_deg"), 6);
    }
    for (std::size_t k = 0; k < first.slider_mm.size(); ++k) {
      add("ring_slider" + std::to_string(k) + "_mm", 6);
      add("ring_slider" + std::to_string(k) + "_mm_s", 6);
    }
    add("ring_out_of_step_deg", 6);
  }
  const RibLoad load = RibLoadOf(scene);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    const SixBarSolution solution = animation.MotionAt(t);
    const SixBarPose& p = solution.pose;
    const DriveMotion& drive = animation.drive();
    const double inset_s = 1e-9 * (drive.t_end_s - drive.t_start_s);
    double rate_t = t;
    if (rates_from_inside && std::abs(t - drive.t_start_s) <= inset_s) rate_t = drive.t_start_s + inset_s;
    if (rates_from_inside && std::abs(t - drive.t_end_s) <= inset_s) rate_t = drive.t_end_s - inset_s;
    const SixBarSolution moving = rate_t == t ? solution : animation.MotionAt(rate_t);
    const SixBarRates& v = moving.rates;
    const SixBarStatics statics = SolveStatics(animation.geometry(), p.theta1_rad, load);
    std::vector<double> values = {t,
                                  p.theta1_rad / kDeg, p.theta2_rad / kDeg, p.theta3_rad / kDeg,
                                  p.theta0_rad / kDeg, p.x_mm, v.x_dot_mm_s, v.x_ddot_mm_s2,
                                  v.theta0_dot / kDeg, v.theta0_ddot / kDeg, p.transmission_rad / kDeg,
                                  p.p2_mm.x(), p.p2_mm.y(), p.p3_mm.x(), p.p3_mm.y(),
                                  p.p4_mm.x(), p.p4_mm.y(), p.p5_mm.x(), p.p5_mm.y(),
                                  p.p6_mm.x(), p.p6_mm.y(), p.rocker_rad / kDeg,
                                  statics.rib_moment_Nmm, statics.crank_torque_Nmm};
    if (slider_drive) values.push_back(statics.slider_force_N);
    if (scene.rope.present) {
      // all sliders move together: dL/dt = (sum_k dL/dr_k) r_dot with r_s = p1_radius - p3.x
      const RopeState rope = RopeStateAt(scene, animation, t);
      values.push_back(rope.loop_length_mm);
      values.push_back(rope.speed_ratio * -v.v_p3.x());
    }
    if (scene.ring.present) {
      const RingSample& r = ring.samples[i];
      double spread = 0;
      values.insert(values.end(), r.rib_deg.begin(), r.rib_deg.end());
      for (std::size_t k = 0; k < r.slider_mm.size(); ++k) {
        values.push_back(r.slider_mm[k]);
        values.push_back(r.slider_mm_s[k]);
      }
      for (double lag : r.out_of_step_deg) spread = std::max(spread, std::abs(lag));
      values.push_back(spread);
    }
    for (double value : values) {
      // the constructor proved the drive closes with finite rates; a NaN here would be a bug
      if (!solution.ok() || !std::isfinite(value)) {
        throw InputError(scene.drive.loc, "no finite solution at t = " + Fixed(t, 3) + " s: " + solution.detail);
      }
    }
    table.rows.push_back(std::move(values));
  }
  return table;
}

}  // namespace unfurl
