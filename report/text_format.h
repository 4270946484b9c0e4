// Numbers as the reports print them (Markdown, HTML, summaries).
#pragma once

#include <string>

namespace graspsim {

struct ConfusionMatrix;

// `v` with `digits` decimals ("%.*f").
std::string Fixed(double v, int digits);

// part / whole with `digits` decimals, or "n/a" when `whole` is 0: a figure nothing measured
// (no candidate stable, none held, none checked), never printed as 0.
std::string FixedRatio(int part, int whole, int digits);

// A confusion matrix's precision and recall, FixedRatio with two decimals.
std::string PrecisionText(const ConfusionMatrix& c);
std::string RecallText(const ConfusionMatrix& c);

}  // namespace graspsim
