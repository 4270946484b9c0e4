#include "experiment/fidelity.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <deque>
#include <stdexcept>

#include "core/actuation.h"
#include "core/scene_params.h"
#include "experiment/ground_truth.h"
#include "quasistatic/analysis_stage.h"
#include "quasistatic/ranking.h"

namespace graspsim {
namespace {

using Kind = ParamCheck::Kind;

// The value text of `key` in the type its check gives, or std::logic_error.
ParamValue ParseOverride(const SceneParam& p, const std::string& text) {
  const std::string what = "model variant: " + p.key + ": " + text;
  const ParamCheck& c = p.check;
  try {
    switch (c.kind) {
      case Kind::kOneOf:
        if (std::find(c.choices.begin(), c.choices.end(), text) == c.choices.end()) break;
        return text;
      case Kind::kPositive:
      case Kind::kNonNegative: {
        size_t end = 0;
        const double v = std::stod(text, &end);
        if (end != text.size() || (c.kind == Kind::kPositive ? v <= 0.0 : v < 0.0)) break;
        return v;
      }
      case Kind::kIntegerAtLeast: {
        size_t end = 0;
        const int v = std::stoi(text, &end);
        if (end != text.size() || v < c.min) break;
        return v;
      }
      default: break;
    }
  } catch (const std::exception&) {
  }
  throw std::logic_error(what);
}

// Whether two variants' options analyse every candidate alike: the same resolved model switches
// and the same numbers of the quasistatic section (the ranking may differ).
bool SameAnalysis(const ContactParams& contact, const RunOptions& a, const RunOptions& b) {
  const QsSwitches sa = a.quasistatic.Resolve(), sb = b.quasistatic.Resolve();
  if (sa != sb || (sa.weight_hold && a.quasistatic.weight_residual != b.quasistatic.weight_residual)) return false;
  for (const ParamSection& section : SceneParamSections())
    if (section.name == "quasistatic")
      for (const SceneParam& p : section.params)
        if (p.check.kind != Kind::kOneOf && p.key != "pose_samples" && p.get(contact, a) != p.get(contact, b))
          return false;
  return true;
}

bool Held(const CandidateRecord& r) { return LeadTruth(r) == Truth::kHeld; }

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The variant whose misses the report lists and draws: the model the verdict's targets concern.
constexpr char kMissesVariant[] = "robust";

int MissesVariantIndex() {
  const std::vector<ModelVariant>& v = ModelVariants();
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i].name == kMissesVariant) return static_cast<int>(i);
  throw std::logic_error(std::string("no model variant ") + kMissesVariant);
}

}  // namespace

VariantScore ScoreVariant(const std::string& name, const std::vector<const QsResult*>& results,
                          const std::vector<CandidateRecord>& records, const std::vector<int>& top,
                          const DynamicsOptions& dynamics) {
  VariantScore s;
  s.name = name;
  s.firmness.resize(FirmnessThresholds().size());
  std::vector<double> seconds;
  for (size_t i = 0; i < records.size(); ++i) {
    const QsResult& q = *results[i];
    const CandidateRecord& r = records[i];
    const bool stable = IsStable(q);
    s.stable += stable;
    s.qs_cpu_seconds += q.seconds;
    seconds.push_back(q.seconds);
    if (stable && q.robustness >= 1.0) {
      s.robust_stable++;
      s.robust_stable_held += Held(r);
    }
    ScoreCandidate(stable, r, dynamics, &s);
    const Truth truth = LeadTruth(r);
    if (truth != Truth::kHeld && truth != Truth::kNotHeld) continue;  // the charts leave uncertain ones out
    if (q.weight_margin >= 0.0) s.margin_held.emplace_back(q.weight_margin, Held(r));
    if (q.robustness >= 0.0) s.robustness_held.emplace_back(q.robustness, Held(r));
  }
  s.median_seconds = Median(seconds);
  s.top = static_cast<int>(top.size());
  for (int i : top) {
    s.top_held += Held(records[i]);
    s.top_uncertain += LeadTruth(records[i]) == Truth::kUncertain;
  }
  return s;
}

const std::vector<ModelVariant>& ModelVariants() {
  static const std::vector<ModelVariant> variants = {
      {"paper", {{"model", "paper"}}},
      {"review", {{"model", "review"}}},
      {"+pose", {{"model", "review"}, {"pose_samples", "16"}}},
      {"+weight", {{"model", "review"}, {"weight", "on"}}},
      {"+weight balanced", {{"model", "review"}, {"weight", "balanced"}}},
      {"robust", {{"model", "robust"}}},
      {"review+patches", {{"model", "review"}, {"patches", "on"}}},
      {"robust+patches", {{"model", "robust"}, {"patches", "on"}}},
      {"quasidynamic", {{"model", "quasidynamic"}}},
  };
  return variants;
}

RunOptions VariantOptions(const RunOptions& options, const ModelVariant& variant) {
  RunOptions out = options;
  for (const auto& [key, value] : variant.overrides) {
    const SceneParam* found = nullptr;
    for (const ParamSection& section : SceneParamSections())
      for (const SceneParam& p : section.params)
        if (p.key == key && ((section.name == "quasistatic" && key != "contact_tolerance") || key == "ranking"))
          found = &p;
    if (!found) throw std::logic_error("model variant " + variant.name + ": key " + key + " cannot be overridden");
    found->set(nullptr, &out, ParseOverride(*found, value));  // a quasistatic or planner key: never the contact
  }
  return out;
}

std::vector<VariantScore> ScoreVariants(const Scene& scene, const RunOptions& options,
                                        const std::shared_ptr<const SceneGeometry>& geometry,
                                        const std::vector<CandidateRecord>& records) {
  // Analyses done so far: the run's own first, then every variant that analyses differently.
  struct Analysed {
    RunOptions options;
    std::vector<QsResult> results;  // empty for the run's own (the records hold it)
    std::vector<const QsResult*> pointers;
  };
  std::deque<Analysed> done(1);
  done[0].options = options;
  for (const CandidateRecord& r : records) done[0].pointers.push_back(&r.qs);
  // The workspaces depend on the scene only: one per thread serves every variant.
  tbb::enumerable_thread_specific<std::unique_ptr<QsWorkspace>> workspaces;
  std::vector<VariantScore> scores;
  for (const ModelVariant& variant : ModelVariants()) {
    const RunOptions vo = VariantOptions(options, variant);
    auto same = std::find_if(done.begin(), done.end(),
                             [&](const Analysed& a) { return SameAnalysis(scene.contact, a.options, vo); });
    if (same == done.end()) {
      Analysed& a = done.emplace_back();
      a.options = vo;
      a.results.resize(records.size());
      const Actuation actuation = SceneActuation(scene, a.options);
      tbb::parallel_for(size_t{0}, records.size(), [&](size_t i) {
        std::unique_ptr<QsWorkspace>& ws = workspaces.local();
        if (!ws) ws = std::make_unique<QsWorkspace>(scene, geometry);
        const CandidateRecord& r = records[i];
        a.results[i] = AnalyzePlaced(scene, a.options.quasistatic, r.candidate, r.placement, actuation, ws.get());
      });
      for (const QsResult& q : a.results) a.pointers.push_back(&q);
      same = done.end() - 1;
    }
    scores.push_back(ScoreVariant(variant.name, same->pointers, records,
                                  TopStable(vo.quasistatic, vo.planner, same->pointers), vo.dynamics));
    scores.back().reused = same == done.begin();
    PlannerOptions every = vo.planner;
    every.top = static_cast<int>(records.size());
    CollectVerdictMisses(same->pointers, records, TopStable(vo.quasistatic, every, same->pointers), &scores.back());
  }
  return scores;
}

const VariantScore* MissesScore(const SceneRun& run) {
  if (run.variants.size() != ModelVariants().size()) return nullptr;
  return &run.variants[MissesVariantIndex()];
}

void CollectVerdictMisses(const std::vector<const QsResult*>& results, const std::vector<CandidateRecord>& records,
                          const std::vector<int>& ranked, VariantScore* s) {
  for (int i : ranked) {
    if (static_cast<int>(s->stable_dropped.size()) >= VariantScore::kVerdictMisses) break;
    if (LeadTruth(records[i]) == Truth::kNotHeld) s->stable_dropped.push_back({i, *results[i]});
  }
  std::vector<int> held;
  for (size_t i = 0; i < records.size(); ++i)
    if (Held(records[i]) && !IsStable(*results[i])) held.push_back(static_cast<int>(i));
  std::stable_sort(held.begin(), held.end(),
                   [&](int a, int b) { return records[a].dyn.displacement < records[b].dyn.displacement; });
  for (int i : held) {
    if (static_cast<int>(s->unstable_held.size()) >= VariantScore::kVerdictMisses) break;
    s->unstable_held.push_back({i, *results[i]});
  }
}

// The per-variant totals over all runs.
VariantScore TotalScore(const std::vector<const SceneRun*>& runs, size_t v) {
  VariantScore t;
  t.name = runs.front()->variants[v].name;
  t.firmness.resize(FirmnessThresholds().size());
  t.both_engines = true;
  std::vector<double> medians;
  for (const SceneRun* r : runs) {
    const VariantScore& s = r->variants[v];
    t.stable += s.stable;
    t.confusion += s.confusion;
    if (!s.engine.empty()) t.engine = t.engine.empty() || t.engine == s.engine ? s.engine : "mixed";
    t.both_engines = t.both_engines && s.both_engines;
    for (int k = 0; k < 2; ++k) t.per_engine[k] += s.per_engine[k];
    t.uncertain += s.uncertain;
    for (size_t i = 0; i < s.firmness.size() && i < t.firmness.size(); ++i) t.firmness[i] += s.firmness[i];
    t.top += s.top;
    t.top_held += s.top_held;
    t.top_uncertain += s.top_uncertain;
    t.robust_stable += s.robust_stable;
    t.robust_stable_held += s.robust_stable_held;
    t.qs_cpu_seconds += s.qs_cpu_seconds;
    t.reused = t.reused || s.reused;
    t.margin_held.insert(t.margin_held.end(), s.margin_held.begin(), s.margin_held.end());
    t.robustness_held.insert(t.robustness_held.end(), s.robustness_held.begin(), s.robustness_held.end());
    medians.push_back(s.median_seconds);
  }
  t.median_seconds = Median(medians);
  return t;
}

const char* MissesVariant() { return kMissesVariant; }

}  // namespace graspsim
