#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace graspsim {
namespace {
namespace fs = std::filesystem;
const char kTempMarker[] = ".partial-";
std::atomic<unsigned> temp_counter{0};

// "<path>: cannot write file: <what>: <errno's reason>", the temporary removed first.
[[noreturn]] void Fail(const std::string& path, const fs::path& temp, const std::string& what, int error) {
  std::error_code ec;
  if (!temp.empty()) fs::remove(temp, ec);
  throw std::runtime_error(path + ": cannot write file: " + what + ": " + std::strerror(error));
}

}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const fs::path target(path);
  if (target.filename().empty()) Fail(path, {}, "not a file name", EISDIR);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) Fail(path, {}, "cannot create its folder " + target.parent_path().string(), ec.value());
  }
  const fs::path temp = target.parent_path() /
                        ("." + target.filename().string() + kTempMarker + std::to_string(getpid()) + "-" +
                         std::to_string(temp_counter++));
  const int fd = open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) Fail(path, {}, "cannot create " + temp.string(), errno);
  for (size_t done = 0; done < content.size();) {
    const ssize_t n = write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      close(fd);
      Fail(path, temp, "writing " + std::to_string(content.size()) + " bytes", error);
    }
    done += static_cast<size_t>(n);
  }
  if (close(fd) != 0) Fail(path, temp, "closing " + temp.string(), errno);
  if (rename(temp.c_str(), target.c_str()) != 0) Fail(path, temp, "renaming " + temp.string() + " over it", errno);
}

void RemoveStaleTemporaries(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename().string().find(kTempMarker) != std::string::npos) fs::remove(entry.path(), ec);
}

}  // namespace graspsim
