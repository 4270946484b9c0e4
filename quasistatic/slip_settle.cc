#include "quasistatic/slip_settle.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

SlideDirection ProjectSlide(const SlideProblem& p, double tolerance, int max_iterations) {
  const int n = static_cast<int>(p.residual.size());
  const int m = static_cast<int>(p.constraints.rows());
  const VecX kinv = p.stiffness.cwiseInverse();
  const VecX free = kinv.cwiseProduct(p.residual);  // K^-1 r
  SlideDirection out;
  out.multipliers = VecX::Zero(m);
  out.dq = free;
  if (m == 0 || n == 0) return out;
  // Dual: minimize 1/2 lambda^T H lambda - lambda^T (A K^-1 r), lambda >= 0, H = A K^-1 A^T.
  const MatX& a = p.constraints;
  const MatX h = a * kinv.asDiagonal() * a.transpose();
  const VecX g = a * free;
  VecX& lambda = out.multipliers;
  const double scale = std::max(g.cwiseAbs().maxCoeff(), 1e-300);
  for (int it = 0; it < max_iterations; ++it) {
    double change = 0.0;
    for (int i = 0; i < m; ++i) {
      if (!(h(i, i) > 0.0)) continue;  // a zero row constrains nothing
      const double grad = h.row(i).dot(lambda) - g[i];
      const double next = std::max(0.0, lambda[i] - grad / h(i, i));
      change = std::max(change, std::abs(next - lambda[i]) * std::sqrt(h(i, i)));
      lambda[i] = next;
    }
    out.iterations = it + 1;
    if (change <= tolerance * scale) break;
  }
  out.dq = kinv.cwiseProduct(p.residual - a.transpose() * lambda);
  // Remove what the iteration's accuracy leaves on the active rows' wrong side.
  for (int i = 0; i < m; ++i) {
    const double viol = a.row(i).dot(out.dq);
    const double norm2 = a.row(i).cwiseProduct(kinv.transpose()).dot(a.row(i));
    if (viol > 0.0 && norm2 > 0.0) out.dq -= kinv.cwiseProduct(a.row(i).transpose()) * (viol / norm2);
  }
  return out;
}

}  // namespace graspsim
