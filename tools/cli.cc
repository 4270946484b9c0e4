#include "tools/cli.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <csignal>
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

void CheckOutputFile(const std::string& path, const std::vector<std::string>& extensions) {
  std::string extension;  // "a .png" or "a .png, .glb or .gltf"
  for (size_t i = 0; i < extensions.size(); ++i)
    extension += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
  const fs::path file(path);
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  std::error_code ec;
  if (path.empty()) throw InputError("-o", "no file name given: give the " + extension + " file to write");
  if (file.filename().empty() || fs::is_directory(file, ec))
    throw InputError(path, "is a folder, not a file name: give the " + extension + " file to write");
  if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end())
    throw InputError(path, "only " + extension + " files are written: give a name ending in " + extension +
                               (ext.empty() ? std::string() : " (not " + file.extension().string() + ")"));
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::exists(folder, ec)) throw InputError(path, "its folder " + folder.string() + " does not exist");
  if (!fs::is_directory(folder, ec)) throw InputError(path, folder.string() + " is not a folder");
  if (access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(path, "its folder " + folder.string() + " is not writable");
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
    throw InputError(path, "exists and is not a regular file");
}

void CheckOutputFolder(const std::string& dir, const std::string& flag) {
  if (dir.empty()) throw InputError(flag, "no folder given");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir, "exists and is not a folder: give " + flag + " the folder to write into");
  fs::path existing = fs::absolute(dir, ec).lexically_normal();  // the nearest folder there is
  while (existing.has_relative_path() && !fs::exists(existing, ec)) existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) throw InputError(dir, existing.string() + " is not a folder");
  if (access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError(dir, "folder " + existing.string() + " is not writable");
}

int RunTool(const std::string& tool, const std::function<int()>& body) {
  // A write beyond the file-size limit (ulimit -f) then fails with its reason, reported and
  // leaving the previous file, instead of ending the process.
  std::signal(SIGXFSZ, SIG_IGN);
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

void AddCorpusOptions(CLI::App* app, CorpusFlags* f) {
  app->add_option("--objects", f->objects_dir, "corpus: every object of this folder (its manifest.csv, or its meshes with --density)");
  app->add_option("--manifest", f->manifest, "corpus: the objects this manifest lists (name,mesh,mass|density)");
  app->add_option("--hand", f->hand, "corpus: the hand YAML (default run parameters)");
  app->add_option("--template", f->templ, "corpus: a scene YAML giving the hand and run parameters (its object is replaced)");
  app->add_option("--density", f->density, "corpus: kg/m^3 for objects without a mass")->check(CLI::PositiveNumber);
  app->add_option("--corpus", f->name, "corpus: its name, the output folder OUT/NAME (default: the objects' folder's name)");
  app->add_flag("--slurm", f->slurm, "corpus: run the shards as a Slurm array job and merge them in a dependent job");
  app->add_flag("--slurm-dry-run", f->dry_run, "corpus: print the sbatch scripts, submit nothing");
  app->add_flag("--no-wait", f->no_wait, "corpus on Slurm: return once submitted");
  app->add_option("--shards", f->shards, "corpus on Slurm: number of array tasks (default: one per object, at most 100)")
      ->check(CLI::Range(1, 1000));
  app->add_option("--sbatch-arg", f->sbatch_args, "corpus on Slurm: an argument for sbatch (repeatable), e.g. --partition=x");
  app->add_option("--shard", f->shard, "corpus: run only this shard (what a Slurm array task runs)")->check(CLI::NonNegativeNumber)->group("");
  app->add_flag("--merge", f->merge, "corpus: merge finished shards (what the Slurm merge job runs)")->group("");
}

}  // namespace graspsim
