// Model building, validation and the Grubler/Kutzbach count of the general constraint solver.
#include "mechanism/kinematic_model.h"

#include <cmath>
#include <set>

namespace unfurl {

namespace {

constexpr double kZeroAxis = 1e-12;
constexpr double kPlanarTolerance = 1e-9;

// true when X is a frame of the x-y plane: z translation 0, rotation about z only
bool IsPlanarFrame(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return std::abs(X.translation().z()) < kPlanarTolerance && std::abs(R(2, 2) - 1.0) < kPlanarTolerance &&
         std::abs(R(0, 2)) < kPlanarTolerance && std::abs(R(1, 2)) < kPlanarTolerance;
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

}  // namespace

Eigen::Isometry3d KinematicState::X_WB(BodyIndex body) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_WB[body];
  X.translation() = p_WB_mm[body];
  return X;
}

Eigen::Vector3d KinematicState::PointInWorld(BodyIndex body, const Eigen::Vector3d& p_BQ) const {
  return p_WB_mm[body] + R_WB[body] * p_BQ;
}

KinematicModel::KinematicModel() {
  BodySpec ground;
  ground.name = "ground";
  ground.kind = BodyKind::kGround;
  bodies_.push_back(ground);
}

BodyIndex KinematicModel::AddSpatialBody(const std::string& name, const Eigen::Isometry3d& X_WB_guess) {
  BodySpec body;
  body.name = name;
  body.kind = BodyKind::kSpatial;
  body.X_WB_guess = X_WB_guess;
  bodies_.push_back(body);
  return body_count() - 1;
}

BodyIndex KinematicModel::AddPlanarBody(const std::string& name, double x_mm, double y_mm,
                                        double angle_rad) {
  BodySpec body;
  body.name = name;
  body.kind = BodyKind::kPlanar;
  body.X_WB_guess = Eigen::Isometry3d::Identity();
  body.X_WB_guess.linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  body.X_WB_guess.translation() = Eigen::Vector3d(x_mm, y_mm, 0.0);
  bodies_.push_back(body);
  return body_count() - 1;
}

JointIndex KinematicModel::AddJoint(const JointSpec& joint) {
  joints_.push_back(joint);
  return joint_count() - 1;
}

JointIndex KinematicModel::AddJointAtWorld(const std::string& name, JointKind kind,
                                           const std::string& body_a, const std::string& body_b,
                                           const Eigen::Vector3d& p_WJ_mm, const Eigen::Vector3d& axis_W) {
  JointSpec joint;
  joint.name = name;
  joint.kind = kind;
  joint.body_a = body_a;
  joint.body_b = body_b;
  joint.axis_F = axis_W;
  Eigen::Isometry3d X_WJ = Eigen::Isometry3d::Identity();
  X_WJ.translation() = p_WJ_mm;
  const BodyIndex a = FindBody(body_a);
  const BodyIndex b = FindBody(body_b);
  if (a >= 0) joint.X_AF = bodies_[a].X_WB_guess.inverse() * X_WJ;
  if (b >= 0) joint.X_BM = bodies_[b].X_WB_guess.inverse() * X_WJ;
  // F has the world's orientation, so axis_F = axis_W; X_AF and X_BM absorb the bodies' rotations
  return AddJoint(joint);
}

DriverIndex KinematicModel::AddDriver(const std::string& name, const std::string& joint,
                                      const DriverProfile& profile) {
  drivers_.push_back(DriverSpec{name, joint, profile});
  return driver_count() - 1;
}

BodyIndex KinematicModel::FindBody(const std::string& name) const {
  for (int b = 0; b < body_count(); ++b) {
    if (bodies_[b].name == name) return b;
  }
  return -1;
}

JointIndex KinematicModel::FindJoint(const std::string& name) const {
  for (int j = 0; j < joint_count(); ++j) {
    if (joints_[j].name == name) return j;
  }
  return -1;
}

DriverIndex KinematicModel::FindDriver(const std::string& name) const {
  for (int d = 0; d < driver_count(); ++d) {
    if (drivers_[d].name == name) return d;
  }
  return -1;
}

int KinematicModel::BodyCoordinates(BodyIndex b) const {
  switch (bodies_[b].kind) {
    case BodyKind::kGround: return 0;
    case BodyKind::kPlanar: return 3;
    case BodyKind::kSpatial: return 6;
  }
  return 0;
}

int KinematicModel::CoordinateOffset(BodyIndex b) const {
  int offset = 0;
  for (int i = 0; i < b; ++i) offset += BodyCoordinates(i);
  return offset;
}

int KinematicModel::coordinate_count() const { return CoordinateOffset(body_count()); }

bool KinematicModel::IsPlanarJoint(JointIndex j) const {
  const BodyIndex a = FindBody(joints_[j].body_a);
  const BodyIndex b = FindBody(joints_[j].body_b);
  return bodies_[a].kind == BodyKind::kPlanar || bodies_[b].kind == BodyKind::kPlanar;
}

int KinematicModel::JointConstraintCount(JointIndex j) const {
  const bool planar = IsPlanarJoint(j);
  switch (joints_[j].kind) {
    case JointKind::kRevolute: return planar ? 2 : 5;
    case JointKind::kPrismatic: return planar ? 2 : 5;
    case JointKind::kSpherical: return 3;
    case JointKind::kFixed: return planar ? 3 : 6;
  }
  return 0;
}

int KinematicModel::KutzbachMobility() const {
  int mobility = coordinate_count();
  for (int j = 0; j < joint_count(); ++j) mobility -= JointConstraintCount(j);
  return mobility;
}

std::vector<std::string> KinematicModel::Validate() const {
  std::vector<std::string> problems;
  // names: non-empty and unique within bodies, joints and drivers
  std::set<std::string> seen;
  for (int b = 0; b < body_count(); ++b) {
    const BodySpec& body = bodies_[b];
    if (body.name.empty()) problems.push_back("body " + std::to_string(b) + ": has no name");
    if (!seen.insert(body.name).second) problems.push_back("body " + Quote(body.name) + ": duplicate name");
    if (b > 0 && body.kind == BodyKind::kGround) {
      problems.push_back("body " + Quote(body.name) + ": only body 0 may be ground");
    }
    if (body.kind == BodyKind::kPlanar && !IsPlanarFrame(body.X_WB_guess)) {
      problems.push_back("body " + Quote(body.name) + ": planar body's guess leaves the x-y plane");
    }
  }
  seen.clear();
  for (int j = 0; j < joint_count(); ++j) {
    const JointSpec& joint = joints_[j];
    const std::string who = "joint " + Quote(joint.name);
    if (joint.name.empty()) problems.push_back("joint " + std::to_string(j) + ": has no name");
    if (!seen.insert(joint.name).second) problems.push_back(who + ": duplicate name");
    const BodyIndex a = FindBody(joint.body_a);
    const BodyIndex b = FindBody(joint.body_b);
    if (a < 0) problems.push_back(who + ": names unknown body " + Quote(joint.body_a));
    if (b < 0) problems.push_back(who + ": names unknown body " + Quote(joint.body_b));
    if (a < 0 || b < 0) continue;
    if (a == b) {
      problems.push_back(who + ": joins body " + Quote(joint.body_a) + " to itself");
      continue;
    }
    const BodyKind ka = bodies_[a].kind;
    const BodyKind kb = bodies_[b].kind;
    if ((ka == BodyKind::kPlanar && kb == BodyKind::kSpatial) ||
        (ka == BodyKind::kSpatial && kb == BodyKind::kPlanar)) {
      problems.push_back(who + ": joins planar body and spatial body (" + Quote(joint.body_a) + ", " +
                         Quote(joint.body_b) + ")");
      continue;
    }
    const bool has_axis = joint.kind == JointKind::kRevolute || joint.kind == JointKind::kPrismatic;
    if (has_axis && !(joint.axis_F.norm() > kZeroAxis)) {
      problems.push_back(who + ": axis is zero");
      continue;
    }
    if (!joint.X_AF.matrix().allFinite() || !joint.X_BM.matrix().allFinite()) {
      problems.push_back(who + ": frame is not finite");
      continue;
    }
    if (IsPlanarJoint(j)) {
      if (!IsPlanarFrame(joint.X_AF) || !IsPlanarFrame(joint.X_BM)) {
        problems.push_back(who + ": planar joint's frames leave the x-y plane");
      }
      const Eigen::Vector3d axis = joint.axis_F.normalized();
      if (joint.kind == JointKind::kSpherical) {
        problems.push_back(who + ": spherical joint between planar bodies");
      } else if (joint.kind == JointKind::kRevolute && std::abs(std::abs(axis.z()) - 1.0) > kPlanarTolerance) {
        problems.push_back(who + ": planar revolute's axis must be +z or -z");
      } else if (joint.kind == JointKind::kPrismatic && std::abs(axis.z()) > kPlanarTolerance) {
        problems.push_back(who + ": planar prismatic's axis must lie in the x-y plane");
      }
    }
  }
  seen.clear();
  std::set<JointIndex> driven;
  for (int d = 0; d < driver_count(); ++d) {
    const DriverSpec& driver = drivers_[d];
    const std::string who = "driver " + Quote(driver.name);
    if (!seen.insert(driver.name).second) problems.push_back(who + ": duplicate name");
    const JointIndex j = FindJoint(driver.joint);
    if (j < 0) {
      problems.push_back(who + ": names unknown joint " + Quote(driver.joint));
      continue;
    }
    const JointKind kind = joints_[j].kind;
    if (kind != JointKind::kRevolute && kind != JointKind::kPrismatic) {
      problems.push_back(who + ": joint " + Quote(driver.joint) + " has no coordinate to drive");
    }
    if (!driven.insert(j).second) problems.push_back(who + ": joint " + Quote(driver.joint) + " is driven twice");
    const DriverProfile& p = driver.profile;
    if (!std::isfinite(p.value) || !std::isfinite(p.rate) || !std::isfinite(p.accel) || !std::isfinite(p.t0_s)) {
      problems.push_back(who + ": profile is not finite");
    }
  }
  return problems;
}

KinematicState KinematicModel::InitialState() const {
  KinematicState state;
  for (const BodySpec& body : bodies_) {
    state.p_WB_mm.push_back(body.X_WB_guess.translation());
    state.R_WB.push_back(body.X_WB_guess.linear());
    const Eigen::Matrix3d& R = body.X_WB_guess.linear();
    state.angle_rad.push_back(body.kind == BodyKind::kPlanar ? std::atan2(R(1, 0), R(0, 0)) : 0.0);
  }
  state.p_WB_mm[kGroundBody].setZero();
  state.R_WB[kGroundBody].setIdentity();
  state.v = Eigen::VectorXd::Zero(coordinate_count());
  state.a = Eigen::VectorXd::Zero(coordinate_count());
  return state;
}

void RetractState(const KinematicModel& model, const Eigen::VectorXd& delta, KinematicState* state) {
  int offset = 0;
  for (int b = 0; b < model.body_count(); ++b) {
    switch (model.body(b).kind) {
      case BodyKind::kGround:
        break;
      case BodyKind::kPlanar: {
        state->p_WB_mm[b].x() += delta[offset];
        state->p_WB_mm[b].y() += delta[offset + 1];
        state->angle_rad[b] += delta[offset + 2];
        state->R_WB[b] = Eigen::AngleAxisd(state->angle_rad[b], Eigen::Vector3d::UnitZ()).toRotationMatrix();
        offset += 3;
        break;
      }
      case BodyKind::kSpatial: {
        state->p_WB_mm[b] += delta.segment<3>(offset);
        const Eigen::Vector3d w = delta.segment<3>(offset + 3);
        const double angle = w.norm();
        if (angle > 0.0) {
          const Eigen::Matrix3d R_step = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
          state->R_WB[b] = R_step * state->R_WB[b];
        }
        offset += 6;
        break;
      }
    }
  }
}

}  // namespace unfurl
