// A progress bar on stderr when it is a terminal, plain lines otherwise: stage, done/total,
// rate and ETA. Thread-safe: Tick() may be called from worker threads.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace graspsim {

class Progress {
 public:
  Progress(const std::string& stage, int total, bool quiet);
  ~Progress();
  void Tick(int n = 1);
  void Done();

 private:
  void Print(bool final_line);
  std::string stage_;
  int total_;
  bool quiet_;
  bool tty_;
  bool done_{false};
  std::atomic<int> count_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  int last_decile_{-1};
};

}  // namespace graspsim
