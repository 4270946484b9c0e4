// A small dense strictly convex quadratic program, the quasi-dynamic model's step
// (quasidynamic.h; docs/design.md section 14, "The quasi-dynamic model"):
//
//   minimize    1/2 x^T H x + g^T x
//   subject to  A x >= b
//
// H symmetric positive definite (n x n), A m x n. Solved by the dual active-set method of
// Goldfarb and Idnani (1983): from the unconstrained minimum, the most violated constraint is
// added to the active set and constraints whose multipliers would turn negative are dropped, each
// step keeping the active normals linearly independent, until no constraint is violated. In the
// metric of H (x = L^-T y, H = L L^T) the steps are projections; the active normals' QR is
// computed afresh at every change, which is cheap at these sizes (n ~ 10-30, |active| <= n).
// Rows are scaled to unit norm in that metric, so `tolerance` is a distance in it.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace graspsim {

struct DenseQp {
  MatX H;  // n x n, symmetric positive definite
  VecX g;  // n
  MatX A;  // m x n
  VecX b;  // m
};

struct DenseQpResult {
  enum class Status { kOptimal, kInfeasible, kIterationLimit, kBadProblem };
  Status status{Status::kBadProblem};
  VecX x;                   // n: the minimizer (kOptimal)
  VecX multipliers;         // m: lambda >= 0, H x + g = A^T lambda, lambda_i (A_i x - b_i) = 0
  std::vector<int> active;  // rows in the final active set
  int iterations{0};        // constraints added or dropped
  std::string message;
};

const char* DenseQpStatusName(DenseQpResult::Status status);  // "optimal", "infeasible", ...

// Solves `qp`; a row counts as met when A_i x - b_i >= -tolerance |A_i|_H^-1 (its violation as a
// distance in H's metric). At most `max_iterations` active-set changes (0: 10 (n + m)).
DenseQpResult SolveDenseQp(const DenseQp& qp, double tolerance = 1e-12, int max_iterations = 0);

// How far (x, multipliers) is from meeting the optimality conditions of `qp`: an independent
// certificate of an answer, which for a convex QP proves it optimal when every figure is ~0.
struct KktResiduals {
  double stationarity{0.0};     // |H x + g - A^T lambda| / (|H x| + |g| + |A^T lambda|)
  double primal{0.0};           // max_i (b_i - A_i x) / |A_i|, 0 when every row is met
  double dual{0.0};             // max_i -lambda_i, 0 when every multiplier is >= 0
  double complementarity{0.0};  // max_i |lambda_i (A_i x - b_i)| / (|lambda| |A_i| (1 + |x|))
};
KktResiduals CheckKkt(const DenseQp& qp, const VecX& x, const VecX& multipliers);

}  // namespace graspsim
