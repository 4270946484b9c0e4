#include "quasistatic/ipopt_ma27.h"

#include <HSLLoader.h>

#include <algorithm>
#include <mutex>

#include "quasistatic/dense_ldlt.h"

namespace graspsim::internal {
namespace {

// ---- MA27-compatible entry points (argument lists of HSL's MA27, as HSLLoader.h declares) ----
// IKEEP (3n, kept by the caller from analysis to factorization): the pivot preference order.
// IW: [kMagic, n, nz, order(n), kind(n), l_start(n + 1), scratch(n), l_rows(n (n - 1) / 2)].
// A: [the nz values Ipopt writes, the n x n matrix / factor, D (2n)].
constexpr ipfint kMagic = 0x4c444c54;  // "LDLT"
constexpr int kHeader = 3;
constexpr int kMaxOrder = 2000;  // dense storage: 32 MB at this order; contact QPs are ~100

long RealsNeeded(long n, long nz) { return nz + n * n + 2 * n; }
long IntsNeeded(long n) { return kHeader + 4 * n + 1 + n * (n - 1) / 2; }

LdlArrays ArraysIn(double* a, ipfint* iw, const ipfint* ikeep, int n, int nz) {
  LdlArrays v;
  v.n = n;
  v.m = a + nz;
  v.d = v.m + static_cast<long>(n) * n;
  v.preference = ikeep;
  v.order = iw + kHeader;
  v.kind = v.order + n;
  v.l_start = v.kind + n;
  v.scratch = v.l_start + n + 1;
  v.l_rows = v.scratch + n;
  return v;
}

// Adds the triplets (1-based, either triangle, duplicates summed) into the full matrix.
void Assemble(int n, int nz, const ipfint* irn, const ipfint* icn, const double* values, double* m) {
  std::fill(m, m + static_cast<long>(n) * n, 0.0);
  for (int k = 0; k < nz; ++k) {
    const int i = irn[k] - 1, j = icn[k] - 1;
    m[static_cast<long>(j) * n + i] += values[k];
    if (i != j) m[static_cast<long>(i) * n + j] += values[k];
  }
}

extern "C" {

void DenseMa27id(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 0.1;  // pivot threshold u
}

void DenseMa27ad(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint* iw, ipfint* liw,
                 ipfint* ikeep, ipfint* iw1, ipfint* nsteps, ipfint* iflag, ipfint* icntl, double* cntl,
                 ipfint* info, double* ops) {
  std::fill(info, info + 20, 0);
  if (*n < 1 || *n > kMaxOrder) {
    info[0] = -1;  // MA27's "N out of range": Ipopt stops with an error
    return;
  }
  for (int k = 0; k < *nz; ++k) {
    if (irn[k] < 1 || irn[k] > *n || icn[k] < 1 || icn[k] > *n) info[0] = 1;  // index out of range
  }
  if (info[0] != 0) return;
  SparsestFirst(*n, *nz, irn, icn, iw1, ikeep);
  info[4] = static_cast<ipfint>(RealsNeeded(*n, *nz));  // NRLNEC
  info[5] = static_cast<ipfint>(IntsNeeded(*n));        // NIRNEC
  *nsteps = std::max<ipfint>(*n, 1);
  *ops = static_cast<double>(*n) * *n * *n / 3.0;
}

void DenseMa27bd(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, double* a, ipfint* la,
                 ipfint* iw, ipfint* liw, ipfint* ikeep, ipfint* nsteps, ipfint* maxfrt, ipfint* iw1,
                 ipfint* icntl, double* cntl, ipfint* info) {
  std::fill(info, info + 20, 0);
  if (*la < RealsNeeded(*n, *nz)) {
    info[0] = -4, info[1] = static_cast<ipfint>(RealsNeeded(*n, *nz));
    return;
  }
  if (*liw < IntsNeeded(*n)) {
    info[0] = -3, info[1] = static_cast<ipfint>(IntsNeeded(*n));
    return;
  }
  iw[0] = kMagic, iw[1] = *n, iw[2] = *nz;
  const LdlArrays arrays = ArraysIn(a, iw, ikeep, *n, *nz);
  Assemble(*n, *nz, irn, icn, a, arrays.m);
  int negative = 0;
  const bool ok = FactorLdl(arrays, cntl[0], &negative);
  *maxfrt = std::max<ipfint>(*n, 1);
  info[0] = ok ? 0 : -5;  // -5: singular, Ipopt then regularizes the system
  info[14] = negative;
}

void DenseMa27cd(ipfint* n, double* a, ipfint* la, ipfint* iw, ipfint* liw, double* w, ipfint* maxfrt,
                 double* rhs, ipfint* iw1, ipfint* nsteps, ipfint* icntl, double* cntl) {
  if (iw[0] != kMagic || iw[1] != *n) return;  // not a factorization of ours: leave rhs
  SolveLdl(ArraysIn(a, iw, nullptr, iw[1], iw[2]), rhs);
}

}  // extern "C"

}  // namespace

void RegisterDenseMa27() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(&DenseMa27ad, &DenseMa27bd, &DenseMa27cd, &DenseMa27id); });
}

}  // namespace graspsim::internal
