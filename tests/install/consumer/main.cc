// consumer: loads the installed mug scene, analyses one candidate through the quasistatic stage
// and runs the grasp-planning experiment (RunScene) on the scene's first 40 candidates, the
// dynamic check on its top grasps, printing what each gives.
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
#include "experiment/pipeline.h"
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
    graspsim::PipelineOptions pipeline;
    pipeline.dynamics = graspsim::PipelineOptions::DynamicsMode::kTop;
    pipeline.limit = 40;
    pipeline.threads = 2;
    pipeline.quiet = true;
    const graspsim::SceneRun run = graspsim::RunScene(scene, file.options, pipeline);
    std::printf("run: %zu candidates, %d stable, top %zu, %d held\n", run.records.size(), run.num_stable,
                run.top.size(), run.num_top_held);
    return 0;
  } catch (const graspsim::InputError& e) {
    std::fprintf(stderr, "consumer: error: %s\n", e.what());
    return 2;
  }
}
