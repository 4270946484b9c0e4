#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace graspsim {
namespace {
namespace fs = std::filesystem;
const char kTempMarker[] = ".partial-";
std::atomic<unsigned> temp_counter{0};
}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  const fs::path temp = target.parent_path() /
                        ("." + target.filename().string() + kTempMarker + std::to_string(getpid()) + "-" +
                         std::to_string(temp_counter++));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      fs::remove(temp, ec);
      throw std::runtime_error(path + ": cannot write file");
    }
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw std::runtime_error(path + ": cannot write file (" + ec.message() + ")");
  }
}

void RemoveStaleTemporaries(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename().string().find(kTempMarker) != std::string::npos) fs::remove(entry.path(), ec);
}

}  // namespace graspsim
