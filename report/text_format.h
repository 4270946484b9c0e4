// Numbers as the reports print them (Markdown, HTML, summaries).
#pragma once

#include <string>

namespace graspsim {

// `v` with `digits` decimals ("%.*f").
std::string Fixed(double v, int digits);

}  // namespace graspsim
