#include "report/results_compare.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>
#include <stdexcept>

namespace graspsim {
namespace {

using nlohmann::json;

// Keys whose values are not results: timings and the software that wrote the file; at the top,
// the run's options as given and as used (results_io.h), which "parameters" already holds.
bool Ignored(const std::string& path, const std::string& key) {
  return key == "timing" || key == "software" || (path.empty() && key == "options");
}

// Keys a newer file may have where an older one does not: any parameter, and the figures added
// since that are derived from others compared beside them (a hold's firmness from its motion; the
// per-engine confusion matrices and the uncertain count of a run on both engines). A key present
// in both files is compared like any other, and one the expected file has must be there.
bool MayGain(const std::string& path, const std::string& key) {
  if (path == "/parameters") return true;
  if (key == "firmness") {
    const std::string tail = "/dynamics";
    const bool dynamics = path.size() >= tail.size() && path.compare(path.size() - tail.size(), tail.size(), tail) == 0;
    return dynamics || path.find("/dynamics/engines/") != std::string::npos;
  }
  if (path == "/summary") return key == "confusion_bullet" || key == "confusion_mujoco";
  return path == "/summary/confusion" && key == "uncertain";
}

struct Comparer {
  double tolerance;
  int max_lines;
  int count{0};
  std::vector<std::string> lines;

  void Report(const std::string& line) {
    if (count++ < max_lines) lines.push_back(line);
  }

  bool NumbersAgree(double a, double b) const {
    if (a == b) return true;
    if (std::isnan(a) && std::isnan(b)) return true;
    return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b));
  }

  void Compare(const json& e, const json& a, const std::string& path) {
    if (e.is_number() && a.is_number()) {
      if (!NumbersAgree(e.get<double>(), a.get<double>())) Report(path + ": " + e.dump() + " != " + a.dump());
      return;
    }
    if (e.type() != a.type()) {
      Report(path + ": " + e.dump() + " != " + a.dump());
      return;
    }
    if (e.is_object()) {
      std::set<std::string> keys;
      for (auto it = e.begin(); it != e.end(); ++it) keys.insert(it.key());
      for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
      for (const std::string& k : keys) {
        if (Ignored(path, k)) continue;
        const bool in_e = e.contains(k), in_a = a.contains(k);
        if (in_e && in_a) Compare(e[k], a[k], path + "/" + k);
        else if (in_e) Report(path + "/" + k + ": missing");
        else if (!MayGain(path, k)) Report(path + "/" + k + ": not expected");
      }
      return;
    }
    if (e.is_array()) {
      if (e.size() != a.size()) {
        Report(path + ": " + std::to_string(e.size()) + " elements != " + std::to_string(a.size()));
        return;
      }
      for (size_t i = 0; i < e.size(); ++i) Compare(e[i], a[i], path + "/" + std::to_string(i));
      return;
    }
    if (e != a) Report(path + ": " + e.dump() + " != " + a.dump());
  }
};

json Parse(const std::string& text, const char* which) {
  try {
    return json::parse(text);
  } catch (const json::exception& ex) {
    throw std::invalid_argument(std::string(which) + " is not JSON: " + ex.what());
  }
}

}  // namespace

std::vector<std::string> CompareResults(const std::string& expected, const std::string& actual,
                                        double relative_tolerance, int max_lines) {
  Comparer c{relative_tolerance, max_lines, 0, {}};
  c.Compare(Parse(expected, "the expected file"), Parse(actual, "the actual file"), "");
  if (c.count > max_lines) c.lines.push_back("... and " + std::to_string(c.count - max_lines) + " more");
  return c.lines;
}

}  // namespace graspsim
