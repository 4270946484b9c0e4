// bench_fidelity: processor time of the fidelity report's model variants (experiment/fidelity.h,
// ScoreVariants) over each scene's candidates, from the placements of the scene's own run, on one
// thread. The dynamic check is left out (the variants' cost is their analyses); prints figures only.
//
//   bench_fidelity [--scene scenes/mug.yaml ...]     (default: the paper's five objects)
#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/scene.h"
#include "experiment/fidelity.h"
#include "experiment/pipeline.h"
#include "tools/cli.h"

namespace graspsim {
namespace {

int Main(int argc, char** argv) {
  CLI::App app{"bench_fidelity: processor time of the fidelity report's model variants, one thread"};
  std::vector<std::string> scene_paths;
  app.add_option("--scene", scene_paths, "scene YAML file(s) (default: the paper's five objects)");
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  if (scene_paths.empty()) scene_paths = PaperScenes(FindScenesDir(""));
  const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  double total = 0.0;
  for (const std::string& path : scene_paths) {
    const SceneFile file = LoadSceneFile(path, StderrWarnings("bench_fidelity"));
    PipelineOptions pipeline;
    pipeline.dynamics = PipelineOptions::DynamicsMode::kNone;
    pipeline.threads = 1;
    pipeline.quiet = true;
    const SceneRun run = RunScene(file.scene, file.options, pipeline);
    const std::shared_ptr<const SceneGeometry> geometry = BuildSceneGeometry(file.scene);
    const std::clock_t c0 = std::clock();
    const std::vector<VariantScore> scores = ScoreVariants(file.scene, file.options, geometry, run.records);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    int stable = 0;
    for (const VariantScore& s : scores) stable += s.stable;
    std::printf("%s: %zu candidates, %zu variants, %d stable in all, ScoreVariants CPU %.2f s\n",
                file.scene.name.c_str(), run.records.size(), scores.size(), stable, cpu);
    total += cpu;
  }
  std::printf("total ScoreVariants CPU %.2f s\n", total);
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("bench_fidelity", [&] { return graspsim::Main(argc, argv); });
}
