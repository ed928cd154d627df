// The seven-bar ring as a KinematicModel: the symmetric closed-form pose that seeds it, joint
// perturbations for tolerance studies, and deployment runs through the general solver.
#include "mechanism/seven_bar_ring.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace unfurl {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
// a leg shorter than this (mm) has lost its direction: the two U centres meet
constexpr double kMinLegLength = 1e-6;
// points at which CheckSevenBarParams samples the leg length between stowed and deployed
constexpr int kStrokeCheckSamples = 257;

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string Printf(const char* format, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c, d);
  return buffer;
}

double RibAzimuthRad(const SevenBarParams& params, int rib) {
  return params.azimuth0_deg * kDegToRad + 2.0 * kPi * rib / params.ribs;
}

// the bay frame's axes of rib k: x = e_r, y = e_z, z = -e_theta (docs/frames.md)
Eigen::Matrix3d BayRotation(const SevenBarParams& params, int rib) {
  const double azimuth = RibAzimuthRad(params, rib);
  const Eigen::Vector3d e_r(std::cos(azimuth), std::sin(azimuth), 0.0);
  const Eigen::Vector3d e_theta(-std::sin(azimuth), std::cos(azimuth), 0.0);
  Eigen::Matrix3d R;
  R.col(0) = e_r;
  R.col(1) = Eigen::Vector3d::UnitZ();
  R.col(2) = -e_theta;
  return R;
}

// U centres in the rib frame: loop k's on rib k sits toward rib k+1 (+e_theta = rib -z), its
// other end on rib k+1 toward rib k (rib +z); the mirror about the bisecting plane swaps them
Eigen::Vector3d MountA_R(const SevenBarParams& params) {
  return Eigen::Vector3d(params.mount_distance_mm, params.mount_height_mm, -params.mount_offset_mm);
}
Eigen::Vector3d MountB_R(const SevenBarParams& params) {
  return Eigen::Vector3d(params.mount_distance_mm, params.mount_height_mm, params.mount_offset_mm);
}

Eigen::Isometry3d MakePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// a frame with x = a and y = b (b perpendicular to a), z = a x b
Eigen::Matrix3d FrameFromXY(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Matrix3d R;
  R.col(0) = a;
  R.col(1) = b;
  R.col(2) = a.cross(b);
  return R;
}

// A joint whose F frame has body A's orientation, so axis_F is in A's axes; both frames sit at
// p_WJ in the guessed configuration, which is therefore the joint's coordinate zero.
JointSpec JointAt(const std::string& name, JointKind kind, const std::string& body_a, const Eigen::Isometry3d& X_WA,
                  const std::string& body_b, const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_WJ,
                  const Eigen::Vector3d& axis_W) {
  const Eigen::Isometry3d X_WJ = MakePose(X_WA.linear(), p_WJ);
  JointSpec joint;
  joint.name = name;
  joint.kind = kind;
  joint.body_a = body_a;
  joint.body_b = body_b;
  joint.X_AF = X_WA.inverse() * X_WJ;
  joint.X_BM = X_WB.inverse() * X_WJ;
  joint.axis_F = X_WA.linear().transpose() * axis_W;
  return joint;
}

// rib k's hinge: F is the rib frame at bay angle 0, M the rib frame, so the coordinate is the
// rib's bay angle (rad)
JointSpec HingeJoint(const SevenBarParams& params, const std::string& name, const std::string& rib_body, int rib) {
  JointSpec joint;
  joint.name = name;
  joint.kind = JointKind::kRevolute;
  joint.body_a = "ground";
  joint.body_b = rib_body;
  joint.X_AF = RibPose(params, rib, 0.0);
  joint.X_BM = Eigen::Isometry3d::Identity();
  joint.axis_F = Eigen::Vector3d::UnitZ();
  return joint;
}

// bay angle of a rib body from its pose
double RibAngleRad(const SevenBarParams& params, int rib, const Eigen::Matrix3d& R_W_rib) {
  const Eigen::Matrix3d R_bay = BayRotation(params, rib);
  const Eigen::Vector3d x_W = R_W_rib.col(0);
  return std::atan2(x_W.dot(R_bay.col(1)), x_W.dot(R_bay.col(0)));
}

int LoopCount(const SevenBarParams& params, SevenBarTopology topology) {
  return topology == SevenBarTopology::kSingleLoop ? 1 : params.ribs;
}

// the ribs of the model: N, 2 for a single loop, N + 1 with the closure
int RibBodies(const KinematicModel& model, const SevenBarParams& params) {
  if (model.FindBody("rib0_closure") >= 0) return params.ribs + 1;
  if (model.FindBody(RibName(2)) < 0) return 2;
  return params.ribs;
}

int ModelLoops(const KinematicModel& model, const SevenBarParams& params) {
  int loops = 0;
  while (loops < params.ribs && model.FindJoint(LoopJointName(loops, "slider")) >= 0) ++loops;
  return loops;
}

}  // namespace

std::string RibName(int rib) { return "rib" + std::to_string(rib); }
std::string LoopBodyName(int loop, const char* part) { return "loop" + std::to_string(loop) + "_" + part; }
std::string LoopJointName(int loop, const char* part) { return "loop" + std::to_string(loop) + "_" + part; }

Eigen::Isometry3d RibPose(const SevenBarParams& params, int rib, double rib_angle_rad) {
  const Eigen::Matrix3d R_bay = BayRotation(params, rib);
  const Eigen::Vector3d p_W_hinge = params.hinge_radius_mm * R_bay.col(0) + params.hinge_height_mm * R_bay.col(1);
  const Eigen::Matrix3d R = R_bay * Eigen::AngleAxisd(rib_angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return MakePose(R, p_W_hinge);
}

SevenBarLoopPose SymmetricLoopPose(const SevenBarParams& params, int loop, double rib_angle_rad) {
  SevenBarLoopPose pose;
  const Eigen::Isometry3d X_W_ribk = RibPose(params, loop, rib_angle_rad);
  const Eigen::Isometry3d X_W_ribl = RibPose(params, loop + 1, rib_angle_rad);
  pose.p_WA = X_W_ribk * MountA_R(params);
  pose.p_WB = X_W_ribl * MountB_R(params);
  // the U axes on the ribs: each rib's in-plane normal, mirror images of each other
  pose.u1_W = X_W_ribk.linear().col(1);
  pose.u4_W = X_W_ribl.linear().col(1);
  const Eigen::Vector3d AB = pose.p_WB - pose.p_WA;
  pose.leg_length_mm = AB.norm();
  pose.d_W = AB / std::max(pose.leg_length_mm, kMinLegLength);
  // the spiders' second axes, in phase: perpendicular to the leg and to u1; by symmetry
  // d . (u1 x u4) = 0, so n is perpendicular to u4 too
  pose.n_W = pose.d_W.cross(pose.u1_W).normalized();
  pose.X_W_cross_a = MakePose(FrameFromXY(pose.u1_W, pose.n_W), pose.p_WA);
  pose.X_W_housing = MakePose(FrameFromXY(pose.d_W, pose.n_W), pose.p_WA);
  pose.X_W_rod = MakePose(FrameFromXY(pose.d_W, pose.n_W), pose.p_WB);
  pose.X_W_cross_b = MakePose(FrameFromXY(pose.u4_W, pose.n_W), pose.p_WB);
  return pose;
}

std::vector<std::string> CheckSevenBarParams(const SevenBarParams& params) {
  std::vector<std::string> problems;
  if (params.ribs < 3) {
    problems.push_back("seven-bar ring: needs at least 3 ribs, got " + std::to_string(params.ribs));
    return problems;
  }
  const bool finite = std::isfinite(params.azimuth0_deg) && std::isfinite(params.hinge_radius_mm) &&
                      std::isfinite(params.hinge_height_mm) && std::isfinite(params.mount_distance_mm) &&
                      std::isfinite(params.mount_height_mm) && std::isfinite(params.mount_offset_mm) &&
                      std::isfinite(params.stroke_min_mm) && std::isfinite(params.stroke_max_mm) &&
                      std::isfinite(params.stowed_deg) && std::isfinite(params.deployed_deg) &&
                      std::isfinite(params.duration_s);
  if (!finite) {
    problems.push_back("seven-bar ring: a design value is not finite");
    return problems;
  }
  for (const double angle : {params.stowed_deg, params.deployed_deg}) {
    if (!(std::abs(angle) < 90.0)) {
      problems.push_back("joint 'rib0_hinge': rib angle " + Printf("%.6g", angle) +
                         " deg is outside (-90, 90) deg from the radial direction");
      return problems;
    }
  }
  if (!(params.duration_s > 0)) problems.push_back("seven-bar ring: duration must be positive");
  if (!(params.stroke_min_mm < params.stroke_max_mm)) {
    problems.push_back("joint 'loop0_slider': stroke " + Printf("[%.6g, %.6g] mm", params.stroke_min_mm,
                                                                 params.stroke_max_mm) + " is empty");
    return problems;
  }
  // the leg's length over the whole deployment (every loop is the same by symmetry)
  double shortest = HUGE_VAL, longest = 0, at_shortest = 0, at_longest = 0;
  for (int i = 0; i < kStrokeCheckSamples; ++i) {
    const double f = static_cast<double>(i) / (kStrokeCheckSamples - 1);
    const double angle_deg = params.stowed_deg + f * (params.deployed_deg - params.stowed_deg);
    // signed along the bisecting plane's normal (e_theta at the mid azimuth): a negative length
    // means the two U centres have passed through each other
    const SevenBarLoopPose pose = SymmetricLoopPose(params, 0, angle_deg * kDegToRad);
    const double mid = 0.5 * (RibAzimuthRad(params, 0) + RibAzimuthRad(params, 1));
    const double length = (pose.p_WB - pose.p_WA).dot(Eigen::Vector3d(-std::sin(mid), std::cos(mid), 0.0));
    if (length < shortest) {
      shortest = length;
      at_shortest = angle_deg;
    }
    if (length > longest) {
      longest = length;
      at_longest = angle_deg;
    }
  }
  if (shortest < kMinLegLength) {
    problems.push_back("joint 'loop0_slider': the two universal-joint centres meet at rib angle " +
                       Printf("%.4g deg (mount offset %.6g mm is too large for %.0f ribs)", at_shortest,
                              params.mount_offset_mm, params.ribs));
  } else if (shortest < params.stroke_min_mm || longest > params.stroke_max_mm) {
    problems.push_back("joint 'loop0_slider': the leg needs " +
                       Printf("%.4f mm (at %.4g deg) to %.4f mm (at %.4g deg)", shortest, at_shortest, longest,
                              at_longest) +
                       Printf(", outside the stroke [%.6g, %.6g] mm", params.stroke_min_mm, params.stroke_max_mm));
  }
  return problems;
}

KinematicModel BuildSevenBar(const SevenBarParams& params, SevenBarTopology topology, double rib_angle_deg) {
  const double angle_rad = rib_angle_deg * kDegToRad;
  const int loops = LoopCount(params, topology);
  const int ribs = topology == SevenBarTopology::kSingleLoop ? 2 : params.ribs;
  KinematicModel model;

  // ribs on their hinges (the closure is a second rib 0 on the same hinge line)
  for (int k = 0; k < ribs; ++k) {
    model.AddSpatialBody(RibName(k), RibPose(params, k, angle_rad));
    model.AddJoint(HingeJoint(params, RibName(k) + "_hinge", RibName(k), k));
  }
  if (topology == SevenBarTopology::kOpenAtRib0) {
    model.AddSpatialBody("rib0_closure", RibPose(params, params.ribs, angle_rad));
    model.AddJoint(HingeJoint(params, "rib0_closure_hinge", "rib0_closure", params.ribs));
  }

  // each loop: rib k -u1- cross_a -u2- housing =slider= rod -u3- cross_b -u4- rib k+1
  for (int k = 0; k < loops; ++k) {
    const SevenBarLoopPose pose = SymmetricLoopPose(params, k, angle_rad);
    const std::string rib_a = RibName(k);
    std::string rib_b = RibName((k + 1) % params.ribs);
    if (topology == SevenBarTopology::kSingleLoop) rib_b = RibName(1);
    if (topology == SevenBarTopology::kOpenAtRib0 && k == params.ribs - 1) rib_b = "rib0_closure";
    const Eigen::Isometry3d X_W_ribk = RibPose(params, k, angle_rad);
    const Eigen::Isometry3d X_W_ribl = RibPose(params, k + 1, angle_rad);
    const std::string cross_a = LoopBodyName(k, "cross_a");
    const std::string housing = LoopBodyName(k, "housing");
    const std::string rod = LoopBodyName(k, "rod");
    const std::string cross_b = LoopBodyName(k, "cross_b");
    model.AddSpatialBody(cross_a, pose.X_W_cross_a);
    model.AddSpatialBody(housing, pose.X_W_housing);
    model.AddSpatialBody(rod, pose.X_W_rod);
    model.AddSpatialBody(cross_b, pose.X_W_cross_b);
    model.AddJoint(JointAt(LoopJointName(k, "u1"), JointKind::kRevolute, rib_a, X_W_ribk, cross_a, pose.X_W_cross_a,
                           pose.p_WA, pose.u1_W));
    model.AddJoint(JointAt(LoopJointName(k, "u2"), JointKind::kRevolute, cross_a, pose.X_W_cross_a, housing,
                           pose.X_W_housing, pose.p_WA, pose.n_W));
    // the slider's coordinate is the leg length: M is the rod's origin B, F the housing's A
    JointSpec slider = JointAt(LoopJointName(k, "slider"), JointKind::kPrismatic, housing, pose.X_W_housing, rod,
                               pose.X_W_rod, pose.p_WA, pose.d_W);
    slider.X_BM = Eigen::Isometry3d::Identity();
    model.AddJoint(slider);
    model.AddJoint(JointAt(LoopJointName(k, "u3"), JointKind::kRevolute, rod, pose.X_W_rod, cross_b,
                           pose.X_W_cross_b, pose.p_WB, pose.n_W));
    model.AddJoint(JointAt(LoopJointName(k, "u4"), JointKind::kRevolute, cross_b, pose.X_W_cross_b, rib_b, X_W_ribl,
                           pose.p_WB, pose.u4_W));
  }

  DriverProfile profile;
  profile.value = angle_rad;
  model.AddDriver("rib0_angle", "rib0_hinge", profile);
  return model;
}

KinematicModel BuildSevenBarRing(const SevenBarParams& params) {
  return BuildSevenBar(params, SevenBarTopology::kClosedRing, params.stowed_deg);
}

std::vector<std::string> PerturbJoints(const std::vector<JointPerturbation>& perturbations, KinematicModel* model) {
  std::vector<std::string> problems;
  for (const JointPerturbation& perturbation : perturbations) {
    const JointIndex j = model->FindJoint(perturbation.joint);
    const std::string who = "joint " + Quote(perturbation.joint);
    if (j < 0) {
      problems.push_back(who + ": no such joint to perturb");
      continue;
    }
    if (!(perturbation.direction_F.norm() > 1e-12) || !perturbation.direction_F.allFinite()) {
      problems.push_back(who + ": perturbation direction is zero");
    }
    if (!std::isfinite(perturbation.amount)) problems.push_back(who + ": perturbation amount is not finite");
    const JointKind kind = model->joint(j).kind;
    if (perturbation.kind == PerturbationKind::kAxisTilt && kind != JointKind::kRevolute &&
        kind != JointKind::kPrismatic) {
      problems.push_back(who + ": has no axis to tilt");
    }
  }
  if (!problems.empty()) return problems;
  for (const JointPerturbation& perturbation : perturbations) {
    JointSpec& joint = model->mutable_joint(model->FindJoint(perturbation.joint));
    const Eigen::Vector3d direction = perturbation.direction_F.normalized();
    if (perturbation.kind == PerturbationKind::kAxisTilt) {
      const Eigen::AngleAxisd tilt(perturbation.amount * kDegToRad, direction);
      joint.axis_F = tilt * joint.axis_F;
    } else {
      // F's origin moves on body A (F's axes are A's up to the joint's own rotation)
      joint.X_AF.translation() += joint.X_AF.linear() * (perturbation.amount * direction);
    }
  }
  return problems;
}

std::vector<RibDriveSample> LinearDeployment(const SevenBarParams& params, int samples) {
  std::vector<RibDriveSample> drive;
  const int count = std::max(samples, 2);
  const double rate = (params.deployed_deg - params.stowed_deg) / params.duration_s;
  for (int i = 0; i < count; ++i) {
    RibDriveSample sample;
    sample.t_s = params.duration_s * i / (count - 1);
    sample.angle_deg = params.stowed_deg + rate * sample.t_s;
    sample.rate_deg_s = rate;
    drive.push_back(sample);
  }
  return drive;
}

bool RingRun::ok() const {
  if (!problems.empty() || samples.empty()) return false;
  for (const RingSample& sample : samples) {
    if (!sample.result.ok() || !sample.stroke_faults.empty()) return false;
  }
  return true;
}

double SmallestSingularValue(const KinematicSolver& solver, const KinematicState& state, double t_s,
                             double length_scale_mm) {
  Eigen::MatrixXd J = Eigen::MatrixXd(solver.Jacobian(state, t_s));
  const ConstraintEquations& equations = solver.equations();
  const KinematicModel& model = solver.model();
  for (int i = 0; i < J.rows(); ++i) {
    if (!equations.blocks()[equations.row_block()[i]].angular) J.row(i) /= length_scale_mm;
  }
  // translation columns come first in each body's block (spatial: v then w; planar: x, y then angle)
  for (BodyIndex b = 0; b < model.body_count(); ++b) {
    const BodyKind kind = model.body(b).kind;
    const int translations = kind == BodyKind::kSpatial ? 3 : (kind == BodyKind::kPlanar ? 2 : 0);
    for (int c = 0; c < translations; ++c) J.col(model.CoordinateOffset(b) + c) *= length_scale_mm;
  }
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd sigma = svd.singularValues();
  return sigma.size() > 0 ? sigma.minCoeff() : 0.0;
}

RingRun RunSevenBar(const KinematicModel& model, const SevenBarParams& params,
                    const std::vector<RibDriveSample>& drive, const RingRunOptions& options) {
  RingRun run;
  run.problems = model.Validate();
  if (!run.problems.empty()) return run;
  if (model.FindDriver("rib0_angle") < 0) {
    run.problems.push_back("driver 'rib0_angle': missing from the seven-bar model");
    return run;
  }
  const int rib_bodies = RibBodies(model, params);
  const int loops = ModelLoops(model, params);
  std::vector<BodyIndex> rib_index, housing_index, rod_index;
  std::vector<JointIndex> slider_joint;
  for (int k = 0; k < rib_bodies; ++k) {
    rib_index.push_back(model.FindBody(k < params.ribs || rib_bodies == 2 ? RibName(k) : "rib0_closure"));
  }
  for (int k = 0; k < loops; ++k) {
    housing_index.push_back(model.FindBody(LoopBodyName(k, "housing")));
    rod_index.push_back(model.FindBody(LoopBodyName(k, "rod")));
    slider_joint.push_back(model.FindJoint(LoopJointName(k, "slider")));
  }

  KinematicSolver solver(model);
  KinematicState state = solver.InitialState();
  const DriverIndex driver = model.FindDriver("rib0_angle");
  double previous_t = 0;
  bool predict = false;
  for (const RibDriveSample& drive_sample : drive) {
    // warm start: the previous solution moved on by its velocity
    if (predict) {
      const Eigen::VectorXd delta = (drive_sample.t_s - previous_t) * state.v;
      RetractState(model, delta, &state);
    }
    DriverProfile profile;
    profile.value = drive_sample.angle_deg * kDegToRad;
    profile.rate = drive_sample.rate_deg_s * kDegToRad;
    profile.t0_s = drive_sample.t_s;
    solver.SetDriverProfile(driver, profile);

    RingSample sample;
    sample.t_s = drive_sample.t_s;
    sample.drive_deg = drive_sample.angle_deg;
    sample.result = solver.SolvePosition(drive_sample.t_s, &state);
    predict = false;
    if (sample.result.ok()) {
      const SolveResult velocity = solver.SolveVelocity(drive_sample.t_s, &state);
      if (!velocity.ok()) {
        SolveResult failed = velocity;
        failed.iterations = sample.result.iterations;
        failed.residual_norm = sample.result.residual_norm;
        sample.result = failed;
      } else {
        predict = true;
      }
    } else {
      state.v = Eigen::VectorXd::Zero(model.coordinate_count());
    }
    previous_t = drive_sample.t_s;

    // read the ribs and sliders off the solution
    for (int k = 0; k < rib_bodies; ++k) {
      const int rib = k < params.ribs ? k : params.ribs;
      sample.rib_deg.push_back(RibAngleRad(params, rib, state.R_WB[rib_index[k]]) * kRadToDeg);
    }
    for (int k = 0; k < rib_bodies; ++k) sample.out_of_step_deg.push_back(sample.rib_deg[k] - sample.rib_deg[0]);
    for (int k = 0; k < loops; ++k) {
      const BodyIndex h = housing_index[k];
      const BodyIndex r = rod_index[k];
      const Eigen::Vector3d axis_W = state.R_WB[h] * model.joint(slider_joint[k]).axis_F.normalized();
      const Eigen::Vector3d p_W_rel = state.p_WB_mm[r] - state.p_WB_mm[h];
      const double length = p_W_rel.dot(axis_W);
      double rate = 0;
      if (state.v.size() == model.coordinate_count()) {
        const Eigen::Vector3d v_h = state.v.segment<3>(model.CoordinateOffset(h));
        const Eigen::Vector3d w_h = state.v.segment<3>(model.CoordinateOffset(h) + 3);
        const Eigen::Vector3d v_r = state.v.segment<3>(model.CoordinateOffset(r));
        rate = (v_r - v_h).dot(axis_W) + p_W_rel.dot(w_h.cross(axis_W));
      }
      sample.slider_mm.push_back(length);
      sample.slider_mm_s.push_back(rate);
      if (length < params.stroke_min_mm || length > params.stroke_max_mm) {
        sample.stroke_faults.push_back(
            "joint " + Quote(LoopJointName(k, "slider")) +
            Printf(": leg %.4f mm at t = %.6g s is outside the stroke [%.6g, %.6g] mm", length, drive_sample.t_s,
                   params.stroke_min_mm, params.stroke_max_mm));
      }
    }
    if (options.analyze_mobility) {
      const MobilityReport mobility = solver.AnalyzeMobility(state, drive_sample.t_s);
      sample.rank = mobility.rank_without_drivers;
      sample.mobility = mobility.mobility;
    }
    if (options.singular_values) {
      sample.sigma_min = SmallestSingularValue(solver, state, drive_sample.t_s, params.mount_distance_mm);
    }
    sample.state = state;
    const bool failed = !sample.result.ok();
    run.samples.push_back(sample);
    if (failed && options.stop_on_failure) break;
  }
  return run;
}

ToleranceReport StudyTolerance(const SevenBarParams& params, const std::vector<JointPerturbation>& perturbations,
                               const std::vector<RibDriveSample>& drive) {
  ToleranceReport report;
  report.problems = CheckSevenBarParams(params);
  if (!report.problems.empty() || drive.empty()) return report;
  const double start_deg = drive.front().angle_deg;

  // (i) the ring cut open at rib 0: the chain rib 0 -> loop 0 -> ... -> loop N-1 -> closure
  KinematicModel open = BuildSevenBar(params, SevenBarTopology::kOpenAtRib0, start_deg);
  report.problems = PerturbJoints(perturbations, &open);
  if (!report.problems.empty()) return report;
  RingRunOptions options;
  options.stop_on_failure = true;
  report.open_run = RunSevenBar(open, params, drive, options);
  if (!report.open_run.problems.empty()) {
    report.problems = report.open_run.problems;
    return report;
  }
  const BodyIndex rib0 = open.FindBody(RibName(0));
  const BodyIndex closure = open.FindBody("rib0_closure");
  const Eigen::Vector3d p_R_mount = MountB_R(params);
  report.max_out_of_step_deg.assign(params.ribs, 0.0);
  for (const RingSample& sample : report.open_run.samples) {
    for (int k = 1; k < params.ribs; ++k) {
      report.max_out_of_step_deg[k] = std::max(report.max_out_of_step_deg[k], std::abs(sample.out_of_step_deg[k]));
      report.max_out_of_step_any_deg = std::max(report.max_out_of_step_any_deg, report.max_out_of_step_deg[k]);
    }
    report.max_closing_gap_deg = std::max(report.max_closing_gap_deg, std::abs(sample.out_of_step_deg[params.ribs]));
    const Eigen::Vector3d p_W_on_closure = sample.state.PointInWorld(closure, p_R_mount);
    const Eigen::Vector3d p_W_on_rib0 = sample.state.PointInWorld(rib0, p_R_mount);
    report.max_closing_gap_mm = std::max(report.max_closing_gap_mm, (p_W_on_closure - p_W_on_rib0).norm());
  }

  // (ii) the closed ring: over-constrained once perturbed; the solver's least-squares point
  KinematicModel closed = BuildSevenBar(params, SevenBarTopology::kClosedRing, start_deg);
  PerturbJoints(perturbations, &closed);
  options.stop_on_failure = false;
  report.closed_run = RunSevenBar(closed, params, drive, options);
  for (const RingSample& sample : report.closed_run.samples) {
    if (sample.result.residual_norm >= report.max_closed_residual) {
      report.max_closed_residual = sample.result.residual_norm;
      if (!sample.result.ok()) report.closed_status = sample.result.status;
    }
    for (int k = 1; k < params.ribs; ++k) {
      report.max_closed_out_of_step_deg =
          std::max(report.max_closed_out_of_step_deg, std::abs(sample.out_of_step_deg[k]));
    }
  }
  return report;
}

}  // namespace unfurl
