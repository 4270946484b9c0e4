// Ferrari-Canny grasp wrench space quality, L1 version (paper section III-C, ref. [22]):
// the convex hull of the wrenches of unit normal force along every friction-cone edge of every
// contact (torque divided by rho), and epsilon = the distance from the origin to its nearest facet
// when the origin is strictly inside, else 0.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace graspsim {

struct GwsContact {
  Vec3 point;   // contact point, object frame (m)
  Vec3 normal;  // unit, into the object (the way the hand pushes)
  double mu;    // Coulomb friction coefficient
};

struct GwsResult {
  double epsilon{0.0};        // distance from the origin to the hull boundary (N, torque / rho)
  bool origin_inside{false};  // the origin is strictly inside the hull
  int num_wrenches{0};        // hull input points: contacts x friction edges
  int num_facets{0};          // facets of the hull (0 when it was not built)
  std::string message;        // why epsilon is 0, when it is
};

// Epsilon of the contacts about the object's centre of mass; rho scales torques (m). Degenerate
// input (wrenches spanning fewer than 6 dimensions, qhull failures) gives 0 and a message.
[[nodiscard]] GwsResult ComputeGwsEpsilon(const std::vector<GwsContact>& contacts, const Vec3& com,
                                          double rho, int friction_edges);

}  // namespace graspsim
