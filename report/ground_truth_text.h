// How the reports name the ground truth their `held` figures use (experiment/ground_truth.h):
// the consensus of both engines, or the one engine's verdict.
#pragma once

#include <string>
#include <vector>

#include "experiment/pipeline.h"

namespace graspsim {

// A column's or heading's short name of the ground truth of engine `engine` ("both",
// "bullet", "mujoco", VariantScore::engine): "consensus", "Bullet", "MuJoCo", else "dynamic check".
std::string GroundTruthLabel(const std::string& engine);

// What `held` means over the runs, as a phrase for a sentence ("Held: ..."): the consensus of both
// engines with the count of uncertain candidates left out, one engine's verdict, or (runs on
// different engines) each object's.
std::string GroundTruthPhrase(const std::vector<const SceneRun*>& runs);

}  // namespace graspsim
