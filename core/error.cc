#include "core/error.h"

namespace graspsim {
namespace {

std::string FormatMessage(const std::string& file, const std::string& message, int line) {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line > 0) where += ":" + std::to_string(line);
  return where + ": " + message;
}

}  // namespace

InputError::InputError(const std::string& file, const std::string& message, int line)
    : std::runtime_error(FormatMessage(file, message, line)), file_(file), line_(line) {}

}  // namespace graspsim
