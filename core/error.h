// Errors for bad user input: each names the file and, where known, the place in it.
#pragma once

#include <stdexcept>
#include <string>

namespace graspsim {

// Thrown for any invalid input (file missing, syntax, unknown key, bad value...).
// what() is the full message "FILE[:LINE]: message"; the CLIs print it and exit 2.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& message, int line = -1);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based, or -1 when not known

 private:
  std::string file_;
  int line_;
};

}  // namespace graspsim
