// A corpus on Slurm (docs/design.md section 18): an array job of shards and a merge job that
// depends on it (--dependency=afterok:), both as sbatch scripts in <corpus dir>/slurm/. A task
// writes its shard's files (each whole or absent), then its marker shard_<i>.done; the merge
// writes the outputs a local run writes, then merge.done. A rerun of the same job (same
// signature) submits only the shards without a marker; another signature starts over.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace graspsim {

struct ShardedJob {
  std::string name;                        // the Slurm job name
  std::string dir;                         // <corpus dir>/slurm: scripts, markers, logs
  int shards{1};                           // array indices 0..shards-1
  std::string signature;                   // what the shards compute (JSON text)
  std::vector<std::string> task_command;   // argv; the shard index is appended
  std::vector<std::string> merge_command;  // argv
  int cpus_per_task{1};
  std::vector<std::string> sbatch_args;    // passed to both sbatch calls (e.g. --partition=x)
};

struct SubmitOptions {
  bool dry_run{false};        // print the scripts, submit nothing, write nothing
  bool wait{true};            // wait for the merge (polling its marker and squeue)
  double poll_seconds{0.25};
};

// Marks shard `shard` (or the merge) finished in `dir`; written last by the task.
void MarkShardDone(const std::string& dir, int shard);
void MarkMergeDone(const std::string& dir);
// The shards of `job` without a marker.
std::vector<int> MissingShards(const std::string& dir, int shards);
// "0-3,5,7-9".
std::string ArrayIndexList(const std::vector<int>& indices);

// Submits the missing shards and the merge; with `wait`, returns when the merge has finished.
// Returns the exit code: 0 done (or submitted, or printed), 1 a shard or the merge failed (the
// message names the logs). Slurm unreachable throws SlurmError.
int SubmitShardedJob(const ShardedJob& job, const SubmitOptions& options, std::ostream& out, std::ostream& err);

}  // namespace graspsim
