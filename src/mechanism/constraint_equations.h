// The constraint equations Phi(q, t) = 0 of a KinematicModel, compiled into primitive row blocks
// (Haug's point, dot-1 and dot-2 constraints and their planar forms) with the analytic Jacobian
// Phi_q, Phi_t and the acceleration right-hand side gamma. Formulation: docs/constraint-solver.md.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mechanism/kinematic_model.h"

namespace unfurl {

enum class ConstraintPrimitive {
  kPoint,            // 3 rows, mm: r_M - r_F = 0, r = p_WB + R_WB s_B
  kPerpendicular,    // 1 row: (R_WA c_A) . (R_WB c_B) = 0                       (dot-1)
  kOffsetAlong,      // 1 row, mm: (R_WA c_A) . (r_M - r_F) - s(t) = 0           (dot-2)
  kRevoluteAngle,    // 1 row: (R_WA (cos s w_A - sin s u_A)) . (R_WB u_B) = sin(theta - s)
  kPlanarPoint,      // 2 rows, mm: r_M - r_F = 0 in the plane
  kPlanarAngle,      // 1 row, rad: sign (angle_B - angle_A) - offset - s(t) = 0
  kPlanarOffsetAlong,// 1 row, mm: (R(angle_A) c_A) . (r_M - r_F) - s(t) = 0
};

// One block of consecutive rows, between bodies A and B. For driver rows, s(t) comes from the driver.
struct ConstraintBlock {
  ConstraintPrimitive primitive = ConstraintPrimitive::kPoint;
  JointIndex joint = -1;    // the model joint the rows belong to (a driver's joint for driver rows)
  DriverIndex driver = -1;  // >= 0 for a driver's row
  BodyIndex body_a = 0;
  BodyIndex body_b = 0;
  int row = 0;   // first row in Phi
  int rows = 1;
  bool angular = false;     // rows measure an angle or a cosine (dimensionless), not a length
  Eigen::Vector3d c_A = Eigen::Vector3d::Zero();  // direction on A, in A's frame (u_A for kRevoluteAngle)
  Eigen::Vector3d w_A = Eigen::Vector3d::Zero();  // kRevoluteAngle: w_A = a_A x u_A
  Eigen::Vector3d c_B = Eigen::Vector3d::Zero();  // direction on B, in B's frame
  Eigen::Vector3d s_A = Eigen::Vector3d::Zero();  // p_AF, mm
  Eigen::Vector3d s_B = Eigen::Vector3d::Zero();  // p_BM, mm
  double sign = 1.0;
  double offset = 0.0;
};

// The drivers' values at one instant: s, s_dot, s_ddot per driver.
struct DriverValues {
  std::vector<double> s, s_dot, s_ddot;
};

class ConstraintEquations {
 public:
  // Precondition: model.Validate() is empty.
  explicit ConstraintEquations(const KinematicModel& model);

  int rows() const { return rows_; }
  int constraint_rows() const { return constraint_rows_; }  // joint rows; driver rows follow them
  int coordinates() const { return coordinates_; }
  const std::vector<ConstraintBlock>& blocks() const { return blocks_; }
  // block index of each row
  const std::vector<int>& row_block() const { return row_block_; }
  int BodyOffset(BodyIndex b) const { return offset_[b]; }
  int BodyCoordinates(BodyIndex b) const { return dof_[b]; }

  // The Jacobian's sparsity: entry k sits at (entry_row()[k], entry_col()[k]); JacobianValues writes
  // the values in this order. Every entry is written, none twice.
  const std::vector<int>& entry_row() const { return entry_row_; }
  const std::vector<int>& entry_col() const { return entry_col_; }
  int entry_count() const { return static_cast<int>(entry_row_.size()); }

  // Phi(q, t): joint rows (mm or dimensionless) then driver rows. phi must have rows() rows.
  void Residual(const KinematicState& q, const DriverValues& drivers, Eigen::VectorXd* phi) const;
  // Phi_q at (q, t), as entry_count() values, with respect to the retraction's increments.
  void JacobianValues(const KinematicState& q, const DriverValues& drivers, double* values) const;
  // Phi_t, the partial derivative in time at fixed q (non-zero only in driver rows).
  void TimeDerivative(const KinematicState& q, const DriverValues& drivers, Eigen::VectorXd* phi_t) const;
  // gamma = -(Phi_q q_dot)_q q_dot - 2 Phi_qt q_dot - Phi_tt, with q_dot = q.v; Phi_q q_ddot = gamma.
  void Gamma(const KinematicState& q, const DriverValues& drivers, Eigen::VectorXd* gamma) const;

 private:
  void AddBlock(ConstraintBlock block);

  std::vector<ConstraintBlock> blocks_;
  std::vector<int> row_block_;
  std::vector<int> block_entry_;  // first Jacobian entry of each block
  std::vector<int> entry_row_, entry_col_;
  std::vector<int> offset_, dof_;
  std::vector<BodyKind> kind_;
  int rows_ = 0;
  int constraint_rows_ = 0;
  int coordinates_ = 0;
};

}  // namespace unfurl
