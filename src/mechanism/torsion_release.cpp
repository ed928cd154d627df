// Torsion-spring release (thesis ch. 5): spring figures, motor pay-out, and the ribs' equations of
// motion integrated by Dormand-Prince 5(4) with latch and slack/taut events (docs/torsion-spring.md).
#include "mechanism/torsion_release.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace unfurl {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRad = kPi / 180.0;
// 1 N mm = 1000 kg mm^2 / s^2: theta'' (rad/s^2) = 1000 tau (N mm) / I (kg mm^2)
constexpr double kKgMm2PerS2PerNmm = 1000.0;
// Coulomb friction is regularised as tau_f tanh(omega / kFrictionRate): smooth, so the integrator
// keeps its order; a rib slower than ~0.6 deg/s feels proportionally less friction
constexpr double kFrictionRate_rad_s = 0.01;
// a pulse or phase change within this fraction of a pulse period counts as reached (rounding)
constexpr double kPieceEps = 1e-6;
constexpr double kTimeEps = 1e-12;

std::string Num(double value, int digits = 1) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string Gen(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// ---- motor profiles: piecewise smooth; `t_piece` picks the piece, `t_s` evaluates it, so that a
// step that ends on a pulse sees the pulse only from the next step on

double StepperStepMm(const MotorProfile& motor) {
  return motor.drum_radius_mm * motor.step_deg * kRad;
}

long StepperTotalSteps(const MotorProfile& motor) {
  return static_cast<long>(std::ceil(motor.total_mm / StepperStepMm(motor) - 1e-9));
}

struct Trapezoid {
  double t_accel_s, t_cruise_s, v_peak_mm_s;
};

Trapezoid TrapezoidPhases(const MotorProfile& motor) {
  const double a = motor.accel_mm_s2;
  double v = motor.speed_mm_s;
  double cruise_mm = motor.total_mm - v * v / a;
  if (cruise_mm < 0) {
    // too short to reach the speed: a triangle
    v = std::sqrt(a * motor.total_mm);
    cruise_mm = 0;
  }
  return {v / a, cruise_mm / v, v};
}

void PayOutOnPiece(const MotorProfile& motor, double t_s, double t_piece_s, double* s_mm,
                   double* rate_mm_s) {
  *s_mm = 0;
  *rate_mm_s = 0;
  const double tau_piece = t_piece_s - motor.start_s;
  const double tau = t_s - motor.start_s;
  switch (motor.kind) {
    case PayOutKind::kConstant: {
      const double t_full = motor.total_mm / motor.speed_mm_s;
      if (tau_piece < -kPieceEps * t_full) return;
      if (tau_piece >= t_full * (1 - kPieceEps)) {
        *s_mm = motor.total_mm;
        return;
      }
      *s_mm = motor.speed_mm_s * tau;
      *rate_mm_s = motor.speed_mm_s;
      return;
    }
    case PayOutKind::kTrapezoid: {
      const Trapezoid phases = TrapezoidPhases(motor);
      const double a = motor.accel_mm_s2, v = phases.v_peak_mm_s;
      const double t1 = phases.t_accel_s, t2 = t1 + phases.t_cruise_s, t3 = t2 + t1;
      const double eps = kPieceEps * t3;
      if (tau_piece < -eps) return;
      if (tau_piece < t1 - eps) {
        *s_mm = 0.5 * a * tau * tau;
        *rate_mm_s = a * tau;
      } else if (tau_piece < t2 - eps) {
        *s_mm = 0.5 * a * t1 * t1 + v * (tau - t1);
        *rate_mm_s = v;
      } else if (tau_piece < t3 - eps) {
        const double left = t3 - tau;
        *s_mm = motor.total_mm - 0.5 * a * left * left;
        *rate_mm_s = a * left;
      } else {
        *s_mm = motor.total_mm;
      }
      return;
    }
    case PayOutKind::kStepper: {
      // pulse k (k = 0, 1, ...) at start + k / pulse_hz pays out one step
      const double pulses = tau_piece * motor.pulse_hz;
      if (pulses < -kPieceEps) return;
      const long taken = std::min(StepperTotalSteps(motor),
                                  static_cast<long>(std::floor(pulses + kPieceEps)) + 1);
      *s_mm = static_cast<double>(taken) * StepperStepMm(motor);
      return;
    }
  }
}

// the first piece boundary of the profile after t (infinity when none is left)
double NextMotorBreak(const MotorProfile& motor, double t_s) {
  const double inf = std::numeric_limits<double>::infinity();
  const double tau = t_s - motor.start_s;
  std::vector<double> breaks;
  switch (motor.kind) {
    case PayOutKind::kConstant:
      breaks = {0, motor.total_mm / motor.speed_mm_s};
      break;
    case PayOutKind::kTrapezoid: {
      const Trapezoid phases = TrapezoidPhases(motor);
      breaks = {0, phases.t_accel_s, phases.t_accel_s + phases.t_cruise_s,
                2 * phases.t_accel_s + phases.t_cruise_s};
      break;
    }
    case PayOutKind::kStepper: {
      const double period = 1.0 / motor.pulse_hz;
      const long last = StepperTotalSteps(motor) - 1;
      long k = tau < 0 ? 0 : static_cast<long>(std::floor(tau / period + kPieceEps)) + 1;
      if (tau < -kPieceEps * period) k = 0;
      if (k > last) return inf;
      return motor.start_s + static_cast<double>(k) * period;
    }
  }
  for (double b : breaks) {
    if (motor.start_s + b > t_s + kTimeEps) return motor.start_s + b;
  }
  return inf;
}

// ---- one rib's constant figures

struct RibModel {
  double k_Nmm_rad, theta_free_rad, theta_stowed_rad, theta_deployed_rad;
  double open_sign;      // +1 when the rib opens toward larger theta
  double inertia_kgmm2;
  double stowed_rope_mm;  // geometric length at stowed
  Eigen::Vector3d e_r_W;  // the rib's radial direction
};

Eigen::Vector2d RopeAttach(const ReleaseRope& rope, double theta_rad) {
  return rope.attach_mm * Eigen::Vector2d(std::cos(theta_rad), std::sin(theta_rad));
}

Eigen::Vector2d PulleyPoint(const ReleaseRope& rope) {
  return Eigen::Vector2d(-rope.hinge_radius_mm, rope.pulley_height_mm);
}

struct RibForces {
  double spring_Nmm = 0;   // in the sense of increasing theta
  double gravity_Nmm = 0;
  double rope_Nmm = 0;
  double tension_N = 0;
  double stretch_mm = 0;   // geometric minus unstretched length: > 0 taut
  double free_mm = 0;      // unstretched length
  double accel_rad_s2 = 0;
};

}  // namespace

SpringFigures TorsionSpringRate(const TorsionSpring& spring) {
  SpringFigures figures;
  const double d = spring.wire_diameter_mm, D = spring.mean_coil_diameter_mm;
  figures.spring_index = D / d;
  figures.active_turns = spring.turns;
  if (spring.arm_correction) {
    // Shigley's correction: an arm of length l loaded at its end turns by M l / (3 E I) when its
    // rotation is read from the end's displacement, l / (3 pi D) turns of the body's M pi D / (E I)
    figures.active_turns += (spring.arm1_length_mm + spring.arm2_length_mm) / (3 * kPi * D);
  }
  // theta = M L / (E I) with L = pi D N_a and I = pi d^4 / 64: k = E d^4 / (64 D N_a)
  figures.rate_Nmm_rad =
      spring.youngs_modulus_MPa * std::pow(d, 4) / (64 * D * figures.active_turns);
  const double C = figures.spring_index;
  figures.wahl_factor = (4 * C * C - C - 1) / (4 * C * (C - 1));
  return figures;
}

double TorsionSpringStressMPa(const TorsionSpring& spring, double moment_Nmm) {
  const double d = spring.wire_diameter_mm;
  return TorsionSpringRate(spring).wahl_factor * 32 * moment_Nmm / (kPi * d * d * d);
}

double PayOutMm(const MotorProfile& motor, double t_s) {
  double s = 0, rate = 0;
  PayOutOnPiece(motor, t_s, t_s, &s, &rate);
  return s;
}

double PayOutRateMm_s(const MotorProfile& motor, double t_s) {
  double s = 0, rate = 0;
  PayOutOnPiece(motor, t_s, t_s, &s, &rate);
  return rate;
}

ReleaseFixture TwoRibFixture() {
  ReleaseFixture fixture;
  fixture.ribs.resize(2);
  fixture.ribs[1].azimuth_deg = 180;
  return fixture;
}

ReleaseFixture Antenna48() {
  ReleaseFixture fixture;
  fixture.ribs.resize(48);
  for (int i = 0; i < 48; ++i) fixture.ribs[i].azimuth_deg = 7.5 * i;
  fixture.gravity_on = false;
  return fixture;
}

const char* ReleaseEventName(ReleaseEventKind kind) {
  switch (kind) {
    case ReleaseEventKind::kRelease: return "release";
    case ReleaseEventKind::kTaut: return "taut";
    case ReleaseEventKind::kSlack: return "slack";
    case ReleaseEventKind::kLatch: return "latch";
  }
  return "?";
}

double RopeGeometricLengthMm(const ReleaseRope& rope, double theta_rad) {
  // law of cosines in the rib's plane: |P - A(theta)|
  return (PulleyPoint(rope) - RopeAttach(rope, theta_rad)).norm();
}

double RopeLengthSlopeMm_rad(const ReleaseRope& rope, double theta_rad) {
  const Eigen::Vector2d along = PulleyPoint(rope) - RopeAttach(rope, theta_rad);
  const Eigen::Vector2d dA =
      rope.attach_mm * Eigen::Vector2d(-std::sin(theta_rad), std::cos(theta_rad));
  return -along.dot(dA) / along.norm();
}

namespace {

Eigen::Vector3d RadialDirection(const ReleaseRib& rib) {
  return Eigen::Vector3d(std::cos(rib.azimuth_deg * kRad), std::sin(rib.azimuth_deg * kRad), 0);
}

// the centre of mass's position from the hinge in W, mm, and its derivative in theta
Eigen::Vector3d CentreOfMass(const ReleaseRib& rib, const Eigen::Vector3d& e_r, double theta_rad,
                             bool derivative) {
  const double phi = theta_rad + rib.body.cg_angle_deg * kRad;
  const double R = rib.body.cg_distance_mm;
  if (derivative) return R * (-std::sin(phi) * e_r + std::cos(phi) * Eigen::Vector3d::UnitZ());
  return R * (std::cos(phi) * e_r + std::sin(phi) * Eigen::Vector3d::UnitZ());
}

}  // namespace

double GravityTorqueNmm(const ReleaseFixture& fixture, const ReleaseRib& rib, double theta_rad) {
  if (!fixture.gravity_on) return 0;
  // tau = -dV/dtheta with V = -m g . p_Cm (kg m/s^2 mm = N mm)
  return rib.body.mass_kg *
         fixture.g_W_m_s2.dot(CentreOfMass(rib, RadialDirection(rib), theta_rad, true));
}

namespace {

// ---- the integrator's view of the fixture

class ReleaseSystem {
 public:
  explicit ReleaseSystem(const ReleaseFixture& fixture) : fixture_(fixture) {
    for (const ReleaseRib& rib : fixture.ribs) {
      RibModel model;
      model.k_Nmm_rad = TorsionSpringRate(rib.spring).rate_Nmm_rad;
      model.theta_free_rad = rib.spring.free_angle_deg * kRad;
      model.theta_stowed_rad = rib.stowed_deg * kRad;
      model.theta_deployed_rad = rib.deployed_deg * kRad;
      model.open_sign = rib.deployed_deg > rib.stowed_deg ? 1.0 : -1.0;
      model.inertia_kgmm2 = rib.body.inertia_kgmm2;
      model.stowed_rope_mm = RopeGeometricLengthMm(fixture.rope, model.theta_stowed_rad);
      model.e_r_W = RadialDirection(rib);
      models_.push_back(model);
    }
    latched_.assign(fixture.ribs.size(), false);
  }

  int Ribs() const { return static_cast<int>(models_.size()); }
  const RibModel& Model(int i) const { return models_[i]; }
  bool Released(double t_piece_s) const {
    return t_piece_s >= fixture_.settings.t_release_s - kTimeEps;
  }
  bool Latched(int i) const { return latched_[i]; }
  void Latch(int i) { latched_[i] = true; }

  // every force on rib i at (t, theta, omega), the motor on the piece that holds t_piece
  RibForces Forces(int i, double t_s, double t_piece_s, double theta, double omega) const {
    const ReleaseRib& rib = fixture_.ribs[i];
    const RibModel& model = models_[i];
    const ReleaseRope& rope = fixture_.rope;
    RibForces forces;
    forces.spring_Nmm = -model.k_Nmm_rad * (theta - model.theta_free_rad);
    if (fixture_.gravity_on) {
      forces.gravity_Nmm =
          rib.body.mass_kg * fixture_.g_W_m_s2.dot(CentreOfMass(rib, model.e_r_W, theta, true));
    }
    if (rope.present) {
      double s_mm = 0, s_rate = 0;
      PayOutOnPiece(fixture_.motor, t_s, t_piece_s, &s_mm, &s_rate);
      const double length = RopeGeometricLengthMm(rope, theta);
      const double slope = RopeLengthSlopeMm_rad(rope, theta);
      forces.free_mm = model.stowed_rope_mm + rib.rope_offset_mm + s_mm;
      forces.stretch_mm = length - forces.free_mm;
      if (forces.stretch_mm > 0) {
        // one-sided Kelvin-Voigt rope over its whole length to the drum, never pushing
        const double k_N_mm = rope.EA_N / (forces.free_mm + rope.run_to_drum_mm);
        const double stretch_rate = slope * omega - s_rate;
        forces.tension_N =
            std::max(0.0, k_N_mm * forces.stretch_mm + rope.damping_Ns_mm * stretch_rate);
      }
      // virtual work: the rope's pull shortens it, tau = -T dl/dtheta
      forces.rope_Nmm = -forces.tension_N * slope;
    }
    const double damping = -rib.damping_Nmm_s_rad * omega;
    const double friction = -rib.friction_Nmm * std::tanh(omega / kFrictionRate_rad_s);
    forces.accel_rad_s2 = kKgMm2PerS2PerNmm *
                          (forces.spring_Nmm + forces.gravity_Nmm + forces.rope_Nmm + damping +
                           friction) /
                          model.inertia_kgmm2;
    return forces;
  }

  Eigen::VectorXd Derivative(double t_s, double t_piece_s, const Eigen::VectorXd& y) const {
    Eigen::VectorXd dy = Eigen::VectorXd::Zero(y.size());
    if (!Released(t_piece_s)) return dy;
    for (int i = 0; i < Ribs(); ++i) {
      if (latched_[i]) continue;
      dy(2 * i) = y(2 * i + 1);
      dy(2 * i + 1) = Forces(i, t_s, t_piece_s, y(2 * i), y(2 * i + 1)).accel_rad_s2;
    }
    return dy;
  }

  // the latch guard: > 0 while the rib is short of its deployed angle
  double LatchGuard(int i, const Eigen::VectorXd& y) const {
    const RibModel& model = models_[i];
    return model.open_sign * (model.theta_deployed_rad - y(2 * i));
  }

  double Stretch(int i, double t_s, double t_piece_s, const Eigen::VectorXd& y) const {
    if (!fixture_.rope.present) return -1;
    return Forces(i, t_s, t_piece_s, y(2 * i), y(2 * i + 1)).stretch_mm;
  }

 private:
  const ReleaseFixture& fixture_;
  std::vector<RibModel> models_;
  std::vector<bool> latched_;
};

// one Dormand-Prince 5(4) step: the fifth-order solution and the difference to the fourth
void DormandPrinceStep(const ReleaseSystem& system, double t, double t_piece, double h,
                       const Eigen::VectorXd& y, Eigen::VectorXd* y_new, Eigen::VectorXd* error) {
  const Eigen::VectorXd k1 = system.Derivative(t, t_piece, y);
  const Eigen::VectorXd k2 = system.Derivative(t + h / 5, t_piece, y + h * (k1 / 5));
  const Eigen::VectorXd k3 =
      system.Derivative(t + 3 * h / 10, t_piece, y + h * (3.0 / 40 * k1 + 9.0 / 40 * k2));
  const Eigen::VectorXd k4 = system.Derivative(
      t + 4 * h / 5, t_piece, y + h * (44.0 / 45 * k1 - 56.0 / 15 * k2 + 32.0 / 9 * k3));
  const Eigen::VectorXd k5 = system.Derivative(
      t + 8 * h / 9, t_piece,
      y + h * (19372.0 / 6561 * k1 - 25360.0 / 2187 * k2 + 64448.0 / 6561 * k3 -
               212.0 / 729 * k4));
  const Eigen::VectorXd k6 = system.Derivative(
      t + h, t_piece,
      y + h * (9017.0 / 3168 * k1 - 355.0 / 33 * k2 + 46732.0 / 5247 * k3 + 49.0 / 176 * k4 -
               5103.0 / 18656 * k5));
  *y_new = y + h * (35.0 / 384 * k1 + 500.0 / 1113 * k3 + 125.0 / 192 * k4 -
                    2187.0 / 6784 * k5 + 11.0 / 84 * k6);
  const Eigen::VectorXd k7 = system.Derivative(t + h, t_piece, *y_new);
  *error = h * (71.0 / 57600 * k1 - 71.0 / 16695 * k3 + 71.0 / 1920 * k4 -
                17253.0 / 339200 * k5 + 22.0 / 525 * k6 - 1.0 / 40 * k7);
}

ReleaseResult Failure(ReleaseStatus status, const std::string& message) {
  ReleaseResult result;
  result.status = status;
  result.message = message;
  return result;
}

// ---- input checks, each naming its parameter

std::string CheckPositive(const std::string& name, double value) {
  if (value > 0 && std::isfinite(value)) return "";
  return name + " must be positive, got " + Gen(value);
}

std::string CheckNonNegative(const std::string& name, double value) {
  if (value >= 0 && std::isfinite(value)) return "";
  return name + " must be zero or positive, got " + Gen(value);
}

std::string CheckParameters(const ReleaseFixture& fixture) {
  std::vector<std::string> problems;
  if (fixture.ribs.empty()) return "ribs: no ribs";
  for (std::size_t i = 0; i < fixture.ribs.size(); ++i) {
    const ReleaseRib& rib = fixture.ribs[i];
    const std::string p = "ribs[" + std::to_string(i) + "].";
    problems.push_back(CheckPositive(p + "body.mass_kg", rib.body.mass_kg));
    problems.push_back(CheckPositive(p + "body.inertia_kgmm2", rib.body.inertia_kgmm2));
    problems.push_back(CheckNonNegative(p + "body.cg_distance_mm", rib.body.cg_distance_mm));
    problems.push_back(CheckPositive(p + "spring.wire_diameter_mm", rib.spring.wire_diameter_mm));
    problems.push_back(
        CheckPositive(p + "spring.mean_coil_diameter_mm", rib.spring.mean_coil_diameter_mm));
    problems.push_back(CheckPositive(p + "spring.turns", rib.spring.turns));
    problems.push_back(CheckNonNegative(p + "spring.arm1_length_mm", rib.spring.arm1_length_mm));
    problems.push_back(CheckNonNegative(p + "spring.arm2_length_mm", rib.spring.arm2_length_mm));
    problems.push_back(
        CheckPositive(p + "spring.youngs_modulus_MPa", rib.spring.youngs_modulus_MPa));
    problems.push_back(CheckNonNegative(p + "damping_Nmm_s_rad", rib.damping_Nmm_s_rad));
    problems.push_back(CheckNonNegative(p + "friction_Nmm", rib.friction_Nmm));
    if (rib.spring.mean_coil_diameter_mm <= rib.spring.wire_diameter_mm) {
      problems.push_back(p + "spring.mean_coil_diameter_mm (" +
                         Gen(rib.spring.mean_coil_diameter_mm) +
                         ") must exceed spring.wire_diameter_mm (" +
                         Gen(rib.spring.wire_diameter_mm) + ")");
    }
    if (!(std::abs(rib.stowed_deg - rib.deployed_deg) > 1e-6) || !std::isfinite(rib.stowed_deg) ||
        !std::isfinite(rib.deployed_deg)) {
      problems.push_back(p + "stowed_deg and deployed_deg must differ, got " +
                         Gen(rib.stowed_deg) + " and " + Gen(rib.deployed_deg));
    }
    if (!std::isfinite(rib.spring.free_angle_deg) || !std::isfinite(rib.rope_offset_mm) ||
        !std::isfinite(rib.azimuth_deg) || !std::isfinite(rib.body.cg_angle_deg)) {
      problems.push_back(p + "free_angle_deg, rope_offset_mm, azimuth_deg, cg_angle_deg must be "
                             "finite");
    }
  }
  const ReleaseRope& rope = fixture.rope;
  if (rope.present) {
    problems.push_back(CheckPositive("rope.attach_mm", rope.attach_mm));
    problems.push_back(CheckNonNegative("rope.hinge_radius_mm", rope.hinge_radius_mm));
    problems.push_back(CheckNonNegative("rope.run_to_drum_mm", rope.run_to_drum_mm));
    problems.push_back(CheckPositive("rope.EA_N", rope.EA_N));
    problems.push_back(CheckPositive("rope.breaking_load_N", rope.breaking_load_N));
    problems.push_back(CheckNonNegative("rope.damping_Ns_mm", rope.damping_Ns_mm));
    if (!std::isfinite(rope.pulley_height_mm)) problems.push_back("rope.pulley_height_mm: not finite");
    const MotorProfile& motor = fixture.motor;
    if (!std::isfinite(motor.start_s)) problems.push_back("motor.start_s: not finite");
    problems.push_back(CheckPositive("motor.total_mm", motor.total_mm));
    switch (motor.kind) {
      case PayOutKind::kConstant:
        problems.push_back(CheckPositive("motor.speed_mm_s", motor.speed_mm_s));
        break;
      case PayOutKind::kTrapezoid:
        problems.push_back(CheckPositive("motor.speed_mm_s", motor.speed_mm_s));
        problems.push_back(CheckPositive("motor.accel_mm_s2", motor.accel_mm_s2));
        break;
      case PayOutKind::kStepper:
        problems.push_back(CheckPositive("motor.drum_radius_mm", motor.drum_radius_mm));
        problems.push_back(CheckPositive("motor.step_deg", motor.step_deg));
        problems.push_back(CheckPositive("motor.pulse_hz", motor.pulse_hz));
        break;
    }
  }
  if (fixture.gravity_on && !fixture.g_W_m_s2.allFinite()) {
    problems.push_back("g_W_m_s2: not finite");
  }
  const ReleaseSettings& s = fixture.settings;
  problems.push_back(CheckNonNegative("settings.t_release_s", s.t_release_s));
  problems.push_back(CheckPositive("settings.sample_dt_s", s.sample_dt_s));
  problems.push_back(CheckPositive("settings.rel_tol", s.rel_tol));
  problems.push_back(CheckPositive("settings.abs_tol", s.abs_tol));
  problems.push_back(CheckPositive("settings.max_step_s", s.max_step_s));
  problems.push_back(CheckPositive("settings.min_step_s", s.min_step_s));
  problems.push_back(CheckPositive("settings.event_tol_s", s.event_tol_s));
  if (!(s.t_end_s > s.t_release_s) || !std::isfinite(s.t_end_s)) {
    problems.push_back("settings.t_end_s (" + Gen(s.t_end_s) +
                       ") must be finite and after settings.t_release_s (" + Gen(s.t_release_s) +
                       ")");
  }
  for (const std::string& problem : problems) {
    if (!problem.empty()) return problem;  // the first, in declaration order
  }
  return "";
}

// the rib's opening torque net of gravity and friction must stay positive over the whole stroke
std::string CheckSpringOpens(const ReleaseFixture& fixture, int i, const RibModel& model) {
  const ReleaseRib& rib = fixture.ribs[i];
  const int samples = 180;
  for (int j = 0; j <= samples; ++j) {
    const double theta = model.theta_stowed_rad +
                         (model.theta_deployed_rad - model.theta_stowed_rad) * j / samples;
    const double spring = model.open_sign * -model.k_Nmm_rad * (theta - model.theta_free_rad);
    const double gravity = model.open_sign * GravityTorqueNmm(fixture, rib, theta);
    const double resisting = -gravity + rib.friction_Nmm;
    if (spring > resisting) continue;
    const std::string where = j == 0 ? " (stowed)" : j == samples ? " (deployed)" : "";
    return "ribs[" + std::to_string(i) + "]: the spring cannot open the rib: at " +
           Num(theta / kRad) + " deg" + where + " it gives " + Num(spring) +
           " N mm but gravity and hinge friction resist with " + Num(resisting) +
           " N mm; wind it up further (ribs[" + std::to_string(i) +
           "].spring.free_angle_deg = " + Gen(rib.spring.free_angle_deg) + ")";
  }
  return "";
}

}  // namespace

ReleaseResult SimulateRelease(const ReleaseFixture& fixture) {
  const std::string bad = CheckParameters(fixture);
  if (!bad.empty()) return Failure(ReleaseStatus::kBadParameter, bad);

  ReleaseSystem system(fixture);
  const ReleaseRope& rope = fixture.rope;
  const ReleaseSettings& settings = fixture.settings;
  const int ribs = system.Ribs();

  // physical checks before integrating
  for (int i = 0; i < ribs; ++i) {
    const RibModel& model = system.Model(i);
    const ReleaseRib& rib = fixture.ribs[i];
    const std::string spring = CheckSpringOpens(fixture, i, model);
    if (!spring.empty()) return Failure(ReleaseStatus::kSpringCannotOpen, spring);
    if (!rope.present) continue;
    const std::string r = "ribs[" + std::to_string(i) + "]";
    // the rope must lengthen as the rib opens, or it cannot hold the rib back
    for (int j = 0; j <= 180; ++j) {
      const double theta = model.theta_stowed_rad +
                           (model.theta_deployed_rad - model.theta_stowed_rad) * j / 180.0;
      if (model.open_sign * RopeLengthSlopeMm_rad(rope, theta) <= 0) {
        return Failure(ReleaseStatus::kBadParameter,
                       r + ": the rope would not hold the rib back: at " + Num(theta / kRad) +
                           " deg it shortens as the rib opens (rope.pulley_height_mm = " +
                           Gen(rope.pulley_height_mm) + ", rope.hinge_radius_mm = " +
                           Gen(rope.hinge_radius_mm) + ", rope.attach_mm = " +
                           Gen(rope.attach_mm) + ")");
      }
    }
    // a rope shorter than the stowed geometry is stretched at t = 0
    const double free0 = model.stowed_rope_mm + rib.rope_offset_mm + PayOutMm(fixture.motor, 0);
    const double stretch0 = model.stowed_rope_mm - free0;
    const double tension0 =
        free0 > 0 ? rope.EA_N * stretch0 / (free0 + rope.run_to_drum_mm) : HUGE_VAL;
    if (tension0 >= rope.breaking_load_N) {
      return Failure(ReleaseStatus::kRopeTooShort,
                     r + ".rope_offset_mm = " + Gen(rib.rope_offset_mm) + ": the rope is " +
                         Num(stretch0) + " mm shorter than the stowed geometry (" +
                         Num(model.stowed_rope_mm) + " mm to the pulley); at t = 0 it would pull " +
                         (std::isfinite(tension0) ? Num(tension0) : std::string("infinitely")) +
                         " N, beyond rope.breaking_load_N = " + Gen(rope.breaking_load_N));
    }
    // the rope the rib needs paid out to latch, less its static stretch there
    const double deployed_mm = RopeGeometricLengthMm(rope, model.theta_deployed_rad);
    const double net_open = model.open_sign * (-model.k_Nmm_rad * (model.theta_deployed_rad -
                                                                   model.theta_free_rad) +
                                               GravityTorqueNmm(fixture, rib,
                                                                model.theta_deployed_rad)) -
                            rib.friction_Nmm;
    const double arm = std::abs(RopeLengthSlopeMm_rad(rope, model.theta_deployed_rad));
    const double stretch = net_open / arm * (deployed_mm + rope.run_to_drum_mm) / rope.EA_N;
    const double needed = deployed_mm - model.stowed_rope_mm - rib.rope_offset_mm - stretch;
    const double paid = PayOutMm(fixture.motor, settings.t_end_s);
    if (paid < needed) {
      return Failure(ReleaseStatus::kMotorNeverReleases,
                     "motor: by settings.t_end_s = " + Gen(settings.t_end_s) + " s it pays out " +
                         Num(paid) + " mm of rope, but " + r + " needs " + Num(needed) +
                         " mm to reach its deployed angle (motor.total_mm = " +
                         Gen(fixture.motor.total_mm) + ", motor.speed_mm_s or motor.pulse_hz)");
    }
  }

  ReleaseResult result;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * ribs);
  for (int i = 0; i < ribs; ++i) y(2 * i) = system.Model(i).theta_stowed_rad;

  // the state of the discrete guards
  std::vector<bool> taut(ribs);
  double t = 0;
  for (int i = 0; i < ribs; ++i) taut[i] = system.Stretch(i, t, t, y) > 0;
  bool released = false;

  auto record_sample = [&](double t_s) {
    ReleaseSample sample;
    sample.t_s = t_s;
    sample.payout_mm = rope.present ? PayOutMm(fixture.motor, t_s) : 0;
    for (int i = 0; i < ribs; ++i) {
      const RibModel& model = system.Model(i);
      const ReleaseRib& rib = fixture.ribs[i];
      const double theta = y(2 * i), omega = y(2 * i + 1);
      const RibForces forces = system.Forces(i, t_s, t_s, theta, omega);
      RibSample out;
      out.angle_deg = theta / kRad;
      out.rate_deg_s = omega / kRad;
      out.rope_N = forces.tension_N;
      out.rope_free_mm = forces.free_mm;
      out.spring_Nmm = model.open_sign * forces.spring_Nmm;
      out.kinetic_Nmm = 0.5 * model.inertia_kgmm2 * omega * omega / kKgMm2PerS2PerNmm;
      const double wind = theta - model.theta_free_rad;
      out.spring_energy_Nmm = 0.5 * model.k_Nmm_rad * wind * wind;
      if (fixture.gravity_on) {
        out.gravity_energy_Nmm = -rib.body.mass_kg *
                                 fixture.g_W_m_s2.dot(CentreOfMass(rib, model.e_r_W, theta, false));
      }
      out.energy_Nmm = out.kinetic_Nmm + out.spring_energy_Nmm + out.gravity_energy_Nmm;
      out.latched = system.Latched(i);
      sample.ribs.push_back(out);
    }
    result.samples.push_back(sample);
  };

  auto release_if_due = [&]() {
    if (released || !system.Released(t)) return;
    released = true;
    for (int i = 0; i < ribs; ++i) {
      result.events.push_back({t, i, ReleaseEventKind::kRelease});
    }
  };

  // a rope whose stretch changed sign across a piece boundary (a stepper's step) or an event
  auto update_ropes = [&](double t_s) {
    for (int i = 0; i < ribs; ++i) {
      const bool now = system.Stretch(i, t_s, t_s, y) > 0;
      if (now == taut[i]) continue;
      taut[i] = now;
      result.events.push_back({t_s, i, now ? ReleaseEventKind::kTaut : ReleaseEventKind::kSlack});
    }
  };

  result.peak_rope_N.assign(ribs, 0.0);
  result.peak_rope_t_s.assign(ribs, 0.0);
  auto track_peaks = [&]() {
    for (int i = 0; i < ribs; ++i) {
      const double tension = system.Forces(i, t, t, y(2 * i), y(2 * i + 1)).tension_N;
      if (tension <= result.peak_rope_N[i]) continue;
      result.peak_rope_N[i] = tension;
      result.peak_rope_t_s[i] = t;
    }
  };

  release_if_due();
  track_peaks();
  record_sample(0);
  long next_sample = 1;
  const double inf = std::numeric_limits<double>::infinity();
  double h = std::min(settings.max_step_s, 1e-5);
  Eigen::VectorXd y_new(2 * ribs), error(2 * ribs);

  // true when some guard differs between the current state and (t_s, state)
  auto guards_changed = [&](double t_s, double t_piece, const Eigen::VectorXd& state) {
    if (!system.Released(t_piece)) return false;
    for (int i = 0; i < ribs; ++i) {
      if (!system.Latched(i) && system.LatchGuard(i, state) <= 0) return true;
      if ((system.Stretch(i, t_s, t_piece, state) > 0) != taut[i]) return true;
    }
    return false;
  };

  while (t < settings.t_end_s - kTimeEps) {
    // the step ends on the next sample, piece boundary, release or the end
    const double t_sample = static_cast<double>(next_sample) * settings.sample_dt_s;
    double t_stop = std::min({t_sample, settings.t_end_s,
                              rope.present ? NextMotorBreak(fixture.motor, t) : inf});
    if (!released) t_stop = std::min(t_stop, settings.t_release_s);
    const double h_try = std::min(h, t_stop - t);
    const double t_piece = t;
    DormandPrinceStep(system, t, t_piece, h_try, y, &y_new, &error);

    // the error in units of the tolerance, worst component
    double err = 0;
    for (int j = 0; j < y.size(); ++j) {
      const double scale =
          settings.abs_tol + settings.rel_tol * std::max(std::abs(y(j)), std::abs(y_new(j)));
      err = std::max(err, std::abs(error(j)) / scale);
    }
    if (!std::isfinite(err) || !y_new.allFinite()) err = inf;
    if (err > 1) {
      ++result.steps_rejected;
      h = h_try * (std::isfinite(err) ? std::max(0.2, 0.9 * std::pow(err, -0.2)) : 0.1);
      if (h < settings.min_step_s) {
        result.status = ReleaseStatus::kStepDidNotConverge;
        result.message = "at t = " + Gen(t) + " s the step fell below settings.min_step_s = " +
                         Gen(settings.min_step_s) + " s without meeting settings.rel_tol = " +
                         Gen(settings.rel_tol) + " (settings.abs_tol = " +
                         Gen(settings.abs_tol) + ")";
        return result;
      }
      continue;
    }
    ++result.steps_accepted;
    double h_taken = h_try;

    // an event inside the step: bisect for the earliest guard change, end the step just past it
    if (guards_changed(t + h_try, t_piece, y_new)) {
      double lo = 0, hi = 1;
      while ((hi - lo) * h_try > settings.event_tol_s) {
        const double mid = 0.5 * (lo + hi);
        DormandPrinceStep(system, t, t_piece, mid * h_try, y, &y_new, &error);
        if (guards_changed(t + mid * h_try, t_piece, y_new)) {
          hi = mid;
        } else {
          lo = mid;
        }
      }
      h_taken = hi * h_try;
      DormandPrinceStep(system, t, t_piece, h_taken, y, &y_new, &error);
      const double t_event = t + h_taken;
      for (int i = 0; i < ribs; ++i) {
        if (system.Latched(i) || system.LatchGuard(i, y_new) > 0) continue;
        // the latch: the rib stops at its deployed angle and stays
        system.Latch(i);
        y_new(2 * i) = system.Model(i).theta_deployed_rad;
        y_new(2 * i + 1) = 0;
        result.events.push_back({t_event, i, ReleaseEventKind::kLatch});
      }
    }
    t += h_taken;
    y = y_new;
    update_ropes(t);
    release_if_due();
    track_peaks();
    // the next step from this one's error
    const double grow = err > 0 ? std::min(5.0, 0.9 * std::pow(err, -0.2)) : 5.0;
    h = std::min(settings.max_step_s, std::max(h, h_try) * std::max(0.2, grow));
    if (h_taken < h_try) h = std::min(settings.max_step_s, std::max(h_try, settings.min_step_s));
    while (next_sample * settings.sample_dt_s <= t + kTimeEps &&
           next_sample * settings.sample_dt_s <= settings.t_end_s + kTimeEps) {
      record_sample(next_sample * settings.sample_dt_s);
      ++next_sample;
    }
  }

  for (int i = 0; i < ribs; ++i) {
    if (system.Latched(i)) continue;
    result.status = ReleaseStatus::kNotDeployed;
    result.message = "ribs[" + std::to_string(i) + "] had not latched by settings.t_end_s = " +
                     Gen(settings.t_end_s) + " s: it stopped at " + Num(y(2 * i) / kRad) +
                     " deg, short of its deployed " + Gen(fixture.ribs[i].deployed_deg) + " deg";
    return result;
  }
  return result;
}

}  // namespace unfurl
