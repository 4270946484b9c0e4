// Text for HTML and SVG output (report.html, the fidelity section, the held-fraction charts):
// &, <, > and " as entities.
#pragma once

#include <string>

namespace graspsim {

std::string HtmlEscape(const std::string& text);

}  // namespace graspsim
