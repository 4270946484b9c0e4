// What the command-line tools share: the shipped scenes (the paper's five), where they are found,
// and the exit-code convention.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "corpus/corpus_flags.h"

namespace graspsim {

// The folder of the shipped scenes, the first of:
//   1. `flag_dir`, the --scenes-dir flag, when not empty;
//   2. the GRASPSIM_SCENES environment variable, when set and not empty;
//   3. <folder of the executable>/../share/graspsim/scenes (the `cmake --install` layout);
//   4. the source tree's scenes/;
//   5. ./scenes.
// A folder counts when it holds mug.yaml. The working directory's scenes/ is returned as
// "scenes", any other folder as found. Throws InputError naming the folder when the flag or the
// variable names one that does not exist or holds no scenes, and when no folder is found.
std::string FindScenesDir(const std::string& flag_dir = "");

// Adds `--scenes-dir DIR` (the folder FindScenesDir is given) to `app`.
void AddScenesDirOption(CLI::App* app, std::string* scenes_dir);

// <scenes_dir>/<name>.yaml.
std::string ShippedScene(const std::string& scenes_dir, const std::string& name);

// <scenes_dir>/{flask,plane,mug,phone,glass}.yaml, in the order of the paper's Table II.
std::vector<std::string> PaperScenes(const std::string& scenes_dir);

// Parses the command line; when parsing ends the run (--help, or a bad flag, with CLI11's
// message printed), returns the exit code: 0 for --help, 2 for bad input.
std::optional<int> ParseCommandLine(CLI::App* app, int argc, char** argv);

// Checks an output file named on the command line before any work is done: InputError naming
// `path` when it is a folder, its extension is none of `extensions` (lower case, e.g. ".png"; any
// case matches), its folder does not exist, is not a folder or is not writable, or it exists and
// is not a regular file.
void CheckOutputFile(const std::string& path, const std::vector<std::string>& extensions);

// Checks an output folder named on the command line by `flag` (e.g. "--out") before any work:
// InputError naming `dir` when it is not a folder, or when the nearest folder of its path that
// exists (where the missing ones would be created) is not a folder or not writable.
void CheckOutputFolder(const std::string& dir, const std::string& flag);

// Runs `body`, mapping exceptions to exit codes: InputError -> 2 (bad input), any other -> 1,
// each printed on stderr as "<tool>: error: ..." or "<tool>: internal error: ...". Ignores
// SIGXFSZ, so that a write beyond the file-size limit fails as a write.
int RunTool(const std::string& tool, const std::function<int()>& body);

// A WarningSink (core/warnings.h) printing each warning on stderr as "<tool>: warning: <message>".
std::function<void(const std::string&)> StderrWarnings(const std::string& tool);

// Adds the corpus flags (corpus/corpus_flags.h) to `app`.
void AddCorpusOptions(CLI::App* app, CorpusFlags* flags);

}  // namespace graspsim
