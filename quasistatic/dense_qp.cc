#include "quasistatic/dense_qp.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <limits>

namespace graspsim {

const char* DenseQpStatusName(DenseQpResult::Status status) {
  switch (status) {
    case DenseQpResult::Status::kOptimal: return "optimal";
    case DenseQpResult::Status::kInfeasible: return "infeasible";
    case DenseQpResult::Status::kIterationLimit: return "iteration_limit";
    case DenseQpResult::Status::kBadProblem: return "bad_problem";
  }
  return "?";
}

namespace {

DenseQpResult Fail(DenseQpResult::Status status, const std::string& message) {
  DenseQpResult r;
  r.status = status;
  r.message = message;
  return r;
}

}  // namespace

DenseQpResult SolveDenseQp(const DenseQp& qp, double tolerance, int max_iterations) {
  const int n = static_cast<int>(qp.g.size());
  const int m = static_cast<int>(qp.b.size());
  if (qp.H.rows() != n || qp.H.cols() != n || qp.A.rows() != m || (m > 0 && qp.A.cols() != n))
    return Fail(DenseQpResult::Status::kBadProblem, "dimensions disagree");
  if (!qp.H.allFinite() || !qp.g.allFinite() || !qp.A.allFinite() || !qp.b.allFinite())
    return Fail(DenseQpResult::Status::kBadProblem, "data not finite");
  const Eigen::LLT<MatX> llt(qp.H);
  if (llt.info() != Eigen::Success) return Fail(DenseQpResult::Status::kBadProblem, "H is not positive definite");
  if (max_iterations <= 0) max_iterations = 10 * (n + m) + 10;

  // y = L^T x: the objective is 1/2 |y|^2 - y0^T y, the rows c_i^T y >= d_i with |c_i| = 1.
  MatX c = m > 0 ? MatX(llt.matrixL().solve(qp.A.transpose())) : MatX(n, 0);
  VecX d = qp.b;
  VecX row_norm(m);
  DenseQpResult out;
  for (int i = 0; i < m; ++i) {
    row_norm(i) = c.col(i).norm();
    if (row_norm(i) > 0.0) {
      c.col(i) /= row_norm(i);
      d(i) /= row_norm(i);
    } else if (d(i) > tolerance) {
      return Fail(DenseQpResult::Status::kInfeasible, "row " + std::to_string(i) + " reads 0 >= a positive bound");
    }
  }
  VecX y = -llt.matrixL().solve(qp.g);
  std::vector<int> active;
  std::vector<char> is_active(m, 0);
  VecX u = VecX::Zero(m);  // multipliers of the normalized rows
  const double inf = std::numeric_limits<double>::infinity();
  int iterations = 0;
  auto finish = [&](DenseQpResult::Status status, const std::string& message) {
    out.status = status;
    out.message = message;
    out.x = llt.matrixU().solve(y);
    out.multipliers = VecX::Zero(m);
    for (int i : active) out.multipliers(i) = u(i) / row_norm(i);
    out.active = active;
    out.iterations = iterations;
    return out;
  };

  while (true) {
    int p = -1;
    double worst = -tolerance;
    for (int i = 0; i < m; ++i) {
      if (is_active[i] || row_norm(i) == 0.0) continue;
      const double s = c.col(i).dot(y) - d(i);
      if (s < worst) {
        worst = s;
        p = i;
      }
    }
    if (p < 0) return finish(DenseQpResult::Status::kOptimal, "");
    double u_p = 0.0;
    while (true) {
      if (++iterations > max_iterations)
        return finish(DenseQpResult::Status::kIterationLimit, "more than " + std::to_string(max_iterations) + " changes");
      const int k = static_cast<int>(active.size());
      VecX r(k);
      VecX z = c.col(p);
      if (k > 0) {
        MatX normals(n, k);
        for (int a = 0; a < k; ++a) normals.col(a) = c.col(active[a]);
        r = normals.householderQr().solve(c.col(p));
        z -= normals * r;
      }
      double t1 = inf;
      int drop = -1;
      for (int a = 0; a < k; ++a) {
        if (r(a) <= 0.0) continue;
        const double t = u(active[a]) / r(a);
        if (t < t1) {
          t1 = t;
          drop = a;
        }
      }
      const double z2 = z.squaredNorm();
      const double t2 = z2 > 1e-20 ? -(c.col(p).dot(y) - d(p)) / z2 : inf;
      if (t1 == inf && t2 == inf)
        return finish(DenseQpResult::Status::kInfeasible, "row " + std::to_string(p) + " cannot be met with the active rows");
      const double t = std::min(t1, t2);
      if (t2 < inf) y += t * z;
      for (int a = 0; a < k; ++a) u(active[a]) -= t * r(a);
      u_p += t;
      if (t2 <= t1) {
        active.push_back(p);
        is_active[p] = 1;
        u(p) = u_p;
        break;
      }
      const int gone = active[drop];
      u(gone) = 0.0;
      is_active[gone] = 0;
      active.erase(active.begin() + drop);
    }
  }
}

KktResiduals CheckKkt(const DenseQp& qp, const VecX& x, const VecX& multipliers) {
  KktResiduals k;
  const VecX hx = qp.H * x;
  const VecX atl = qp.A.transpose() * multipliers;
  k.stationarity = (hx + qp.g - atl).norm() / (hx.norm() + qp.g.norm() + atl.norm() + 1e-300);
  const double scale = multipliers.norm() * (1.0 + x.norm());
  for (int i = 0; i < qp.b.size(); ++i) {
    const double a = qp.A.row(i).norm();
    const double slack = qp.A.row(i).dot(x) - qp.b(i);
    if (a > 0.0) k.primal = std::max(k.primal, -slack / a);
    k.dual = std::max(k.dual, -multipliers(i));
    if (a > 0.0 && scale > 0.0) k.complementarity = std::max(k.complementarity, std::abs(multipliers(i) * slack) / (scale * a));
  }
  return k;
}

}  // namespace graspsim
