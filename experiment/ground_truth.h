// The dynamic check as the fidelity report's ground truth (docs/design.md section 8). With
// dynamics.engine both there are three: the consensus (held when both engines hold, not held when
// neither does, uncertain candidates left out), Bullet alone and MuJoCo alone; with one engine,
// that engine's verdict. The lead ground truth is the consensus with both engines, else the one
// engine. A hold's firmness is its motion as a fraction of the held limits.
#pragma once

#include <vector>

#include "core/run_options.h"
#include "experiment/pipeline.h"

namespace graspsim {

// A record's dynamic verdict as a ground truth.
enum class Truth { kNone, kHeld, kNotHeld, kUncertain };

// The lead ground truth: kNone without a dynamic verdict, kUncertain where the two engines
// disagree, else held or not.
Truth LeadTruth(const CandidateRecord& r);

// Engine `engine`'s own verdict (0 Bullet, 1 MuJoCo) of a record run on both engines, held or
// not; kNone for a record without both engines' results.
Truth EngineTruth(const CandidateRecord& r, int engine);

// The motion over the hold as a fraction of the held limits, max(displacement /
// held_displacement, rotation_deg / held_rotation_deg): in [0, 1) for a held verdict. A result
// with both engines' runs gives the larger of the two engines' fractions.
double Firmness(const DynamicResult& d, const DynamicsOptions& options);

// The firmness curve's thresholds, largest first: 1 (every hold, the verdict as it is), 0.5,
// 0.25, 0.1, 0.05.
const std::vector<double>& FirmnessThresholds();

// Adds one candidate, with the variant's verdict `stable`, to s's matrices: `confusion` and the
// firmness curve (or `uncertain` instead), `per_engine` with both engines; and sets s->engine and
// s->both_engines. A record without a dynamic verdict adds nothing.
void ScoreCandidate(bool stable, const CandidateRecord& r, const DynamicsOptions& options, VariantScore* s);

// The ids of the candidates whose engines disagree, in the records' order.
std::vector<int> UncertainIds(const std::vector<CandidateRecord>& records);

}  // namespace graspsim
