// sweep: the hand-design study of the paper's Fig. 2. For every torque ratio x stiffness ratio
// cell, the quasistatic analysis of a fixed set of candidates per object; heatmaps per object
// (normalized by its maximum) and of their average; the best design.
//
//   sweep --all                                   the five objects, 0.2:1.0:0.2 x 0.1:1.0:0.1
//   sweep --scene my.yaml --torque 0.2:1:0.1 --stiffness 0.1:1:0.05 --candidates 200
//   sweep --objects DIR --hand HAND.yaml [--slurm]  a corpus: out/sweep/<corpus>/ (docs/design.md 18)
//
// Finished cells are saved in out/sweep/sweep_state.json: a rerun with the same arguments resumes
// (--fresh starts over). Exit codes: 0 success, 2 bad input, 1 internal failure.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "core/error.h"
#include "tools/cli.h"
#include "corpus/corpus_sweep.h"
#include "core/scene.h"
#include "experiment/design_sweep.h"
#include "report/sweep_outputs.h"

namespace graspsim {
namespace {

int Main(int argc, char** argv) {
  CLI::App app{"graspsim sweep: stable grasps over hand design ratios (the paper's Fig. 2)"};
  std::vector<std::string> scene_paths;
  bool all = false;
  std::string torque = "0.2:1.0:0.2", stiffness = "0.1:1.0:0.1";
  SweepOptions options;
  app.add_option("--scene", scene_paths, "scene YAML file(s)");
  app.add_flag("--all", all, "the paper's five objects");
  std::string scenes_dir;
  AddScenesDirOption(&app, &scenes_dir);
  app.add_option("--torque", torque, "torque ratios start:stop:step (default 0.2:1.0:0.2)");
  app.add_option("--stiffness", stiffness, "stiffness ratios start:stop:step (default 0.1:1.0:0.1)");
  app.add_option("--candidates", options.candidates, "candidates per object (default 400)")->check(CLI::PositiveNumber);
  app.add_option("--out", options.out_dir, "output folder (default out/sweep)");
  app.add_option("--threads", options.threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--fresh", options.fresh, "ignore the cells saved by an earlier run");
  app.add_flag("--quiet", options.quiet, "no progress on stderr");
  CorpusFlags corpus;
  AddCorpusOptions(&app, &corpus);
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  CheckOutputFolder(options.out_dir, "--out");
  try {
    options.torque = ParseRatioRange(torque);
    options.stiffness = ParseRatioRange(stiffness);
  } catch (const std::invalid_argument& e) {
    std::cerr << "sweep: error: " << e.what() << "\n";
    return 2;
  }
  if (corpus.Given()) {
    if (all || !scene_paths.empty())
      throw InputError(corpus.manifest.empty() ? corpus.objects_dir : corpus.manifest,
                       "a corpus (--objects, --manifest) goes without --scene and --all");
    return SweepCorpus(corpus, options);
  }
  if (!corpus.hand.empty() || !corpus.templ.empty() || corpus.OnSlurm() || corpus.shard >= 0 || corpus.merge)
    throw InputError(!corpus.hand.empty() ? corpus.hand : corpus.templ,
                     "--hand, --template and the Slurm flags are for a corpus (--objects DIR or --manifest FILE)");
  if (all || !scenes_dir.empty()) scenes_dir = FindScenesDir(scenes_dir);
  if (all) {
    const std::vector<std::string> paper = PaperScenes(scenes_dir);
    scene_paths.insert(scene_paths.end(), paper.begin(), paper.end());
  }
  if (scene_paths.empty()) {
    std::cerr << "sweep: error: give --scene FILE (one or more) or --all\n";
    return 2;
  }
  std::vector<SceneFile> scenes;
  for (const std::string& path : scene_paths) scenes.push_back(LoadSceneFile(path, StderrWarnings("sweep")));
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<SweepCell> cells = RunSweep(scenes, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const SweepSummary s = WriteSweepOutputs(cells, options, wall);
  std::printf("sweep: %zu cells over %zu object(s), %.1f s\n", cells.size(), scenes.size(), wall);
  std::printf("best design (average of normalized counts %.2f): torque ratio %.2f, stiffness ratio %.2f "
              "(the paper: 0.6, 0.3)\n",
              s.best_average, s.best_torque_ratio, s.best_stiffness_ratio);
  std::printf("wrote %s/{sweep.csv,sweep.json,best.txt,heatmap_*.png,sweep.html,viewer/}\n", options.out_dir.c_str());
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("sweep", [&] { return graspsim::Main(argc, argv); });
}
