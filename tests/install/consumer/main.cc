// consumer: loads the installed mug scene and analyses one candidate, printing its outcome.
//
//   consumer [CANDIDATE]     (default 12, the mug's best quasistatic grasp)
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/candidates.h"
#include "core/error.h"
#include "core/scene.h"
#include "core/actuation.h"
#include "quasistatic/analysis_stage.h"

int main(int argc, char** argv) {
  const int id = argc > 1 ? std::atoi(argv[1]) : 12;
  try {
    const std::string path = std::string(GRASPSIM_SCENES_DIR) + "/mug.yaml";
    const graspsim::SceneFile file = graspsim::LoadSceneFile(path);
    const graspsim::Scene& scene = file.scene;
    const std::vector<graspsim::Candidate> candidates = graspsim::GenerateCandidates(scene, file.options.planner);
    graspsim::QsWorkspace workspace(scene);
    const graspsim::QsResult r = graspsim::AnalyzeCandidate(scene, file.options.quasistatic, candidates.at(id),
                                                            graspsim::SceneActuation(scene, file.options), &workspace)
                                     .result;
    std::printf("%s: %zu candidates; candidate %d: %s, quality %.6g, epsilon %.6g, %zu contacts\n", path.c_str(),
                candidates.size(), id, graspsim::OutcomeName(r.outcome), r.quality, r.epsilon, r.contacts.size());
    return 0;
  } catch (const graspsim::InputError& e) {
    std::fprintf(stderr, "consumer: error: %s\n", e.what());
    return 2;
  }
}
