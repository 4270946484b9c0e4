// The fidelity report's pages (docs/design.md section 8): out/fidelity.md and a section of
// report.html, from the model variants' scores (experiment/fidelity.h).
#pragma once

#include <string>
#include <vector>

#include "experiment/fidelity.h"
#include "experiment/pipeline.h"

namespace graspsim {

// out/fidelity.md over the runs; without variants (the dynamics did not cover every candidate)
// it says that the report needs them.
std::string FidelityMarkdown(const std::vector<const SceneRun*>& runs);
// The same tables as an HTML section.
std::string FidelityHtml(const std::vector<const SceneRun*>& runs);

}  // namespace graspsim
