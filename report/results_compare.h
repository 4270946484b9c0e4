// Comparing two results.json files: what a change meant to leave results alone must leave the
// same (docs/design.md section 15). Timings, the software version and the top-level "options"
// block (the run's options given and used) are not compared; the "parameters" object may gain
// keys, and so may a few derived figures added since (a held verdict's "firmness", a two-engine
// run's "confusion_bullet", "confusion_mujoco" and summary.confusion.uncertain): absent from the
// expected file they are not differences, present in both they are compared. Everything else must
// be equal, numbers to within a relative tolerance (0: bit-identical).
#pragma once

#include <string>
#include <vector>

namespace graspsim {

// The differences between `expected` and `actual` (JSON texts), one line each with its JSON
// path ("/candidates/12/dynamics/verdict: held != dropped"); empty when they agree. At most
// `max_lines` lines, the last one counting the rest. Throws std::invalid_argument on bad JSON.
std::vector<std::string> CompareResults(const std::string& expected, const std::string& actual,
                                        double relative_tolerance = 0.0, int max_lines = 50);

}  // namespace graspsim
