#include "corpus/corpus_resume.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/fnv1a.h"
#include "corpus/corpus_run.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char kDone[] = "/done.json";

// The FNV-1a hash of a file's bytes in hexadecimal, or "unreadable".
std::string FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "unreadable";
  Fnv1a h;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof(buffer));
    h.Bytes(buffer, static_cast<size_t>(in.gcount()));
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h.hash()));
  return text;
}

// A path as one run or another names it: absolute, normalised.
std::string Absolute(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  return (ec ? fs::path(path) : p).lexically_normal().string();
}

}  // namespace

std::string ObjectSignature(const CorpusJob& job, const ManifestEntry& entry) {
  json files = json::array();
  for (const std::string& f : job.templ.scene.files_read)
    files.push_back({{"path", Absolute(f)}, {"fnv1a", FileHash(f)}});
  return json{{"software", GRASPSIM_VERSION},
              {"object", {{"name", entry.name}, {"mesh", Absolute(entry.mesh)}, {"fnv1a", FileHash(entry.mesh)},
                          {"mass", entry.mass}, {"density", entry.density},
                          {"poses", entry.poses.empty() ? json(nullptr)
                                                        : json{{"path", Absolute(entry.poses)}, {"fnv1a", FileHash(entry.poses)}}}}},
              {"template", {{"path", Absolute(job.templ.path)}, {"files", files}}},
              {"run", {{"dynamics", OptionToString(job.options.dynamics)}, {"limit", job.options.limit}}}}
      .dump();
}

bool ObjectDone(const std::string& object_dir, const std::string& signature, std::string* error) {
  error->clear();
  std::ifstream in(object_dir + kDone);
  if (!in) return false;
  try {
    if (json::parse(in).at("signature") != json::parse(signature)) return false;
    std::error_code ec;
    if (fs::exists(object_dir + "/error.json", ec)) {
      std::ifstream e(object_dir + "/error.json");
      *error = json::parse(e).at("message").get<std::string>();
      return true;
    }
    for (const char* f : {"results.json", "candidates.csv", "table2.md"})
      if (!fs::exists(object_dir + "/" + f, ec)) return false;
    return true;
  } catch (const json::exception&) {
    return false;  // an unreadable marker or error.json: the object is redone
  }
}

void MarkObjectDone(const std::string& object_dir, const std::string& signature) {
  WriteFileAtomic(object_dir + kDone, json{{"signature", json::parse(signature)}}.dump(1) + "\n");
}

void ClearObjectDone(const std::string& object_dir) {
  std::error_code ec;
  fs::remove(object_dir + kDone, ec);
}

}  // namespace graspsim
