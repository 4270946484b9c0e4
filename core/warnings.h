// Warnings from library code: handed to a sink the caller chooses, never printed by the library.
#pragma once

#include <functional>
#include <string>

namespace graspsim {

// Receives one warning message per call; an empty sink drops them.
using WarningSink = std::function<void(const std::string&)>;

}  // namespace graspsim
