// Benchmark of the protocol's early ends (docs/design.md section 7, "Early end" and "Early end of
// the closing"): every candidate of the given scenes run, from the same placement and on each
// engine, under several protocols: the full-length protocol (the tendon ramped over the whole
// closing, no early end: the reference), the hold's early end alone (also with half its settle
// window, and with twice its settle speeds), the ramp of --ramp seconds alone, and with it the
// closing's early end, with and without the hold's, and the ramp one time step shorter than the
// closing (a change no verdict should depend on: the noise floor). Prints, per protocol,
// the share of verdicts equal to the reference's (and of held / not held), the candidates whose
// verdict changed, and the steps (closing steps) and thread CPU seconds per candidate.
// The collision levers (docs/design.md section 7, "The collision side") run with the hold's early
// end, each changing one thing of the defaults: `gjk` (hulls and boxes without polyhedral
// features: GJK/EPA and Bullet's persistent manifold instead of face clipping), `margin-half` and
// `margin-x2` (the shapes' collision margin halved, doubled), `proc0`, `proc0.05`, `proc0.1`,
// `proc0.2`, `proc-all` (contact processing threshold 0, 0.05, 0.1, 0.2 mm, infinite: points
// farther apart give the solver no rows), `no-pretest` (every box-hull pair through Bullet's GJK),
// `no-levers` (both of Bullet's own: infinite threshold, no pretest); the step levers, also with
// the hold's early end: `dt1.5`, `dt2`, `dt2.5` (the time step 1.5, 2, 2.5 times the scene's),
// `iter25`, `iter35` (Bullet's solver iterations), `dt2-iter25` (both); `hold-nudge` is `nudge`
// with the hold's early end, the noise floor against `--reference hold` (the default protocol).
// Each scene's line also gives its convex parts' vertex counts.
//
//   bench_early_end [--engines bullet,mujoco] [--threads 2] [--stride 1] [--ramp 0.5]
//                   [--protocols hold,ramp,closing,both,hold-w50,hold-v2,nudge,hold-nudge,
//                                gjk,margin-half,margin-x2,proc0,proc0.05,proc0.1,proc0.2,proc-all,
//                                no-pretest,no-levers,dt1.5,dt2,dt2.5,iter25,iter35,dt2-iter25]
//                   [--reference full|hold|no-levers] [--hold-test gravity|directions]
//                   [scenes/mug.yaml ...]   (default: the five Table II scenes)
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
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
using graspsim::Scene;

void Usage() {
  std::fprintf(stderr,
               "usage: bench_early_end [--engines bullet,mujoco] [--threads N] [--stride K] [--ramp S]\n"
               "                       [--protocols hold,ramp,closing,both,hold-w50,hold-v2,nudge,hold-nudge,\n"
               "                                    gjk,margin-half,margin-x2,proc0,proc0.05,proc0.1,proc0.2,\n"
               "                                    proc-all,no-pretest,no-levers,dt1.5,dt2,dt2.5,iter25,\n"
               "                                    iter35,dt2-iter25]\n"
               "                       [--reference full|hold|no-levers] [--hold-test gravity|directions] [SCENE.yaml ...]\n");
}

// A protocol: which early ends, the ramp (the whole closing, --ramp, or one step less than the
// closing), the hold's settle window and speeds relative to the defaults, and the collision
// levers: polyhedral features, the margin relative to the default, the contact processing
// threshold (m; kKeep: DynamicsOptions' default) and the separation pretest (-1: the default).
enum class Ramp { kClosing, kShort, kNudge };
constexpr double kAll = std::numeric_limits<double>::infinity();
constexpr double kKeep = -1.0;
struct Protocol {
  const char* name;
  bool early_end, early_end_closing;
  Ramp ramp;
  double window_factor, speed_factor;
  bool polyhedral{true};
  double margin_factor{1.0};
  double processing_threshold{kKeep};
  int pretest{-1};
  double timestep_factor{1.0};  // the time step relative to the scene's
  int iterations{-1};           // Bullet's solver iterations (-1: the scene's)
};
const Protocol kProtocols[] = {{"full", false, false, Ramp::kClosing, 1.0, 1.0},
                               {"hold", true, false, Ramp::kClosing, 1.0, 1.0},
                               {"ramp", false, false, Ramp::kShort, 1.0, 1.0},
                               {"closing", false, true, Ramp::kShort, 1.0, 1.0},
                               {"both", true, true, Ramp::kShort, 1.0, 1.0},
                               {"hold-w50", true, false, Ramp::kClosing, 0.5, 1.0},
                               {"hold-v2", true, false, Ramp::kClosing, 1.0, 2.0},
                               {"nudge", false, false, Ramp::kNudge, 1.0, 1.0},
                               {"hold-nudge", true, false, Ramp::kNudge, 1.0, 1.0},
                               {"gjk", true, false, Ramp::kClosing, 1.0, 1.0, false},
                               {"margin-half", true, false, Ramp::kClosing, 1.0, 1.0, true, 0.5},
                               {"margin-x2", true, false, Ramp::kClosing, 1.0, 1.0, true, 2.0},
                               {"proc0", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, 0.0},
                               {"proc0.05", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, 5e-5},
                               {"proc0.1", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, 1e-4},
                               {"proc0.2", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, 2e-4},
                               {"proc-all", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, kAll},
                               {"no-pretest", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, kKeep, 0},
                               {"no-levers", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, kAll, 0},
                               {"dt1.5", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, kKeep, -1, 1.5},
                               {"dt2", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, kKeep, -1, 2.0},
                               {"dt2.5", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, kKeep, -1, 2.5},
                               {"iter25", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, kKeep, -1, 1.0, 25},
                               {"iter35", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, kKeep, -1, 1.0, 35},
                               {"dt2-iter25", true, false, Ramp::kClosing, 1.0, 1.0, true, 1.0, kKeep, -1, 2.0, 25}};

const Protocol* FindProtocol(const std::string& name) {
  const Protocol* p = std::find_if(std::begin(kProtocols), std::end(kProtocols),
                                   [&](const Protocol& k) { return name == k.name; });
  return p == std::end(kProtocols) ? nullptr : p;
}

// "parts N, vertices per part min / median / 90th percentile / max" of the object's convex parts.
std::string PartStats(const graspsim::Scene& scene) {
  std::vector<size_t> n;
  for (const auto& part : scene.object.mesh.parts) n.push_back(part.vertices.size());
  if (n.empty()) return "one surface";
  std::sort(n.begin(), n.end());
  size_t total = 0;
  for (size_t v : n) total += v;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%zu convex parts, %zu vertices, per part min %zu median %zu p90 %zu max %zu",
                n.size(), total, n.front(), n[(n.size() - 1) / 2], n[std::min(n.size() - 1, n.size() * 9 / 10)],
                n.back());
  return buf;
}

std::vector<std::string> Split(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    out.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

bool Held(const DynamicResult& r) { return r.verdict == DynamicResult::Verdict::kHeld; }

// One protocol's runs against the reference's.
struct Totals {
  int runs{0}, unchanged{0}, same_held{0}, held{0};
  long steps{0}, close_steps{0};
  double cpu{0.0};
  void Add(const DynamicResult& ref, const DynamicResult& r) {
    ++runs;
    unchanged += ref.verdict == r.verdict;
    same_held += Held(ref) == Held(r);
    held += Held(r);
    steps += r.steps;
    close_steps += r.close_steps;
    cpu += r.cpu_seconds;
  }
  void Print(const char* engine, const char* protocol, double ref_cpu) const {
    if (runs == 0) return;
    std::printf("  %-7s %-8s runs %4d  unchanged %4d (%6.2f%%)  held/not %4d (%6.2f%%)  held %3d  "
                "steps/cand %5.0f (closing %4.0f)  cpu/cand %.4f s (x%.2f)\n",
                engine, protocol, runs, unchanged, 100.0 * unchanged / runs, same_held, 100.0 * same_held / runs,
                held, double(steps) / runs, double(close_steps) / runs, cpu / runs, cpu > 0 ? ref_cpu * runs / cpu : 0.0);
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace graspsim;
  std::vector<std::string> scenes;
  std::vector<DynamicsEngine> engines = {DynamicsEngine::kBullet, DynamicsEngine::kMujoco};
  std::vector<Protocol> protocols(std::begin(kProtocols), std::begin(kProtocols) + 5);
  const Protocol* reference = &kProtocols[0];
  int threads = 2, stride = 1;
  double ramp = 0.5;
  HoldTest hold_test = HoldTest::kGravity;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) { Usage(); std::exit(2); }
      return argv[++i];
    };
    if (a == "--threads") threads = std::max(1, std::atoi(next()));
    else if (a == "--stride") stride = std::max(1, std::atoi(next()));
    else if (a == "--ramp") {
      ramp = std::atof(next());
      if (!(ramp > 0.0)) { Usage(); return 2; }
    } else if (a == "--hold-test") {
      const std::string t = next();
      if (!StringToOption(t, &hold_test)) { Usage(); return 2; }
    } else if (a == "--engines") {
      engines.clear();
      for (const std::string& name : Split(next())) {
        DynamicsEngine e;
        if (!StringToOption(name, &e) || e == DynamicsEngine::kBoth) { Usage(); return 2; }
        engines.push_back(e);
      }
    } else if (a == "--protocols") {
      protocols.clear();
      for (const std::string& name : Split(next())) {
        const Protocol* p = FindProtocol(name);
        if (!p) { Usage(); return 2; }
        protocols.push_back(*p);
      }
    } else if (a == "--reference") {
      const std::string name = next();
      if (name != "full" && name != "hold" && name != "no-levers") { Usage(); return 2; }
      reference = FindProtocol(name);
    } else if (!a.empty() && a[0] == '-') {
      Usage();
      return 2;
    } else {
      scenes.push_back(a);
    }
  }
  // The reference always runs first, once.
  protocols.erase(std::remove_if(protocols.begin(), protocols.end(),
                                 [&](const Protocol& p) { return std::string(p.name) == reference->name; }),
                  protocols.end());
  protocols.insert(protocols.begin(), *reference);
  if (scenes.empty())
    for (const char* s : {"mug", "glass", "flask", "plane", "phone"})
      scenes.push_back(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/" + s + ".yaml");

  const size_t np = protocols.size();
  std::vector<std::vector<Totals>> all(engines.size(), std::vector<Totals>(np));
  for (const std::string& path : scenes) {
    SceneFile base;
    try {
      base = LoadSceneFile(path, [](const std::string&) {});
    } catch (const InputError& e) {
      std::fprintf(stderr, "bench_early_end: %s\n", e.what());
      return 2;
    }
    base.options.dynamics.hold_test = hold_test;
    std::vector<Scene> variant(np, base.scene);  // one scene per protocol: each its own geometry
    std::vector<std::shared_ptr<const SceneGeometry>> geometry(np);
    std::vector<RunOptions> options(np, base.options);
    for (size_t p = 0; p < np; ++p) {
      const Protocol& pr = protocols[p];
      DynamicsOptions& d = options[p].dynamics;
      d.early_end = pr.early_end;
      d.early_end_closing = pr.early_end_closing;
      const double close = base.options.dynamics.close_time;
      d.ramp_time = pr.ramp == Ramp::kShort   ? ramp
                    : pr.ramp == Ramp::kNudge ? close - base.options.dynamics.timestep
                                              : close;
      d.settle_window *= pr.window_factor;
      d.settle_speed *= pr.speed_factor;
      d.settle_speed_change *= pr.speed_factor;
      d.settle_angular_speed *= pr.speed_factor;
      d.settle_angular_change *= pr.speed_factor;
      if (pr.processing_threshold != kKeep) d.contact_processing_threshold = pr.processing_threshold;
      if (pr.pretest >= 0) d.separation_pretest = pr.pretest == 1;
      d.polyhedral_contacts = pr.polyhedral;
      d.dynamics_margin *= pr.margin_factor;
      d.timestep *= pr.timestep_factor;
      if (pr.iterations > 0) d.solver_iterations = pr.iterations;
      geometry[p] = BuildSceneGeometry(variant[p]);
    }
    const std::vector<Candidate> candidates = GenerateCandidates(base.scene, base.options.planner);
    std::vector<size_t> picked;
    for (size_t c = 0; c < candidates.size(); c += stride) picked.push_back(c);
    // results[e][k][p]: engine e, candidate k, protocol p; empty when the placement touched nothing.
    std::vector<std::vector<std::vector<DynamicResult>>> results(engines.size(),
                                                                 std::vector<std::vector<DynamicResult>>(picked.size()));

    std::atomic<size_t> next_index{0};
    auto worker = [&]() {
      std::vector<std::unique_ptr<GraspSimulator>> sims;
      for (size_t p = 0; p < np; ++p) sims.push_back(std::make_unique<GraspSimulator>(variant[p], geometry[p], options[p]));
      CollisionWorld collision(variant[0], geometry[0]);
      const Actuation actuation = SceneActuation(variant[0], options[0]);
      for (size_t k = next_index++; k < picked.size(); k = next_index++) {
        const Placement placement =
            Place(variant[0], candidates[picked[k]], options[0].quasistatic.contact_tolerance, &collision);
        if (!placement.contact) continue;
        for (size_t e = 0; e < engines.size(); ++e)
          for (size_t p = 0; p < np; ++p) results[e][k].push_back(sims[p]->SimulateWith(engines[e], placement, actuation));
      }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();

    std::printf("%s: %zu candidates, %zu run (stride %d), hold_test %s, short ramp %.3f s; %s\n", base.scene.name.c_str(),
                candidates.size(), picked.size(), stride, hold_test == HoldTest::kDirections ? "directions" : "gravity",
                ramp, PartStats(base.scene).c_str());
    for (size_t e = 0; e < engines.size(); ++e) {
      std::vector<Totals> scene_totals(np);
      for (const auto& r : results[e])
        for (size_t p = 0; p < r.size(); ++p) scene_totals[p].Add(r[0], r[p]), all[e][p].Add(r[0], r[p]);
      const double ref_cpu = scene_totals[0].runs ? scene_totals[0].cpu / scene_totals[0].runs : 0.0;
      for (size_t p = 0; p < np; ++p) scene_totals[p].Print(OptionToString(engines[e]), protocols[p].name, ref_cpu);
      for (size_t k = 0; k < picked.size(); ++k)
        for (size_t p = 1; p < results[e][k].size(); ++p) {
          const DynamicResult &ref = results[e][k][0], &r = results[e][k][p];
          if (ref.verdict == r.verdict) continue;
          std::printf("    changed %s %s #%d %s roll %.0f: %s %s (%d steps; %s) -> %s (%d steps, closing %d; %s)\n",
                      OptionToString(engines[e]), protocols[p].name, candidates[picked[k]].id,
                      candidates[picked[k]].face.c_str(), candidates[picked[k]].roll_deg, protocols[0].name,
                      VerdictName(ref.verdict),
                      ref.steps, ref.message.c_str(), VerdictName(r.verdict), r.steps, r.close_steps,
                      r.message.c_str());
        }
    }
    std::fflush(stdout);
  }
  std::printf("all scenes:\n");
  for (size_t e = 0; e < engines.size(); ++e) {
    const double ref_cpu = all[e][0].runs ? all[e][0].cpu / all[e][0].runs : 0.0;
    for (size_t p = 0; p < np; ++p) all[e][p].Print(OptionToString(engines[e]), protocols[p].name, ref_cpu);
  }
  return 0;
}
