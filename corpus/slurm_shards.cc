#include "corpus/slurm_shards.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <thread>

#include "core/atomic_file.h"
#include "corpus/slurm.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

std::string ShardMarker(const std::string& dir, int shard) { return dir + "/shard_" + std::to_string(shard) + ".done"; }
std::string MergeMarker(const std::string& dir) { return dir + "/merge.done"; }
std::string ShardLog(const std::string& dir, int shard) { return dir + "/logs/shard_" + std::to_string(shard) + ".log"; }
std::string MergeLog(const std::string& dir) { return dir + "/logs/merge.log"; }

// A word for sh: as it is when plain, else in single quotes.
std::string Quoted(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@") ==
                           std::string::npos)
    return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string CommandLine(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& a : argv) s += (s.empty() ? "" : " ") + Quoted(a);
  return s;
}

std::string Script(const ShardedJob& job, const std::string& what, const std::vector<std::string>& directives,
                   const std::string& command) {
  std::ostringstream s;
  s << "#!/bin/sh\n# graspsim " << what << " of " << job.name << "; written by the tool, resubmitted by rerunning it.\n";
  s << "#SBATCH --job-name=" << job.name << "\n";
  for (const std::string& d : directives) s << "#SBATCH " << d << "\n";
  s << "exec " << command << "\n";
  return s.str();
}

std::string ArrayScript(const ShardedJob& job, const std::vector<int>& shards) {
  return Script(job, "shards",
                {"--array=" + ArrayIndexList(shards), "--output=" + job.dir + "/logs/shard_%a.log",
                 "--cpus-per-task=" + std::to_string(job.cpus_per_task)},
                CommandLine(job.task_command) + " \"$SLURM_ARRAY_TASK_ID\"");
}

std::string MergeScript(const ShardedJob& job, const std::string& array_id) {
  std::vector<std::string> directives = {"--output=" + MergeLog(job.dir), "--cpus-per-task=1"};
  if (!array_id.empty()) directives.push_back("--dependency=afterok:" + array_id);
  return Script(job, "merge", directives, CommandLine(job.merge_command));
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The last lines of a log, indented, for the failure message.
std::string Tail(const std::string& path, int lines) {
  std::vector<std::string> all;
  std::istringstream s(ReadAll(path));
  for (std::string l; std::getline(s, l);) all.push_back(l);
  std::string out;
  for (size_t i = all.size() > static_cast<size_t>(lines) ? all.size() - lines : 0; i < all.size(); ++i)
    out += "    " + all[i] + "\n";
  return out;
}

}  // namespace

void MarkShardDone(const std::string& dir, int shard) { WriteFileAtomic(ShardMarker(dir, shard), "done\n"); }
void MarkMergeDone(const std::string& dir) { WriteFileAtomic(MergeMarker(dir), "done\n"); }

std::vector<int> MissingShards(const std::string& dir, int shards) {
  std::vector<int> out;
  std::error_code ec;
  for (int i = 0; i < shards; ++i)
    if (!fs::exists(ShardMarker(dir, i), ec)) out.push_back(i);
  return out;
}

std::string ArrayIndexList(const std::vector<int>& indices) {
  std::string s;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    s += (s.empty() ? "" : ",") + std::to_string(indices[i]) + (j > i ? "-" + std::to_string(indices[j]) : "");
    i = j + 1;
  }
  return s;
}

int SubmitShardedJob(const ShardedJob& job, const SubmitOptions& options, std::ostream& out, std::ostream& err) {
  // The saved plan: another signature means other shards, so the markers are stale.
  const std::string plan_path = job.dir + "/plan.json";
  const std::string plan = job.signature + "\n";
  const bool same_plan = ReadAll(plan_path) == plan;
  std::vector<int> todo;
  if (same_plan) {
    todo = MissingShards(job.dir, job.shards);
  } else {
    for (int i = 0; i < job.shards; ++i) todo.push_back(i);
  }
  if (options.dry_run) {
    out << "# " << todo.size() << " of " << job.shards << " shards to run" << (same_plan ? "" : " (a new plan)")
        << "; the scripts sbatch would be given:\n";
    if (!todo.empty()) out << "# " << job.dir << "/shards.sbatch\n" << ArrayScript(job, todo);
    out << "# " << job.dir << "/merge.sbatch\n" << MergeScript(job, todo.empty() ? "" : "<array job id>");
    return 0;
  }
  const SlurmClient slurm;
  slurm.Check();  // before anything is written
  std::error_code ec;
  if (!same_plan) {
    fs::remove_all(job.dir, ec);
    WriteFileAtomic(plan_path, plan);
  }
  fs::create_directories(job.dir + "/logs");
  RemoveStaleTemporaries(job.dir);
  fs::remove(MergeMarker(job.dir), ec);
  std::string array_id;
  if (!todo.empty()) {
    for (int i : todo) fs::remove(ShardLog(job.dir, i), ec);
    WriteFileAtomic(job.dir + "/shards.sbatch", ArrayScript(job, todo));
    array_id = slurm.Submit(job.dir + "/shards.sbatch", job.sbatch_args);
    out << "submitted array job " << array_id << ": " << todo.size() << " of " << job.shards << " shards ("
        << ArrayIndexList(todo) << "), logs in " << job.dir << "/logs/\n";
  } else {
    out << "all " << job.shards << " shards are done; submitting the merge only\n";
  }
  fs::remove(MergeLog(job.dir), ec);
  WriteFileAtomic(job.dir + "/merge.sbatch", MergeScript(job, array_id));
  const std::string merge_id = slurm.Submit(job.dir + "/merge.sbatch", job.sbatch_args);
  out << "submitted merge job " << merge_id << (array_id.empty() ? "" : " (after array job " + array_id + ")") << "\n";
  out.flush();
  if (!options.wait) {
    out << "not waiting: the merge writes " << MergeMarker(job.dir) << " when done; rerun to resume failed shards\n";
    return 0;
  }
  const auto poll = std::chrono::duration<double>(options.poll_seconds);
  for (;;) {
    if (fs::exists(MergeMarker(job.dir), ec)) {
      // The merge's marker is its last write; wait for it to leave the queue too.
      while (slurm.Queued({merge_id}).count(merge_id)) std::this_thread::sleep_for(poll);
      out << "merge job " << merge_id << " done\n";
      return 0;
    }
    std::vector<std::string> ids = {merge_id};
    if (!array_id.empty()) ids.push_back(array_id);
    const std::map<std::string, std::string> queued = slurm.Queued(ids);
    bool array_queued = false;
    for (const auto& [id, state] : queued) array_queued |= id != merge_id;
    if (!array_queued && !array_id.empty()) {
      const std::vector<int> failed = MissingShards(job.dir, job.shards);
      if (!failed.empty()) {
        slurm.Cancel(merge_id);
        err << failed.size() << " shard(s) of array job " << array_id << " failed; rerun the same command to resume them:\n";
        const size_t shown = std::min<size_t>(failed.size(), 10);
        for (size_t k = 0; k < shown; ++k)
          err << "  shard " << failed[k] << ": log " << ShardLog(job.dir, failed[k]) << "\n"
              << Tail(ShardLog(job.dir, failed[k]), 3);
        if (failed.size() > shown)
          err << "  ... and " << failed.size() - shown << " more (logs in " << job.dir << "/logs/)\n";
        return 1;
      }
    }
    if (!queued.count(merge_id) && !fs::exists(MergeMarker(job.dir), ec)) {
      err << "merge job " << merge_id << " ended without finishing; log " << MergeLog(job.dir) << "\n"
          << Tail(MergeLog(job.dir), 5);
      return 1;
    }
    std::this_thread::sleep_for(poll);
  }
}

}  // namespace graspsim
