// The general kinematic constraint solver: Newton-Raphson positions, velocities and accelerations
// from the linear systems, rank-revealing handling of redundant constraints, mobility by rank next
// to the Grubler/Kutzbach count. Outcomes are values naming the joints at fault, never exceptions.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

#include "mechanism/constraint_equations.h"
#include "mechanism/kinematic_model.h"

namespace unfurl {

enum class SolveStatus {
  kConverged,
  kNotConverged,      // the iteration limit was reached while the residual was still falling
  kSingular,          // the Jacobian lost rank (a toggle or dead point): the joints at fault span it
  kDriverOutOfRange,  // the drivers' values cannot be met: Newton stalls at a least-squares point
  kCannotClose,       // as kDriverOutOfRange, for a model without drivers (assembly fails)
  kInvalidModel,      // model.Validate() reported problems; see KinematicSolver::problems()
};

const char* ToString(SolveStatus status);

struct SolveResult {
  SolveStatus status = SolveStatus::kConverged;
  int iterations = 0;
  double residual_norm = 0;  // max |Phi_i| over all rows (mm for length rows, 1 for angle rows)
  int rank = 0;              // rank of Phi_q (with drivers) where the solver computed it, else -1
  // For a failure, the joints to blame, worst first (a driver's row counts for its joint): for
  // kDriverOutOfRange, kCannotClose and kNotConverged those whose rows carry the largest residual;
  // for kSingular those whose rows take part in the Jacobian's left null space.
  std::vector<std::string> joints_at_fault;
  std::string detail;  // one line for a person
  bool ok() const { return status == SolveStatus::kConverged; }
};

// Mobility of a model at a configuration: the Jacobian's rank next to the Grubler/Kutzbach count.
struct MobilityReport {
  int coordinates = 0;           // sum of body coordinates (3 planar, 6 spatial)
  int constraint_rows = 0;       // joint equations
  int driver_rows = 0;
  int rank_without_drivers = 0;  // rank of the joints' Phi_q
  int rank_with_drivers = 0;     // rank of [Phi_q joints; Phi_q drivers]
  int mobility = 0;              // coordinates - rank_without_drivers: the true degrees of freedom
  int mobility_with_drivers = 0; // coordinates - rank_with_drivers: 0 for a fully driven mechanism
  int redundant_constraints = 0; // constraint_rows - rank_without_drivers
  int kutzbach = 0;              // coordinates - constraint_rows (Grubler/Kutzbach)
  std::vector<std::string> redundant_joints;  // joints whose rows take part in a redundancy
};

struct SolverOptions {
  int max_iterations = 40;
  double length_tolerance_mm = 1e-10;  // |Phi_i| for length rows at convergence
  double angle_tolerance = 1e-12;      // |Phi_i| for angle and cosine rows at convergence
  // a pivot below rank_tolerance * the largest pivot counts as zero in the rank-revealing factorisations
  double rank_tolerance = 1e-9;
  // after a failed solve, a Jacobian whose rank to this looser tolerance is below the reference rank
  // (with a small residual) makes the outcome kSingular
  double singular_tolerance = 1e-4;
  // systems with at most this many coordinates use dense factorisations, larger ones sparse
  int dense_max_coordinates = 64;
  int max_backtracks = 16;
  // after Newton fails, at most this many Levenberg-Marquardt steps toward a least-squares point
  int max_least_squares_iterations = 200;
  // the length (mm) that makes angle rows and rotation coordinates commensurate with lengths in the
  // rank decisions, least-squares steps and merit; 0: the RMS of the model's joint offsets
  double length_scale_mm = 0;
  // keep the last factorisation (from an earlier iterate or frame) while each step shrinks the
  // residual at least 4-fold (simplified Newton), refactorising otherwise; the converged residual
  // is evaluated exactly either way, so accuracy is the same and only the step count changes
  bool reuse_factorization = true;
};

class KinematicSolver {
 public:
  // The model is copied. If model.Validate() reports problems, every solve returns kInvalidModel.
  explicit KinematicSolver(const KinematicModel& model, const SolverOptions& options = SolverOptions());
  ~KinematicSolver();
  KinematicSolver(const KinematicSolver&) = delete;
  KinematicSolver& operator=(const KinematicSolver&) = delete;

  const KinematicModel& model() const { return model_; }
  const std::vector<std::string>& problems() const { return problems_; }
  const ConstraintEquations& equations() const { return *equations_; }
  double length_scale_mm() const { return length_scale_mm_; }
  KinematicState InitialState() const { return model_.InitialState(); }

  // The driver's function of time; starts as the model's profile.
  void SetDriverProfile(DriverIndex driver, const DriverProfile& profile);
  const DriverProfile& driver_profile(DriverIndex driver) const { return profiles_[driver]; }

  // Newton-Raphson on Phi(q, t) = 0 from *state (the warm start), which holds the result on return
  // (on failure: the last iterate, never NaN). Lengths mm, angles rad, t in s.
  SolveResult SolvePosition(double t_s, KinematicState* state);
  // state->v from Phi_q v = -Phi_t at the state's positions (minimum-norm where not unique).
  SolveResult SolveVelocity(double t_s, KinematicState* state);
  // state->a from Phi_q a = gamma at the state's positions and velocities.
  SolveResult SolveAcceleration(double t_s, KinematicState* state);
  // positions, then velocities, then accelerations; the first failure is returned
  SolveResult Solve(double t_s, KinematicState* state);

  // Rank of Phi_q with and without drivers at *state, with the Kutzbach count and redundant joints.
  MobilityReport AnalyzeMobility(const KinematicState& state, double t_s) const;

  // The equations at (state, t), for tests and diagnostics.
  Eigen::VectorXd Residual(const KinematicState& state, double t_s) const;
  Eigen::SparseMatrix<double> Jacobian(const KinematicState& state, double t_s) const;
  Eigen::VectorXd TimeDerivative(const KinematicState& state, double t_s) const;
  Eigen::VectorXd Gamma(const KinematicState& state, double t_s) const;

 private:
  struct Linear;  // factorisations

  DriverValues DriversAt(double t_s) const;
  double MaxResidual(const Eigen::VectorXd& phi) const;
  bool Converged(const Eigen::VectorXd& phi) const;
  // fills the Jacobian at q and factorises it; false when it cannot (then rank_ says why)
  bool Factorize(const KinematicState& q, const DriverValues& drivers);
  // x = the minimum-norm least-squares solution of Phi_q x = rhs with the current factorisation
  void SolveLinear(const Eigen::VectorXd& rhs, Eigen::VectorXd* x);
  SolveResult SolveRates(double t_s, KinematicState* state, bool acceleration);
  // Levenberg-Marquardt from *state; true when it stops at a least-squares (stationary) point
  bool LeastSquares(const DriverValues& drivers, KinematicState* state, Eigen::VectorXd* phi, int* iterations);
  std::vector<std::string> JointsByResidual(const Eigen::VectorXd& phi) const;
  std::vector<std::string> JointsInLeftNullSpace(const KinematicState& q, const DriverValues& drivers,
                                                 bool with_drivers, double tolerance, int* rank) const;
  void Orthonormalize(KinematicState* state) const;

  KinematicModel model_;
  SolverOptions options_;
  std::vector<std::string> problems_;
  std::unique_ptr<ConstraintEquations> equations_;
  std::vector<DriverProfile> profiles_;
  std::unique_ptr<Linear> linear_;
  int reference_rank_ = -1;
  double length_scale_mm_ = 1.0;
  Eigen::VectorXd row_scale_, col_scale_;  // D_r (angle rows) and D_c (rotation columns)
  std::vector<double> entry_scale_;        // D_r J D_c entry by entry  // rank at the last analysed converged configuration
};

}  // namespace unfurl
