#include "core/actuation.h"

#include "core/scene.h"

namespace graspsim {

Actuation HandActuation(const Hand& hand, double tendon_force, double default_damping) {
  const int n = hand.NumJoints();
  Actuation a;
  a.moment_arm.resize(n);
  a.stiffness.resize(n);
  a.rest.resize(n);
  a.damping.resize(n);
  for (int j = 0; j < n; ++j) {
    const Joint& jt = hand.joints[j];
    a.moment_arm[j] = jt.moment_arm;
    a.stiffness[j] = jt.stiffness;
    a.rest[j] = jt.rest;
    a.damping[j] = jt.damping > 0.0 ? jt.damping : default_damping;
  }
  a.tendon_force = tendon_force;
  a.torque_ratio = hand.torque_ratio;
  a.stiffness_ratio = hand.stiffness_ratio;
  return a;
}

Actuation SceneActuation(const Scene& scene) {
  return HandActuation(scene.hand, scene.quasistatic.tendon_force, scene.dynamics.joint_damping);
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
      actuation.moment_arm[j] = torque_ratio * actuation.moment_arm[root];
      actuation.stiffness[j] = stiffness_ratio * actuation.stiffness[root];
    }
  }
  return actuation;
}

VecX RestPosture(const Hand& hand, const Actuation& actuation) { return hand.Clamp(actuation.rest); }

VecX FreePosture(const Hand& hand, const Actuation& actuation, double alpha) {
  VecX q(actuation.NumJoints());
  for (int j = 0; j < q.size(); ++j) {
    const double k = actuation.stiffness[j];
    q[j] = k > 0.0 ? actuation.rest[j] + actuation.moment_arm[j] * alpha / k : actuation.rest[j];
  }
  return hand.Clamp(q);
}

VecX ActuationTorque(const Actuation& actuation, double alpha, const VecX& q) {
  VecX tau(actuation.NumJoints());
  for (int j = 0; j < tau.size(); ++j)
    tau[j] = actuation.moment_arm[j] * alpha - actuation.stiffness[j] * (q[j] - actuation.rest[j]);
  return tau;
}

}  // namespace graspsim
