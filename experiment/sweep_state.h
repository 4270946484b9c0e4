// The design sweep's resume state: every finished cell saved in <out_dir>/sweep_state.json
// with the signature of the sweep (objects, ranges, candidate count); a rerun with the same
// signature reuses the saved cells.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "experiment/design_sweep.h"

namespace graspsim {

// The key of a cell in the state: "<object>@<torque ratio>/<stiffness ratio>".
std::string CellKey(const std::string& object, double torque_ratio, double stiffness_ratio);

// A sweep's saved cells, keyed by CellKey.
class SweepState {
 public:
  // The state of the sweep over `scenes` with `options` (the signature both define).
  SweepState(const std::vector<const Scene*>& scenes, const SweepOptions& options);
  // Reads the saved cells when the file exists, is readable and has this sweep's signature.
  void Load();
  // Writes every cell (atomically).
  void Save() const;
  bool Has(const std::string& key) const { return cells_.count(key) > 0; }
  const SweepCell& Get(const std::string& key) const { return cells_.at(key); }
  void Put(const std::string& key, const SweepCell& cell) { cells_[key] = cell; }

 private:
  std::string path_;
  std::string signature_;  // JSON text
  bool fresh_{false};
  std::map<std::string, SweepCell> cells_;
};

// A cell as JSON text and back (also used by sweep.json).
std::string CellJsonText(const SweepCell& cell);

}  // namespace graspsim
