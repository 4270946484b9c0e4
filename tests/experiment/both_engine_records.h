// Six hand-made candidate records (ids 100-105) run on Bullet and MuJoCo, two of them uncertain,
// for the fidelity scores (tests/experiment/fidelity_test.cc works the answers out by hand) and
// the fidelity report (tests/report/fidelity_report_test.cc):
//
//   record:     0                 1          2        3                  4          5
//   stable:     yes               yes        yes      no                 no         no
//   Bullet:     held 2 mm, 2 deg  held       dropped  held 1 mm, 1 deg   dropped    dropped
//   MuJoCo:     held 16 mm, 4 deg dropped    dropped  held 0.4 mm, 3 deg held       dropped
//   consensus:  held              uncertain  dropped  held               uncertain  dropped
//   firmness:   max(0.1, 0.1, 0.8, 0.2) = 0.8 (marginal)  record 3: max(0.05, 0.05, 0.02, 0.15) = 0.15
#pragma once

#include <vector>

#include "experiment/pipeline.h"

namespace graspsim::test {

// One engine's result: its verdict and motion over the hold.
inline DynamicResult EngineResult(const char* engine, bool held, double displacement, double rotation_deg) {
  DynamicResult d;
  d.engine = engine;
  d.verdict = held ? DynamicResult::Verdict::kHeld : DynamicResult::Verdict::kDropped;
  d.displacement = displacement;
  d.rotation_deg = rotation_deg;
  return d;
}

struct BothEngineRecords {
  std::vector<QsResult> results = std::vector<QsResult>(6);
  std::vector<CandidateRecord> records = std::vector<CandidateRecord>(6);
  std::vector<const QsResult*> pointers;  // into `results`
  // both false: Bullet's runs alone, as with dynamics.engine bullet.
  explicit BothEngineRecords(bool both = true) {
    const bool stable[] = {true, true, true, false, false, false};
    const bool bullet[] = {true, true, false, true, false, false};
    const bool mujoco[] = {true, false, false, true, true, false};
    const double motion[6][4] = {{0.002, 2.0, 0.016, 4.0}, {0.001, 1.0, 0.05, 90.0}, {0.05, 30.0, 0.05, 40.0},
                                 {0.001, 1.0, 0.0004, 3.0}, {0.05, 60.0, 0.003, 2.0}, {0.05, 90.0, 0.05, 90.0}};
    for (int i = 0; i < 6; ++i) {
      results[i].outcome = stable[i] ? QsOutcome::kStable : QsOutcome::kSlip;
      records[i].candidate.id = 100 + i;
      records[i].has_dynamics = true;
      const DynamicResult b = EngineResult("bullet", bullet[i], motion[i][0], motion[i][1]);
      DynamicResult& d = records[i].dyn;
      d = b;  // the top-level figures are Bullet's, as CombineEngines writes them
      if (!both) continue;
      d.engine = "both";
      d.verdict = bullet[i] != mujoco[i] ? DynamicResult::Verdict::kUncertain : b.verdict;
      d.engines = {b, EngineResult("mujoco", mujoco[i], motion[i][2], motion[i][3])};
    }
    for (const QsResult& r : results) pointers.push_back(&r);
  }
  BothEngineRecords(const BothEngineRecords&) = delete;  // `pointers` point into `results`
  BothEngineRecords& operator=(const BothEngineRecords&) = delete;
};

}  // namespace graspsim::test
