// The design sweep's outputs: sweep.csv, sweep.json, a heatmap per object (normalized to its
// maximum), the average heatmap with the best cell, and best.txt.
#pragma once

#include <vector>

#include "tools/lib/design_sweep.h"

namespace graspsim {

struct SweepSummary {
  double best_torque_ratio{0.0};
  double best_stiffness_ratio{0.0};
  double best_average{0.0};  // the average of the per-object normalized counts at the best cell
};

// Writes every output into options.out_dir; returns the best cell.
SweepSummary WriteSweepOutputs(const std::vector<SweepCell>& cells, const SweepOptions& options,
                               double wall_seconds);

}  // namespace graspsim
