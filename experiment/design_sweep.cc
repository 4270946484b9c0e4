#include "experiment/design_sweep.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/actuation.h"
#include "core/atomic_file.h"
#include "core/placement.h"
#include "quasistatic/analysis_stage.h"
#include "experiment/progress.h"
#include "experiment/sweep_state.h"

namespace graspsim {
namespace {

using Workspaces = tbb::enumerable_thread_specific<std::unique_ptr<QsWorkspace>>;

// One object of the sweep: its candidates placed once (the placement is made in the rest
// posture, which the design ratios do not change), its shared geometry and per-thread workspaces.
// A cell counts stable grasps only, so the analysis runs without pose samples (pose_samples 0,
// whatever the model): the robustness would not change the count.
struct SweepObject {
  const Scene* scene{nullptr};
  RunOptions options;
  std::vector<Candidate> candidates;
  std::vector<Placement> placements;
  std::shared_ptr<const SceneGeometry> geometry;
  Workspaces workspaces;

  void Prepare(const SceneFile& file, int count) {
    const Scene& s = file.scene;
    scene = &s;
    options = file.options;
    options.quasistatic.pose_samples = 0;
    candidates = SweepCandidates(s, options.planner, count);
    geometry = BuildSceneGeometry(s);
    CollisionWorld world(s, geometry);
    placements.clear();
    for (const Candidate& c : candidates)
      placements.push_back(Place(s, c, options.quasistatic.contact_tolerance, &world));
  }
};

// Counts the stable grasps of one design over the object's fixed placements.
SweepCell RunCell(SweepObject* object, double tr, double sr) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene& scene = *object->scene;
  const Actuation actuation = WithDesignRatios(scene.hand, SceneActuation(scene, object->options), tr, sr);
  std::vector<char> stable(object->candidates.size(), 0);
  tbb::parallel_for(size_t{0}, object->candidates.size(), [&](size_t i) {
    if (!object->placements[i].contact) return;
    std::unique_ptr<QsWorkspace>& ws = object->workspaces.local();
    if (!ws) ws = std::make_unique<QsWorkspace>(scene, object->geometry);
    stable[i] = IsStable(AnalyzePlaced(scene, object->options.quasistatic, object->candidates[i], object->placements[i],
                                       actuation, ws.get()));
  });
  SweepCell cell;
  cell.object = scene.name;
  cell.torque_ratio = tr;
  cell.stiffness_ratio = sr;
  cell.candidates = static_cast<int>(object->candidates.size());
  cell.stable = static_cast<int>(std::count(stable.begin(), stable.end(), 1));
  cell.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return cell;
}

}  // namespace

std::string FormatRatio(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

std::vector<double> RatioRange::Values() const {
  std::vector<double> out;
  const int n = static_cast<int>(std::floor((stop - start) / step + 1e-9)) + 1;
  for (int i = 0; i < n; ++i) out.push_back(std::round((start + i * step) * 1e9) / 1e9);
  return out;
}

std::string RatioRange::ToString() const {
  return FormatRatio(start) + ":" + FormatRatio(stop) + ":" + FormatRatio(step);
}

RatioRange ParseRatioRange(const std::string& text) {
  RatioRange r;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf:%lf:%lf%c", &r.start, &r.stop, &r.step, &extra) != 3)
    throw std::invalid_argument("'" + text + "' is not start:stop:step (e.g. 0.2:1.0:0.2)");
  if (!(r.start > 0.0) || !(r.stop >= r.start) || !(r.step > 0.0) || !std::isfinite(r.stop))
    throw std::invalid_argument("'" + text + "': need 0 < start <= stop and step > 0");
  if (r.Values().size() > 1000) throw std::invalid_argument("'" + text + "': more than 1000 values");
  return r;
}

std::vector<Candidate> SweepCandidates(const Scene& scene, const PlannerOptions& planner, int count) {
  std::vector<Candidate> all = GenerateCandidates(scene, planner);
  // Too few on the scene's grid: refine the grid (spacing x 0.8 each time) until there are enough.
  PlannerOptions finer = planner;
  for (int i = 0; i < 12 && static_cast<int>(all.size()) < count; ++i) {
    finer.spacing *= 0.8;
    all = GenerateCandidates(scene, finer);
  }
  if (static_cast<int>(all.size()) <= count) return all;
  std::vector<Candidate> out;
  for (int i = 0; i < count; ++i) out.push_back(all[static_cast<size_t>(i) * all.size() / count]);
  return out;
}

std::vector<SweepCell> RunSweep(const std::vector<SceneFile>& scenes, const SweepOptions& options,
                                const std::function<void(const SweepCell&)>& on_cell) {
  const int threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::filesystem::create_directories(options.out_dir);
  RemoveStaleTemporaries(options.out_dir);
  std::vector<const Scene*> pointers;
  for (const SceneFile& s : scenes) pointers.push_back(&s.scene);
  SweepState state(pointers, options);
  state.Load();
  const std::vector<double> trs = options.torque.Values(), srs = options.stiffness.Values();
  int todo = 0;
  for (const SceneFile& s : scenes)
    for (double tr : trs)
      for (double sr : srs) todo += !state.Has(CellKey(s.scene.name, tr, sr));
  Progress progress("sweep cells", todo, options.quiet);
  std::vector<SweepCell> out;
  for (const SceneFile& file : scenes) {
    const Scene& scene = file.scene;
    SweepObject object;
    bool prepared = false;
    for (double tr : trs)
      for (double sr : srs) {
        const std::string key = CellKey(scene.name, tr, sr);
        if (!state.Has(key)) {
          if (!prepared) object.Prepare(file, options.candidates);
          prepared = true;
          state.Put(key, RunCell(&object, tr, sr));
          state.Save();
          if (on_cell) on_cell(state.Get(key));
          progress.Tick();
        }
        out.push_back(state.Get(key));
      }
  }
  progress.Done();
  return out;
}

std::vector<SweepCell> RunCells(const SceneFile& scene, const SweepOptions& options,
                                const std::vector<std::pair<double, double>>& ratios) {
  const int threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  SweepObject object;
  object.Prepare(scene, options.candidates);
  std::vector<SweepCell> out;
  for (const auto& [tr, sr] : ratios) out.push_back(RunCell(&object, tr, sr));
  return out;
}

}  // namespace graspsim
