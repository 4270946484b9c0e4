// The corpus flags `simulate` and `sweep` share (docs/design.md section 18): which objects
// (--objects DIR or --manifest FILE, --density), which hand and parameters (--hand FILE or
// --template SCENE), the corpus name, and how to run it on Slurm (--slurm, --slurm-dry-run,
// --no-wait, --shards, --sbatch-arg; --shard I and --merge are what the Slurm jobs run).
#pragma once

#include <string>
#include <vector>

#include "corpus/corpus_scene.h"
#include "corpus/manifest.h"
#include "corpus/slurm_shards.h"

namespace graspsim {

struct CorpusFlags {
  std::string objects_dir, manifest, hand, templ, name;
  double density{0.0};
  bool slurm{false}, dry_run{false}, no_wait{false};
  int shards{0};  // 0: the default for the corpus's size
  std::vector<std::string> sbatch_args;
  int shard{-1};      // run this shard only (a Slurm array task)
  bool merge{false};  // merge the shards (the Slurm merge job)

  bool Given() const { return !objects_dir.empty() || !manifest.empty(); }
  bool OnSlurm() const { return slurm || dry_run; }
};

// Checks the flags' combination; InputError (naming the flag) when wrong.
void CheckCorpusFlags(const CorpusFlags& flags);

// The manifest (paths made absolute, so every job reads the same files) and the template.
Manifest LoadCorpusManifest(const CorpusFlags& flags);
CorpusTemplate LoadCorpusTemplate(const CorpusFlags& flags);

// The corpus's name: --corpus, or the manifest's.
std::string CorpusName(const CorpusFlags& flags, const Manifest& manifest);

// The number of shards: --shards, else one per object up to 100; never more than the objects.
int CorpusShards(const CorpusFlags& flags, int units);

// The corpus arguments again, with absolute paths, for the Slurm jobs' command lines.
std::vector<std::string> CorpusArguments(const CorpusFlags& flags, const std::string& name);

// The running executable's absolute path.
std::string SelfExecutable();

// The Slurm job of a corpus that `tool` ("simulate", "sweep") runs: named `job_name`, `shards`
// tasks of `threads` processors (at least 1). Both commands are this executable with the corpus
// arguments and `args`; the merge adds --merge, each task `task_args`, --threads and --shard. The
// signature covers the task command and the manifest's objects.
ShardedJob CorpusShardedJob(const std::string& tool, const std::string& job_name, const CorpusFlags& flags,
                            const std::string& name, const Manifest& manifest, const std::string& slurm_dir,
                            int shards, int threads, const std::vector<std::string>& args,
                            const std::vector<std::string>& task_args);

}  // namespace graspsim
