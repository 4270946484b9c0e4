// Benchmark of the hold's early end (docs/design.md section 7, "Early end"): every candidate of
// the given scenes run with dynamics.early_end off and on, on each engine, from the same
// placement; prints the share of verdicts unchanged, the candidates whose verdict changed, and
// the steps and thread CPU seconds per candidate with the early end off and on.
//
//   bench_early_end [--engines bullet,mujoco] [--threads 2] [--stride 1] [--hold-test gravity|directions]
//                   [scenes/mug.yaml ...]   (default: the five Table II scenes)
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/actuation.h"
#include "core/candidates.h"
#include "core/collision.h"
#include "core/error.h"
#include "core/placement.h"
#include "core/scene.h"
#include "core/scene_params.h"
#include "dynamics/dynamic_grasp.h"

namespace {

using graspsim::DynamicResult;
using graspsim::DynamicsEngine;

void Usage() {
  std::fprintf(stderr,
               "usage: bench_early_end [--engines bullet,mujoco] [--threads N] [--stride K]\n"
               "                       [--hold-test gravity|directions] [SCENE.yaml ...]\n");
}

// One candidate on one engine, early end off and on.
struct Pair {
  bool run{false};  // false: no contact
  DynamicResult off, on;
};

struct Totals {
  int runs{0}, unchanged{0}, held_off{0}, held_on{0};
  long steps_off{0}, steps_on{0};
  double cpu_off{0.0}, cpu_on{0.0};
  void Add(const Pair& p) {
    if (!p.run) return;
    ++runs;
    unchanged += p.off.verdict == p.on.verdict;
    held_off += p.off.verdict == DynamicResult::Verdict::kHeld;
    held_on += p.on.verdict == DynamicResult::Verdict::kHeld;
    steps_off += p.off.steps;
    steps_on += p.on.steps;
    cpu_off += p.off.cpu_seconds;
    cpu_on += p.on.cpu_seconds;
  }
  void Print(const char* label) const {
    if (runs == 0) return;
    std::printf("  %-8s %-7s runs %4d  unchanged %4d (%.2f%%)  held %3d -> %3d  steps/cand %6.0f -> %6.0f  "
                "cpu/cand %.4f s -> %.4f s (x%.2f)\n",
                label, "", runs, unchanged, 100.0 * unchanged / runs, held_off, held_on,
                double(steps_off) / runs, double(steps_on) / runs, cpu_off / runs, cpu_on / runs,
                cpu_on > 0 ? cpu_off / cpu_on : 0.0);
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace graspsim;
  std::vector<std::string> scenes;
  std::vector<DynamicsEngine> engines = {DynamicsEngine::kBullet, DynamicsEngine::kMujoco};
  int threads = 2, stride = 1;
  HoldTest hold_test = HoldTest::kGravity;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) { Usage(); std::exit(2); }
      return argv[++i];
    };
    if (a == "--threads") threads = std::max(1, std::atoi(next()));
    else if (a == "--stride") stride = std::max(1, std::atoi(next()));
    else if (a == "--hold-test") {
      const std::string t = next();
      if (t != "gravity" && t != "directions") { Usage(); return 2; }
      hold_test = t == "directions" ? HoldTest::kDirections : HoldTest::kGravity;
    } else if (a == "--engines") {
      engines.clear();
      std::string list = next();
      size_t start = 0;
      while (start <= list.size()) {
        const size_t comma = std::min(list.find(',', start), list.size());
        DynamicsEngine e;
        if (!ParseDynamicsEngine(list.substr(start, comma - start), &e) || e == DynamicsEngine::kBoth) {
          Usage();
          return 2;
        }
        engines.push_back(e);
        start = comma + 1;
      }
    } else if (!a.empty() && a[0] == '-') {
      Usage();
      return 2;
    } else {
      scenes.push_back(a);
    }
  }
  if (scenes.empty())
    for (const char* s : {"mug", "glass", "flask", "plane", "phone"})
      scenes.push_back(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/" + s + ".yaml");

  std::vector<Totals> all(engines.size());
  for (const std::string& path : scenes) {
    Scene off_scene, on_scene;
    try {
      off_scene = LoadScene(path, [](const std::string&) {});
    } catch (const InputError& e) {
      std::fprintf(stderr, "bench_early_end: %s\n", e.what());
      return 2;
    }
    off_scene.dynamics.early_end = false;
    off_scene.dynamics.hold_test = hold_test;
    on_scene = off_scene;
    on_scene.dynamics.early_end = true;
    const auto off_geometry = BuildSceneGeometry(off_scene);
    const auto on_geometry = BuildSceneGeometry(on_scene);
    const std::vector<Candidate> candidates = GenerateCandidates(on_scene);
    std::vector<size_t> picked;
    for (size_t c = 0; c < candidates.size(); c += stride) picked.push_back(c);
    std::vector<std::vector<Pair>> pairs(engines.size(), std::vector<Pair>(picked.size()));

    std::atomic<size_t> next_index{0};
    auto worker = [&]() {
      GraspSimulator off_sim(off_scene, off_geometry), on_sim(on_scene, on_geometry);
      CollisionWorld collision(on_scene, on_geometry);
      const Actuation actuation = SceneActuation(on_scene);
      for (size_t k = next_index++; k < picked.size(); k = next_index++) {
        const Placement placement = Place(on_scene, candidates[picked[k]], &collision);
        if (!placement.contact) continue;
        for (size_t e = 0; e < engines.size(); ++e) {
          Pair& p = pairs[e][k];
          p.run = true;
          p.off = off_sim.SimulateWith(engines[e], placement, actuation);
          p.on = on_sim.SimulateWith(engines[e], placement, actuation);
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();

    std::printf("%s: %zu candidates, %zu run (stride %d), hold_test %s\n", on_scene.name.c_str(), candidates.size(),
                picked.size(), stride, hold_test == HoldTest::kDirections ? "directions" : "gravity");
    for (size_t e = 0; e < engines.size(); ++e) {
      Totals scene_totals;
      for (const Pair& p : pairs[e]) scene_totals.Add(p), all[e].Add(p);
      scene_totals.Print(DynamicsEngineName(engines[e]));
      for (size_t k = 0; k < picked.size(); ++k) {
        const Pair& p = pairs[e][k];
        if (!p.run || p.off.verdict == p.on.verdict) continue;
        std::printf("    changed #%d %s roll %.0f: off %s (%d steps; %s) -> on %s (%d steps; %s)\n",
                    candidates[picked[k]].id, candidates[picked[k]].face.c_str(), candidates[picked[k]].roll_deg,
                    VerdictName(p.off.verdict), p.off.steps, p.off.message.c_str(), VerdictName(p.on.verdict),
                    p.on.steps, p.on.message.c_str());
      }
    }
    std::fflush(stdout);
  }
  std::printf("all scenes:\n");
  for (size_t e = 0; e < engines.size(); ++e) all[e].Print(DynamicsEngineName(engines[e]));
  return 0;
}
