// Shared by the loader fuzz targets: a private folder for the files a loader reads, set up once
// per process and removed at exit, and the checks every target makes on a caught InputError.
#pragma once

#include <stdlib.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <utility>

#include "core/error.h"

namespace graspsim::fuzz {

inline std::string SourcePath(const std::string& relative) {
  return std::string(GRASPSIM_SOURCE_DIR) + "/" + relative;
}

// A fresh folder under the system temp dir; `Copy` and `Write` put files in it.
class FuzzDir {
 public:
  explicit FuzzDir(const std::string& label) {
    std::string tmpl =
        (std::filesystem::temp_directory_path() / ("graspsim_fuzz_" + label + "_XXXXXX")).string();
    if (mkdtemp(tmpl.data()) == nullptr) Die("cannot create a folder under " + tmpl);
    path_ = tmpl;
  }
  // The folder with repository files copied in: {repository path, name in the folder} pairs.
  FuzzDir(const std::string& label, std::initializer_list<std::pair<const char*, const char*>> files)
      : FuzzDir(label) {
    for (const auto& [from, to] : files) Copy(from, to);
  }
  ~FuzzDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  FuzzDir(const FuzzDir&) = delete;
  FuzzDir& operator=(const FuzzDir&) = delete;

  const std::string& path() const { return path_; }
  std::string Path(const std::string& name) const { return path_ + "/" + name; }

  // Copies a repository file to `name` (sub-folders created).
  void Copy(const std::string& repo_relative, const std::string& name) const {
    const std::filesystem::path to = Path(name);
    std::filesystem::create_directories(to.parent_path());
    std::error_code ec;
    std::filesystem::copy_file(SourcePath(repo_relative), to,
                               std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) Die("cannot copy " + SourcePath(repo_relative) + ": " + ec.message());
  }

  std::string Write(const std::string& name, const uint8_t* data, size_t size) const {
    const std::string p = Path(name);
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) Die("cannot write " + p);
    return p;
  }

  [[noreturn]] static void Die(const std::string& message) {
    std::fprintf(stderr, "fuzz: %s\n", message.c_str());
    abort();
  }

 private:
  std::string path_;
};

// An InputError must name a file and say something; `expected_file`, when given, is that file.
inline void CheckInputError(const InputError& e, const std::string& expected_file = "") {
  const std::string what = e.what();
  if (e.file().empty() || what.find(e.file()) != 0 || what.size() <= e.file().size())
    FuzzDir::Die("InputError without its file: '" + what + "'");
  if (!expected_file.empty() && e.file() != expected_file)
    FuzzDir::Die("InputError names '" + e.file() + "', expected '" + expected_file + "': " + what);
}

}  // namespace graspsim::fuzz
