// Surfaces of revolution about z, shared by every object generator (the shipped surfaces and the
// random corpus objects).
#pragma once

#include <utility>
#include <vector>

#include "core/mesh.h"
#include "core/types.h"

namespace graspsim {

// A meridian of a surface of revolution: points (r, z), from a point on the axis to a point on
// the axis, with the solid on the left when walked in order (r to the right, z up): outward
// along the bottom, up the outside, over the rim, down the inside, inward over the inner bottom.
using Profile = std::vector<Eigen::Vector2d>;

// cos and sin that return exact zeros at quarter turns, so extreme vertices land exactly.
double Cos(double angle);
double Sin(double angle);

// How the cross-section departs from a circle: its radius at angle a is scaled by
// (1 + lobe cos(lobes a + phase)) and its y by `stretch`. The default is a circle.
struct RevolveShape {
  double lobe{0.0};
  int lobes{0};
  double phase{0.0};
  double stretch{1.0};
};

// Revolves `profile` about z in n segments (vertex k at angle 2 pi k / n, k = 0 on +x) into
// `part`, in the profile's units; a profile point on the axis is one vertex. Returns ring[i][k],
// the vertex of profile point i at angle k. The quads listed in `skip` as (profile step i -> i +
// 1, angle step k -> k + 1) are left out (holes for a handle); vertices they alone used stay
// unreferenced. Quads are split along (k, i) - (k + 1, i + 1); at a pole they are fans.
std::vector<std::vector<int>> Revolve(const Profile& profile, int n, const std::vector<std::pair<int, int>>& skip,
                                      MeshPart* part, const RevolveShape& shape = {});

}  // namespace graspsim
