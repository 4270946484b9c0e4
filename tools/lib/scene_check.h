// `simulate --check`: what a user needs to trust a loaded scene.
#pragma once

#include <ostream>

#include "core/scene.h"

namespace graspsim {

// Prints the files read, the hand's joints (limits, moment arms, stiffnesses, rest angles),
// the design ratios and the object's bounding box, mass, centre of mass, rho and parts.
void PrintSceneCheck(const Scene& scene, std::ostream& out);

}  // namespace graspsim
