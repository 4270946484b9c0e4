// bench_quasistatic: time per candidate and per QP of the quasistatic analysis (approach +
// Algorithm 1 + GWS epsilon) over a scene's candidates, on one thread. Prints figures only.
//
//   bench_quasistatic [--scene scenes/mug.yaml] [--repeat 1]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <numeric>
#include <vector>

#include "core/candidates.h"
#include "core/scene.h"
#include "quasistatic/grasp_analysis.h"
#include "tools/lib/cli.h"

namespace graspsim {
namespace {

// Processor time of the calling thread (s): unlike wall time, not inflated by other processes.
double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))];
}

// Analyses every candidate of `scene` `repeat` times on one thread and prints the figures.
void Bench(const Scene& scene, int repeat) {
  const std::vector<Candidate> candidates = GenerateCandidates(scene);
  QsWorkspace ws(scene);
  std::vector<double> per_candidate, per_candidate_cpu, per_qp, qps, stable_times;
  std::map<std::string, int> outcomes;
  double total = 0.0, qp_total = 0.0, queries = 0.0;
  for (int pass = 0; pass < repeat; ++pass)
    for (const Candidate& c : candidates) {
      const double cpu0 = ThreadSeconds();
      const QsResult r = AnalyzeCandidate(scene, c, &ws);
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
  std::printf("scene %s (%s, %d triangles): %zu candidates x %d pass(es), one thread\n", scene.name.c_str(),
              scene.object.convex_parts ? "convex parts" : "one surface", scene.object.mesh.NumTriangles(),
              candidates.size(), repeat);
  std::printf("per candidate: median %.2f ms, p90 %.2f ms, mean %.2f ms, max %.2f ms\n",
              1e3 * Percentile(per_candidate, 0.5), 1e3 * Percentile(per_candidate, 0.9),
              1e3 * total / per_candidate.size(), 1e3 * Percentile(per_candidate, 1.0));
  std::printf("per candidate, processor time of the thread: median %.2f ms, p90 %.2f ms\n",
              1e3 * Percentile(per_candidate_cpu, 0.5), 1e3 * Percentile(per_candidate_cpu, 0.9));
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
}

int Main(int argc, char** argv) {
  CLI::App app{"bench_quasistatic: quasistatic analysis time per candidate and per QP, one thread"};
  std::vector<std::string> scene_paths;
  int repeat = 1;
  app.add_option("--scene", scene_paths, "scene YAML file(s), benchmarked one after the other (default: the shipped mug)");
  app.add_option("--repeat", repeat, "passes over the candidates")->check(CLI::PositiveNumber);
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  if (scene_paths.empty()) scene_paths.push_back(ShippedScene(FindScenesDir(""), "mug"));
  std::vector<Scene> scenes;
  for (const std::string& path : scene_paths) scenes.push_back(LoadScene(path, StderrWarnings("bench_quasistatic")));
  for (size_t i = 0; i < scenes.size(); ++i) {
    if (i > 0) std::printf("\n");
    Bench(scenes[i], repeat);
  }
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("bench_quasistatic", [&] { return graspsim::Main(argc, argv); });
}
