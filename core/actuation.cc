#include "core/actuation.h"

#include <algorithm>

#include "core/scene.h"

namespace graspsim {

double Actuation::RampEnd() const { return max_forces.size() > 0 ? max_forces.maxCoeff() : 0.0; }

VecX Actuation::TendonForces(double s) const {
  VecX alpha(NumTendons());
  for (int t = 0; t < alpha.size(); ++t) alpha[t] = std::min(s, max_forces[t]);
  return alpha;
}

double Actuation::TendonTorque(int j, const VecX& alpha) const {
  // Summed in tendon order from the first term, so that one tendon gives r_j alpha exactly.
  double tau = moment_arms(j, 0) * alpha[0];
  for (int t = 1; t < NumTendons(); ++t) tau += moment_arms(j, t) * alpha[t];
  return tau;
}

double Actuation::RampTorque(int j, double s) const {
  double tau = moment_arms(j, 0) * std::min(s, max_forces[0]);
  for (int t = 1; t < NumTendons(); ++t) tau += moment_arms(j, t) * std::min(s, max_forces[t]);
  return tau;
}

Actuation HandActuation(const Hand& hand, double tendon_force, double default_damping) {
  const int n = hand.NumJoints();
  Actuation a;
  a.stiffness.resize(n);
  a.rest.resize(n);
  a.damping.resize(n);
  for (int j = 0; j < n; ++j) {
    const Joint& jt = hand.joints[j];
    a.stiffness[j] = jt.stiffness;
    a.rest[j] = jt.rest;
    a.damping[j] = jt.damping > 0.0 ? jt.damping : default_damping;
  }
  if (hand.tendons.empty()) {
    a.moment_arms.resize(n, 1);
    for (int j = 0; j < n; ++j) a.moment_arms(j, 0) = hand.joints[j].moment_arm;
    a.max_forces = VecX::Constant(1, tendon_force);
    a.tendon_names = {"tendon"};
  } else {
    const int m = static_cast<int>(hand.tendons.size());
    a.moment_arms.resize(n, m);
    a.max_forces.resize(m);
    for (int t = 0; t < m; ++t) {
      a.moment_arms.col(t) = hand.tendons[t].moment_arm;
      a.max_forces[t] = hand.tendons[t].max_force;
      a.tendon_names.push_back(hand.tendons[t].name);
    }
  }
  a.torque_ratio = hand.torque_ratio;
  a.stiffness_ratio = hand.stiffness_ratio;
  return a;
}

Actuation SceneActuation(const Scene& scene, const RunOptions& options) {
  return HandActuation(scene.hand, options.quasistatic.tendon_force, options.dynamics.joint_damping);
}

Actuation WithDesignRatios(const Hand& hand, Actuation actuation, double torque_ratio,
                           double stiffness_ratio) {
  actuation.torque_ratio = torque_ratio;
  actuation.stiffness_ratio = stiffness_ratio;
  for (const Finger& finger : hand.fingers) {
    if (finger.joints.empty()) continue;
    const int root = finger.joints.front();
    for (size_t i = 1; i < finger.joints.size(); ++i) {
      const int j = finger.joints[i];
      for (int t = 0; t < actuation.NumTendons(); ++t)
        actuation.moment_arms(j, t) = torque_ratio * actuation.moment_arms(root, t);
      actuation.stiffness[j] = stiffness_ratio * actuation.stiffness[root];
    }
  }
  return actuation;
}

VecX RestPosture(const Hand& hand, const Actuation& actuation) { return hand.Clamp(actuation.rest); }

VecX FreePosture(const Hand& hand, const Actuation& actuation, double s) {
  const VecX alpha = actuation.TendonForces(s);
  VecX q(actuation.NumJoints());
  for (int j = 0; j < q.size(); ++j) {
    const double k = actuation.stiffness[j];
    q[j] = k > 0.0 ? actuation.rest[j] + actuation.TendonTorque(j, alpha) / k : actuation.rest[j];
  }
  return hand.Clamp(q);
}

VecX ActuationTorque(const Actuation& actuation, double s, const VecX& q) {
  return ActuationTorque(actuation, actuation.TendonForces(s), q);
}

VecX ActuationTorque(const Actuation& actuation, const VecX& alpha, const VecX& q) {
  VecX tau(actuation.NumJoints());
  for (int j = 0; j < tau.size(); ++j)
    tau[j] = actuation.TendonTorque(j, alpha) - actuation.stiffness[j] * (q[j] - actuation.rest[j]);
  return tau;
}

}  // namespace graspsim
