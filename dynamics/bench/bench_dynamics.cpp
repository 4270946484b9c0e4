// Benchmark of the dynamic cross-check: wall time per candidate, steps per second and creep
// (slip speed) over the first N candidates of a scene, with the scene's protocol.
//
//   bench_dynamics [--scene scenes/mug.yaml] [--n 20] [--first 0] [--stride 1] [--iterations K]
//                  [--timestep S] [--gjk] [--residual R] [--engine bullet|mujoco|both] [--verbose] [--shapes]
//                  [--no-pretest]
// With --engine both, each engine's CPU per candidate and the two engines' agreement.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <ctime>
#include <vector>

#include "core/candidates.h"
#include "core/collision.h"
#include "core/geometry.h"
#include "core/hand.h"
#include "core/scene.h"
#include "core/scene_params.h"
#include "dynamics/dynamic_grasp.h"

namespace {

// CPU time of this process (s): steadier than wall time on a shared machine.
double CpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void Usage() {
  std::fprintf(stderr,
               "usage: bench_dynamics [--scene FILE] [--n N] [--first I] [--stride K] [--iterations K]\n"
               "                      [--timestep S] [--gjk] [--residual R] [--engine E] [--verbose] [--shapes]\n                      [--no-pretest]\n");
}

// What the per-step cost scales with: each body's convex pieces and their points.
void PrintShapes(const graspsim::Scene& scene, const graspsim::SceneGeometry& geometry) {
  using graspsim::Shape;
  for (const graspsim::Link& link : scene.hand.links) {
    int primitives = 0, hulls = 0;
    size_t points = 0, most = 0;
    for (const Shape& shape : link.shapes) {
      if (shape.type != Shape::Type::kMesh) {
        ++primitives;
        continue;
      }
      for (const graspsim::MeshPart& part : shape.mesh.parts) {
        ++hulls;
        points += part.vertices.size();
        most = std::max(most, part.vertices.size());
      }
    }
    std::printf("  link %-16s %d primitives, %d hulls, %zu points (largest hull %zu)\n", link.name.c_str(),
                primitives, hulls, points, most);
  }
  size_t points = 0, most = 0;
  for (const graspsim::MeshPart& part : geometry.object_pieces()) {
    points += part.vertices.size();
    most = std::max(most, part.vertices.size());
  }
  std::printf("  object: %zu pieces, %zu points (largest %zu)\n", geometry.object_pieces().size(), points, most);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace graspsim;
  std::string scene_path = std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug.yaml";
  int n = 20, stride = 1, iterations = -1, first = 0;
  double timestep = -1.0;
  bool verbose = false, engine_given = false, shapes = false;
  DynamicsEngine engine = DynamicsEngine::kBullet;
  DynamicsOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) { Usage(); std::exit(2); }
      return argv[++i];
    };
    if (a == "--scene") scene_path = next();
    else if (a == "--n") n = std::atoi(next());
    else if (a == "--first") first = std::max(0, std::atoi(next()));
    else if (a == "--stride") stride = std::max(1, std::atoi(next()));
    else if (a == "--iterations") iterations = std::atoi(next());
    else if (a == "--timestep") timestep = std::atof(next());
    else if (a == "--gjk") options.polyhedral_contacts = false;
    else if (a == "--residual") options.solver_residual = std::atof(next());
    else if (a == "--verbose") verbose = true;
    else if (a == "--shapes") shapes = true;
    else if (a == "--no-pretest") options.separation_pretest = false;
    else if (a == "--engine") {
      if (!StringToOption(next(), &engine)) { Usage(); return 2; }
      engine_given = true;
    }
    else { Usage(); return 2; }
  }

  SceneFile file = LoadSceneFile(scene_path, [](const std::string& w) { std::fprintf(stderr, "bench_dynamics: warning: %s\n", w.c_str()); });
  const Scene& scene = file.scene;
  RunOptions& run = file.options;
  run.dynamics.solver_residual = options.solver_residual;
  run.dynamics.polyhedral_contacts = options.polyhedral_contacts;
  run.dynamics.separation_pretest = options.separation_pretest;
  if (iterations > 0) run.dynamics.solver_iterations = iterations;
  if (timestep > 0.0) run.dynamics.timestep = timestep;
  if (engine_given) run.dynamics.engine = engine;
  const std::vector<Candidate> candidates = GenerateCandidates(scene, run.planner);
  std::printf("scene %s: %zu candidates; protocol %.2f s close + %.2f s hold at %.4f s, %d iterations, %s contacts, engine %s\n",
              scene.name.c_str(), candidates.size(), run.dynamics.close_time, run.dynamics.hold_time,
              run.dynamics.timestep, run.dynamics.solver_iterations,
              run.dynamics.polyhedral_contacts ? "polyhedral" : "GJK", OptionToString(run.dynamics.engine));

  const auto t0 = std::chrono::steady_clock::now();
  const auto geometry = BuildSceneGeometry(scene);
  // A surface object's decomposition is built here, not in the first candidate's run.
  PrepareDynamics(*geometry);
  const double decomposition = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  GraspSimulator sim(scene, geometry, run);
  if (shapes) PrintShapes(scene, *geometry);
  CollisionWorld collision(scene, geometry);
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  int runs = 0, held = 0, steps = 0;
  int counts[6] = {0, 0, 0, 0, 0, 0};
  int agree = 0, both_runs = 0;
  double engine_wall[2] = {0.0, 0.0};
  std::vector<int> disagree;
  double wall = 0.0, cpu = 0.0, wall_max = 0.0, slip_held = 0.0, slip_held_max = 0.0;
  const auto t1 = std::chrono::steady_clock::now();
  int tried = 0;
  for (size_t c = first; c < candidates.size() && tried < n; c += stride, ++tried) {
    const double cpu0 = CpuSeconds();
    const DynamicResult r = sim.SimulateCandidate(candidates[c], &collision);
    const double cpu_run = CpuSeconds() - cpu0;
    ++counts[static_cast<int>(r.verdict)];
    if (r.verdict == DynamicResult::Verdict::kNoContact) continue;
    ++runs;
    steps += r.steps;
    wall += r.wall_seconds;
    cpu += cpu_run;
    wall_max = std::max(wall_max, r.wall_seconds);
    if (r.verdict == DynamicResult::Verdict::kHeld) {
      ++held;
      slip_held += r.slip_speed;
      slip_held_max = std::max(slip_held_max, r.slip_speed);
    }
    if (verbose)
      std::printf("  #%-4d %-3s roll %3.0f  %-9s %6.3f s (cpu %6.3f s) %5d steps  disp %6.2f mm  rot %5.1f deg  slip %8.3f mm/s  links %d  pen %.2f mm\n",
                  candidates[c].id, candidates[c].face.c_str(), candidates[c].roll_deg, VerdictName(r.verdict),
                  r.wall_seconds, cpu_run, r.steps, r.displacement * 1e3, r.rotation_deg, r.slip_speed * 1e3,
                  r.links_touching, r.max_penetration * 1e3);
    if (r.engines.size() == 2) {
      ++both_runs;
      const bool h0 = r.engines[0].verdict == DynamicResult::Verdict::kHeld;
      const bool h1 = r.engines[1].verdict == DynamicResult::Verdict::kHeld;
      if (h0 == h1) ++agree;
      else disagree.push_back(candidates[c].id);
      engine_wall[0] += r.engines[0].cpu_seconds;
      engine_wall[1] += r.engines[1].cpu_seconds;
      if (verbose)
        for (const DynamicResult& e : r.engines)
          std::printf("    %-6s %-9s %6.3f s cpu %5d steps  disp %6.2f mm  rot %5.1f deg  slip %8.3f mm/s  links %d  pen %.2f mm\n",
                      e.engine.c_str(), VerdictName(e.verdict), e.cpu_seconds, e.steps, e.displacement * 1e3,
                      e.rotation_deg, e.slip_speed * 1e3, e.links_touching, e.max_penetration * 1e3);
    }
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::printf("setup (geometry + collision world): %.3f s, of which the object's pieces %.3f s\n", setup,
              decomposition);
  std::printf("candidates tried %d: held %d, dropped %d, ejected %d, sim_error %d, no_contact %d, uncertain %d\n",
              tried, counts[0], counts[1], counts[2], counts[3], counts[4], counts[5]);
  if (both_runs > 0) {
    std::printf("engines agree on held / not held: %d of %d (%.1f%%); CPU per candidate: bullet %.3f s, mujoco %.3f s\n",
                agree, both_runs, 100.0 * agree / both_runs, engine_wall[0] / both_runs, engine_wall[1] / both_runs);
    std::printf("uncertain (engines disagree):");
    for (int id : disagree) std::printf(" %d", id);
    std::printf("\n");
  }
  if (runs > 0) {
    std::printf("simulated %d: wall %.3f s per candidate (max %.3f), %.0f steps/s, %.1f us/step; total %.2f s (with approach)\n",
                runs, wall / runs, wall_max, steps / wall, 1e6 * wall / steps, total);
    std::printf("cpu %.3f s per candidate (with approach), %.0f steps/s, %.1f us/step\n", cpu / runs,
                steps / cpu, 1e6 * cpu / steps);
    std::printf("held fraction %.1f%%; creep of held grasps over the last 0.5 s: mean %.3f mm/s, max %.3f mm/s\n",
                100.0 * held / runs, held ? 1e3 * slip_held / held : 0.0, 1e3 * slip_held_max);
  }
  return 0;
}
