// The design sweep's outputs: sweep.csv, sweep.json, a heatmap per object (normalized to its
// maximum), the average heatmap with the best cell, best.txt, and sweep.html (the heatmaps as charts
// with each cell's value on hover, and as tables; its scripts in viewer/).
#pragma once

#include <string>
#include <vector>

#include "experiment/design_sweep.h"

namespace graspsim {

struct SweepSummary {
  double best_torque_ratio{0.0};
  double best_stiffness_ratio{0.0};
  double best_average{0.0};  // the average of the per-object normalized counts at the best cell
};

// An object of a corpus sweep that did not load, and why.
struct SweepFailure {
  std::string object;
  std::string message;
};

// Writes every output into options.out_dir; returns the best cell. `failed` objects (a corpus's)
// are listed in sweep.json ("failed") and best.txt.
SweepSummary WriteSweepOutputs(const std::vector<SweepCell>& cells, const SweepOptions& options,
                               double wall_seconds, const std::vector<SweepFailure>& failed = {});

}  // namespace graspsim
