// `simulate --objects DIR | --manifest FILE` (docs/design.md section 18): the hand over every
// object of a corpus, locally (one process, the objects one after the other, each over the
// threads) or on Slurm (an array job of shards and a dependent merge job); both write
// OUT/<corpus>/<object>/{results.json,candidates.csv,table2.md} (or error.json) and
// OUT/<corpus>/summary.{md,json}.
#pragma once

#include <string>

#include "corpus/corpus_flags.h"
#include "experiment/pipeline.h"

namespace graspsim {

// Runs the corpus mode of `simulate`; returns the exit code. Bad input throws InputError
// before anything is written. `fresh`: every object is run, none resumed (not on Slurm).
int SimulateCorpus(const CorpusFlags& flags, const PipelineOptions& options, const std::string& out_dir,
                   const std::string& cache_dir, bool fresh = false);

}  // namespace graspsim
