// Internal to the Ipopt adapter: the registration of the dense LDL^T factorization (dense_ldlt.h)
// with Ipopt's MA27 loader (HSLLoader's LSL_setMA27), so that Ipopt's MA27 interface (option
// linear_solver ma27) factors its KKT systems there instead of in MUMPS. The MA27 entry points
// accept orders up to 2000 (dense storage).
#pragma once

namespace graspsim::internal {

// Registers the dense factorization as Ipopt's MA27 (once per process; safe to call often).
void RegisterDenseMa27();

}  // namespace graspsim::internal
