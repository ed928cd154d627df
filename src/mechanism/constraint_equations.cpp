// Constraint rows per joint type, their analytic Jacobian, Phi_t and gamma
// (derivations in docs/constraint-solver.md).
#include "mechanism/constraint_equations.h"

#include <cmath>

namespace unfurl {

namespace {

// Rotation increments are world-frame: R <- exp([dw]x) R, so d(R c) = dw x (R c) and
// d(p + R s) = dp - [R s]x dw. Planar: d(R(angle) s) = dangle * S R s with S the +90 deg turn.
Eigen::Vector2d Perp(const Eigen::Vector2d& x) { return Eigen::Vector2d(-x.y(), x.x()); }

// A body's pose and rates as the rows need them.
struct BodyView {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  // planar: (x_dot, y_dot, 0)
  Eigen::Vector3d w = Eigen::Vector3d::Zero();  // planar: (0, 0, angle_dot)
  double angle = 0;
};

// unit vectors u, w with (u, w, axis) right-handed and orthonormal
void Basis(const Eigen::Vector3d& axis, Eigen::Vector3d* u, Eigen::Vector3d* w) {
  const Eigen::Vector3d a = axis.normalized();
  const Eigen::Vector3d trial = std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *u = (trial - a * a.dot(trial)).normalized();
  *w = a.cross(*u);
}

double PlanarAngleOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

ConstraintEquations::ConstraintEquations(const KinematicModel& model) {
  // coordinate layout
  for (int b = 0; b < model.body_count(); ++b) {
    offset_.push_back(coordinates_);
    dof_.push_back(model.BodyCoordinates(b));
    kind_.push_back(model.body(b).kind);
    coordinates_ += dof_.back();
  }

  // joint rows
  for (int j = 0; j < model.joint_count(); ++j) {
    const JointSpec& spec = model.joint(j);
    ConstraintBlock base;
    base.joint = j;
    base.body_a = model.FindBody(spec.body_a);
    base.body_b = model.FindBody(spec.body_b);
    base.s_A = spec.X_AF.translation();
    base.s_B = spec.X_BM.translation();
    const Eigen::Matrix3d R_AF = spec.X_AF.linear();
    const Eigen::Matrix3d R_BM = spec.X_BM.linear();
    const Eigen::Vector3d axis = spec.axis_F.normalized();
    Eigen::Vector3d u, w;
    Basis(axis, &u, &w);
    if (model.IsPlanarJoint(j)) {
      if (spec.kind == JointKind::kRevolute || spec.kind == JointKind::kFixed) {
        ConstraintBlock point = base;
        point.primitive = ConstraintPrimitive::kPlanarPoint;
        point.rows = 2;
        AddBlock(point);
      }
      if (spec.kind == JointKind::kPrismatic || spec.kind == JointKind::kFixed) {
        ConstraintBlock angle = base;
        angle.primitive = ConstraintPrimitive::kPlanarAngle;
        angle.angular = true;
        angle.offset = PlanarAngleOf(R_AF) - PlanarAngleOf(R_BM);
        AddBlock(angle);
      }
      if (spec.kind == JointKind::kPrismatic) {
        // no motion across the axis: the in-plane normal of axis_F
        ConstraintBlock across = base;
        across.primitive = ConstraintPrimitive::kPlanarOffsetAlong;
        const Eigen::Vector3d a_A = R_AF * axis;
        across.c_A = Eigen::Vector3d(-a_A.y(), a_A.x(), 0.0).normalized();
        AddBlock(across);
      }
      continue;
    }
    // spatial joints: basis (u, w, a) of F on A and of M on B
    const Eigen::Vector3d u_A = R_AF * u, w_A = R_AF * w;
    const Eigen::Vector3d w_B = R_BM * w, a_B = R_BM * axis;
    auto perpendicular = [&](const Eigen::Vector3d& c_A, const Eigen::Vector3d& c_B) {
      ConstraintBlock block = base;
      block.primitive = ConstraintPrimitive::kPerpendicular;
      block.angular = true;
      block.c_A = c_A;
      block.c_B = c_B;
      AddBlock(block);
    };
    auto along = [&](const Eigen::Vector3d& c_A) {
      ConstraintBlock block = base;
      block.primitive = ConstraintPrimitive::kOffsetAlong;
      block.c_A = c_A;
      AddBlock(block);
    };
    auto point = [&]() {
      ConstraintBlock block = base;
      block.primitive = ConstraintPrimitive::kPoint;
      block.rows = 3;
      AddBlock(block);
    };
    switch (spec.kind) {
      case JointKind::kRevolute:
        point();
        perpendicular(u_A, a_B);
        perpendicular(w_A, a_B);
        break;
      case JointKind::kPrismatic:
        perpendicular(u_A, w_B);  // no turn about the axis
        perpendicular(u_A, a_B);  // axes parallel
        perpendicular(w_A, a_B);
        along(u_A);               // no offset across the axis
        along(w_A);
        break;
      case JointKind::kSpherical:
        point();
        break;
      case JointKind::kFixed: {
        const Eigen::Vector3d x_A = R_AF.col(0), y_A = R_AF.col(1), z_A = R_AF.col(2);
        const Eigen::Vector3d x_B = R_BM.col(0), y_B = R_BM.col(1), z_B = R_BM.col(2);
        point();
        perpendicular(x_A, y_B);
        perpendicular(y_A, z_B);
        perpendicular(z_A, x_B);
        break;
      }
    }
  }
  constraint_rows_ = rows_;

  // driver rows: the joint's coordinate equals s(t)
  for (int d = 0; d < model.driver_count(); ++d) {
    const JointIndex j = model.FindJoint(model.driver(d).joint);
    const JointSpec& spec = model.joint(j);
    ConstraintBlock block;
    block.joint = j;
    block.driver = d;
    block.body_a = model.FindBody(spec.body_a);
    block.body_b = model.FindBody(spec.body_b);
    block.s_A = spec.X_AF.translation();
    block.s_B = spec.X_BM.translation();
    const Eigen::Matrix3d R_AF = spec.X_AF.linear();
    const Eigen::Matrix3d R_BM = spec.X_BM.linear();
    const Eigen::Vector3d axis = spec.axis_F.normalized();
    const bool revolute = spec.kind == JointKind::kRevolute;
    if (model.IsPlanarJoint(j)) {
      if (revolute) {
        block.primitive = ConstraintPrimitive::kPlanarAngle;
        block.angular = true;
        block.sign = axis.z() > 0 ? 1.0 : -1.0;
        block.offset = block.sign * (PlanarAngleOf(R_AF) - PlanarAngleOf(R_BM));
      } else {
        block.primitive = ConstraintPrimitive::kPlanarOffsetAlong;
        block.c_A = R_AF * axis;
      }
    } else if (revolute) {
      Eigen::Vector3d u, w;
      Basis(axis, &u, &w);
      block.primitive = ConstraintPrimitive::kRevoluteAngle;
      block.angular = true;
      block.c_A = R_AF * u;
      block.w_A = R_AF * w;
      block.c_B = R_BM * u;
    } else {
      block.primitive = ConstraintPrimitive::kOffsetAlong;
      block.c_A = R_AF * axis;
    }
    AddBlock(block);
  }
}

void ConstraintEquations::AddBlock(ConstraintBlock block) {
  block.row = rows_;
  const int cols_a = dof_[block.body_a];
  const int cols_b = dof_[block.body_b];
  block_entry_.push_back(entry_count());
  for (int r = 0; r < block.rows; ++r) {
    row_block_.push_back(static_cast<int>(blocks_.size()));
    for (int c = 0; c < cols_a; ++c) {
      entry_row_.push_back(rows_ + r);
      entry_col_.push_back(offset_[block.body_a] + c);
    }
    for (int c = 0; c < cols_b; ++c) {
      entry_row_.push_back(rows_ + r);
      entry_col_.push_back(offset_[block.body_b] + c);
    }
  }
  rows_ += block.rows;
  blocks_.push_back(block);
}

namespace {

BodyView View(const KinematicState& q, BodyIndex b, BodyKind kind, int offset) {
  BodyView view;
  view.p = q.p_WB_mm[b];
  view.R = q.R_WB[b];
  view.angle = q.angle_rad[b];
  if (kind == BodyKind::kSpatial) {
    view.v = q.v.segment<3>(offset);
    view.w = q.v.segment<3>(offset + 3);
  } else if (kind == BodyKind::kPlanar) {
    view.v = Eigen::Vector3d(q.v[offset], q.v[offset + 1], 0.0);
    view.w = Eigen::Vector3d(0.0, 0.0, q.v[offset + 2]);
  }
  return view;
}

// Writes one row's local Jacobian: A's columns then B's. For a spatial body the columns are
// (dp, dw) = 6, for a planar body (dx, dy, dangle) = 3, for ground none.
struct RowWriter {
  double* out;
  int cols_a, cols_b;
  void Spatial(const Eigen::Vector3d& dp_a, const Eigen::Vector3d& dw_a, const Eigen::Vector3d& dp_b,
               const Eigen::Vector3d& dw_b) {
    if (cols_a == 6) {
      for (int i = 0; i < 3; ++i) *out++ = dp_a[i];
      for (int i = 0; i < 3; ++i) *out++ = dw_a[i];
    }
    if (cols_b == 6) {
      for (int i = 0; i < 3; ++i) *out++ = dp_b[i];
      for (int i = 0; i < 3; ++i) *out++ = dw_b[i];
    }
  }
  void Planar(const Eigen::Vector2d& dp_a, double da_a, const Eigen::Vector2d& dp_b, double da_b) {
    if (cols_a == 3) {
      *out++ = dp_a.x();
      *out++ = dp_a.y();
      *out++ = da_a;
    }
    if (cols_b == 3) {
      *out++ = dp_b.x();
      *out++ = dp_b.y();
      *out++ = da_b;
    }
  }
};

double DriverS(const ConstraintBlock& block, const DriverValues& drivers) {
  return block.driver >= 0 ? drivers.s[block.driver] : 0.0;
}

}  // namespace

void ConstraintEquations::Residual(const KinematicState& q, const DriverValues& drivers,
                                   Eigen::VectorXd* phi) const {
  for (const ConstraintBlock& block : blocks_) {
    const Eigen::Vector3d& p_A = q.p_WB_mm[block.body_a];
    const Eigen::Vector3d& p_B = q.p_WB_mm[block.body_b];
    const Eigen::Matrix3d& R_A = q.R_WB[block.body_a];
    const Eigen::Matrix3d& R_B = q.R_WB[block.body_b];
    const double s = DriverS(block, drivers);
    switch (block.primitive) {
      case ConstraintPrimitive::kPoint: {
        const Eigen::Vector3d d = p_B + R_B * block.s_B - p_A - R_A * block.s_A;
        phi->segment<3>(block.row) = d;
        break;
      }
      case ConstraintPrimitive::kPerpendicular:
        (*phi)[block.row] = (R_A * block.c_A).dot(R_B * block.c_B);
        break;
      case ConstraintPrimitive::kOffsetAlong: {
        const Eigen::Vector3d d = p_B + R_B * block.s_B - p_A - R_A * block.s_A;
        (*phi)[block.row] = (R_A * block.c_A).dot(d) - s;
        break;
      }
      case ConstraintPrimitive::kRevoluteAngle: {
        const Eigen::Vector3d c = std::cos(s) * block.w_A - std::sin(s) * block.c_A;
        (*phi)[block.row] = (R_A * c).dot(R_B * block.c_B);
        break;
      }
      case ConstraintPrimitive::kPlanarPoint: {
        const Eigen::Vector3d d = p_B + R_B * block.s_B - p_A - R_A * block.s_A;
        phi->segment<2>(block.row) = d.head<2>();
        break;
      }
      case ConstraintPrimitive::kPlanarAngle:
        (*phi)[block.row] =
            block.sign * (q.angle_rad[block.body_b] - q.angle_rad[block.body_a]) - block.offset - s;
        break;
      case ConstraintPrimitive::kPlanarOffsetAlong: {
        const Eigen::Vector3d d = p_B + R_B * block.s_B - p_A - R_A * block.s_A;
        (*phi)[block.row] = (R_A * block.c_A).head<2>().dot(d.head<2>()) - s;
        break;
      }
    }
  }
}

void ConstraintEquations::JacobianValues(const KinematicState& q, const DriverValues& drivers,
                                         double* values) const {
  for (size_t k = 0; k < blocks_.size(); ++k) {
    const ConstraintBlock& block = blocks_[k];
    RowWriter writer{values + block_entry_[k], dof_[block.body_a], dof_[block.body_b]};
    const Eigen::Vector3d& p_A = q.p_WB_mm[block.body_a];
    const Eigen::Vector3d& p_B = q.p_WB_mm[block.body_b];
    const Eigen::Matrix3d& R_A = q.R_WB[block.body_a];
    const Eigen::Matrix3d& R_B = q.R_WB[block.body_b];
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    switch (block.primitive) {
      case ConstraintPrimitive::kPoint: {
        // d(r_B - r_A) = dp_B - rho_B x ... : row i of [-I, [rho_A]x] and [I, -[rho_B]x]
        const Eigen::Vector3d rho_A = R_A * block.s_A;
        const Eigen::Vector3d rho_B = R_B * block.s_B;
        for (int i = 0; i < 3; ++i) {
          const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
          // e . (rho_A x dw) = dw . (e x rho_A)
          writer.Spatial(-e, e.cross(rho_A), e, -e.cross(rho_B));
        }
        break;
      }
      case ConstraintPrimitive::kPerpendicular:
      case ConstraintPrimitive::kRevoluteAngle: {
        Eigen::Vector3d c_A = block.c_A;
        if (block.primitive == ConstraintPrimitive::kRevoluteAngle) {
          const double s = DriverS(block, drivers);
          c_A = std::cos(s) * block.w_A - std::sin(s) * block.c_A;
        }
        const Eigen::Vector3d a = R_A * c_A;
        const Eigen::Vector3d b = R_B * block.c_B;
        const Eigen::Vector3d axb = a.cross(b);
        writer.Spatial(zero, axb, zero, -axb);
        break;
      }
      case ConstraintPrimitive::kOffsetAlong: {
        const Eigen::Vector3d rho_A = R_A * block.s_A;
        const Eigen::Vector3d rho_B = R_B * block.s_B;
        const Eigen::Vector3d d = p_B + rho_B - p_A - rho_A;
        const Eigen::Vector3d a = R_A * block.c_A;
        writer.Spatial(-a, a.cross(d + rho_A), a, rho_B.cross(a));
        break;
      }
      case ConstraintPrimitive::kPlanarPoint: {
        const Eigen::Vector2d rho_A = (R_A * block.s_A).head<2>();
        const Eigen::Vector2d rho_B = (R_B * block.s_B).head<2>();
        const Eigen::Vector2d S_rho_A = Perp(rho_A);
        const Eigen::Vector2d S_rho_B = Perp(rho_B);
        writer.Planar(Eigen::Vector2d(-1, 0), -S_rho_A.x(), Eigen::Vector2d(1, 0), S_rho_B.x());
        writer.Planar(Eigen::Vector2d(0, -1), -S_rho_A.y(), Eigen::Vector2d(0, 1), S_rho_B.y());
        break;
      }
      case ConstraintPrimitive::kPlanarAngle:
        writer.Planar(Eigen::Vector2d::Zero(), -block.sign, Eigen::Vector2d::Zero(), block.sign);
        break;
      case ConstraintPrimitive::kPlanarOffsetAlong: {
        const Eigen::Vector2d rho_A = (R_A * block.s_A).head<2>();
        const Eigen::Vector2d rho_B = (R_B * block.s_B).head<2>();
        const Eigen::Vector2d d = (p_B - p_A).head<2>() + rho_B - rho_A;
        const Eigen::Vector2d n = (R_A * block.c_A).head<2>();
        writer.Planar(-n, Perp(n).dot(d + rho_A), n, n.dot(Perp(rho_B)));
        break;
      }
    }
  }
}

void ConstraintEquations::TimeDerivative(const KinematicState& q, const DriverValues& drivers,
                                         Eigen::VectorXd* phi_t) const {
  phi_t->setZero(rows_);
  for (int k = static_cast<int>(blocks_.size()) - 1; k >= 0 && blocks_[k].driver >= 0; --k) {
    const ConstraintBlock& block = blocks_[k];
    const double s = drivers.s[block.driver];
    const double s_dot = drivers.s_dot[block.driver];
    if (block.primitive == ConstraintPrimitive::kRevoluteAngle) {
      // d/ds (R_A c(s)) . b with c'(s) = -sin s w_A - cos s u_A
      const Eigen::Vector3d c_s = -std::sin(s) * block.w_A - std::cos(s) * block.c_A;
      (*phi_t)[block.row] = (q.R_WB[block.body_a] * c_s).dot(q.R_WB[block.body_b] * block.c_B) * s_dot;
    } else {
      (*phi_t)[block.row] = -s_dot;
    }
  }
}

void ConstraintEquations::Gamma(const KinematicState& q, const DriverValues& drivers,
                                Eigen::VectorXd* gamma) const {
  for (const ConstraintBlock& block : blocks_) {
    const BodyView A = View(q, block.body_a, kind_[block.body_a], offset_[block.body_a]);
    const BodyView B = View(q, block.body_b, kind_[block.body_b], offset_[block.body_b]);
    const double s = DriverS(block, drivers);
    const double s_dot = block.driver >= 0 ? drivers.s_dot[block.driver] : 0.0;
    const double s_ddot = block.driver >= 0 ? drivers.s_ddot[block.driver] : 0.0;
    // every gamma below is minus the part of Phi_ddot that does not multiply an acceleration
    switch (block.primitive) {
      case ConstraintPrimitive::kPoint: {
        const Eigen::Vector3d rho_A = A.R * block.s_A;
        const Eigen::Vector3d rho_B = B.R * block.s_B;
        const Eigen::Vector3d quad = B.w.cross(B.w.cross(rho_B)) - A.w.cross(A.w.cross(rho_A));
        gamma->segment<3>(block.row) = -quad;
        break;
      }
      case ConstraintPrimitive::kPerpendicular: {
        const Eigen::Vector3d a = A.R * block.c_A;
        const Eigen::Vector3d b = B.R * block.c_B;
        const double quad = A.w.cross(A.w.cross(a)).dot(b) + 2.0 * A.w.cross(a).dot(B.w.cross(b)) +
                            a.dot(B.w.cross(B.w.cross(b)));
        (*gamma)[block.row] = -quad;
        break;
      }
      case ConstraintPrimitive::kRevoluteAngle: {
        // a = R_A c(s) depends on time through s: its derivative a' = R_A c'(s), c'' = -c
        const Eigen::Vector3d a = A.R * (std::cos(s) * block.w_A - std::sin(s) * block.c_A);
        const Eigen::Vector3d a_s = A.R * (-std::sin(s) * block.w_A - std::cos(s) * block.c_A);
        const Eigen::Vector3d b = B.R * block.c_B;
        const Eigen::Vector3d b_dot = B.w.cross(b);
        const double quad = A.w.cross(A.w.cross(a)).dot(b) + 2.0 * A.w.cross(a).dot(b_dot) +
                            a.dot(B.w.cross(b_dot)) + 2.0 * s_dot * A.w.cross(a_s).dot(b) +
                            2.0 * s_dot * a_s.dot(b_dot) + s_ddot * a_s.dot(b) - s_dot * s_dot * a.dot(b);
        (*gamma)[block.row] = -quad;
        break;
      }
      case ConstraintPrimitive::kOffsetAlong: {
        const Eigen::Vector3d rho_A = A.R * block.s_A;
        const Eigen::Vector3d rho_B = B.R * block.s_B;
        const Eigen::Vector3d d = B.p + rho_B - A.p - rho_A;
        const Eigen::Vector3d d_dot = B.v + B.w.cross(rho_B) - A.v - A.w.cross(rho_A);
        const Eigen::Vector3d a = A.R * block.c_A;
        const double quad = A.w.cross(A.w.cross(a)).dot(d) + 2.0 * A.w.cross(a).dot(d_dot) +
                            a.dot(B.w.cross(B.w.cross(rho_B)) - A.w.cross(A.w.cross(rho_A)));
        (*gamma)[block.row] = -quad + s_ddot;
        break;
      }
      case ConstraintPrimitive::kPlanarPoint: {
        const Eigen::Vector2d rho_A = (A.R * block.s_A).head<2>();
        const Eigen::Vector2d rho_B = (B.R * block.s_B).head<2>();
        const Eigen::Vector2d quad = -B.w.z() * B.w.z() * rho_B + A.w.z() * A.w.z() * rho_A;
        gamma->segment<2>(block.row) = -quad;
        break;
      }
      case ConstraintPrimitive::kPlanarAngle:
        (*gamma)[block.row] = s_ddot;
        break;
      case ConstraintPrimitive::kPlanarOffsetAlong: {
        const double wa = A.w.z(), wb = B.w.z();
        const Eigen::Vector2d rho_A = (A.R * block.s_A).head<2>();
        const Eigen::Vector2d rho_B = (B.R * block.s_B).head<2>();
        const Eigen::Vector2d d = (B.p - A.p).head<2>() + rho_B - rho_A;
        const Eigen::Vector2d d_dot = (B.v - A.v).head<2>() + wb * Perp(rho_B) - wa * Perp(rho_A);
        const Eigen::Vector2d n = (A.R * block.c_A).head<2>();
        const double quad = -wa * wa * n.dot(d) + 2.0 * wa * Perp(n).dot(d_dot) +
                            n.dot(-wb * wb * rho_B + wa * wa * rho_A);
        (*gamma)[block.row] = -quad + s_ddot;
        break;
      }
    }
  }
}

}  // namespace unfurl
