#include "quasistatic/weight_hold.h"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

#include "quasistatic/friction.h"

namespace graspsim {
namespace {

Mat3 Skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// The contact's relative-displacement map: s_i = B_i x, the link point's motion minus the object
// point's, x = (d, phi, dq of the compliant joints). The object point moves by d + phi x r =
// d - [r]x phi.
MatX RelativeMotion(const WeightProblem& p, const WeightContact& c, const std::vector<int>& columns) {
  MatX b = MatX::Zero(3, 6 + static_cast<int>(columns.size()));
  b.block<3, 3>(0, 0) = -Mat3::Identity();
  b.block<3, 3>(0, 3) = Skew(c.point - p.com);
  for (size_t m = 0; m < columns.size(); ++m) b.col(6 + m) = c.jacobian.col(columns[m]);
  return b;
}

// Mode and, when sliding, the tangential direction of a trial force.
struct Mode {
  ContactMode mode{ContactMode::kStick};
  Vec3 direction{Vec3::Zero()};
};

Mode ClassifyTrial(const WeightProblem& p, const WeightContact& c, const Vec3& trial) {
  const double fn = c.normal.dot(trial);
  if (!(fn > 0.0)) return {ContactMode::kOpen, Vec3::Zero()};
  const Vec3 ft = trial - fn * c.normal;
  const double tangential = ft.norm();
  if (tangential <= 1e-12 * fn) return {ContactMode::kStick, Vec3::Zero()};
  const Vec3 t = ft / tangential;
  const double capacity = PolygonFrictionRadius(c.normal, c.mu, p.friction_edges, t) * fn;
  if (tangential <= capacity * (1.0 + 1e-12)) return {ContactMode::kStick, Vec3::Zero()};
  return {ContactMode::kSlide, t};
}

}  // namespace

const char* ContactModeName(ContactMode mode) {
  switch (mode) {
    case ContactMode::kStick: return "stick";
    case ContactMode::kSlide: return "slide";
    case ContactMode::kOpen: return "open";
  }
  return "?";
}

double PolygonFrictionRadius(const Vec3& normal, double mu, int k, const Vec3& t) {
  const Vec3 n = normal.normalized();
  const Vec3 t0 = FirstTangent(n);
  const Vec3 t1 = n.cross(t0);
  const double angle = std::atan2(t.dot(t1), t.dot(t0));  // from edge 0, in (-pi, pi]
  const double sector = 2.0 * kPi / k;
  // Angle to the middle of the face between the two nearest edges, in [-sector/2, sector/2].
  double offset = std::fmod(angle, sector);
  if (offset < 0.0) offset += sector;
  offset -= 0.5 * sector;
  return mu * std::cos(0.5 * sector) / std::cos(offset);
}

WeightState SettleUnderLoad(const WeightProblem& p, double load) {
  const int nc = static_cast<int>(p.contacts.size());
  const int nj = static_cast<int>(p.stiffness.size());
  std::vector<int> columns;  // compliant joints, in order
  for (int j = 0; j < nj; ++j)
    if (p.compliant[j]) columns.push_back(j);
  const int n = 6 + static_cast<int>(columns.size());
  WeightState state;
  state.joint_deflection = VecX::Zero(nj);
  state.forces.assign(nc, Vec3::Zero());
  state.modes.assign(nc, ContactMode::kStick);
  if (nc == 0) {
    state.reason = "no contacts";
    return state;
  }
  // Rows and columns scaled by a length: rotations and joint angles as arcs of that radius, torques
  // as forces at it, so that every entry of the system is a stiffness in N/m.
  double length = 1e-3;
  for (const WeightContact& c : p.contacts) length = std::max(length, (c.point - p.com).norm());
  VecX scale = VecX::Ones(n);
  scale.tail(n - 3).setConstant(1.0 / length);

  std::vector<MatX> b(nc);
  for (int i = 0; i < nc; ++i) b[i] = RelativeMotion(p, p.contacts[i], columns);
  // Constant part of the right-hand side: the load at the com and the joints' preload torques
  // J^T c0 (the tendon and springs balanced by the final QP's forces; fixed while alpha is).
  VecX constant = VecX::Zero(n);
  constant.head<3>() = load * p.weight;
  if (p.residual_supported)
    for (const WeightContact& c : p.contacts) {
      constant.head<3>() -= c.preload;
      constant.segment<3>(3) -= (c.point - p.com).cross(c.preload);
    }
  for (int i = 0; i < nc; ++i) constant.tail(n - 6) += b[i].rightCols(n - 6).transpose() * p.contacts[i].preload;

  std::vector<Mode> modes(nc);
  VecX x = VecX::Zero(n);
  for (int it = 0; it < p.max_iterations; ++it) {
    state.iterations = it + 1;
    MatX h = MatX::Zero(n, n);
    for (int m = 0; m < static_cast<int>(columns.size()); ++m) h(6 + m, 6 + m) = p.stiffness[columns[m]];
    VecX rhs = constant;
    for (int i = 0; i < nc; ++i) {
      const WeightContact& c = p.contacts[i];
      if (modes[i].mode == ContactMode::kStick) {
        h += p.contact_stiffness * b[i].transpose() * b[i];
        rhs -= b[i].transpose() * c.preload;
      } else if (modes[i].mode == ContactMode::kSlide) {
        const Vec3 edge = c.normal + PolygonFrictionRadius(c.normal, c.mu, p.friction_edges, modes[i].direction) *
                                         modes[i].direction;
        h += p.contact_stiffness * b[i].transpose() * edge * (c.normal.transpose() * b[i]);
        rhs -= b[i].transpose() * edge * c.normal.dot(c.preload);
      }
    }
    const MatX hs = scale.asDiagonal() * h * scale.asDiagonal();
    const VecX rs = scale.asDiagonal() * rhs;
    Eigen::CompleteOrthogonalDecomposition<MatX> cod;
    cod.setThreshold(1e-10);
    cod.compute(hs);
    const VecX y = cod.solve(rs);
    const double residual = (hs * y - rs).norm();
    if (!(residual <= 1e-8 * std::max(rs.norm(), 1e-9 * p.contact_stiffness * length)) || !y.allFinite()) {
      state.reason = "the load moves a mechanism: no equilibrium of the remaining contacts";
      return state;
    }
    x = scale.asDiagonal() * y;
    // New modes from the trial forces.
    bool same = true;
    std::vector<Mode> next(nc);
    for (int i = 0; i < nc; ++i) {
      const WeightContact& c = p.contacts[i];
      next[i] = ClassifyTrial(p, c, c.preload + p.contact_stiffness * (b[i] * x));
      if (next[i].mode != modes[i].mode ||
          (next[i].mode == ContactMode::kSlide && (next[i].direction - modes[i].direction).norm() > 1e-7))
        same = false;
    }
    if (same) {
      state.translation = x.head<3>();
      state.rotation = x.segment<3>(3);
      for (size_t m = 0; m < columns.size(); ++m) state.joint_deflection[columns[m]] = x[6 + m];
      for (int i = 0; i < nc; ++i) {
        const WeightContact& c = p.contacts[i];
        state.modes[i] = modes[i].mode;
        const Vec3 trial = c.preload + p.contact_stiffness * (b[i] * x);
        if (modes[i].mode == ContactMode::kStick) {
          state.forces[i] = trial;
        } else if (modes[i].mode == ContactMode::kSlide) {
          const double fn = c.normal.dot(trial);
          state.forces[i] = fn * (c.normal + PolygonFrictionRadius(c.normal, c.mu, p.friction_edges, modes[i].direction) *
                                                 modes[i].direction);
        }
      }
      bool any_closed = false;
      for (ContactMode m : state.modes) any_closed |= m != ContactMode::kOpen;
      if (!any_closed) {
        state.reason = "every contact opens";
      } else if (state.translation.norm() > p.max_translation) {
        state.reason = "settles " + std::to_string(state.translation.norm() * 1e3) + " mm away";
      } else if (state.rotation.norm() > p.max_rotation) {
        state.reason = "settles " + std::to_string(state.rotation.norm() * 180.0 / kPi) + " deg away";
      } else {
        state.held = true;
      }
      return state;
    }
    modes = next;
  }
  state.reason = "the contact modes did not settle in " + std::to_string(p.max_iterations) + " iterations";
  return state;
}

WeightResult AnalyzeWeightHold(const WeightProblem& p) {
  WeightResult result;
  result.at_weight = SettleUnderLoad(p, 1.0);
  result.solves = 1;
  double lo = 0.0, hi = 1.0;  // held at lo (or lo = 0), not held at hi
  if (result.at_weight.held) {
    lo = 1.0;
    hi = p.margin_cap;
    result.solves++;
    if (SettleUnderLoad(p, hi).held) {
      result.margin = hi;
      return result;
    }
  }
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    result.solves++;
    (SettleUnderLoad(p, mid).held ? lo : hi) = mid;
  }
  result.margin = lo;
  return result;
}

}  // namespace graspsim
