// What the benchmark CLIs share: the calling thread's processor time and percentiles.
#pragma once

#include <time.h>

#include <algorithm>
#include <vector>

namespace graspsim {

// Processor time of the calling thread (s): unlike wall time, not inflated by other processes.
inline double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The value at share p in [0, 1] of `v` (nearest rank); 0 for an empty `v`.
inline double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))];
}

}  // namespace graspsim
