// Newton-Raphson with rank-revealing linear algebra: dense complete orthogonal decomposition for
// small systems; for large ones a sparse QR picks independent rows once and a sparse LU, whose
// symbolic analysis is kept, factorises them every iteration. See docs/constraint-solver.md.
#include "mechanism/kinematic_solver.h"

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/SparseQR>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace unfurl {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// the residual must shrink at least this much per step for a reused factorisation to be kept
constexpr double kReuseContraction = 0.25;
// a row counts toward "the joints at fault" when its share is above this fraction of the largest
constexpr double kFaultShare = 1e-3;
// a stalled residual below this (mm) with a rank drop is a singular configuration, not infeasibility
constexpr double kSmallResidual = 1e-6;

std::string Format(const char* format, double a, double b) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

// worst first; shares equal to 9 digits keep the model's order, so ties do not depend on round-off
void SortByShare(const std::vector<double>& share, double largest, std::vector<int>* order) {
  auto key = [&](int j) { return std::round(share[j] / largest * 1e9); };
  std::stable_sort(order->begin(), order->end(), [&](int a, int b) { return key(a) > key(b); });
}

}  // namespace

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kNotConverged: return "not_converged";
    case SolveStatus::kSingular: return "singular";
    case SolveStatus::kDriverOutOfRange: return "driver_out_of_range";
    case SolveStatus::kCannotClose: return "cannot_close";
    case SolveStatus::kInvalidModel: return "invalid_model";
  }
  return "unknown";
}

// The factorisations of Phi_q and the index maps that let an iteration refill them in place.
struct KinematicSolver::Linear {
  bool dense = true;
  std::vector<double> values;  // Jacobian entries in ConstraintEquations order
  int rank = 0;
  bool valid = false;          // a factorisation is held (maybe of an older iterate)

  // dense path
  Eigen::MatrixXd J_dense;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;

  // sparse path: J (all rows) and J_sel (the independent rows chosen by sparse QR)
  SparseMatrix J;
  std::vector<int> value_index;      // entry k -> J.valuePtr() index
  bool selection_valid = false;
  std::vector<int> selected_rows;    // ascending
  SparseMatrix J_sel;
  std::vector<int> sel_value_index;  // entry k -> J_sel.valuePtr() index, or -1
  bool square = true;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
  Eigen::SimplicialLDLT<SparseMatrix> ldlt;  // J_sel J_sel^T for under-driven systems
  bool ldlt_analyzed = false;
  Eigen::VectorXd rhs_sel;
};

KinematicSolver::KinematicSolver(const KinematicModel& model, const SolverOptions& options)
    : model_(model), options_(options), problems_(model.Validate()), linear_(std::make_unique<Linear>()) {
  for (int d = 0; d < model_.driver_count(); ++d) profiles_.push_back(model_.driver(d).profile);
  if (!problems_.empty()) return;
  equations_ = std::make_unique<ConstraintEquations>(model_);
  Linear& L = *linear_;
  const int n = equations_->coordinates();
  const int m = equations_->rows();

  // scaling to one unit, mm: angle rows and rotation columns times a length of the model (the RMS
  // of its joint offsets), so that ranks, least squares and the merit do not depend on units
  double length = options_.length_scale_mm;
  if (!(length > 0)) {
    double sum = 0;
    int count = 0;
    for (const ConstraintBlock& block : equations_->blocks()) {
      for (const Eigen::Vector3d& offset : {block.s_A, block.s_B}) {
        if (offset.norm() > 0) {
          sum += offset.squaredNorm();
          ++count;
        }
      }
    }
    length = count > 0 ? std::sqrt(sum / count) : 1.0;
  }
  length_scale_mm_ = length;
  row_scale_ = Eigen::VectorXd::Ones(m);
  for (int i = 0; i < m; ++i) {
    if (equations_->blocks()[equations_->row_block()[i]].angular) row_scale_[i] = length;
  }
  col_scale_ = Eigen::VectorXd::Ones(n);
  for (int b = 0; b < model_.body_count(); ++b) {
    const int offset = equations_->BodyOffset(b);
    if (model_.body(b).kind == BodyKind::kSpatial) col_scale_.segment<3>(offset + 3).setConstant(1.0 / length);
    if (model_.body(b).kind == BodyKind::kPlanar) col_scale_[offset + 2] = 1.0 / length;
  }
  entry_scale_.resize(equations_->entry_count());
  for (int k = 0; k < equations_->entry_count(); ++k) {
    entry_scale_[k] = row_scale_[equations_->entry_row()[k]] * col_scale_[equations_->entry_col()[k]];
  }
  L.values.assign(equations_->entry_count(), 0.0);
  L.dense = n <= options_.dense_max_coordinates;
  if (L.dense) {
    L.J_dense = Eigen::MatrixXd::Zero(m, n);
    L.cod.setThreshold(options_.rank_tolerance);
    return;
  }
  // the sparse pattern once; each iteration writes values through value_index
  std::vector<Eigen::Triplet<double>> triplets;
  for (int k = 0; k < equations_->entry_count(); ++k) {
    triplets.emplace_back(equations_->entry_row()[k], equations_->entry_col()[k], 1.0);
  }
  L.J.resize(m, n);
  L.J.setFromTriplets(triplets.begin(), triplets.end());
  L.J.makeCompressed();
  L.value_index.resize(triplets.size());
  for (int k = 0; k < equations_->entry_count(); ++k) {
    L.value_index[k] =
        static_cast<int>(&L.J.coeffRef(equations_->entry_row()[k], equations_->entry_col()[k]) - L.J.valuePtr());
  }
}

KinematicSolver::~KinematicSolver() = default;

void KinematicSolver::SetDriverProfile(DriverIndex driver, const DriverProfile& profile) {
  profiles_[driver] = profile;
}

DriverValues KinematicSolver::DriversAt(double t_s) const {
  DriverValues values;
  for (const DriverProfile& profile : profiles_) {
    values.s.push_back(profile.ValueAt(t_s));
    values.s_dot.push_back(profile.RateAt(t_s));
    values.s_ddot.push_back(profile.AccelAt(t_s));
  }
  return values;
}

double KinematicSolver::MaxResidual(const Eigen::VectorXd& phi) const {
  return phi.size() == 0 ? 0.0 : phi.cwiseAbs().maxCoeff();
}

bool KinematicSolver::Converged(const Eigen::VectorXd& phi) const {
  const std::vector<ConstraintBlock>& blocks = equations_->blocks();
  const std::vector<int>& row_block = equations_->row_block();
  for (int i = 0; i < phi.size(); ++i) {
    const double tolerance = blocks[row_block[i]].angular ? options_.angle_tolerance : options_.length_tolerance_mm;
    if (!(std::abs(phi[i]) <= tolerance)) return false;  // NaN is not converged
  }
  return true;
}

bool KinematicSolver::Factorize(const KinematicState& q, const DriverValues& drivers) {
  Linear& L = *linear_;
  equations_->JacobianValues(q, drivers, L.values.data());
  for (size_t k = 0; k < L.values.size(); ++k) L.values[k] *= entry_scale_[k];
  const std::vector<int>& rows = equations_->entry_row();
  const std::vector<int>& cols = equations_->entry_col();
  if (L.dense) {
    L.J_dense.setZero();
    for (size_t k = 0; k < L.values.size(); ++k) L.J_dense(rows[k], cols[k]) = L.values[k];
    L.cod.compute(L.J_dense);
    L.rank = static_cast<int>(L.cod.rank());
    L.valid = true;
    return true;
  }
  double* J_values = L.J.valuePtr();
  for (size_t k = 0; k < L.values.size(); ++k) J_values[L.value_index[k]] = L.values[k];

  for (int attempt = 0; attempt < 2; ++attempt) {
    if (!L.selection_valid) {
      // rank-revealing sparse QR of J^T: its leading columns (rows of J) are independent
      const int m = equations_->rows();
      SparseMatrix Jt = L.J.transpose();
      Eigen::SparseQR<SparseMatrix, Eigen::COLAMDOrdering<int>> qr;
      double max_norm = 0;
      for (int c = 0; c < Jt.cols(); ++c) max_norm = std::max(max_norm, Jt.col(c).norm());
      qr.setPivotThreshold(options_.rank_tolerance * std::max(max_norm, 1.0));
      qr.compute(Jt);
      if (qr.info() != Eigen::Success) {
        L.valid = false;
        return false;
      }
      L.rank = static_cast<int>(qr.rank());
      L.selected_rows.assign(qr.colsPermutation().indices().data(),
                             qr.colsPermutation().indices().data() + L.rank);
      std::sort(L.selected_rows.begin(), L.selected_rows.end());
      std::vector<int> row_to_sel(m, -1);
      for (int i = 0; i < L.rank; ++i) row_to_sel[L.selected_rows[i]] = i;
      std::vector<Eigen::Triplet<double>> triplets;
      for (size_t k = 0; k < rows.size(); ++k) {
        if (row_to_sel[rows[k]] >= 0) triplets.emplace_back(row_to_sel[rows[k]], cols[k], 1.0);
      }
      L.J_sel.resize(L.rank, equations_->coordinates());
      L.J_sel.setFromTriplets(triplets.begin(), triplets.end());
      L.J_sel.makeCompressed();
      L.sel_value_index.assign(rows.size(), -1);
      for (size_t k = 0; k < rows.size(); ++k) {
        if (row_to_sel[rows[k]] >= 0) {
          L.sel_value_index[k] =
              static_cast<int>(&L.J_sel.coeffRef(row_to_sel[rows[k]], cols[k]) - L.J_sel.valuePtr());
        }
      }
      L.square = L.rank == equations_->coordinates();
      if (L.square) L.lu.analyzePattern(L.J_sel);
      L.ldlt_analyzed = false;
      L.selection_valid = true;
      L.rhs_sel.resize(L.rank);
      attempt = 1;  // a fresh selection gets no second try
    }
    double* sel_values = L.J_sel.valuePtr();
    for (size_t k = 0; k < L.values.size(); ++k) {
      if (L.sel_value_index[k] >= 0) sel_values[L.sel_value_index[k]] = L.values[k];
    }
    bool ok = false;
    if (L.square) {
      L.lu.factorize(L.J_sel);
      ok = L.lu.info() == Eigen::Success;
    } else {
      const SparseMatrix JJt = L.J_sel * L.J_sel.transpose();
      if (!L.ldlt_analyzed) {
        L.ldlt.analyzePattern(JJt);
        L.ldlt_analyzed = true;
      }
      L.ldlt.factorize(JJt);
      ok = L.ldlt.info() == Eigen::Success;
    }
    if (ok) {
      L.valid = true;
      return true;
    }
    // the rows chosen at another configuration are dependent here: choose again
    L.selection_valid = false;
  }
  L.valid = false;
  return false;
}

void KinematicSolver::SolveLinear(const Eigen::VectorXd& rhs, Eigen::VectorXd* x) {
  // the factorisations are of D_r J D_c: solve D_r J D_c y = D_r rhs, then x = D_c y
  Linear& L = *linear_;
  if (L.dense) {
    const Eigen::VectorXd scaled_rhs = row_scale_.cwiseProduct(rhs);
    *x = col_scale_.cwiseProduct(L.cod.solve(scaled_rhs));
    return;
  }
  for (int i = 0; i < L.rank; ++i) L.rhs_sel[i] = row_scale_[L.selected_rows[i]] * rhs[L.selected_rows[i]];
  if (L.square) {
    *x = L.lu.solve(L.rhs_sel);
  } else {
    const Eigen::VectorXd y = L.ldlt.solve(L.rhs_sel);
    *x = L.J_sel.transpose() * y;
  }
  *x = x->cwiseProduct(col_scale_);
}

void KinematicSolver::Orthonormalize(KinematicState* state) const {
  for (int b = 0; b < model_.body_count(); ++b) {
    if (model_.body(b).kind != BodyKind::kSpatial) continue;
    const Eigen::Quaterniond quaternion(state->R_WB[b]);
    state->R_WB[b] = quaternion.normalized().toRotationMatrix();
  }
}

std::vector<std::string> KinematicSolver::JointsByResidual(const Eigen::VectorXd& phi) const {
  // each joint's share: the largest scaled |Phi_i| over its rows (driver rows count for the driven joint)
  std::vector<double> share(model_.joint_count(), 0.0);
  const std::vector<ConstraintBlock>& blocks = equations_->blocks();
  const std::vector<int>& row_block = equations_->row_block();
  for (int i = 0; i < phi.size(); ++i) {
    const int j = blocks[row_block[i]].joint;
    share[j] = std::max(share[j], std::isfinite(phi[i]) ? std::abs(row_scale_[i] * phi[i]) : HUGE_VAL);
  }
  const double largest = share.empty() ? 0.0 : *std::max_element(share.begin(), share.end());
  std::vector<int> order;
  for (int j = 0; j < model_.joint_count(); ++j) {
    if (largest > 0 && share[j] >= kFaultShare * largest) order.push_back(j);
  }
  SortByShare(share, largest, &order);
  std::vector<std::string> names;
  for (int j : order) names.push_back(model_.joint(j).name);
  return names;
}

std::vector<std::string> KinematicSolver::JointsInLeftNullSpace(const KinematicState& q,
                                                                const DriverValues& drivers,
                                                                bool with_drivers, double tolerance,
                                                                int* rank) const {
  const int n = equations_->coordinates();
  const int m = with_drivers ? equations_->rows() : equations_->constraint_rows();
  std::vector<double> values(equations_->entry_count());
  equations_->JacobianValues(q, drivers, values.data());
  for (size_t k = 0; k < values.size(); ++k) values[k] *= entry_scale_[k];
  const std::vector<int>& rows = equations_->entry_row();
  const std::vector<int>& cols = equations_->entry_col();
  // weight of each row in the left null space {y : J^T y = 0}
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(m);
  if (n <= options_.dense_max_coordinates) {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
    for (size_t k = 0; k < values.size(); ++k) {
      if (rows[k] < m) J(rows[k], cols[k]) = values[k];
    }
    if (m == 0) {
      *rank = 0;
      return {};
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU);
    const Eigen::VectorXd sigma = svd.singularValues();
    const double threshold = tolerance * std::max(sigma.size() > 0 ? sigma[0] : 0.0, 1e-300);
    int r = 0;
    while (r < sigma.size() && sigma[r] > threshold) ++r;
    *rank = r;
    for (int i = r; i < m; ++i) weight += svd.matrixU().col(i).cwiseAbs2();
  } else {
    std::vector<Eigen::Triplet<double>> triplets;
    for (size_t k = 0; k < values.size(); ++k) {
      if (rows[k] < m) triplets.emplace_back(cols[k], rows[k], values[k]);
    }
    SparseMatrix Jt(n, m);
    Jt.setFromTriplets(triplets.begin(), triplets.end());
    Jt.makeCompressed();
    double max_norm = 0;
    for (int c = 0; c < Jt.cols(); ++c) max_norm = std::max(max_norm, Jt.col(c).norm());
    Eigen::SparseQR<SparseMatrix, Eigen::COLAMDOrdering<int>> qr;
    qr.setPivotThreshold(tolerance * std::max(max_norm, 1.0));
    qr.compute(Jt);
    const int r = static_cast<int>(qr.rank());
    *rank = r;
    if (r < m) {
      // J^T P = Q [R11 R12; 0 0]: each dead column d gives y = P [-R11^-1 R12 e_d; e_d], J^T y = 0
      const SparseMatrix R = qr.matrixR();
      const SparseMatrix R11 = R.topLeftCorner(r, r);
      const Eigen::VectorXi& perm = qr.colsPermutation().indices();
      for (int d = r; d < m; ++d) {
        const Eigen::VectorXd r12 = R.block(0, d, r, 1);
        const Eigen::VectorXd z = R11.triangularView<Eigen::Upper>().solve(r12);
        const double norm2 = z.squaredNorm() + 1.0;
        for (int i = 0; i < r; ++i) weight[perm[i]] += z[i] * z[i] / norm2;
        weight[perm[d]] += 1.0 / norm2;
      }
    }
  }
  std::vector<double> share(model_.joint_count(), 0.0);
  const std::vector<ConstraintBlock>& blocks = equations_->blocks();
  const std::vector<int>& row_block = equations_->row_block();
  for (int i = 0; i < m; ++i) {
    const int j = blocks[row_block[i]].joint;
    share[j] = std::max(share[j], weight[i]);
  }
  const double largest = share.empty() ? 0.0 : *std::max_element(share.begin(), share.end());
  std::vector<int> order;
  for (int j = 0; j < model_.joint_count(); ++j) {
    // shares are squared components of unit null vectors; 1e-12 keeps round-off out
    if (largest > 0 && share[j] >= 1e-12 && share[j] >= kFaultShare * kFaultShare * largest) order.push_back(j);
  }
  SortByShare(share, largest, &order);
  std::vector<std::string> names;
  for (int j : order) names.push_back(model_.joint(j).name);
  return names;
}

SolveResult KinematicSolver::SolvePosition(double t_s, KinematicState* state) {
  SolveResult result;
  if (!problems_.empty()) {
    result.status = SolveStatus::kInvalidModel;
    result.detail = problems_.front();
    return result;
  }
  Linear& L = *linear_;
  const DriverValues drivers = DriversAt(t_s);
  const int m = equations_->rows();
  Eigen::VectorXd phi(m), phi_trial(m), step;
  equations_->Residual(*state, drivers, &phi);
  double norm = row_scale_.cwiseProduct(phi).norm();  // the merit, in mm
  bool fresh = false;  // the factorisation is of the current iterate
  KinematicState trial = *state;
  int it = 0;
  for (; it < options_.max_iterations; ++it) {
    if (Converged(phi)) break;
    if (!options_.reuse_factorization && !fresh) L.valid = false;
    if (!L.valid) {
      if (!Factorize(*state, drivers)) break;
      fresh = true;
    }
    // Newton step, then halve it until the residual falls (a reused factorisation must contract)
    SolveLinear(-phi, &step);
    double alpha = 1.0;
    bool accepted = false;
    for (int backtrack = 0; backtrack <= options_.max_backtracks; ++backtrack) {
      trial.p_WB_mm = state->p_WB_mm;
      trial.R_WB = state->R_WB;
      trial.angle_rad = state->angle_rad;
      const Eigen::VectorXd scaled = alpha * step;
      RetractState(model_, scaled, &trial);
      equations_->Residual(trial, drivers, &phi_trial);
      const double trial_norm = row_scale_.cwiseProduct(phi_trial).norm();
      const bool enough = fresh ? trial_norm < norm : trial_norm < kReuseContraction * norm;
      if (enough && std::isfinite(trial_norm)) {
        accepted = true;
        norm = trial_norm;
        break;
      }
      if (!fresh) break;  // refactorise before shortening a step from an old Jacobian
      alpha *= 0.5;
    }
    if (!accepted && !fresh) {
      L.valid = false;
      --it;  // the retry at a fresh Jacobian is the same iteration
      continue;
    }
    if (!accepted) {
      break;
    }
    std::swap(state->p_WB_mm, trial.p_WB_mm);
    std::swap(state->R_WB, trial.R_WB);
    std::swap(state->angle_rad, trial.angle_rad);
    phi.swap(phi_trial);
    fresh = false;
  }
  // Newton failed: Levenberg-Marquardt to the nearest least-squares point, where the residual
  // that is left shows which equations conflict (or to a solution Newton's steps overshot)
  int lm_iterations = 0;
  bool stationary = false;
  if (!Converged(phi)) {
    stationary = LeastSquares(drivers, state, &phi, &lm_iterations);
    norm = row_scale_.cwiseProduct(phi).norm();
  }
  result.iterations = it + lm_iterations;
  result.residual_norm = MaxResidual(phi);
  result.rank = -1;
  if (Converged(phi)) {
    Orthonormalize(state);
    result.status = SolveStatus::kConverged;
    // the first converged configuration fixes the reference rank (and, sparse, the row selection)
    if (reference_rank_ < 0 || (!L.dense && L.rank < reference_rank_)) {
      L.selection_valid = false;
      if (Factorize(*state, drivers)) reference_rank_ = L.rank;
    }
    result.rank = L.valid ? L.rank : -1;
    return result;
  }

  // classify the failure at the last iterate
  // rank to the strict tolerance for the report; to the loose one to call a configuration singular,
  // since Newton never reaches a singular point exactly: it creeps toward it, the Jacobian nearly
  // but not numerically rank-deficient
  int rank_now = 0, rank_loose = 0;
  JointsInLeftNullSpace(*state, drivers, true, options_.rank_tolerance, &rank_now);
  const std::vector<std::string> null_joints =
      JointsInLeftNullSpace(*state, drivers, true, options_.singular_tolerance, &rank_loose);
  result.rank = rank_now;
  const int expected_rank = reference_rank_ >= 0 ? reference_rank_ : equations_->coordinates();
  const bool rank_drop = rank_loose < expected_rank;
  const std::string where = Format("at t = %.6g s (largest residual %.3g)", t_s, result.residual_norm);
  if (rank_drop && result.residual_norm < kSmallResidual) {
    // Newton creeps toward a solution where the Jacobian loses rank
    result.status = SolveStatus::kSingular;
    result.joints_at_fault = null_joints;
    result.detail = "singular configuration " + where;
  } else if (stationary || rank_drop) {
    // a least-squares point with residual left (or creeping toward one, the Jacobian losing rank
    // there): the equations conflict, and the rows in the left null space are the conflict
    const bool driven = model_.driver_count() > 0;
    result.status = driven ? SolveStatus::kDriverOutOfRange : SolveStatus::kCannotClose;
    // at a least-squares point the residual lies in the left null space: its rows are the conflict
    result.joints_at_fault = stationary || null_joints.empty() ? JointsByResidual(phi) : null_joints;
    std::string names;
    for (int d = 0; d < model_.driver_count(); ++d) names += (d > 0 ? ", '" : "'") + model_.driver(d).name + "'";
    result.detail = driven ? "driver " + names + " out of range " + where + ": the joints cannot all close"
                           : "the joints cannot all close " + where;
  } else {
    result.status = SolveStatus::kNotConverged;
    result.joints_at_fault = JointsByResidual(phi);
    result.detail = Format("no convergence in %g iterations at t = %.6g s", result.iterations, t_s) +
                    Format(" (largest residual %.3g)", result.residual_norm, 0.0);
  }
  if (!result.joints_at_fault.empty()) {
    std::string list;
    for (const std::string& name : result.joints_at_fault) list += (list.empty() ? "" : ", ") + name;
    result.detail += " (joints " + list + ")";
  }
  L.valid = false;
  return result;
}

bool KinematicSolver::LeastSquares(const DriverValues& drivers, KinematicState* state, Eigen::VectorXd* phi,
                                   int* iterations) {
  // minimise |D_r Phi|^2 over y = D_c^-1 dq: (J_s^T J_s + mu I) y = -J_s^T D_r Phi, J_s = D_r J D_c
  const int n = equations_->coordinates();
  std::vector<double> values(equations_->entry_count());
  std::vector<Eigen::Triplet<double>> triplets(values.size());
  SparseMatrix J_s(equations_->rows(), n);
  Eigen::VectorXd phi_trial(equations_->rows());
  KinematicState trial = *state;
  double merit = row_scale_.cwiseProduct(*phi).squaredNorm();
  double mu = -1;
  for (*iterations = 0; *iterations < options_.max_least_squares_iterations; ++*iterations) {
    if (Converged(*phi)) return false;
    equations_->JacobianValues(*state, drivers, values.data());
    for (size_t k = 0; k < values.size(); ++k) {
      triplets[k] = Eigen::Triplet<double>(equations_->entry_row()[k], equations_->entry_col()[k],
                                           values[k] * entry_scale_[k]);
    }
    J_s.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::VectorXd scaled_phi = row_scale_.cwiseProduct(*phi);
    const Eigen::VectorXd gradient = J_s.transpose() * scaled_phi;
    const SparseMatrix JtJ = J_s.transpose() * J_s;
    double largest = 0;
    for (int i = 0; i < n; ++i) largest = std::max(largest, JtJ.coeff(i, i));
    // stationary: the residual is orthogonal to every direction the joints can move in
    if (gradient.norm() <= 1e-10 * std::sqrt(largest) * std::sqrt(merit)) return true;
    if (mu < 0) mu = 1e-3 * largest;
    bool accepted = false;
    while (!accepted && mu <= 1e12 * std::max(largest, 1e-300)) {
      SparseMatrix A = JtJ;
      for (int i = 0; i < n; ++i) A.coeffRef(i, i) += mu;
      Eigen::VectorXd y;
      if (n <= options_.dense_max_coordinates) {
        y = Eigen::MatrixXd(A).ldlt().solve(-gradient);
      } else {
        Eigen::SimplicialLDLT<SparseMatrix> ldlt(A);
        y = ldlt.solve(-gradient);
      }
      trial.p_WB_mm = state->p_WB_mm;
      trial.R_WB = state->R_WB;
      trial.angle_rad = state->angle_rad;
      const Eigen::VectorXd step = col_scale_.cwiseProduct(y);
      RetractState(model_, step, &trial);
      equations_->Residual(trial, drivers, &phi_trial);
      const double trial_merit = row_scale_.cwiseProduct(phi_trial).squaredNorm();
      if (std::isfinite(trial_merit) && trial_merit < merit) {
        accepted = true;
        // no measurable progress left: a least-squares point
        const bool flat = merit - trial_merit <= 1e-14 * merit;
        std::swap(state->p_WB_mm, trial.p_WB_mm);
        std::swap(state->R_WB, trial.R_WB);
        std::swap(state->angle_rad, trial.angle_rad);
        phi->swap(phi_trial);
        merit = trial_merit;
        mu = std::max(mu / 3.0, 1e-12 * largest);
        if (flat) return true;
      } else {
        mu *= 4.0;
      }
    }
    if (!accepted) return true;  // no step of any length lowers the residual
  }
  return false;
}

// Velocities from Phi_q v = -Phi_t, or accelerations from Phi_q a = gamma (which needs v): one
// linear solve with the position's Jacobian. A rank below the assembled configuration's is a
// singular configuration, reported with the joints in the Jacobian's left null space.
SolveResult KinematicSolver::SolveRates(double t_s, KinematicState* state, bool acceleration) {
  const std::string what = acceleration ? "acceleration" : "velocity";
  SolveResult result;
  if (!problems_.empty()) {
    result.status = SolveStatus::kInvalidModel;
    result.detail = problems_.front();
    return result;
  }
  const DriverValues drivers = DriversAt(t_s);
  if (!Factorize(*state, drivers)) {
    result.status = SolveStatus::kSingular;
    result.detail = what + ": the Jacobian cannot be factorised";
    return result;
  }
  result.rank = linear_->rank;
  Eigen::VectorXd rhs(equations_->rows());
  if (acceleration) {
    equations_->Gamma(*state, drivers, &rhs);
  } else {
    equations_->TimeDerivative(*state, drivers, &rhs);
    rhs = -rhs;
  }
  Eigen::VectorXd x;
  SolveLinear(rhs, &x);
  (acceleration ? state->a : state->v) = x;
  if (reference_rank_ >= 0 && linear_->rank < reference_rank_) {
    result.status = SolveStatus::kSingular;
    int rank = 0;
    result.joints_at_fault = JointsInLeftNullSpace(*state, drivers, true, options_.singular_tolerance, &rank);
    result.detail = what + ": singular configuration";
  }
  return result;
}

SolveResult KinematicSolver::SolveVelocity(double t_s, KinematicState* state) {
  return SolveRates(t_s, state, false);
}

SolveResult KinematicSolver::SolveAcceleration(double t_s, KinematicState* state) {
  return SolveRates(t_s, state, true);
}

SolveResult KinematicSolver::Solve(double t_s, KinematicState* state) {
  const SolveResult position = SolvePosition(t_s, state);
  if (!position.ok()) return position;
  const SolveResult velocity = SolveVelocity(t_s, state);
  if (!velocity.ok()) return velocity;
  SolveResult acceleration = SolveAcceleration(t_s, state);
  if (!acceleration.ok()) return acceleration;
  acceleration.iterations = position.iterations;
  acceleration.residual_norm = position.residual_norm;
  return acceleration;
}

MobilityReport KinematicSolver::AnalyzeMobility(const KinematicState& state, double t_s) const {
  MobilityReport report;
  if (!problems_.empty()) return report;
  const DriverValues drivers = DriversAt(t_s);
  report.coordinates = equations_->coordinates();
  report.constraint_rows = equations_->constraint_rows();
  report.driver_rows = equations_->rows() - equations_->constraint_rows();
  report.redundant_joints =
      JointsInLeftNullSpace(state, drivers, false, options_.rank_tolerance, &report.rank_without_drivers);
  JointsInLeftNullSpace(state, drivers, true, options_.rank_tolerance, &report.rank_with_drivers);
  report.mobility = report.coordinates - report.rank_without_drivers;
  report.mobility_with_drivers = report.coordinates - report.rank_with_drivers;
  report.redundant_constraints = report.constraint_rows - report.rank_without_drivers;
  report.kutzbach = model_.KutzbachMobility();
  return report;
}

Eigen::VectorXd KinematicSolver::Residual(const KinematicState& state, double t_s) const {
  Eigen::VectorXd phi(equations_->rows());
  equations_->Residual(state, DriversAt(t_s), &phi);
  return phi;
}

Eigen::SparseMatrix<double> KinematicSolver::Jacobian(const KinematicState& state, double t_s) const {
  std::vector<double> values(equations_->entry_count());
  equations_->JacobianValues(state, DriversAt(t_s), values.data());
  std::vector<Eigen::Triplet<double>> triplets;
  for (size_t k = 0; k < values.size(); ++k) {
    triplets.emplace_back(equations_->entry_row()[k], equations_->entry_col()[k], values[k]);
  }
  SparseMatrix J(equations_->rows(), equations_->coordinates());
  J.setFromTriplets(triplets.begin(), triplets.end());
  return J;
}

Eigen::VectorXd KinematicSolver::TimeDerivative(const KinematicState& state, double t_s) const {
  Eigen::VectorXd phi_t(equations_->rows());
  equations_->TimeDerivative(state, DriversAt(t_s), &phi_t);
  return phi_t;
}

Eigen::VectorXd KinematicSolver::Gamma(const KinematicState& state, double t_s) const {
  Eigen::VectorXd gamma(equations_->rows());
  equations_->Gamma(state, DriversAt(t_s), &gamma);
  return gamma;
}

}  // namespace unfurl
