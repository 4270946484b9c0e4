// The scene's run parameters (sections contact, quasistatic, planner, dynamics and render of a
// scene YAML), each described once: key, unit, meaning, check and accessor. The YAML reader,
// results.json's "parameters" and `simulate --check` all iterate these tables.
#pragma once

#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace graspsim {

struct ContactParams;  // core/scene.h
struct RunOptions;     // core/run_options.h

// A parameter's value: double, int, string, list of numbers or list of strings.
using ParamValue = std::variant<double, int, std::string, std::vector<double>, std::vector<std::string>>;

// The range of a number (docs/design.md section 4, "Parameter ranges"): a value outside
// refuse_below..refuse_above cannot give a meaningful answer and is refused; one outside
// warn_below..warn_above is legal but outside what the models were validated over, and warned.
// `reason` says why, for both, in the messages.
struct ParamRange {
  double refuse_below{-std::numeric_limits<double>::infinity()};
  double refuse_above{std::numeric_limits<double>::infinity()};
  double warn_below{-std::numeric_limits<double>::infinity()};
  double warn_above{std::numeric_limits<double>::infinity()};
  std::string reason;
};

// What the reader requires of a value; the kind also fixes the type held in ParamValue. The
// numeric kinds also have a range.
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
  ParamRange range;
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

// Where a number lies in a range, and the message saying so ("" when within the validated range).
struct RangeVerdict {
  enum class Level { kWithin, kWarn, kRefuse };
  Level level{Level::kWithin};
  std::string message;  // e.g. "0.1 s is above 0.01 s, the largest accepted: <reason>"
};
RangeVerdict CheckRange(const ParamRange& range, double value, const std::string& unit);

// The value as text: numbers as %g, strings as they are, lists as "[a, b, c]".
std::string ParamValueText(const ParamValue& value);

}  // namespace graspsim
