#include "quasistatic/dense_ldlt.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspsim::internal {
namespace {

constexpr double kBunchKaufmanAlpha = 0.6403882032022076;  // (1 + sqrt(17)) / 8
constexpr double kTiny = std::numeric_limits<double>::min();

// One factorization in progress: the matrix, the pivots taken so far and L's row lists.
class Factorizer {
 public:
  explicit Factorizer(const LdlArrays& a) : a_(a), n_(a.n), done_(a.scratch) {}

  // Pass 1 then pass 2; false when a zero pivot column is met.
  bool Run(double u, int* negative) {
    std::fill(done_, done_ + n_, 0);
    a_.l_start[0] = 0;
    ThresholdPass(u);
    const bool ok = BunchKaufmanPass();
    *negative = negative_;
    return ok;
  }

 private:
  double& M(int i, int j) { return a_.m[static_cast<long>(j) * n_ + i]; }
  int Candidate(int t) const { return a_.preference ? a_.preference[t] : t; }
  int* Rows() { return a_.l_rows + a_.l_start[position_]; }

  // Rows() = remaining indices i (not p, not q) with a nonzero in column p or q; returns the
  // count and, in *colmax, the largest |a_ip| among them.
  int Gather(int p, int q, double* colmax) {
    int* rows = Rows();
    int count = 0;
    double best = 0.0;
    for (int i = 0; i < n_; ++i) {
      if (done_[i] || i == p || i == q) continue;
      const double v = std::abs(M(i, p));
      if (v != 0.0 || (q >= 0 && M(i, q) != 0.0)) rows[count++] = i;
      best = std::max(best, v);
    }
    *colmax = best;
    return count;
  }

  // Largest |a_ip| over remaining rows i != skip; *arg receives the row.
  double ColumnMax(int p, int skip, int* arg) {
    double best = 0.0;
    *arg = -1;
    for (int i = 0; i < n_; ++i) {
      if (done_[i] || i == p || i == skip) continue;
      const double v = std::abs(M(i, p));
      if (v > best) best = v, *arg = i;
    }
    return best;
  }

  void Record(int p, int kind, int count) {
    a_.order[position_] = p;
    a_.kind[position_] = kind;
    a_.l_start[position_ + 1] = a_.l_start[position_] + count;
    done_[p] = 1;
    ++position_;
  }

  // 1x1 pivot on the `count` rows gathered: A22 -= l d l^T with l = a_p / d, L kept in column p.
  void Eliminate1(int p, int count) {
    const double d = M(p, p);
    const int* rows = Rows();
    for (int ii = 0; ii < count; ++ii) {
      const int i = rows[ii];
      const double f = M(i, p) / d;
      double* column = &M(0, i);
      const double* pivot = &M(0, p);
      for (int jj = 0; jj < count; ++jj) column[rows[jj]] -= pivot[rows[jj]] * f;
    }
    for (int ii = 0; ii < count; ++ii) M(rows[ii], p) /= d;
    a_.d[position_] = d;
    negative_ += (d < 0.0);
    Record(p, 1, count);
  }

  // 2x2 pivot on (p, q): A22 -= W D^-1 W^T, L = W D^-1 kept in columns p and q.
  void Eliminate2(int p, int q) {
    const double a = M(p, p), b = M(q, p), c = M(q, q);
    const double det = a * c - b * b;
    double colmax;
    const int count = Gather(p, q, &colmax);
    const int* rows = Rows();
    for (int ii = 0; ii < count; ++ii) {
      const int i = rows[ii];
      const double lp = (c * M(i, p) - b * M(i, q)) / det;
      const double lq = (a * M(i, q) - b * M(i, p)) / det;
      for (int jj = 0; jj < count; ++jj) {
        const int j = rows[jj];
        M(j, i) -= M(j, p) * lp + M(j, q) * lq;
      }
    }
    for (int ii = 0; ii < count; ++ii) {
      const int i = rows[ii];
      const double wp = M(i, p), wq = M(i, q);
      M(i, p) = (c * wp - b * wq) / det;
      M(i, q) = (a * wq - b * wp) / det;
    }
    a_.d[position_] = a;
    a_.d[position_ + 1] = c;
    a_.d[n_ + position_] = b;
    negative_ += det < 0.0 ? 1 : (a + c < 0.0 ? 2 : 0);
    Record(p, 2, count);
    Record(q, 3, 0);
  }

  // Pass 1: 1x1 pivots that pass |a_pp| >= u max |a_ip|, in preference order.
  void ThresholdPass(double u) {
    for (int t = 0; t < n_; ++t) {
      const int p = Candidate(t);
      const double d = std::abs(M(p, p));
      if (!(d > kTiny) || !std::isfinite(d)) continue;
      double colmax;
      const int count = Gather(p, -1, &colmax);
      if (d >= u * colmax) Eliminate1(p, count);
    }
  }

  // Pass 2: Bunch-Kaufman partial pivoting on the indices pass 1 left.
  bool BunchKaufmanPass() {
    for (int t = 0; t < n_; ++t) {
      const int k = Candidate(t);
      if (done_[k]) continue;
      int imax;
      const double absakk = std::abs(M(k, k));
      const double colmax = ColumnMax(k, -1, &imax);
      if (!(std::max(absakk, colmax) > kTiny) || !std::isfinite(absakk + colmax)) return false;
      double ignored;
      if (absakk >= kBunchKaufmanAlpha * colmax) {
        Eliminate1(k, Gather(k, -1, &ignored));
        continue;
      }
      int jmax;
      const double rowmax = std::max(ColumnMax(imax, k, &jmax), colmax);
      if (absakk * rowmax >= kBunchKaufmanAlpha * colmax * colmax) {
        Eliminate1(k, Gather(k, -1, &ignored));
      } else if (std::abs(M(imax, imax)) >= kBunchKaufmanAlpha * rowmax) {
        Eliminate1(imax, Gather(imax, -1, &ignored));
        --t;  // k is still to be pivoted
      } else {
        Eliminate2(k, imax);
      }
    }
    return true;
  }

  const LdlArrays& a_;
  const int n_;
  int* done_;
  int position_{0};
  int negative_{0};
};

double L(const LdlArrays& a, int i, int p) { return a.m[static_cast<long>(p) * a.n + i]; }

// y <- L^-1 y (unit lower triangular in pivot order; L's columns as row lists).
void ForwardSubstitute(const LdlArrays& a, double* y) {
  for (int k = 0; k < a.n; ++k) {
    const int* rows = a.l_rows + a.l_start[k];
    const int count = a.l_start[k + 1] - a.l_start[k];
    const int p = a.order[k];
    if (a.kind[k] == 1) {
      const double yp = y[p];
      if (yp != 0.0) for (int r = 0; r < count; ++r) y[rows[r]] -= L(a, rows[r], p) * yp;
    } else if (a.kind[k] == 2) {
      const int q = a.order[k + 1];
      const double yp = y[p], yq = y[q];
      for (int r = 0; r < count; ++r) y[rows[r]] -= L(a, rows[r], p) * yp + L(a, rows[r], q) * yq;
    }
  }
}

// y <- D^-1 y.
void DiagonalSolve(const LdlArrays& a, double* y) {
  for (int k = 0; k < a.n; ++k) {
    const int p = a.order[k];
    if (a.kind[k] == 1) {
      y[p] /= a.d[k];
    } else if (a.kind[k] == 2) {
      const int q = a.order[k + 1];
      const double pa = a.d[k], pc = a.d[k + 1], pb = a.d[a.n + k];
      const double det = pa * pc - pb * pb;
      const double yp = y[p], yq = y[q];
      y[p] = (pc * yp - pb * yq) / det;
      y[q] = (pa * yq - pb * yp) / det;
    }
  }
}

// y <- L^-T y.
void BackSubstitute(const LdlArrays& a, double* y) {
  for (int k = a.n - 1; k >= 0; --k) {
    const int* rows = a.l_rows + a.l_start[k];
    const int count = a.l_start[k + 1] - a.l_start[k];
    const int p = a.order[k];
    if (a.kind[k] == 1) {
      double sum = 0.0;
      for (int r = 0; r < count; ++r) sum += L(a, rows[r], p) * y[rows[r]];
      y[p] -= sum;
    } else if (a.kind[k] == 2) {
      const int q = a.order[k + 1];
      double sp = 0.0, sq = 0.0;
      for (int r = 0; r < count; ++r) {
        sp += L(a, rows[r], p) * y[rows[r]];
        sq += L(a, rows[r], q) * y[rows[r]];
      }
      y[p] -= sp;
      y[q] -= sq;
    }
  }
}

}  // namespace

void SparsestFirst(int n, int nz, const int* rows, const int* cols, int* degree, int* order) {
  std::fill(degree, degree + n, 1);
  for (int k = 0; k < nz; ++k) {
    if (rows[k] != cols[k]) ++degree[rows[k] - 1], ++degree[cols[k] - 1];
  }
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order, order + n, [degree](int x, int y) { return degree[x] < degree[y]; });
}

bool FactorLdl(const LdlArrays& a, double u, int* negative) {
  Factorizer factorizer(a);
  return factorizer.Run(std::clamp(u, 1e-12, 1.0), negative);
}

void SolveLdl(const LdlArrays& a, double* rhs) {
  ForwardSubstitute(a, rhs);
  DiagonalSolve(a, rhs);
  BackSubstitute(a, rhs);
}

}  // namespace graspsim::internal
