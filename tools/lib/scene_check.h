// `simulate --check`: what a user needs to trust a loaded scene.
#pragma once

#include <ostream>

#include "core/scene.h"

namespace graspsim {

// Prints the files read, hand joints, design ratios, object, run parameters with units, and warnings.
void PrintSceneCheck(const Scene& scene, std::ostream& out);

}  // namespace graspsim
