// render: a picture of any candidate of a scene, or of the object's convex parts; or the same
// as a glTF 2.0 file for 3D viewers.
//
//   render --scene scenes/mug.yaml --candidate 12 [--posture rest|final] [--view three_quarter]
//          [--cones] [--width 800 --height 600] -o grasp.png   (its folder must exist)
//   render --scene scenes/cup.yaml --decomposition [--candidate 12] [--cache DIR] -o parts.png
//   render --scene scenes/mug.yaml --candidate 12 [--posture rest|final] -o grasp.glb (or .gltf)
//   render --scene scenes/mug.yaml --candidate 12 --dynamics [--engine bullet|mujoco] -o run.glb
//   render --scene scenes/mug.yaml --pose "x y z qw qx qy qz" [--advance] -o mine.png
//   render --scene scenes/mug.yaml --poses my_grasps.csv --candidate 17 -o grasp17.png
//
// Without --scene, the shipped mug (found as by simulate: --scenes-dir DIR, $GRASPSIM_SCENES, ...).
// `rest`: the hand placed by the approach, fingers at rest; `final`: after the quasistatic
// closing (Algorithm 1), with its contacts. `--decomposition` draws the object as the dynamic
// check's body, each convex part in its own colour (a one-surface object's decomposition, loaded
// from the cache or computed; a convex-part object's parts), with the hand when a candidate is
// given. An output ending .glb or .gltf is a glTF 2.0 file (report/grasp_gltf.h: named nodes for
// the object, the links, the contacts, the cones and the palm frame; view, size and --cones are
// the pictures' only); with --dynamics, the dynamic check from the same placement replayed as a
// glTF animation sampled at 50 Hz (report/grasp_gltf.h's DynamicGltf; engine both animates
// Bullet's run). Exit codes: 0 success, 2 bad input, 1 internal failure.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "core/candidates.h"
#include "core/error.h"
#include "core/geometry.h"
#include "tools/cli.h"
#include "core/option_names.h"
#include "core/scene.h"
#include "dynamics/dynamic_grasp.h"
#include "quasistatic/analysis_stage.h"
#include "render/camera.h"
#include "render/gltf.h"
#include "tools/pose_flags.h"
#include "render/png.h"
#include "report/grasp_gltf.h"
#include "report/grasp_pictures.h"

namespace graspsim {
namespace {


std::string Millimetres(double m) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f mm", m * 1e3);
  return buf;
}

int Main(int argc, char** argv) {
  CLI::App app{"graspsim render: a picture of one grasp candidate, or of the object's convex parts"};
  std::string scene_path, posture = "final", view, output, cache_dir = "out/cache";
  int candidate_id = -1, width = 0, height = 0;
  bool cones = false, decomposition = false, dynamics = false;
  std::string engine;
  std::string scenes_dir;
  app.add_option("--scene", scene_path, "scene YAML file (default: the shipped mug.yaml)");
  AddScenesDirOption(&app, &scenes_dir);
  app.add_option("--candidate", candidate_id, "candidate id (as in results.json); required without --decomposition")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--posture", posture, "rest (after the approach) or final (after the closing)")
      ->check(CLI::IsMember({"rest", "final"}));
  std::vector<std::string> views = NamedViewNames();
  views.push_back("approach");
  app.add_option("--view", view,
                 "approach (across the closing axis; the default with a candidate) or a named view "
                 "(three_quarter without one)")
      ->check(CLI::IsMember(views));
  app.add_flag("--cones", cones, "draw the friction cones at the contacts");
  app.add_flag("--dynamics", dynamics, "with a .glb/.gltf output: the dynamic check replayed as an animation (50 Hz)");
  app.add_option("--engine", engine, "--dynamics on this engine (default: the scene's dynamics.engine; both: Bullet's run)")
      ->check(CLI::IsMember({"bullet", "mujoco", "both"}));
  app.add_flag("--decomposition", decomposition, "draw the object's convex parts (the dynamics body) in colours");
  app.add_option("--cache", cache_dir, "where convex decompositions are cached (default: out/cache, as simulate)");
  app.add_option("--width", width, "image width (default: the scene's render.width)")->check(CLI::Range(16, 8192));
  app.add_option("--height", height, "image height (default: the scene's render.height)")->check(CLI::Range(16, 8192));
  app.add_option("-o,--output", output, "file to write: .png a picture, .glb or .gltf a glTF 2.0 scene")->required();
  PoseFlags pose_flags;
  AddPoseOptions(&app, &pose_flags, "draw");
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  CheckOutputFile(output, {".png", ".glb", ".gltf"});
  CheckPoseFlags(pose_flags);
  if (!pose_flags.pose.empty()) {
    if (candidate_id > 0) throw InputError("--pose", "is candidate 0: no --candidate " + std::to_string(candidate_id));
    candidate_id = 0;
  }
  if (!pose_flags.poses.empty() && candidate_id < 0)
    throw InputError(pose_flags.poses, "give --candidate ID: the id of the pose to draw");
  if (candidate_id < 0 && !decomposition) {
    std::cerr << "render: error: --candidate is required (or --decomposition for the object's parts)\n";
    return 2;
  }
  if (view.empty()) view = candidate_id >= 0 ? "approach" : "three_quarter";
  if (view == "approach" && candidate_id < 0) {
    std::cerr << "render: error: --view approach needs a --candidate\n";
    return 2;
  }
  const bool gltf = IsGltfPath(output);
  if (dynamics && (!gltf || candidate_id < 0)) {
    std::cerr << "render: error: --dynamics needs a --candidate and a .glb or .gltf output\n";
    return 2;
  }
  if (scene_path.empty() || !scenes_dir.empty()) scenes_dir = FindScenesDir(scenes_dir);
  if (scene_path.empty()) scene_path = ShippedScene(scenes_dir, "mug");
  const SceneFile file = LoadSceneFile(scene_path, StderrWarnings("render"));
  const Scene& scene = file.scene;

  // The dynamics body, when asked for: a surface object's decomposition, or the convex parts.
  GeometryOptions geometry_options;
  geometry_options.decomposition_cache_dir = cache_dir;
  const std::shared_ptr<const SceneGeometry> geometry = BuildSceneGeometry(scene, geometry_options);
  const std::vector<MeshPart>* parts = nullptr;
  std::string parts_label;
  if (decomposition) {
    if (const Decomposition* d = ObjectDecomposition(*geometry)) {
      parts = &d->hulls;
      parts_label = "convex decomposition: " + std::to_string(d->hulls.size()) + " parts, deviation " +
                    Millimetres(d->deviation) + (d->from_cache ? " (from the cache)" : "");
    } else {
      parts = &scene.object.mesh.parts;
      parts_label = "convex parts: " + std::to_string(parts->size()) + " (used as given)";
    }
  }

  GraspPictureOptions o;
  o.view = view;
  o.cones = cones;
  o.object_parts = parts;
  GraspGltfOptions g;
  g.object_parts = parts;
  Pose palm = Pose::Identity();
  VecX q = scene.hand.RestPosture();
  std::vector<QsContact> contacts;
  std::string what;
  if (candidate_id < 0) {
    o.hand = false;
    g.hand = false;
    g.palm_frame = false;
    o.label = scene.name + "  " + parts_label;
    what = parts_label;
  } else {
    Candidate c;
    if (pose_flags.Given()) {  // a given pose: the one --pose, or the list's pose of that id
      const std::vector<Candidate> poses = GivenPoses(pose_flags, scene, StderrWarnings("render"));
      const auto it = std::find_if(poses.begin(), poses.end(), [&](const Candidate& p) { return p.id == candidate_id; });
      if (it == poses.end()) throw InputError(pose_flags.Source(), "no pose of id " + std::to_string(candidate_id));
      c = *it;
    } else {
      const std::vector<Candidate> candidates = GenerateCandidates(scene, file.options.planner);
      if (candidate_id >= static_cast<int>(candidates.size())) {
        std::cerr << "render: error: " << scene_path << " has " << candidates.size() << " candidates (0.."
                  << candidates.size() - 1 << "), not " << candidate_id << "\n";
        return 2;
      }
      c = candidates[candidate_id];
    }
    QsWorkspace ws(scene, geometry);
    // The picture shows the closing only: no pose samples.
    QuasistaticOptions options = file.options.quasistatic;
    options.pose_samples = 0;
    const CandidateAnalysis analysis = AnalyzeCandidate(scene, options, c, SceneActuation(scene, file.options), &ws);
    const QsResult& r = analysis.result;
    if (dynamics) {
      RunOptions run_options = file.options;
      if (!engine.empty()) StringToOption(engine, &run_options.dynamics.engine);
      GraspSimulator simulator(scene, geometry, run_options);
      const DynamicResult d = simulator.Record(analysis.placement, SceneActuation(scene, file.options), kReplaySampleHz);
      if (d.samples.empty()) {
        std::cerr << "render: error: candidate " << c.id << " has no dynamic run to replay: " << VerdictName(d.verdict)
                  << "\n";
        return 2;
      }
      WriteGltf(DynamicGltf(scene, analysis.placement, d.samples), output);
      std::cout << "wrote " << output << ": candidate " << c.id << ", the dynamic check (" << d.engine << ", "
                << VerdictName(d.verdict) << "), " << d.samples.size() << " samples over "
                << d.samples.back().time << " s\n";
      return 0;
    }
    const bool final_posture = posture == "final";
    const std::string where = c.given ? std::string(" (a given pose)")
                                      : " (" + c.face + ", roll " + std::to_string(static_cast<int>(c.roll_deg)) + ")";
    o.label = scene.name + "  candidate " + std::to_string(c.id) + where + "  " + posture + "\nquasistatic: " +
              OutcomeName(r.outcome) + (r.outcome == QsOutcome::kStable ? "" : " - " + r.message) +
              (parts_label.empty() ? "" : "\n" + parts_label);
    palm = r.palm_in_object;
    if (final_posture) {
      q = r.final_q;
      contacts = r.contacts;
    }
    what = "candidate " + std::to_string(c.id) + ", " + OutcomeName(r.outcome) +
           (parts_label.empty() ? "" : "; " + parts_label);
  }
  if (gltf) {
    WriteGltf(GraspGltf(scene, palm, q, contacts, g), output);
    std::cout << "wrote " << output << ": " << what << "\n";
    return 0;
  }
  RenderOptions ro;
  ro.width = width > 0 ? width : file.options.render.width;
  ro.height = height > 0 ? height : file.options.render.height;
  Renderer renderer(ro);
  const Image img = RenderGrasp(&renderer, scene, palm, q, contacts, o);
  WritePng(img, output);
  std::cout << "wrote " << output << " (" << img.width << " x " << img.height << "): " << what << "\n";
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("render", [&] { return graspsim::Main(argc, argv); });
}
