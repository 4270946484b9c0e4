// The fidelity report's model variants (docs/design.md section 8): named model variants, each a set of
// `quasistatic:` overrides (and planner.ranking), analysed on the run's own candidates and
// placements and scored against the run's dynamic check (each ground truth of
// experiment/ground_truth.h): precision, recall, accuracy of `stable` against `held`, the
// firmness curve, and %QS-S of the variant's own top grasps. The report's pages are written by
// report/fidelity_report.h.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/collision.h"
#include "core/scene.h"
#include "experiment/pipeline.h"

namespace graspsim {

struct ModelVariant {
  std::string name;
  std::vector<std::pair<std::string, std::string>> overrides;  // scene key -> value, as in a YAML file
};

// The variants of the report, in its order: the one table to extend.
const std::vector<ModelVariant>& ModelVariants();

// The run's options with the variant's overrides applied through the scene parameter tables
// (core/scene_params.h). Only quasistatic keys other than contact_tolerance (which moves the
// placement) and planner.ranking may be overridden; anything else, or a value the key's check
// refuses, throws std::logic_error.
RunOptions VariantOptions(const RunOptions& options, const ModelVariant& variant);

// Every variant of ModelVariants() on `records` (their placements and dynamic verdicts): one
// scene and its shared geometry, one workspace per thread for every variant, each variant's
// options the run's `options` with its overrides, each ranked by its own options. A variant that
// analyses like the run (the same resolved switches and numbers) or like an earlier variant
// reuses that analysis and only ranks it again.
std::vector<VariantScore> ScoreVariants(const Scene& scene, const RunOptions& options,
                                        const std::shared_ptr<const SceneGeometry>& geometry,
                                        const std::vector<CandidateRecord>& records);

// One variant's score: its verdicts `results` (one per record) against the records' dynamic
// verdicts under each ground truth of experiment/ground_truth.h (firmness from `dynamics`'s held
// limits), and %QS-S of its ranked `top` (indices into `records`). The misses are not collected.
VariantScore ScoreVariant(const std::string& name, const std::vector<const QsResult*>& results,
                          const std::vector<CandidateRecord>& records, const std::vector<int>& top,
                          const DynamicsOptions& dynamics);

// Fills s->stable_dropped and s->unstable_held (at most VariantScore::kVerdictMisses each) under
// the lead ground truth (uncertain candidates are neither): `ranked` holds every stable result
// (indices into `results` and `records`) in the variant's order, the first not held ones of it
// are taken; the held results that are not stable are taken in increasing order of the dynamic
// check's com motion (the firmest holds first; ties keep the candidates' order).
void CollectVerdictMisses(const std::vector<const QsResult*>& results, const std::vector<CandidateRecord>& records,
                          const std::vector<int>& ranked, VariantScore* s);

// The score of the variant whose misses the report lists and draws (robust) in `run`; nullptr
// when the run scored no variants.
const VariantScore* MissesScore(const SceneRun& run);

// The per-variant totals of variant `v` over all runs (each run scored every variant).
VariantScore TotalScore(const std::vector<const SceneRun*>& runs, size_t v);

// The name of the variant whose misses the report lists and draws ("robust").
const char* MissesVariant();

}  // namespace graspsim
