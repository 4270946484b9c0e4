// bench_quasistatic: time per candidate and per QP of the quasistatic analysis (approach +
// Algorithm 1 + GWS epsilon, and the pose samples of the stable grasps when the model has them)
// over a scene's candidates, on one thread. Prints figures only.
//
//   bench_quasistatic [--scene scenes/mug.yaml] [--repeat 1] [--model paper --model robust]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "core/candidates.h"
#include "core/scene.h"
#include "core/actuation.h"
#include "quasistatic/analysis_stage.h"
#include "tools/bench_stats.h"
#include "tools/cli.h"

namespace graspsim {
namespace {

// Analyses every candidate of `scene` `repeat` times on one thread and prints the figures; returns
// the median and the mean processor time per candidate (s).
std::pair<double, double> Bench(const Scene& scene, const RunOptions& options, int repeat) {
  const std::vector<Candidate> candidates = GenerateCandidates(scene, options.planner);
  QsWorkspace ws(scene);
  const Actuation actuation = SceneActuation(scene, options);
  std::vector<double> per_candidate, per_candidate_cpu, per_qp, qps, stable_times;
  std::map<std::string, int> outcomes;
  double total = 0.0, qp_total = 0.0, queries = 0.0;
  for (int pass = 0; pass < repeat; ++pass)
    for (const Candidate& c : candidates) {
      const double cpu0 = ThreadSeconds();
      const QsResult r = AnalyzeCandidate(scene, options.quasistatic, c, actuation, &ws).result;
      per_candidate_cpu.push_back(ThreadSeconds() - cpu0);
      per_candidate.push_back(r.seconds);
      qps.push_back(r.num_qps);
      total += r.seconds;
      qp_total += r.qp_seconds;
      queries += r.num_distance_queries;
      if (r.num_qps > 0) per_qp.push_back(r.qp_seconds / r.num_qps);
      if (r.outcome == QsOutcome::kStable) stable_times.push_back(r.seconds);
      if (pass == 0) outcomes[OutcomeName(r.outcome)]++;
    }
  std::printf("scene %s, model %s (%s, %d triangles): %zu candidates x %d pass(es), one thread\n",
              scene.name.c_str(), OptionToString(options.quasistatic.model),
              scene.object.convex_parts ? "convex parts" : "one surface", scene.object.mesh.NumTriangles(),
              candidates.size(), repeat);
  std::printf("per candidate: median %.2f ms, p90 %.2f ms, mean %.2f ms, max %.2f ms\n",
              1e3 * Percentile(per_candidate, 0.5), 1e3 * Percentile(per_candidate, 0.9),
              1e3 * total / per_candidate.size(), 1e3 * Percentile(per_candidate, 1.0));
  std::printf("per candidate, processor time of the thread: median %.2f ms, p90 %.2f ms, mean %.2f ms\n",
              1e3 * Percentile(per_candidate_cpu, 0.5), 1e3 * Percentile(per_candidate_cpu, 0.9),
              1e3 * std::accumulate(per_candidate_cpu.begin(), per_candidate_cpu.end(), 0.0) / per_candidate_cpu.size());
  std::printf("per stable candidate: median %.2f ms (%zu stable; the paper: 100-200 ms)\n",
              1e3 * Percentile(stable_times, 0.5), stable_times.size());
  std::printf("per QP (candidate means): median %.2f ms, p90 %.2f ms; QPs per candidate: mean %.2f, max %.0f\n",
              1e3 * Percentile(per_qp, 0.5), 1e3 * Percentile(per_qp, 0.9),
              std::accumulate(qps.begin(), qps.end(), 0.0) / qps.size(), Percentile(qps, 1.0));
  std::printf("time in QPs: %.0f%% of %.2f s; distance queries per candidate: mean %.0f\n", 100.0 * qp_total / total,
              total, queries / per_candidate.size());
  std::printf("outcomes:");
  for (const auto& [k, v] : outcomes) std::printf(" %s %d", k.c_str(), v);
  std::printf("\n");
  return {Percentile(per_candidate_cpu, 0.5),
          std::accumulate(per_candidate_cpu.begin(), per_candidate_cpu.end(), 0.0) / per_candidate_cpu.size()};
}

int Main(int argc, char** argv) {
  CLI::App app{"bench_quasistatic: quasistatic analysis time per candidate and per QP, one thread"};
  std::vector<std::string> scene_paths;
  int repeat = 1;
  app.add_option("--scene", scene_paths, "scene YAML file(s), benchmarked one after the other (default: the shipped mug)");
  app.add_option("--repeat", repeat, "passes over the candidates")->check(CLI::PositiveNumber);
  std::vector<std::string> models;
  app.add_option("--model", models, "quasistatic.model to run each scene with, in turn (default: the scene's own)")
      ->check(CLI::IsMember(OptionChoices<AnalysisModel>()));
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  if (scene_paths.empty()) scene_paths.push_back(ShippedScene(FindScenesDir(""), "mug"));
  std::vector<SceneFile> scenes;
  for (const std::string& path : scene_paths) scenes.push_back(LoadSceneFile(path, StderrWarnings("bench_quasistatic")));
  if (models.empty()) models.push_back("");
  for (size_t i = 0; i < scenes.size(); ++i) {
    if (i > 0) std::printf("\n");
    std::vector<std::pair<double, double>> times;
    for (const std::string& model : models) {
      RunOptions options = scenes[i].options;
      if (!model.empty()) StringToOption(model, &options.quasistatic.model);
      times.push_back(Bench(scenes[i].scene, options, repeat));
    }
    for (size_t m = 1; m < models.size(); ++m)
      std::printf("%s: processor time per candidate, %s / %s: median %.2f / %.2f ms = %.2fx, mean %.2f / %.2f ms = "
                  "%.2fx\n",
                  scenes[i].scene.name.c_str(), models[m].c_str(), models[0].c_str(), 1e3 * times[m].first,
                  1e3 * times[0].first, times[0].first > 0.0 ? times[m].first / times[0].first : 0.0,
                  1e3 * times[m].second, 1e3 * times[0].second,
                  times[0].second > 0.0 ? times[m].second / times[0].second : 0.0);
  }
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("bench_quasistatic", [&] { return graspsim::Main(argc, argv); });
}
