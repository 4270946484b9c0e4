// Helpers shared by the tools tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace graspsim::test {

// A fresh directory under the system temp dir (the caller removes it).
inline std::string MakeTempDir(const std::string& prefix) {
  std::string tmpl = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
  return mkdtemp(tmpl.data());
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `command` through the shell; returns its exit code (-1 when it did not exit), its stdout
// and stderr in *output when given.
inline int RunCommand(const std::string& command, std::string* output = nullptr) {
  const std::string log =
      (std::filesystem::temp_directory_path() / ("graspsim_command_log_" + std::to_string(getpid()))).string();
  const int status = std::system((command + " > '" + log + "' 2>&1").c_str());
  if (output) *output = ReadFile(log);
  std::filesystem::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace graspsim::test
