// Linearized Coulomb friction cones and contact wrenches (paper section III-A and eq. 7).
//
// The cone is kept in its generator form: a contact force is c_i = sum_e lambda_ie (n_i + mu_i t_ie)
// with lambda_ie >= 0, where t_ie are k unit tangents evenly spaced around the normal n_i. This is
// the same set as the paper's eq. (2)-(6) (c_i = n_i n + D_i beta_i, beta_i >= 0,
// sum_e beta_ie <= mu_i n_i, D_i = [t_i1 .. t_ik]) for k >= 3: both describe forces whose tangential
// part lies in the k-gon inscribed in the friction circle of radius mu_i n_i (edge midpoints at
// radius mu_i n_i cos(pi / k)).
#pragma once

#include "core/types.h"

namespace graspsim {

// The first tangent t_0 for a normal: unit, orthogonal to it, a fixed function of the normal.
Vec3 FirstTangent(const Vec3& normal);

// The k cone generators n + mu t_e, t_e = cos(2 pi e / k) t_0 + sin(2 pi e / k) (n x t_0) (eq. 2).
Mat3X FrictionEdges(const Vec3& normal, double mu, int k);

// The object wrench [f; (p - com) x f / rho] of force f applied at point p (one block of R, eq. 7).
Vec6 ContactWrench(const Vec3& force, const Vec3& point, const Vec3& com, double rho);

// The wrench of each column of `forces` applied at `point`: 6 x k columns of G = S R D (eq. 7).
Mat6X ContactWrenches(const Mat3X& forces, const Vec3& point, const Vec3& com, double rho);

}  // namespace graspsim
