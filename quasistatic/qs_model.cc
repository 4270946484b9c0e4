#include "quasistatic/qs_model.h"

#include <limits>

#include "core/types.h"

namespace graspsim {

double ClosingThreshold(const QuasistaticOptions& options, const QsSwitches& used, double object_mass) {
  switch (used.threshold) {
    case ClosingThresholdRule::kOff: return std::numeric_limits<double>::infinity();
    case ClosingThresholdRule::kWeight: return options.threshold_weight_fraction * object_mass * kStandardGravity;
    case ClosingThresholdRule::kFixed:
    case ClosingThresholdRule::kModel: break;
  }
  return options.unbalanced_threshold;
}

}  // namespace graspsim
