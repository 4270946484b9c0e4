// Static HTML reports (relative links only): out/<name>/report.html per scene and out/report.html
// over several scenes: Table II beside the paper's figures, the confusion matrix, timings, pictures.
#pragma once

#include <string>
#include <vector>

#include "core/scene.h"
#include "report/grasp_pictures.h"
#include "report/grasp_viewer.h"
#include "experiment/pipeline.h"

namespace graspsim {

struct ReportScene {
  const Scene* scene{nullptr};
  const SceneRun* run{nullptr};
  PictureTimes pictures;
  ViewerFiles viewer;  // the 3D view's files (the section is on the page when the run has grasps or misses)
};

// The page of one scene; links point into the scene's own folder.
std::string SceneReportHtml(const ReportScene& s, bool dynamics_all);
// The page over several scenes, in their parent folder (links into <name>/).
std::string CombinedReportHtml(const std::vector<ReportScene>& scenes, bool dynamics_all);

}  // namespace graspsim
