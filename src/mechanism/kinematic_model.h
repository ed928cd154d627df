// The input of the general constraint solver: named bodies (spatial or planar) with guessed poses,
// joints between two bodies with a frame on each, and drivers on joint coordinates. Plain data,
// Eigen only; the equations are in constraint_equations.h and the solver in kinematic_solver.h.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace unfurl {

using BodyIndex = int;
using JointIndex = int;
using DriverIndex = int;

// Body 0 of every model: the world W, fixed, named "ground". A ground pose is the identity.
constexpr BodyIndex kGroundBody = 0;

enum class BodyKind {
  kGround,   // 0 coordinates
  kSpatial,  // 6 coordinates: p_WB (mm) and a rotation; increments are world-frame rotation vectors
  kPlanar,   // 3 coordinates: x_mm, y_mm, angle_rad in the world x-y plane (rotation about +z)
};

struct BodySpec {
  std::string name;
  BodyKind kind = BodyKind::kSpatial;
  // the initial guess (and the solver's first warm start). A planar body's guess must lie in the
  // world x-y plane: translation z = 0 and a rotation about z only.
  Eigen::Isometry3d X_WB_guess = Eigen::Isometry3d::Identity();
};

// Joint kinds. Between two spatial bodies (or a spatial body and ground) a joint is spatial; between
// two planar bodies (or a planar body and ground) it is planar. Spherical joints are spatial only.
enum class JointKind {
  kRevolute,   // M turns about axis_F relative to F; coordinate: the angle (rad)
  kPrismatic,  // M slides along axis_F relative to F, no relative rotation; coordinate: mm
  kSpherical,  // the origins of F and M coincide
  kFixed,      // F and M coincide
};

// A joint connects frame F on body A (pose X_AF) to frame M on body B (pose X_BM). At coordinate zero
// F and M coincide; axis_F is expressed in F (and, because they coincide at zero, also in M). For a
// planar joint, F and M must be planar frames (z = 0, rotation about z), a revolute's axis is +z or
// -z (the sign sets the coordinate's sense) and a prismatic's axis lies in the plane.
struct JointSpec {
  std::string name;
  JointKind kind = JointKind::kRevolute;
  std::string body_a;  // a body's name
  std::string body_b;
  Eigen::Isometry3d X_AF = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_BM = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_F = Eigen::Vector3d::UnitZ();  // need not be unit; must not be zero
};

// A driver's joint coordinate as a function of time: s(t) = value + rate (t - t0) + accel (t - t0)^2 / 2,
// in rad, rad/s, rad/s^2 for a revolute and mm, mm/s, mm/s^2 for a prismatic. Callers that have their
// own function of time set {value, rate, accel} before each solve with t = t0.
struct DriverProfile {
  double value = 0;
  double rate = 0;
  double accel = 0;
  double t0_s = 0;

  double ValueAt(double t_s) const {
    const double dt = t_s - t0_s;
    return value + rate * dt + 0.5 * accel * dt * dt;
  }
  double RateAt(double t_s) const { return rate + accel * (t_s - t0_s); }
  double AccelAt(double) const { return accel; }
};

struct DriverSpec {
  std::string name;
  std::string joint;  // a revolute or prismatic joint's name
  DriverProfile profile;
};

// Positions, velocities and accelerations of every body. Index b is the model's body b (0: ground).
// v and a are in the solver's coordinate layout (KinematicModel::CoordinateOffset): per spatial body
// (v_WB mm/s, w_WB rad/s) or (a_WB, alpha_WB), both in the world frame; per planar body
// (x_dot, y_dot, angle_dot) or their second derivatives.
struct KinematicState {
  std::vector<Eigen::Vector3d> p_WB_mm;
  std::vector<Eigen::Matrix3d> R_WB;
  std::vector<double> angle_rad;  // planar bodies: R_WB = Rz(angle_rad); others 0
  Eigen::VectorXd v;
  Eigen::VectorXd a;

  Eigen::Isometry3d X_WB(BodyIndex body) const;
  // the world point of p_BQ (mm, in body B's frame)
  Eigen::Vector3d PointInWorld(BodyIndex body, const Eigen::Vector3d& p_BQ) const;
};

class KinematicModel {
 public:
  KinematicModel();  // holds the ground body only

  // Each returns the new body's index. Names should be unique and non-empty (Validate() says so).
  BodyIndex AddSpatialBody(const std::string& name, const Eigen::Isometry3d& X_WB_guess);
  // (x_mm, y_mm, angle_rad): the body's frame origin and its rotation about +z in the world x-y plane
  BodyIndex AddPlanarBody(const std::string& name, double x_mm, double y_mm, double angle_rad);
  JointIndex AddJoint(const JointSpec& joint);
  // A joint whose frames F and M both sit at p_WJ with the world's orientation, computed from the
  // bodies' guessed poses, so the guess is at coordinate zero; axis_W is expressed in the world.
  // Convenient when the guess is an assembled configuration (rings, test doubles). Unknown body
  // names are kept and reported by Validate().
  JointIndex AddJointAtWorld(const std::string& name, JointKind kind, const std::string& body_a,
                             const std::string& body_b, const Eigen::Vector3d& p_WJ_mm,
                             const Eigen::Vector3d& axis_W);
  DriverIndex AddDriver(const std::string& name, const std::string& joint, const DriverProfile& profile);

  // Problems with the model, one sentence each naming the body, joint or driver ("joint 'p4': axis is
  // zero"); empty when the solver can use it. Never throws.
  std::vector<std::string> Validate() const;

  int body_count() const { return static_cast<int>(bodies_.size()); }
  int joint_count() const { return static_cast<int>(joints_.size()); }
  int driver_count() const { return static_cast<int>(drivers_.size()); }
  const BodySpec& body(BodyIndex b) const { return bodies_[b]; }
  const JointSpec& joint(JointIndex j) const { return joints_[j]; }
  const DriverSpec& driver(DriverIndex d) const { return drivers_[d]; }
  BodySpec& mutable_body(BodyIndex b) { return bodies_[b]; }
  JointSpec& mutable_joint(JointIndex j) { return joints_[j]; }
  DriverSpec& mutable_driver(DriverIndex d) { return drivers_[d]; }

  // -1 when there is no such name
  BodyIndex FindBody(const std::string& name) const;
  JointIndex FindJoint(const std::string& name) const;
  DriverIndex FindDriver(const std::string& name) const;

  // coordinates of a body: 0 ground, 3 planar, 6 spatial; the offset of its first coordinate
  int BodyCoordinates(BodyIndex b) const;
  int CoordinateOffset(BodyIndex b) const;
  int coordinate_count() const;
  // true when the joint joins planar bodies (or a planar body and ground); precondition: valid names
  bool IsPlanarJoint(JointIndex j) const;
  // constraint equations a joint imposes: spatial R 5, P 5, S 3, F 6; planar R 2, P 2, F 3
  int JointConstraintCount(JointIndex j) const;
  // Grubler/Kutzbach count: sum of body coordinates minus sum of joint constraints (drivers not
  // counted). For a planar model it is 3 (n - 1) - sum (3 - f_i), for a spatial one 6 (n - 1) -
  // sum (6 - f_i). Precondition: Validate() is empty.
  int KutzbachMobility() const;

  // The guessed poses as a state, with zero velocities and accelerations.
  KinematicState InitialState() const;

 private:
  std::vector<BodySpec> bodies_;
  std::vector<JointSpec> joints_;
  std::vector<DriverSpec> drivers_;
};

// Moves every body by delta (solver coordinate layout): positions add, spatial rotations compose
// R_WB <- exp([delta_w]x) R_WB, planar angles add. Precondition: delta has coordinate_count() rows.
void RetractState(const KinematicModel& model, const Eigen::VectorXd& delta, KinematicState* state);

}  // namespace unfurl
