#include "core/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace graspsim {
namespace {

// A mapping that gives a key twice means two things; the reader would take the first silently.
// Throws naming the key and both lines.
void RefuseDuplicateKeys(const YAML::Node& node, const std::string& path) {
  if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& kv : node) {
      if (kv.first.IsScalar()) {
        const std::string key = kv.first.Scalar();
        const int line = kv.first.Mark().line + 1;
        const auto [it, fresh] = first_line.emplace(key, line);
        if (!fresh)
          throw InputError(path, "key '" + key + "' is given twice, on lines " + std::to_string(it->second) +
                                     " and " + std::to_string(line), line);
      }
      RefuseDuplicateKeys(kv.second, path);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) RefuseDuplicateKeys(item, path);
  }
}

}  // namespace

YAML::Node LoadYamlFile(const std::string& path) {
  std::error_code ec;
  std::ifstream in(path);
  if (!in || !std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "cannot open file (missing, unreadable or not a regular file)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    YAML::Node root = YAML::Load(text.str());
    if (!root.IsDefined() || root.IsNull()) throw InputError(path, "file is empty");
    RefuseDuplicateKeys(root, path);
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "YAML syntax error: " + e.msg, e.mark.line + 1);
  }
}

YamlReader::YamlReader(const YAML::Node& node, const std::string& file, const std::string& context)
    : node_(node), file_(file), context_(context) {}

InputError YamlReader::At(const std::string& key, const std::string& message) const {
  std::string where = context_;
  if (!key.empty()) where += where.empty() ? key : "." + key;
  const int line = key.empty() || !Has(key) ? Line() : LineOf(key);
  return InputError(file_, (where.empty() ? "" : "'" + where + "': ") + message, line);
}

void YamlReader::Fail(const std::string& key, const std::string& message) const { throw At(key, message); }

std::string YamlReader::Located(const std::string& key, const std::string& message) const {
  return At(key, message).what();
}

void YamlReader::RequireMap() const {
  if (!node_.IsMap()) Fail("", "expected a map of keys");
}

void YamlReader::AllowOnly(const std::set<std::string>& allowed) const {
  RequireMap();
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar())
      throw InputError(file_, "a key must be a plain name" + (context_.empty() ? "" : " in '" + context_ + "'"),
                       kv.first.Mark().line + 1);
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(file_,
                       "unknown key '" + key + "'" +
                           (context_.empty() ? "" : " in '" + context_ + "'") + " (allowed: " + list + ")",
                       kv.first.Mark().line + 1);
    }
  }
}

bool YamlReader::Has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

int YamlReader::LineOf(const std::string& key) const {
  for (const auto& kv : node_)
    if (kv.first.IsScalar() && kv.first.as<std::string>() == key) return kv.second.Mark().line + 1;
  return Line();
}

YamlReader YamlReader::Child(const std::string& key) const {
  if (!Has(key)) Fail(key, "missing required key");
  return YamlReader(node_[key], file_, context_.empty() ? key : context_ + "." + key);
}

std::string YamlReader::String(const std::string& key) const {
  if (!Has(key)) Fail(key, "missing required key");
  const YAML::Node v = node_[key];
  if (!v.IsScalar()) Fail(key, "must be a string");
  const std::string text = v.as<std::string>();
  if (text.find('\0') != std::string::npos) Fail(key, "must not contain a NUL character");
  return text;
}

std::string YamlReader::String(const std::string& key, const std::string& fallback) const {
  return Has(key) ? String(key) : fallback;
}

double YamlReader::ToNumber(const YAML::Node& value, const std::string& key) const {
  if (!value.IsScalar()) Fail(key, "must be a number");
  const std::string text = value.as<std::string>();
  double out = 0.0;
  try {
    out = value.as<double>();
  } catch (const YAML::Exception&) {
    Fail(key, "must be a number, got '" + text + "'");
  }
  if (!std::isfinite(out)) Fail(key, "must be a finite number, got '" + text + "'");
  return out;
}

double YamlReader::Number(const std::string& key) const {
  if (!Has(key)) Fail(key, "missing required key");
  return ToNumber(node_[key], key);
}

double YamlReader::Number(const std::string& key, double fallback) const {
  return Has(key) ? Number(key) : fallback;
}

double YamlReader::Positive(const std::string& key, double fallback) const {
  const double v = Number(key, fallback);
  if (!(v > 0.0)) Fail(key, "must be positive, got " + std::to_string(v));
  return v;
}

double YamlReader::NonNegative(const std::string& key, double fallback) const {
  const double v = Number(key, fallback);
  if (!(v >= 0.0)) Fail(key, "must not be negative, got " + std::to_string(v));
  return v;
}

int YamlReader::Integer(const std::string& key, int fallback) const {
  if (!Has(key)) return fallback;
  const double v = Number(key);
  if (v != std::floor(v)) Fail(key, "must be an integer");
  if (!(std::abs(v) <= std::numeric_limits<int>::max()))
    Fail(key, "must be an integer of magnitude at most " + std::to_string(std::numeric_limits<int>::max()));
  return static_cast<int>(v);
}

std::vector<double> YamlReader::Numbers(const std::string& key,
                                        const std::vector<double>& fallback) const {
  if (!Has(key)) return fallback;
  const YAML::Node v = node_[key];
  if (!v.IsSequence()) Fail(key, "must be a list of numbers");
  std::vector<double> out;
  for (const auto& item : v) out.push_back(ToNumber(item, key));
  return out;
}

std::vector<std::string> YamlReader::Strings(const std::string& key,
                                             const std::vector<std::string>& fallback) const {
  if (!Has(key)) return fallback;
  const YAML::Node v = node_[key];
  if (!v.IsSequence()) Fail(key, "must be a list of strings");
  std::vector<std::string> out;
  for (const auto& item : v) {
    if (!item.IsScalar()) Fail(key, "must be a list of strings");
    out.push_back(item.as<std::string>());
  }
  return out;
}

Vec3 YamlReader::Vector3(const std::string& key, const Vec3& fallback) const {
  if (!Has(key)) return fallback;
  const std::vector<double> v = Numbers(key, {});
  if (v.size() != 3) Fail(key, "must be a list of 3 numbers");
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace graspsim
