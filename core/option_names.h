// The names of the run options' switches (docs/design.md section 4): each switch is an enum with
// one table of its names, the YAML spellings. The reader's choices, results.json, the command
// lines and the Python module all convert through these tables, so a name is written once.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace graspsim {

template <typename E>
struct OptionName {
  E value;
  const char* name;
};

// The table of switch E, in the order the reader lists its choices; specialised once per switch
// (core/run_options.cc, and beside an enum of a later stage, e.g. experiment/pipeline.cc).
template <typename E>
const std::vector<OptionName<E>>& OptionNames();

// The value's name; std::logic_error for a value the table lacks (a missing table row).
template <typename E>
const char* OptionToString(E value) {
  for (const OptionName<E>& n : OptionNames<E>())
    if (n.value == value) return n.name;
  throw std::logic_error("a switch value without a name");
}

// The value named `name`; false, `value` unchanged, for a name the table lacks.
template <typename E>
bool StringToOption(const std::string& name, E* value) {
  for (const OptionName<E>& n : OptionNames<E>())
    if (name == n.name) {
      *value = n.value;
      return true;
    }
  return false;
}

// Every name of switch E, in table order.
template <typename E>
std::vector<std::string> OptionChoices() {
  std::vector<std::string> out;
  for (const OptionName<E>& n : OptionNames<E>()) out.push_back(n.name);
  return out;
}

}  // namespace graspsim
