// A dense symmetric indefinite LDL^T factorization, the kernel behind the Ipopt adapter's MA27
// interface (ipopt_ma27.h). Plain int / double arrays, no Ipopt types.
//
// The factorization works on a full n x n column-major matrix in the original index order and
// records the pivot sequence and the row pattern of L. Pass 1 takes 1x1 pivots in order of
// increasing column count when the pivot passes a threshold test |a_pp| >= u max_i |a_ip|: on an
// interior-point KKT matrix this eliminates the diagonal primal block first, so that only the
// small block of the constraints fills in. Pass 2 factors what is left with Bunch-Kaufman partial
// pivoting (1x1 and 2x2 pivots). It reports the inertia (count of negative
// eigenvalues) that Ipopt needs. No global state: safe in concurrent threads. Dense storage
// limits it to small systems (the contact QPs' are ~50-150).
#pragma once

namespace graspsim::internal {

// Views of the arrays that hold a factorization of order n (all owned by the caller).
struct LdlArrays {
  int n{0};
  double* m{nullptr};          // n * n: the matrix on entry, then L below the pivots (column-major)
  double* d{nullptr};          // 2 n: D; a 2x2 pivot at positions k, k+1 keeps a, c in d[k],
                               // d[k+1] and b in d[n + k]
  const int* preference{nullptr};  // n: the order in which indices are tried as pivots
  int* order{nullptr};         // n: index pivoted at each position
  int* kind{nullptr};          // n: 1 = 1x1 pivot, 2 = first of a 2x2 pivot, 3 = its second
  int* l_start{nullptr};       // n + 1: rows of L's column(s) at position k are
  int* l_rows{nullptr};        //   l_rows[l_start[k] .. l_start[k + 1]), capacity n (n - 1) / 2
  int* scratch{nullptr};       // n work space
};

// Indices sorted by increasing count of structural nonzeros in their column, from the triplets
// (1-based rows / columns of either triangle) of an n x n symmetric matrix; degree is n work space.
void SparsestFirst(int n, int nz, const int* rows, const int* cols, int* degree, int* order);

// Factors the matrix in a.m; returns false when it is numerically singular. *negative receives
// the number of negative eigenvalues. u is the pass-1 threshold (0 < u <= 1).
// Sizes: n (n - 1) / 2 + 4 n + 1 ints and n n + 2 n doubles.
bool FactorLdl(const LdlArrays& a, double u, int* negative);

// Solves A x = rhs in place with a factorization from FactorLdl.
void SolveLdl(const LdlArrays& a, double* rhs);

}  // namespace graspsim::internal
