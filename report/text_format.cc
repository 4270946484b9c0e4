#include "report/text_format.h"

#include <cstdio>

namespace graspsim {

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

}  // namespace graspsim
