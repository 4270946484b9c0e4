// Comma-separated text as the tree's CSV inputs write it (manifest.csv, pose lists): one record per
// line, cells split at every comma and trimmed, no quoting.
#pragma once

#include <string>
#include <vector>

namespace graspsim {

// `s` without leading and trailing blanks (space, tab, carriage return).
std::string Trim(const std::string& s);

// The line's cells, each trimmed; a trailing comma gives a last empty cell.
std::vector<std::string> SplitCsvLine(const std::string& line);

}  // namespace graspsim
