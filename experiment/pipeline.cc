#include "experiment/pipeline.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/error.h"
#include "quasistatic/analysis_stage.h"
#include "experiment/fidelity.h"
#include "experiment/ground_truth.h"
#include "experiment/progress.h"
#include "experiment/size_check.h"
#include "quasistatic/ranking.h"

namespace graspsim {
namespace {

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool Touches(const CandidateRecord& r) { return r.placement.contact; }

void AnalyzeAll(const Scene& scene, const std::shared_ptr<const SceneGeometry>& geometry,
                const QuasistaticOptions& qs_options, const Actuation& actuation, const PipelineOptions& options,
                std::vector<CandidateRecord>* records) {
  tbb::enumerable_thread_specific<std::unique_ptr<QsWorkspace>> workspaces;
  Progress progress(scene.name + ": quasistatic", static_cast<int>(records->size()), options.quiet);
  tbb::parallel_for(size_t{0}, records->size(), [&](size_t i) {
    std::unique_ptr<QsWorkspace>& ws = workspaces.local();
    if (!ws) ws = std::make_unique<QsWorkspace>(scene, geometry);
    CandidateRecord& r = (*records)[i];
    CandidateAnalysis a = AnalyzeCandidate(scene, qs_options, r.candidate, actuation, ws.get());
    r.placement = a.placement;
    r.qs = std::move(a.result);
    progress.Tick();
  });
  progress.Done();
}

void SimulateAll(const Scene& scene, const RunOptions& run, const std::shared_ptr<const SceneGeometry>& geometry,
                 const Actuation& actuation, const std::vector<int>& which, const PipelineOptions& options,
                 std::vector<CandidateRecord>* records) {
  tbb::enumerable_thread_specific<std::unique_ptr<GraspSimulator>> simulators;
  Progress progress(scene.name + ": dynamics", static_cast<int>(which.size()), options.quiet);
  tbb::parallel_for(size_t{0}, which.size(), [&](size_t k) {
    std::unique_ptr<GraspSimulator>& sim = simulators.local();
    if (!sim) sim = std::make_unique<GraspSimulator>(scene, geometry, run);
    CandidateRecord& r = (*records)[which[k]];
    // The runs are kept for the report's replay (those of the top grasps and of the misses, which
    // are known only once the variants are scored: KeepReplays drops the others' samples); a
    // recorded run is the same run.
    const bool record = options.record_hz > 0.0;
    r.dyn = record ? sim->Record(r.placement, actuation, options.record_hz) : sim->Simulate(r.placement, actuation);
    r.has_dynamics = true;
    progress.Tick();
  });
  progress.Done();
}

// The recorded runs the report replays: the top grasps' and the misses' of MissesScore (the same
// misses its pages list); the others' samples are dropped.
void KeepReplays(SceneRun* run) {
  std::vector<bool> keep(run->records.size(), false);
  for (int i : run->top) keep[i] = true;
  if (const VariantScore* misses = MissesScore(*run)) {
    for (const VerdictMiss& m : misses->stable_dropped) keep[m.record] = true;
    for (const VerdictMiss& m : misses->unstable_held) keep[m.record] = true;
  }
  for (size_t i = 0; i < run->records.size(); ++i) {
    if (keep[i]) continue;
    DynamicResult& d = run->records[i].dyn;
    std::vector<DynamicSample>().swap(d.samples);
    for (DynamicResult& e : d.engines) std::vector<DynamicSample>().swap(e.samples);
  }
}

}  // namespace

template <>
const std::vector<OptionName<PipelineOptions::DynamicsMode>>& OptionNames<PipelineOptions::DynamicsMode>() {
  using M = PipelineOptions::DynamicsMode;
  static const std::vector<OptionName<M>> names = {{M::kAll, "all"}, {M::kTop, "top"}, {M::kNone, "none"}};
  return names;
}

double ConfusionMatrix::Precision() const {
  const int p = stable_held + stable_dropped;
  return p > 0 ? static_cast<double>(stable_held) / p : 0.0;
}

double ConfusionMatrix::Recall() const {
  const int p = stable_held + unstable_held;
  return p > 0 ? static_cast<double>(stable_held) / p : 0.0;
}

ConfusionMatrix& ConfusionMatrix::operator+=(const ConfusionMatrix& o) {
  stable_held += o.stable_held;
  stable_dropped += o.stable_dropped;
  unstable_held += o.unstable_held;
  unstable_dropped += o.unstable_dropped;
  return *this;
}

double SceneRun::GSuccess() const { return num_dyn_checked > 0 ? double(num_dyn_held) / num_dyn_checked : 0.0; }

double SceneRun::QsSuccess() const { return top.empty() ? 0.0 : double(num_top_held) / top.size(); }

SceneRun RunScene(const Scene& scene, const RunOptions& run_options, const PipelineOptions& options) {
  const int threads = options.threads > 0 ? options.threads
                                          : std::max(1u, std::thread::hardware_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::string error;
  if (!run_options.IsValid(&error)) throw std::invalid_argument(scene.path + ": " + error);
  if (!options.dump_qp_dir.empty()) std::filesystem::create_directories(options.dump_qp_dir);
  SceneRun run;
  run.name = scene.name;
  run.threads = threads;
  const bool given = !options.poses.empty();
  if (options.size_limit && !given) CheckSize(scene, run_options.planner);
  std::vector<Candidate> candidates = given ? options.poses : GenerateCandidates(scene, run_options.planner);
  (given ? run.num_given : run.num_generated) = static_cast<int>(candidates.size());
  run.poses_source = options.poses_source;
  if (options.limit >= 0 && options.limit < static_cast<int>(candidates.size())) candidates.resize(options.limit);
  if (options.only_candidate >= 0) {
    const auto it = std::find_if(candidates.begin(), candidates.end(),
                                 [&](const Candidate& c) { return c.id == options.only_candidate; });
    if (it == candidates.end())
      throw InputError(given ? options.poses_source : scene.path,
                       "no candidate " + std::to_string(options.only_candidate) + " (" +
                           (given ? "the poses' ids" : "the scene's candidates") + " are " +
                           (given ? "listed there" : "0.." + std::to_string(candidates.size() - 1)) + ")");
    candidates = {*it};
  }
  run.records.resize(candidates.size());
  for (size_t i = 0; i < candidates.size(); ++i) run.records[i].candidate = candidates[i];

  // Built once and shared by every thread of both stages.
  GeometryOptions geometry_options;
  geometry_options.decomposition_cache_dir = options.cache_dir;
  const std::shared_ptr<const SceneGeometry> geometry = BuildSceneGeometry(scene, geometry_options);
  // The decomposition is the dynamics body: built (or loaded) only when there are dynamics.
  const Decomposition* d = options.dynamics != PipelineOptions::DynamicsMode::kNone ? ObjectDecomposition(*geometry) : nullptr;
  if (d) {
    run.decomposition_parts = static_cast<int>(d->hulls.size());
    run.decomposition_deviation = d->deviation;
    run.decomposition_bound = DeviationBound(scene.object.surface);
    run.decomposition_warning = DeviationWarning(*d, run.decomposition_bound, scene.object.mesh_path);
    run.decomposition_from_cache = d->from_cache;
    run.decomposition_seconds = d->seconds;
    run.decomposition_hulls = d->hulls;
  }
  const Actuation actuation = SceneActuation(scene, run_options);
  QuasistaticOptions qs_options = run_options.quasistatic;
  qs_options.dump_qp_dir = options.dump_qp_dir;
  auto t0 = std::chrono::steady_clock::now();
  AnalyzeAll(scene, geometry, qs_options, actuation, options, &run.records);
  for (const CandidateRecord& r : run.records) {
    run.qs_cpu_seconds += r.qs.seconds;
    if (Touches(r)) run.num_touching++;
    if (IsStable(r.qs)) run.num_stable++;
  }
  // The paper model: by quality, ties (|o| = 0 is common once the palm touches) to the larger
  // epsilon, then to the smaller maximum closing unbalanced force; the review model: by |o_f|,
  // ties at the QP's accuracy, then epsilon; the robust ranking puts the weight margin, the
  // robustness and epsilon first (ranking.h).
  std::vector<const QsResult*> results;
  for (const CandidateRecord& r : run.records) results.push_back(&r.qs);
  run.top = TopStable(run_options.quasistatic, run_options.planner, results);
  for (size_t i = 0; i < run.top.size(); ++i) run.records[run.top[i]].rank = static_cast<int>(i) + 1;
  run.qs_seconds = Since(t0);

  std::vector<int> to_simulate;
  if (options.dynamics == PipelineOptions::DynamicsMode::kAll) {
    for (size_t i = 0; i < run.records.size(); ++i)
      if (Touches(run.records[i])) to_simulate.push_back(static_cast<int>(i));
  } else if (options.dynamics == PipelineOptions::DynamicsMode::kTop) {
    to_simulate = run.top;
  }
  t0 = std::chrono::steady_clock::now();
  if (!to_simulate.empty()) SimulateAll(scene, run_options, geometry, actuation, to_simulate, options, &run.records);
  run.dyn_seconds = Since(t0);

  for (const CandidateRecord& r : run.records) {
    if (!r.has_dynamics) continue;
    run.dyn_cpu_seconds += r.dyn.wall_seconds;
    const bool held = r.dyn.verdict == DynamicResult::Verdict::kHeld;
    const bool stable_qs = IsStable(r.qs);
    run.num_dyn_checked++;
    if (held) run.num_dyn_held++;
    if (held && r.rank > 0) run.num_top_held++;
    if (r.dyn.engines.size() == 2) {
      EngineAgreement& e = run.engines;
      e.checked++;
      for (int k = 0; k < 2; ++k) {
        const bool engine_held = EngineTruth(r, k) == Truth::kHeld;
        e.held[k] += engine_held;
        e.cpu_seconds[k] += r.dyn.engines[k].cpu_seconds;
        e.confusion[k].Add(stable_qs, engine_held);
      }
      if (r.dyn.verdict == DynamicResult::Verdict::kUncertain) e.uncertain.push_back(r.candidate.id);
      else e.agree++;
    }
    // The lead ground truth: with both engines the consensus, which leaves the uncertain out.
    if (LeadTruth(r) != Truth::kUncertain) run.confusion.Add(stable_qs, held);
  }
  if (options.variants && options.dynamics == PipelineOptions::DynamicsMode::kAll)
    run.variants = ScoreVariants(scene, run_options, geometry, run.records);
  if (options.record_hz > 0.0) KeepReplays(&run);
  return run;
}

}  // namespace graspsim
