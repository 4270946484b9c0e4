// The contact-force quadratic program of the paper's section III-B, in the paper's own variables:
//
//   minimize    o^T o = beta^T G^T G beta                          (objective, section III-B)
//   subject to  Aeq beta  = beq    joint equilibrium, eq. (1):  Jc^T D beta = A alpha + K theta
//               Ain beta >= bin    joints resting on a stop (one-sided rows of eq. 1)
//               beta     >= 0      friction cone in generator form, eq. (6)
//
// beta are edge force magnitudes (N), G = S R D (eq. 7) maps them to the object wrench o (force in
// N, torque divided by rho), the rows of Aeq and Ain are joint torques (N m per N of beta).
//
// Solution method. Ipopt solves a sparse form with the wrench as extra variables (o = G beta, 6
// linear rows; objective o^T o). The problem is first normalized: every constraint row is divided
// by its norm and all forces by a force scale F (the largest |b_i| / |A_i|, at least
// QpOptions::force_scale_floor), so that row violations become relative figures. Feasibility is
// decided by two certificates, never by Ipopt's own "infeasible" status:
//   1. the QP as posed, stopped after first_step_iterations or when Ipopt enters its restoration
//      phase (infeasible QPs do after ~5 iterations). A converged beta that meets the rows with a
//      relative L1 violation <= feasibility_tol proves feasibility: kOptimal. (Feasible QPs
//      converge here in ~8-15 iterations.)
//   2. otherwise phase 1: minimize the total relative violation 1^T s over beta >= 0 (an LP with
//      slacks s >= 0 on both sides of every equality row and on every inequality row; always
//      feasible and bounded). Minimum above feasibility_tol -> kInfeasible (the fingers slip); the
//      phase-1 beta is returned as the least-violating forces.
//   3. else the problem is feasible but step 1 did not converge (seen on QPs whose optimum needs
//      hundreds of newtons, or with more rows than unknowns): the QP with every row relaxed to
//      +-feasibility_tol (feasible by step 2) and, failing that, an elastic QP (the rows with
//      slack, objective o^T o + elastic_weight 1^T s, an exact penalty) give the kOptimal answer.
// So a problem is "feasible" when some beta >= 0 meets the rows to within feasibility_tol in the
// relative L1 sense (sum_i |A_i beta - b_i| / (|A_i| F)). A kOptimal beta meets the rows to within
// that tolerance in the same sense, or (after step 3's relaxed QP) each row to within 1.1 times
// it. Every Ipopt return status is mapped (ipopt_qp.cc): a run that does not converge is never
// read as a verdict but passes to the next step; kError when the last one fails.
// Accuracy: an interior point leaves forces that vanish at the optimum at ~sqrt(optimality_tol) F,
// so |o| is accurate to ~1e-5 F (F is a few newtons here).
//
// Linear algebra. Debian's Ipopt 3.11.9 ships MUMPS, whose sequential build keeps global state:
// two solvers factoring at once in different threads crash (in MUMPS's load module). The default
// back end is instead a dense symmetric indefinite LDL^T (threshold 1x1 pivots, then
// Bunch-Kaufman; dense_ldlt.h) registered with Ipopt's MA27 loader (ipopt_ma27.h); it holds no
// global state, so solvers in different threads run concurrently, and it is ~5x faster than MUMPS
// on these QPs.
// The MUMPS back end stays selectable and is serialized by a process-wide mutex. (The dense back
// end takes the place of an HSL MA27 that Ipopt could otherwise load in this process.)
#pragma once

#include <memory>
#include <string>

#include "core/types.h"

namespace graspsim {

// The QP data; Aeq / Ain may have zero rows, every matrix has beta's size n as its column count.
struct QpProblem {
  Mat6X G;   // object wrench per unit beta (force N; torque / rho, N)
  MatX Aeq;  // m x n equality rows (joint torque per unit beta, m)
  VecX beq;  // m, joint torque to balance (N m)
  MatX Ain;  // q x n one-sided rows, Ain beta >= bin (m)
  VecX bin;  // q (N m)
};

enum class QpStatus { kOptimal, kInfeasible, kError };

// "optimal", "infeasible" or "error".
const char* QpStatusName(QpStatus status);

struct QpOptions {
  enum class LinearSolver { kDenseLdl, kMumps };
  double feasibility_tol{1e-6};     // largest relative L1 row violation still called feasible (-)
  double optimality_tol{1e-10};     // Ipopt's tol on the normalized problem (-)
  double elastic_weight{1e3};       // penalty per unit of relative slack in step 3 (-)
  double force_scale_floor{1e-3};   // smallest force scale F used to normalize forces (N)
  int first_step_iterations{30};    // Ipopt iterations of step 1 before phase 1 takes over
  int max_iterations{300};          // Ipopt iterations of each later step
  bool mehrotra{false};             // Ipopt's Mehrotra mode: ~1 iteration fewer on feasible QPs,
                                    // but infeasible ones then run to first_step_iterations
  LinearSolver linear_solver{LinearSolver::kDenseLdl};  // kMumps runs one solve at a time
  // True when every field is usable; otherwise false with the reason in *error.
  bool IsValid(std::string* error) const;
};

struct QpResult {
  QpStatus status{QpStatus::kError};
  VecX beta;                        // n edge forces (N) >= 0; for kInfeasible the least-violating
  Vec6 wrench{Vec6::Zero()};        // o = G beta
  double objective{0.0};            // o^T o = beta^T G^T G beta (N^2)
  double equality_residual{0.0};    // max |Aeq beta - beq| (N m)
  double inequality_violation{0.0}; // max(0, max(bin - Ain beta)) (N m)
  double relative_violation{0.0};   // the L1 relative violation judged against feasibility_tol (-)
  double force_scale{0.0};          // the normalization's force scale F (N)
  double accuracy{0.0};             // |o| is accurate to about this: sqrt(optimality_tol) F (N)
  int iterations{0};                // Ipopt iterations, all steps
  int steps{0};                     // Ipopt solves run (1 to 4)
  double seconds{0.0};              // wall time of Solve
  std::string message;
  // One line: status, |o|, residuals, iterations, time.
  std::string BriefReport() const;
};

// Solves contact-force QPs. One instance owns one Ipopt application, created and configured once
// and reused by every Solve. An instance is not shared between threads; instances in different
// threads are independent.
class ContactQpSolver {
 public:
  // Throws std::invalid_argument when the options are not valid.
  explicit ContactQpSolver(QpOptions options = {});
  ~ContactQpSolver();
  ContactQpSolver(const ContactQpSolver&) = delete;
  ContactQpSolver& operator=(const ContactQpSolver&) = delete;

  // Solves one QP; throws std::invalid_argument when the dimensions disagree or data are not finite.
  [[nodiscard]] QpResult Solve(const QpProblem& problem);
  const QpOptions& options() const { return options_; }

 private:
  struct Impl;
  QpOptions options_;
  std::unique_ptr<Impl> impl_;
};

// Writes one QP and its answer as JSON to `path` with WriteFileAtomic (core/atomic_file.h; the
// parent directories are created): {"candidate", "event", "stage", "alpha", "n", "G", "Aeq",
// "beq", "Ain", "bin", "status", "beta", "objective"}; matrices as arrays of rows. Throws
// std::runtime_error naming the path when the file cannot be written.
void WriteQpJson(const std::string& path, int candidate, int event, const std::string& stage,
                 double alpha, const QpProblem& problem, const QpResult& result);

}  // namespace graspsim
