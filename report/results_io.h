// The outputs of `simulate` (docs/design.md section 8): results.json, candidates.csv and table2.md
// per scene, and the combined out/table2.md. Every file is written whole or not at all.
#pragma once

#include <string>
#include <vector>

#include "core/scene.h"
#include "experiment/pipeline.h"

namespace graspsim {

// The paper's Table II row for an object (docs/design.md section 9); found = false if not one of five.
struct PaperRow {
  bool found{false};
  int num_g{0};
  double g_success{0.0};
  int num_qs{0};
  double qs_success{0.0};
  double qs_seconds{0.0};
};
PaperRow PaperTable2(const std::string& object);

// results.json of `run`, a run of `scene` under `run_options`.
std::string ResultsJson(const Scene& scene, const RunOptions& run_options, const SceneRun& run,
                        const PipelineOptions& options);
std::string CandidatesCsv(const Scene& scene, const SceneRun& run);
// Table II (ours beside the paper's), timings and the confusion matrices, for one or more scenes.
std::string Table2Markdown(const std::vector<const SceneRun*>& runs, bool dynamics_all);

// Writes results.json, candidates.csv and table2.md into `dir`.
void WriteSceneOutputs(const Scene& scene, const RunOptions& run_options, const SceneRun& run,
                       const PipelineOptions& options, const std::string& dir);

}  // namespace graspsim
