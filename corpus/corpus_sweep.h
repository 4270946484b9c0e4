// `sweep --objects DIR | --manifest FILE` (docs/design.md section 18): the design sweep over a
// corpus's objects, locally (RunSweep, resumable) or on Slurm: an array job over shards of the
// (object, design cell) pairs, object-major, each task writing its cells to
// <out>/slurm/shard_<i>.json, and a merge job writing the outputs of a local run into OUT.
#pragma once

#include "corpus/corpus_flags.h"
#include "experiment/design_sweep.h"

namespace graspsim {

// Runs the corpus mode of `sweep` (options.out_dir is OUT/<corpus>); returns the exit code.
int SweepCorpus(const CorpusFlags& flags, SweepOptions options);

}  // namespace graspsim
