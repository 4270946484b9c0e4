// render: a picture of any candidate of a scene.
//
//   render --scene scenes/mug.yaml --candidate 12 [--posture rest|final] [--view three_quarter]
//          [--cones] [--width 800 --height 600] -o grasp.png
//
// Without --scene, the shipped mug (found as by simulate: --scenes-dir DIR, $GRASPSIM_SCENES, ...).
// `rest`: the hand placed by the approach, fingers at rest; `final`: after the quasistatic
// closing (Algorithm 1), with its contacts. Exit codes: 0 success, 2 bad input, 1 internal failure.
#include <CLI/CLI.hpp>

#include <iostream>

#include "core/candidates.h"
#include "core/error.h"
#include "tools/lib/cli.h"
#include "core/scene.h"
#include "quasistatic/grasp_analysis.h"
#include "render/camera.h"
#include "render/png.h"
#include "tools/lib/grasp_pictures.h"

namespace graspsim {
namespace {

int Main(int argc, char** argv) {
  CLI::App app{"graspsim render: a picture of one grasp candidate"};
  std::string scene_path, posture = "final", view = "approach", output;
  int candidate_id = 0, width = 0, height = 0;
  bool cones = false;
  std::string scenes_dir;
  app.add_option("--scene", scene_path, "scene YAML file (default: the shipped mug.yaml)");
  AddScenesDirOption(&app, &scenes_dir);
  app.add_option("--candidate", candidate_id, "candidate id (as in results.json)")->required()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--posture", posture, "rest (after the approach) or final (after the closing)")
      ->check(CLI::IsMember({"rest", "final"}));
  std::vector<std::string> views = NamedViewNames();
  views.push_back("approach");
  app.add_option("--view", view, "approach (across the closing axis) or a named view")->check(CLI::IsMember(views));
  app.add_flag("--cones", cones, "draw the friction cones at the contacts");
  app.add_option("--width", width, "image width (default: the scene's render.width)")->check(CLI::Range(16, 8192));
  app.add_option("--height", height, "image height (default: the scene's render.height)")->check(CLI::Range(16, 8192));
  app.add_option("-o,--output", output, "PNG file to write")->required();
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  if (scene_path.empty() || !scenes_dir.empty()) scenes_dir = FindScenesDir(scenes_dir);
  if (scene_path.empty()) scene_path = ShippedScene(scenes_dir, "mug");
  const Scene scene = LoadScene(scene_path, StderrWarnings("render"));
  const std::vector<Candidate> candidates = GenerateCandidates(scene);
  if (candidate_id >= static_cast<int>(candidates.size())) {
    std::cerr << "render: error: " << scene_path << " has " << candidates.size() << " candidates (0.."
              << candidates.size() - 1 << "), not " << candidate_id << "\n";
    return 2;
  }
  const Candidate& c = candidates[candidate_id];
  QsWorkspace ws(scene);
  const QsResult r = AnalyzeCandidate(scene, c, &ws);
  RenderOptions ro;
  ro.width = width > 0 ? width : scene.render.width;
  ro.height = height > 0 ? height : scene.render.height;
  Renderer renderer(ro);
  GraspPictureOptions o;
  o.view = view;
  o.cones = cones;
  const bool final_posture = posture == "final";
  o.label = scene.name + "  candidate " + std::to_string(c.id) + " (" + c.face + ", roll " +
            std::to_string(static_cast<int>(c.roll_deg)) + ")  " + posture + "\nquasistatic: " +
            OutcomeName(r.outcome) + (r.outcome == QsOutcome::kStable ? "" : " - " + r.message);
  const std::vector<QsContact> none;
  const Image img = RenderGrasp(&renderer, scene, r.palm, final_posture ? r.final_q : scene.hand.RestPosture(),
                                final_posture ? r.contacts : none, o);
  WritePng(img, output);
  std::cout << "wrote " << output << " (" << img.width << " x " << img.height << "): candidate " << c.id << ", "
            << OutcomeName(r.outcome) << "\n";
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("render", [&] { return graspsim::Main(argc, argv); });
}
