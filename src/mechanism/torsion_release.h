// Deployment dynamics of ribs opened by torsion springs at their hinges and held back by ropes that
// a motor pays out, latching when deployed (thesis ch. 5, §5.1–5.6; issue 4). Eigen only.
// Derivations, defaults and the recomputation of §5.2: docs/torsion-spring.md.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace unfurl {

// ---------------------------------------------------------------------------------------------
// The spring (thesis §5.2)

// A helical torsion spring. Its wire is in bending, so the rate uses E (not the thesis's G).
struct TorsionSpring {
  double wire_diameter_mm = 2.0;        // d, §5.2 "Wire diameter = 2 mm"
  double mean_coil_diameter_mm = 27.5;  // D, §5.2 "C = 27.5 / 2"
  double turns = 4;                     // N (body turns), §5.2 "No. of turns = 4"
  double arm1_length_mm = 45;           // L1, §5.2 "Spring arm length = 45 mm"
  double arm2_length_mm = 45;           // L2, the same
  // E of spring steel: 200 GPa (Shigley, Mechanical Engineering Design, table 10-5, lists
  // 196.5-203.4 GPa for spring wires; the thesis's G = 78.3 GPa with nu = 0.28 gives
  // 2 G (1 + nu) = 200.4 GPa); the thesis names IS 4454 grade II spring steel
  double youngs_modulus_MPa = 200e3;
  // count the straight arms as extra active turns, (L1 + L2) / (3 pi D): each arm is a cantilever
  // loaded at its end (the Teflon bush of §5.4 bears on the rib at the arm's end)
  bool arm_correction = true;
  // the rib angle at which the spring is relaxed (our choice): 35 deg past the deployed latch
  // angle (0 deg), so that the spring still gives k * 35 deg = 255.5 N mm >= m g R = 252.76 N mm
  // at deployed (§5.2's requirement read as "hold the rib's weight at the horizontal")
  double free_angle_deg = -35;
};

// The spring's figures, from TorsionSpringRate.
struct SpringFigures {
  double spring_index = 0;     // C = D / d (§5.2: 13.75, "4 < C < 16")
  double active_turns = 0;     // N_a = N + (L1 + L2) / (3 pi D) with the arm correction, else N
  double rate_Nmm_rad = 0;     // k = E d^4 / (64 D N_a)
  double wahl_factor = 0;      // K_i = (4 C^2 - C - 1) / (4 C (C - 1)), inner fibre in bending
};

// k, N_a, C and K_i of `spring`. Preconditions (checked by SimulateRelease, not here): d, D, N, E
// positive and D > d.
SpringFigures TorsionSpringRate(const TorsionSpring& spring);

// Bending stress at the coil's inner fibre, sigma = K_i 32 M / (pi d^3), MPa, for a moment M
// (N mm) on the spring.
double TorsionSpringStressMPa(const TorsionSpring& spring, double moment_Nmm);

// ---------------------------------------------------------------------------------------------
// The fixture: ribs on hinges, ropes over a central pulley, a motor (thesis §5.1, §5.3, §5.4)

// A rib's rigid body about its hinge. Defaults: the thesis's aluminium rib link (§5.2).
struct RibBody {
  double mass_kg = 0.214;         // §5.2 "m = mass of the link = 214 grams"
  double cg_distance_mm = 120.4;  // §5.2 "R = distance between centre of gravity ... = 120.4 mm"
  // the centre of mass's direction from the rib line, in the rib's plane, toward the axis when
  // positive (0: on the rib line)
  double cg_angle_deg = 0;
  // about the hinge, kg mm^2: from a mesh (assets/mass_properties.h, InertiaAboutAxis) or given.
  // Default: a uniform slender bar with the link's centre of gravity, m (2 R)^2 / 3 = 4136.3
  double inertia_kgmm2 = 4136.3;
};

// One rib. Angles are the rib's elevation in its radial plane: 0 deg points radially outward,
// 90 deg along the antenna's axis toward the feed (+z of docs/frames.md's W).
struct ReleaseRib {
  double azimuth_deg = 0;     // the rib's radial plane, from W's +x toward +y
  RibBody body;
  TorsionSpring spring;
  double stowed_deg = 90;     // our choice: folded along the axis (Fig. 5.4)
  double deployed_deg = 0;    // our choice: the latch stops it radial (Fig. 5.5)
  double damping_Nmm_s_rad = 0;  // viscous hinge damping c
  double friction_Nmm = 0;       // Coulomb friction at the hinge, regularised (see .cpp)
  double rope_offset_mm = 0;     // this rib's rope is longer by this much (Δℓ_i, may be < 0)
};

// The rope from each rib over the central pulley (§5.3) to the motor's drum. Geometry in a rib's
// radial plane, origin at its hinge; the pulley is ideal (no friction, no radius).
struct ReleaseRope {
  bool present = true;             // false: no rope, the rib opens freely (energy tests)
  double attach_mm = 200;          // r_a: the rope's point on the rib from the hinge (our choice)
  double hinge_radius_mm = 60;     // the hinge's distance from the axis (our choice)
  double pulley_height_mm = 250;   // the pulley's height above the hinges, on the axis (our choice)
  double run_to_drum_mm = 400;     // rope from the pulley to the drum: it stretches too
  // EA of a ~2 mm cotton cord (our estimate, docs/torsion-spring.md): break load ~150 N at ~10 %
  // strain gives a secant EA of ~1500 N
  double EA_N = 1500;
  double breaking_load_N = 150;
  // rope damping, N s/mm: about 10 % of critical for the rib on its rope at stowed (our choice)
  double damping_Ns_mm = 0.005;
};

enum class PayOutKind {
  kConstant,   // speed_mm_s from start_s until total_mm
  kTrapezoid,  // accelerate at accel_mm_s2 to speed_mm_s, cruise, decelerate to stop at total_mm
  kStepper,    // steps of drum_radius * step_deg at pulse_hz, until total_mm (§3.7)
};

// How the motor's drum pays rope out (the same for every rib: one drum, ideal pulley).
struct MotorProfile {
  PayOutKind kind = PayOutKind::kStepper;
  double start_s = 0;
  double speed_mm_s = 20;
  double accel_mm_s2 = 40;
  double total_mm = 320;
  double drum_radius_mm = 30;  // 30 mm, as recovered from §3.6 in docs/rope-pulley.md
  double step_deg = 1.8;       // §3.7 "1.8 deg step angle"
  double pulse_hz = 20;        // §3.7: the PLC sends pulses; the rate is our choice
};

// Rope paid out (mm) and its rate (mm/s) at t. The stepper's rate is 0 between steps.
double PayOutMm(const MotorProfile& motor, double t_s);
double PayOutRateMm_s(const MotorProfile& motor, double t_s);

struct ReleaseSettings {
  double t_release_s = 0;   // every rib is held at stowed until then
  double t_end_s = 30;
  double sample_dt_s = 0.01;
  // Dormand-Prince 5(4): error per step below abs_tol + rel_tol |y| in every component (angles
  // in rad, rates in rad/s)
  double rel_tol = 1e-8;
  double abs_tol = 1e-10;
  double max_step_s = 1e-3;
  double min_step_s = 1e-12;    // a step that must shrink below this does not converge
  double event_tol_s = 1e-9;    // events (latch, slack/taut) located to this by bisection
};

struct ReleaseFixture {
  std::vector<ReleaseRib> ribs;
  ReleaseRope rope;
  MotorProfile motor;
  bool gravity_on = true;  // bench; false: orbit
  // gravity in W (m/s^2): the bench with the antenna's axis vertical is (0, 0, -9.81); tilt it
  // to tilt the fixture
  Eigen::Vector3d g_W_m_s2 = Eigen::Vector3d(0, 0, -9.81);
  ReleaseSettings settings;
};

// The two-rib fixture of §5.1-5.4: ribs at azimuth 0 and 180 deg, on the bench, axis vertical.
ReleaseFixture TwoRibFixture();
// The 48-rib antenna of §5.6, every 7.5 deg, in orbit (gravity off).
ReleaseFixture Antenna48();

// ---------------------------------------------------------------------------------------------
// Results

struct RibSample {
  double angle_deg = 0;
  double rate_deg_s = 0;
  double rope_N = 0;           // tension, never negative
  double rope_free_mm = 0;     // the rope's unstretched length from the rib to the pulley
  double spring_Nmm = 0;       // the spring's torque, positive when it opens the rib
  double kinetic_Nmm = 0;      // energies in N mm (= mJ)
  double spring_energy_Nmm = 0;
  double gravity_energy_Nmm = 0;   // -m g . p_Cm, zero at the hinge's height
  double energy_Nmm = 0;           // kinetic + spring + gravity (the rope's is not included)
  bool latched = false;
};

struct ReleaseSample {
  double t_s = 0;
  double payout_mm = 0;
  std::vector<RibSample> ribs;
};

enum class ReleaseEventKind { kRelease, kTaut, kSlack, kLatch };
const char* ReleaseEventName(ReleaseEventKind kind);  // "release", "taut", "slack", "latch"

struct ReleaseEvent {
  double t_s = 0;
  int rib = 0;
  ReleaseEventKind kind = ReleaseEventKind::kRelease;
};

enum class ReleaseStatus {
  kOk,
  kBadParameter,        // non-positive mass, inertia, rate, length, speed, step; bad angles
  kSpringCannotOpen,    // the spring's torque falls below gravity's (and friction's) somewhere
  kRopeTooShort,        // shorter than the stowed geometry by more than its breaking stretch
  kMotorNeverReleases,  // by t_end the motor has not paid out the rope a rib needs to deploy
  kStepDidNotConverge,  // the step fell below min_step_s, or the state went non-finite
  kNotDeployed,         // a rib had not latched by t_end
};

struct ReleaseResult {
  ReleaseStatus status = ReleaseStatus::kOk;
  std::string message;   // for a failure: the rib, the parameter and the numbers
  std::vector<ReleaseSample> samples;  // t = 0, sample_dt, ..., t_end (up to the failure)
  std::vector<ReleaseEvent> events;    // in time order
  // each rib's highest rope tension over every accepted step (not only the samples), N, and when
  std::vector<double> peak_rope_N;
  std::vector<double> peak_rope_t_s;
  int steps_accepted = 0;
  int steps_rejected = 0;
  bool ok() const { return status == ReleaseStatus::kOk; }
};

// Integrates I_i theta_i'' = tau_spring + tau_gravity + tau_rope - c theta_i' - friction for every
// rib from t = 0 to t_end (one state vector, adaptive Dormand-Prince, events by bisection), after
// checking the inputs. Deterministic. Never throws: a bad input is a status with a message naming
// the parameter ("ribs[1].body.mass_kg must be positive, got -0.2").
ReleaseResult SimulateRelease(const ReleaseFixture& fixture);

// The rope's geometric length from the rib's attachment to the pulley at rib angle theta (law of
// cosines) and its derivative d length / d theta (mm/rad).
double RopeGeometricLengthMm(const ReleaseRope& rope, double theta_rad);
double RopeLengthSlopeMm_rad(const ReleaseRope& rope, double theta_rad);

// Gravity's torque on a rib about its hinge at angle theta (N mm, in the sense of increasing
// theta), for the fixture's gravity; 0 with gravity off.
double GravityTorqueNmm(const ReleaseFixture& fixture, const ReleaseRib& rib, double theta_rad);

}  // namespace unfurl
