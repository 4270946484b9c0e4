// The scene's run parameters (sections contact, quasistatic, planner, dynamics and render of a
// scene YAML), each described once: key, unit, meaning, check and accessor. The YAML reader,
// results.json's "parameters" and `simulate --check` all iterate these tables.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace graspsim {

struct ContactParams;  // core/scene.h
struct RunOptions;     // core/run_options.h

// A parameter's value: double, int, string, list of numbers or list of strings.
using ParamValue = std::variant<double, int, std::string, std::vector<double>, std::vector<std::string>>;

// What the reader requires of a value; the kind also fixes the type held in ParamValue.
struct ParamCheck {
  enum class Kind {
    kPositive,        // double > 0
    kNonNegative,     // double >= 0
    kIntegerAtLeast,  // int >= min
    kIntegerWithin,   // int within min..max; the error names `subject` and the unit
    kOneOf,           // string, one of `choices`
    kNumberList,      // non-empty list of numbers
    kFaceList,        // list of strings, each one of `choices`
  };
  Kind kind{Kind::kPositive};
  int min{0};
  int max{0};
  std::vector<std::string> choices;
  std::string subject;
};

struct SceneParam {
  std::string key;      // YAML key inside its section; also the results.json key
  std::string unit;     // "N", "m", "s", "deg", "pixels", ... or "" when dimensionless
  std::string meaning;  // one line
  ParamCheck check;
  // A switch's value is its name (core/option_names.h). `set` takes the type `get` returns (a
  // switch: one of check.choices, else std::logic_error); the contact section's parameters are
  // the scene's contact, the others the run options.
  ParamValue (*get)(const ContactParams& contact, const RunOptions& options);
  void (*set)(ContactParams* contact, RunOptions* options, const ParamValue& value);
};

struct ParamSection {
  std::string name;  // YAML section: "contact", "quasistatic", "planner", "dynamics", "render"
  std::vector<SceneParam> params;
};

// The five sections in file order, each with its parameters in file order; keys are unique overall.
const std::vector<ParamSection>& SceneParamSections();

// The value as text: numbers as %g, strings as they are, lists as "[a, b, c]".
std::string ParamValueText(const ParamValue& value);

}  // namespace graspsim
