// Internal to core (the yaml-cpp adapter): typed, validated reads of YAML nodes that throw
// InputError naming the file, the key and the line. Not included by any public header.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/types.h"

namespace graspsim {

// Reads and parses a YAML file; syntax errors carry the line.
YAML::Node LoadYamlFile(const std::string& path);

class YamlReader {
 public:
  YamlReader(const YAML::Node& node, const std::string& file, const std::string& context);

  // Throws if `node` is not a map or holds a key not in `allowed`.
  void RequireMap() const;
  void AllowOnly(const std::set<std::string>& allowed) const;

  bool Has(const std::string& key) const;
  YamlReader Child(const std::string& key) const;  // throws if absent
  const YAML::Node& node() const { return node_; }
  int Line() const { return node_.Mark().line + 1; }
  const std::string& File() const { return file_; }
  int LineOf(const std::string& key) const;

  std::string String(const std::string& key) const;  // required
  std::string String(const std::string& key, const std::string& fallback) const;
  double Number(const std::string& key) const;       // required, finite
  double Number(const std::string& key, double fallback) const;
  double Positive(const std::string& key, double fallback) const;     // > 0
  double NonNegative(const std::string& key, double fallback) const;  // >= 0
  int Integer(const std::string& key, int fallback) const;
  std::vector<double> Numbers(const std::string& key, const std::vector<double>& fallback) const;
  std::vector<std::string> Strings(const std::string& key,
                                   const std::vector<std::string>& fallback) const;
  Vec3 Vector3(const std::string& key, const Vec3& fallback) const;

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  // The text Fail's InputError would carry ("FILE:LINE: 'context.key': message"), for a warning.
  std::string Located(const std::string& key, const std::string& message) const;

 private:
  InputError At(const std::string& key, const std::string& message) const;
  double ToNumber(const YAML::Node& value, const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string context_;
};

}  // namespace graspsim
