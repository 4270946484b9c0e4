#include "tools/lib/cli.h"

#include <exception>
#include <iostream>

#include "core/error.h"

namespace graspsim {

const std::vector<std::string>& PaperScenes() {
  static const std::vector<std::string> scenes = {"scenes/flask.yaml", "scenes/plane.yaml", "scenes/mug.yaml",
                                                  "scenes/phone.yaml", "scenes/glass.yaml"};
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
