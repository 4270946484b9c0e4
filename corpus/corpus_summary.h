// The corpus summary (docs/design.md section 18): from each object's results.json (or
// error.json), <corpus dir>/summary.json and summary.md: a Table II row per object, the totals,
// the confusion matrix per object and over the corpus, and the objects that failed to load.
// Built only from the files, so a local run and a merge of Slurm shards write the same summary.
#pragma once

#include <string>

#include "corpus/manifest.h"

namespace graspsim {

struct CorpusTotals {
  int objects{0};
  int failed{0};       // failed to load (error.json)
  int missing{0};      // neither file: the object was not run
  int touching{0};     // #G over the corpus
  int stable{0};
  int ranked{0};       // #QS
  int ranked_held{0};
  int checked{0};      // dynamics
  int held{0};
};

// The names of the objects of `manifest` without results.json or error.json in `dir`.
std::vector<std::string> MissingObjects(const Manifest& manifest, const std::string& dir);

// Writes dir/summary.json and dir/summary.md. Throws std::runtime_error naming the file when an
// object's file is unreadable, and when objects are missing (naming the first).
CorpusTotals WriteCorpusSummary(const Manifest& manifest, const std::string& dir, const std::string& template_path);

}  // namespace graspsim
