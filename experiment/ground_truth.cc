#include "experiment/ground_truth.h"

#include <algorithm>

namespace graspsim {
namespace {

using Verdict = DynamicResult::Verdict;

bool BothEngines(const CandidateRecord& r) { return r.has_dynamics && r.dyn.engines.size() == 2; }

double OwnFirmness(const DynamicResult& d, const DynamicsOptions& o) {
  return o.HoldFraction(d.displacement, d.rotation_deg);
}

}  // namespace

Truth LeadTruth(const CandidateRecord& r) {
  if (!r.has_dynamics) return Truth::kNone;
  if (r.dyn.verdict == Verdict::kUncertain) return Truth::kUncertain;
  return r.dyn.verdict == Verdict::kHeld ? Truth::kHeld : Truth::kNotHeld;
}

Truth EngineTruth(const CandidateRecord& r, int engine) {
  if (!BothEngines(r)) return Truth::kNone;
  return r.dyn.engines[engine].verdict == Verdict::kHeld ? Truth::kHeld : Truth::kNotHeld;
}

double Firmness(const DynamicResult& d, const DynamicsOptions& options) {
  if (d.engines.size() == 2) return std::max(OwnFirmness(d.engines[0], options), OwnFirmness(d.engines[1], options));
  return OwnFirmness(d, options);
}

const std::vector<double>& FirmnessThresholds() {
  static const std::vector<double> thresholds = {1.0, 0.5, 0.25, 0.1, 0.05};
  return thresholds;
}

void ScoreCandidate(bool stable, const CandidateRecord& r, const DynamicsOptions& options, VariantScore* s) {
  const Truth truth = LeadTruth(r);
  if (truth == Truth::kNone) return;
  const bool both = BothEngines(r);
  const std::string engine = both ? "both" : r.dyn.engine;
  const bool first = s->confusion.Total() + s->uncertain == 0;
  if (first) {
    s->engine = engine;
    s->both_engines = both;
  } else if (s->engine != engine) {
    s->engine = "mixed";
  }
  s->both_engines = s->both_engines && both;
  if (both)
    for (int k = 0; k < 2; ++k) s->per_engine[k].Add(stable, EngineTruth(r, k) == Truth::kHeld);
  if (truth == Truth::kUncertain) {
    s->uncertain++;
    return;
  }
  const bool held = truth == Truth::kHeld;
  s->confusion.Add(stable, held);
  const std::vector<double>& thresholds = FirmnessThresholds();
  s->firmness.resize(thresholds.size());
  const double firmness = held ? Firmness(r.dyn, options) : 1.0;
  for (size_t i = 0; i < thresholds.size(); ++i) s->firmness[i].Add(stable, held && firmness < thresholds[i]);
}

std::vector<int> UncertainIds(const std::vector<CandidateRecord>& records) {
  std::vector<int> ids;
  for (const CandidateRecord& r : records)
    if (LeadTruth(r) == Truth::kUncertain) ids.push_back(r.candidate.id);
  return ids;
}

}  // namespace graspsim
