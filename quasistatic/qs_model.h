// What the analysis model's resolved switches give the closing (docs/design.md section 14, "The
// review model"); the switches themselves are resolved by QuasistaticOptions::Resolve
// (core/run_options.h).
#pragma once

#include "core/run_options.h"

namespace graspsim {

// The push-away threshold on the closing QPs' |o_f| (N): unbalanced_threshold, +infinity (off),
// or threshold_weight_fraction times the object's weight m g (`object_mass` in kg).
double ClosingThreshold(const QuasistaticOptions& options, const QsSwitches& used, double object_mass);

}  // namespace graspsim
