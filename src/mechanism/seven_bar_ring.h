// The thesis's seven-bar spatial loop (ch. 4) between neighbouring ribs, and the ring of N loops
// around the hub, built as a KinematicModel for the general solver; deployment runs and tolerance
// studies (axis misalignment, link lengths). Geometry and numbers: docs/seven-bar.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "mechanism/kinematic_model.h"
#include "mechanism/kinematic_solver.h"

namespace unfurl {

// The design values of the ring. Frames: docs/frames.md (world W: origin on the base plate, +z the
// antenna's axis, +x toward rib 0; rib k in its radial plane at azimuth0 + k 360/N, its hinge axis
// tangential = -e_theta). Every loop uses the same values (the ring is nominally symmetric).
struct SevenBarParams {
  int ribs = 8;                    // N; the ring needs N >= 3
  double azimuth0_deg = 0;         // rib 0's radial plane, from world +x toward +y
  double hinge_radius_mm = 70;     // the rib hinge p6's distance from the axis
  double hinge_height_mm = 250;    // p6's height above the base plate
  // each loop's universal-joint centre on its rib, in the rib frame (origin p6, x along the rib,
  // y its in-plane normal, z = -e_theta): x = mount_distance, y = mount_height, and
  // mount_offset toward the neighbouring rib (out of the rib's plane)
  double mount_distance_mm = 400;
  double mount_height_mm = 0;
  double mount_offset_mm = 0;
  // the slider's leg length |AB| (between the two universal-joint centres) must stay in
  // [stroke_min, stroke_max]; the defaults fit N = 8 (124 ... 360 mm) and N = 48 (21 ... 62 mm)
  double stroke_min_mm = 15;
  double stroke_max_mm = 400;
  // the rib's bay angle (from radial-outward e_r toward +z) = 180 deg - the six-bar rocker's angle:
  // 180 - 103.317 stowed, 180 - 179.4285 deployed (docs/kinematics.md)
  double stowed_deg = 76.683;
  double deployed_deg = 0.5715;
  double duration_s = 8;           // the thesis's deployment time, t in [0, duration]
};

enum class SevenBarTopology {
  kSingleLoop,  // ribs 0 and 1 and loop 0 only (Kutzbach 6 (7 - 1) - 5 7 = 1)
  kClosedRing,  // N ribs, N loops; loop k joins rib k to rib (k + 1) mod N
  // loop N-1 ends on "rib0_closure", a second copy of rib 0 on rib 0's hinge: the ring cut open at
  // rib 0, so rib k follows rib 0 through loops 0 ... k-1 and the closure's angle minus rib 0's is
  // the closing gap of the whole ring
  kOpenAtRib0,
};

// Names: bodies "rib<k>", "rib0_closure", "loop<k>_cross_a" (the spider of the universal joint on
// rib k), "loop<k>_housing" (the slider's guide), "loop<k>_rod" (the slider), "loop<k>_cross_b"
// (the spider on rib k+1); joints "rib<k>_hinge", "loop<k>_u1" (rib k - cross_a), "loop<k>_u2"
// (cross_a - housing), "loop<k>_slider" (housing - rod), "loop<k>_u3" (rod - cross_b),
// "loop<k>_u4" (cross_b - rib k+1), "rib0_closure_hinge"; the driver "rib0_angle" on rib0_hinge.
std::string RibName(int rib);
std::string LoopBodyName(int loop, const char* part);   // part: "cross_a", "housing", "rod", "cross_b"
std::string LoopJointName(int loop, const char* part);  // part: "u1", "u2", "slider", "u3", "u4"

// The universal-joint centres and link frames of loop k with both its ribs at bay angle
// rib_angle_rad, in closed form: by the loop's mirror symmetry about the plane bisecting the two
// ribs, the leg AB is perpendicular to that plane and the spiders' second axes lie along
// n = (d x u1)/|d x u1| (d = AB/|AB|, u1 the rib's in-plane normal). Frames as in docs/seven-bar.md.
struct SevenBarLoopPose {
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  // U centre on rib k, mm
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  // U centre on rib k+1, mm
  Eigen::Vector3d u1_W = Eigen::Vector3d::Zero();  // rib k's U axis (its in-plane normal)
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();   // the axes u2 = u3 of both spiders
  Eigen::Vector3d u4_W = Eigen::Vector3d::Zero();  // rib k+1's U axis
  Eigen::Vector3d d_W = Eigen::Vector3d::Zero();   // the slider's axis, A to B
  double leg_length_mm = 0;                        // |AB|
  Eigen::Isometry3d X_W_cross_a = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_W_housing = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_W_rod = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_W_cross_b = Eigen::Isometry3d::Identity();
};

// The rib frame of rib k (k may be N for the closure, which is rib 0) at bay angle rib_angle_rad:
// origin p6, x along the rib, y its in-plane normal, z = -e_theta.
Eigen::Isometry3d RibPose(const SevenBarParams& params, int rib, double rib_angle_rad);
SevenBarLoopPose SymmetricLoopPose(const SevenBarParams& params, int loop, double rib_angle_rad);

// Problems with the design values, one sentence each naming the joint at fault ("joint
// 'loop0_slider': ..."): too few ribs, a stow angle outside (-90, 90) deg, and a leg length that
// leaves [stroke_min, stroke_max] (or reaches zero) between the stowed and the deployed angle. Empty
// when the ring can deploy. Never throws.
std::vector<std::string> CheckSevenBarParams(const SevenBarParams& params);

// The model with every body guessed at the symmetric configuration with all ribs at
// rib_angle_deg; the driver "rib0_angle" holds rib 0's hinge coordinate, which is its bay angle
// (rad). Joint frames: each F has its first body's orientation, so a joint's axis_F is expressed
// in that body's frame (rib frame, spider frame, housing frame). Precondition: CheckSevenBarParams
// is empty (otherwise the model may not assemble).
KinematicModel BuildSevenBar(const SevenBarParams& params, SevenBarTopology topology, double rib_angle_deg);
// The closed ring at the stowed angle.
KinematicModel BuildSevenBarRing(const SevenBarParams& params);

// A fabrication error on one joint. kAxisTilt turns the joint's axis by amount_deg about
// direction_F (in the joint's F frame, i.e. its first body's axes); kPointShift moves the joint's
// point on its first body by amount (mm) along direction_F: a link length error (loop3_u1 shifted
// along the rib's x is a mount 0.1 mm further out on rib 3).
enum class PerturbationKind { kAxisTilt, kPointShift };
struct JointPerturbation {
  std::string joint;
  PerturbationKind kind = PerturbationKind::kAxisTilt;
  Eigen::Vector3d direction_F = Eigen::Vector3d::UnitX();
  double amount = 0;  // deg for kAxisTilt, mm for kPointShift
};

// Applies the perturbations to the model's joint frames; returns problems naming the joint
// (unknown joint, zero direction, a tilt of a joint without an axis). Applies none if any is bad.
std::vector<std::string> PerturbJoints(const std::vector<JointPerturbation>& perturbations,
                                       KinematicModel* model);

// One instant of rib 0's drive: its bay angle and rate.
struct RibDriveSample {
  double t_s = 0;
  double angle_deg = 0;
  double rate_deg_s = 0;
};
// rib 0 from stowed_deg at t = 0 to deployed_deg at duration_s at a constant rate, samples >= 2
std::vector<RibDriveSample> LinearDeployment(const SevenBarParams& params, int samples);

struct RingSample {
  double t_s = 0;
  double drive_deg = 0;
  std::vector<double> rib_deg;              // each rib's bay angle (the model's ribs, closure last)
  std::vector<double> out_of_step_deg;      // rib_deg[k] - rib_deg[0]
  std::vector<double> slider_mm;            // each loop's leg length |AB| (the slider's position)
  std::vector<double> slider_mm_s;          // its rate, from the solver's velocities
  SolveResult result;                       // the position solve (then the velocity solve's failure)
  int rank = -1;                            // rank of Phi_q without drivers (when analysed)
  int mobility = -1;                        // coordinates - rank (when analysed)
  double sigma_min = -1;                    // SmallestSingularValue with L = mount distance (when asked)
  std::vector<std::string> stroke_faults;   // "joint 'loop2_slider': leg 412.0 mm at t = ... outside the stroke ..."
  KinematicState state;                     // the solution (positions and velocities)
};

struct RingRunOptions {
  bool analyze_mobility = false;   // AnalyzeMobility at every sample (sparse QR: slower)
  bool singular_values = false;    // dense SVD at every sample: for small models only
  bool stop_on_failure = true;     // stop at the first sample that does not converge
};

struct RingRun {
  std::vector<std::string> problems;  // the model's Validate() problems (e.g. a zero axis)
  std::vector<RingSample> samples;
  bool ok() const;                    // no problems, every sample converged, no stroke fault
};

// Solves the model along rib 0's drive, warm-starting each sample from the previous one (moved on
// by its velocity), and reads rib angles and slider positions and rates off the solution. Works for
// every topology; perturbed models too (a perturbed closed ring does not close: its samples report
// the solver's least-squares point with kDriverOutOfRange and the residual). Never throws.
RingRun RunSevenBar(const KinematicModel& model, const SevenBarParams& params,
                    const std::vector<RibDriveSample>& drive, const RingRunOptions& options = RingRunOptions());

// Smallest singular value of the Jacobian with drivers at a state (dense SVD), made dimensionless
// by a length L: length rows divided by L, translation columns multiplied by L (so a rotation of
// 1 rad and a translation of L weigh the same). Raw mm-and-radian singular values mix units: with
// L = 1 a well-conditioned loop can read 1e-4.
double SmallestSingularValue(const KinematicSolver& solver, const KinematicState& state, double t_s,
                             double length_scale_mm);

// Tolerance study of one set of perturbations: (i) the ring cut open at rib 0 (kOpenAtRib0), every
// rib's lag behind rib 0, and the closing gap at the cut (the closure's angle minus rib 0's, in
// degrees, and the distance between the two copies of rib 0's loop-(N-1) U centre, mm); (ii) the
// closed ring, which cannot close when perturbed: the solver's least-squares residual and the rib
// angles at that point. Maxima over the drive's samples.
struct ToleranceReport {
  std::vector<std::string> problems;
  std::vector<double> max_out_of_step_deg;  // per rib of the open ring, |rib k - rib 0| max over t
  double max_out_of_step_any_deg = 0;       // over ribs 1 ... N-1 of the open ring
  double max_closing_gap_deg = 0;           // |closure - rib 0|
  double max_closing_gap_mm = 0;            // U centre of loop N-1 on the closure vs on rib 0
  double max_closed_residual = 0;           // the closed ring's largest |Phi_i| at its least-squares point
  double max_closed_out_of_step_deg = 0;    // the closed ring's rib spread at that point
  SolveStatus closed_status = SolveStatus::kConverged;  // the worst sample's status
  RingRun open_run;
  RingRun closed_run;
};
ToleranceReport StudyTolerance(const SevenBarParams& params, const std::vector<JointPerturbation>& perturbations,
                               const std::vector<RibDriveSample>& drive);

}  // namespace unfurl
