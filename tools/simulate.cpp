// simulate: load scenes, plan and analyse grasps, check them in dynamics, write the outputs.
//
//   simulate --scene scenes/mug.yaml --check     load, validate and describe a scene
//   simulate --scene scenes/mug.yaml             the full pipeline (DESIGN.md section 8)
//
// Exit codes: 0 success, 2 bad input (flags or scene files), 1 internal failure.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/scene.h"
#include "tools/lib/scene_check.h"

namespace {

const std::vector<std::string> kAllScenes = {"scenes/flask.yaml", "scenes/plane.yaml", "scenes/mug.yaml",
                                             "scenes/phone.yaml", "scenes/glass.yaml"};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"graspsim simulate: quasistatic grasp analysis checked against Bullet dynamics"};
  std::vector<std::string> scene_paths;
  bool all = false, check = false;
  app.add_option("--scene", scene_paths, "scene YAML file(s)")->check(CLI::ExistingFile);
  app.add_flag("--all", all, "the paper's five objects (scenes/*.yaml)");
  app.add_flag("--check", check, "load and validate the scene(s), print what was read, and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (all) scene_paths.insert(scene_paths.end(), kAllScenes.begin(), kAllScenes.end());
  if (scene_paths.empty()) scene_paths.push_back("scenes/mug.yaml");
  try {
    for (const std::string& path : scene_paths) {
      const graspsim::Scene scene = graspsim::LoadScene(path);
      if (check) graspsim::PrintSceneCheck(scene, std::cout);
    }
  } catch (const graspsim::InputError& e) {
    std::cerr << "simulate: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "simulate: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
