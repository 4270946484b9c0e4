// The hand-design sweep of the paper's Fig. 2 (section IV-B, docs/design.md section 8): for every
// (torque ratio, stiffness ratio) cell, the quasistatic analysis of a fixed set of candidates per
// object, counting the stable grasps (IsStable). The placements are made once per object; a cell
// changes only the actuation value, and one workspace per thread serves every cell of an object.
// The resume state is in sweep_state.h, the written outputs in sweep_outputs.h.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/candidates.h"
#include "core/scene.h"

namespace graspsim {

// An inclusive range "start:stop:step" (e.g. 0.2:1.0:0.2).
struct RatioRange {
  double start{0.2};
  double stop{1.0};
  double step{0.2};
  std::vector<double> Values() const;
  std::string ToString() const;
};
// A ratio as printed in keys, file names and tables: two decimals.
std::string FormatRatio(double value);

// Parses "start:stop:step"; throws std::invalid_argument with a message when malformed.
RatioRange ParseRatioRange(const std::string& text);

// `count` candidates chosen evenly over the scene's candidate set (index floor(i * N / count));
// when the scene's grid has fewer than `count`, over a finer grid (spacing x 0.8, repeated) that
// has enough. Deterministic; the same for every cell.
std::vector<Candidate> SweepCandidates(const Scene& scene, const PlannerOptions& planner, int count);

struct SweepCell {
  std::string object;
  double torque_ratio{0.0};
  double stiffness_ratio{0.0};
  int stable{0};       // candidates stable throughout, epsilon >= epsilon_min
  int candidates{0};
  double seconds{0.0};
};

struct SweepOptions {
  RatioRange torque{0.2, 1.0, 0.2};
  RatioRange stiffness{0.1, 1.0, 0.1};
  int candidates{400};
  int threads{0};        // 0: all cores
  bool fresh{false};     // ignore saved cells
  bool quiet{false};
  std::string out_dir{"out/sweep"};
};

// Runs the cells not yet in `out_dir`'s saved state (same arguments), saving after each one.
// `on_cell` is called for every cell finished in this run. Returns all cells, object-major,
// torque then stiffness.
std::vector<SweepCell> RunSweep(const std::vector<SceneFile>& scenes, const SweepOptions& options,
                                const std::function<void(const SweepCell&)>& on_cell = nullptr);

// The cells (torque ratio, stiffness ratio) of one scene, in the order given, its candidates
// placed once; nothing saved. What a Slurm shard of a corpus sweep runs (the same counts as RunSweep).
std::vector<SweepCell> RunCells(const SceneFile& scene, const SweepOptions& options,
                                const std::vector<std::pair<double, double>>& ratios);


}  // namespace graspsim
