#include "experiment/progress.h"

#include <unistd.h>

#include <cstdio>

namespace graspsim {

Progress::Progress(const std::string& stage, int total, bool quiet)
    : stage_(stage), total_(total), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()), last_print_(start_) {}

Progress::~Progress() { Done(); }

void Progress::Tick(int n) {
  count_ += n;
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (now - last_print_ < std::chrono::milliseconds(100) && count_ < total_) return;
  } else {
    const int decile = total_ > 0 ? count_ * 10 / total_ : 10;
    if (decile == last_decile_ || count_ >= total_) return;
    last_decile_ = decile;
  }
  last_print_ = now;
  Print(false);
}

void Progress::Done() {
  if (done_) return;
  done_ = true;
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  Print(true);
}

void Progress::Print(bool final_line) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int done = count_;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
  char line[256];
  if (tty_) {
    const int width = 30;
    const int filled = total_ > 0 ? done * width / total_ : width;
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::snprintf(line, sizeof(line), "\r%-22s [%s] %5d/%-5d %7.1f/s  ETA %5.0fs ", stage_.c_str(), bar.c_str(),
                  done, total_, rate, eta);
    std::fputs(line, stderr);
    if (final_line) std::fprintf(stderr, "\r%-22s %d/%d done in %.1f s%40s\n", stage_.c_str(), done, total_, elapsed, "");
  } else {
    if (final_line)
      std::snprintf(line, sizeof(line), "%s: %d/%d done in %.1f s\n", stage_.c_str(), done, total_, elapsed);
    else
      std::snprintf(line, sizeof(line), "%s: %d/%d (%.1f/s, ETA %.0f s)\n", stage_.c_str(), done, total_, rate, eta);
    std::fputs(line, stderr);
  }
  std::fflush(stderr);
}

}  // namespace graspsim
