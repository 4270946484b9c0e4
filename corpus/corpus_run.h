// Running a hand over a corpus (docs/design.md section 18): each object's scene through the
// pipeline into <corpus dir>/<object>/ (results.json, candidates.csv, table2.md, as `simulate
// --scene`), or, when its mesh does not load, <corpus dir>/<object>/error.json with the message;
// then the corpus summary from those files. A rerun resumes object by object. A shard is a
// contiguous block of the manifest's objects; the local run is one shard of all, a Slurm array
// task one shard each.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "corpus/corpus_scene.h"
#include "corpus/manifest.h"
#include "experiment/pipeline.h"

namespace graspsim {

struct CorpusJob {
  Manifest manifest;
  CorpusTemplate templ;
  std::string dir;           // <out>/<corpus>
  PipelineOptions options;
  bool fresh{false};         // run every object, also those an earlier run finished
};

// The manifest indices of shard `shard` of `shards`: [shard N / shards, (shard + 1) N / shards).
std::vector<int> ShardObjects(int num_objects, int shard, int shards);

// Runs the objects of one shard, writing each object's files, but for the objects an earlier run
// completed with the same inputs (corpus/corpus_resume.h); returns how many of those there were.
// `on_object` (may be empty) is told each object's name and, when it failed to load, the message.
int RunCorpusShard(const CorpusJob& job, int shard, int shards,
                    const std::function<void(const std::string& name, const std::string& error)>& on_object = {});

}  // namespace graspsim
