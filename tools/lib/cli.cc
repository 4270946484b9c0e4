#include "tools/lib/cli.h"

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <system_error>
#include <vector>

#include "core/error.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// The file whose presence makes a folder the scenes folder.
const char kMarkerScene[] = "mug.yaml";

bool HoldsScenes(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kMarkerScene, ec);
}

// A folder named by the user (`origin`: the flag or the variable): used as given, or bad input.
std::string CheckNamedDir(const std::string& dir, const std::string& origin) {
  std::error_code ec;
  if (!fs::exists(dir, ec))
    throw InputError(dir, "scenes folder (" + origin + ") does not exist");
  if (!fs::is_directory(dir, ec))
    throw InputError(dir, "scenes folder (" + origin + ") is not a folder");
  if (!HoldsScenes(dir))
    throw InputError(dir, "scenes folder (" + origin + ") holds no scenes (no " + kMarkerScene + ")");
  return dir;
}

// The folder of the running executable, or empty when /proc/self/exe cannot be read.
fs::path ExecutableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::string FindScenesDir(const std::string& flag_dir) {
  if (!flag_dir.empty()) return CheckNamedDir(flag_dir, "--scenes-dir");
  const char* env = std::getenv("GRASPSIM_SCENES");
  if (env != nullptr && *env != '\0') return CheckNamedDir(env, "GRASPSIM_SCENES");
  std::vector<fs::path> candidates;
  const fs::path exe_dir = ExecutableDir();
  if (!exe_dir.empty()) candidates.push_back((exe_dir / ".." / "share" / "graspsim" / "scenes").lexically_normal());
#ifdef GRASPSIM_SOURCE_DIR
  candidates.push_back(fs::path(GRASPSIM_SOURCE_DIR) / "scenes");
#endif
  candidates.push_back("scenes");
  std::string looked_in;
  for (const fs::path& dir : candidates) {
    if (HoldsScenes(dir)) {
      std::error_code ec;
      if (fs::equivalent(dir, "scenes", ec)) return "scenes";
      return dir.string();
    }
    looked_in += (looked_in.empty() ? "" : ", ") + dir.string();
  }
  throw InputError("scenes", std::string("the shipped scenes are not found (no ") + kMarkerScene + " in " +
                                 looked_in + "); pass --scenes-dir DIR or set GRASPSIM_SCENES");
}

void AddScenesDirOption(CLI::App* app, std::string* scenes_dir) {
  app->add_option("--scenes-dir", *scenes_dir,
                  "folder of the shipped scenes (default: $GRASPSIM_SCENES, the installed "
                  "share/graspsim/scenes, the source tree's scenes/, ./scenes)");
}

std::string ShippedScene(const std::string& scenes_dir, const std::string& name) {
  return (fs::path(scenes_dir) / (name + ".yaml")).string();
}

std::vector<std::string> PaperScenes(const std::string& scenes_dir) {
  std::vector<std::string> scenes;
  for (const char* name : {"flask", "plane", "mug", "phone", "glass"}) scenes.push_back(ShippedScene(scenes_dir, name));
  return scenes;
}

std::optional<int> ParseCommandLine(CLI::App* app, int argc, char** argv) {
  try {
    app->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app->exit(e) == 0 ? 0 : 2;
  }
  return std::nullopt;
}

int RunTool(const std::string& tool, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << tool << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

std::function<void(const std::string&)> StderrWarnings(const std::string& tool) {
  return [tool](const std::string& message) { std::cerr << tool << ": warning: " << message << "\n"; };
}

}  // namespace graspsim
