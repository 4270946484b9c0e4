#include "report/ground_truth_text.h"

#include "experiment/ground_truth.h"

namespace graspsim {

std::string GroundTruthLabel(const std::string& engine) {
  if (engine == "both") return "consensus";
  if (engine == "bullet") return "Bullet";
  if (engine == "mujoco") return "MuJoCo";
  return "dynamic check";
}

std::string GroundTruthPhrase(const std::vector<const SceneRun*>& runs) {
  std::string engine;
  size_t uncertain = 0;
  for (const SceneRun* run : runs) {
    uncertain += UncertainIds(run->records).size();
    for (const CandidateRecord& r : run->records) {
      if (!r.has_dynamics) continue;
      const std::string e = r.dyn.engines.size() == 2 ? "both" : r.dyn.engine;
      engine = engine.empty() || engine == e ? e : "mixed";
    }
  }
  const std::string left_out = "the " + std::to_string(uncertain) + " uncertain candidate" +
                               (uncertain == 1 ? ", held by one engine only, is" : "s, held by one engine only, are") +
                               " left out";
  if (engine == "both") return "both engines hold (the consensus of Bullet and MuJoCo); " + left_out;
  if (engine == "mixed")
    return "each object's dynamic check: both engines hold where both ran (" + left_out +
           "), else the one engine's verdict `held`";
  if (engine == "bullet" || engine == "mujoco") return GroundTruthLabel(engine) + "'s verdict `held`";
  return "the dynamic check's verdict `held`";
}

}  // namespace graspsim
