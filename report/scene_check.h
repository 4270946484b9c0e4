// `simulate --check`: what a user needs to trust a loaded scene.
#pragma once

#include <ostream>

#include "core/convex_decomposition.h"
#include "core/scene.h"

namespace graspsim {

// Prints the files read, hand joints, design ratios, object, run parameters with units, and
// warnings; for a one-surface object also its convex decomposition (`decomposition`, when given:
// parts, deviation, computed or from the cache).
void PrintSceneCheck(const Scene& scene, const RunOptions& options, std::ostream& out,
                     const Decomposition* decomposition = nullptr);

}  // namespace graspsim
