// What the command-line tools share: the paper's five scenes and the exit-code convention.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace graspsim {

// scenes/{flask,plane,mug,phone,glass}.yaml, in the order of the paper's Table II.
const std::vector<std::string>& PaperScenes();

// Parses the command line; when parsing ends the run (--help, or a bad flag, with CLI11's
// message printed), returns the exit code: 0 for --help, 2 for bad input.
std::optional<int> ParseCommandLine(CLI::App* app, int argc, char** argv);

// Runs `body`, mapping exceptions to exit codes: InputError -> 2 (bad input), any other -> 1,
// each printed on stderr as "<tool>: error: ..." or "<tool>: internal error: ...".
int RunTool(const std::string& tool, const std::function<int()>& body);

// A WarningSink (core/warnings.h) printing each warning on stderr as "<tool>: warning: <message>".
std::function<void(const std::string&)> StderrWarnings(const std::string& tool);

}  // namespace graspsim
