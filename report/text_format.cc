#include "report/text_format.h"

#include <cstdio>

#include "experiment/pipeline.h"

namespace graspsim {

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string FixedRatio(int part, int whole, int digits) {
  return whole > 0 ? Fixed(static_cast<double>(part) / whole, digits) : "n/a";
}

std::string PrecisionText(const ConfusionMatrix& c) {
  return FixedRatio(c.stable_held, c.stable_held + c.stable_dropped, 2);
}

std::string RecallText(const ConfusionMatrix& c) {
  return FixedRatio(c.stable_held, c.stable_held + c.unstable_held, 2);
}

}  // namespace graspsim
