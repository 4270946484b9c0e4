#include "corpus/corpus_flags.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/error.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

std::string Absolute(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace

void CheckCorpusFlags(const CorpusFlags& f) {
  if (!f.objects_dir.empty() && !f.manifest.empty())
    throw InputError("--manifest", "give --objects DIR or --manifest FILE, not both");
  if (f.hand.empty() == f.templ.empty())
    throw InputError(f.hand.empty() ? "--hand" : "--template", "a corpus needs --hand FILE or --template SCENE (one of them)");
  if (f.shard >= 0 && f.merge) throw InputError("--shard", "--shard and --merge are separate jobs");
  if ((f.shard >= 0 || f.merge) && f.OnSlurm()) throw InputError("--shard", "--shard and --merge run inside Slurm jobs, not with --slurm");
  if (f.shard >= 0 && f.shards <= 0) throw InputError("--shard", "--shard needs --shards");
  if (f.shard >= 0 && f.shard >= f.shards) throw InputError("--shard", "shard " + std::to_string(f.shard) + " of " + std::to_string(f.shards));
}

Manifest LoadCorpusManifest(const CorpusFlags& f) {
  return f.manifest.empty() ? LoadObjectsDir(Absolute(f.objects_dir), f.density)
                            : LoadManifest(Absolute(f.manifest), f.density);
}

CorpusTemplate LoadCorpusTemplate(const CorpusFlags& f) {
  return LoadCorpusTemplate(f.hand.empty() ? "" : Absolute(f.hand), f.templ.empty() ? "" : Absolute(f.templ));
}

std::string CorpusName(const CorpusFlags& f, const Manifest& m) {
  if (f.name.empty()) return m.name;
  if (f.name.find('/') != std::string::npos || f.name == "." || f.name == "..")
    throw InputError("--corpus", "'" + f.name + "' is not a folder name");
  return f.name;
}

int CorpusShards(const CorpusFlags& f, int units) {
  const int shards = f.shards > 0 ? f.shards : std::min(units, 100);
  return std::max(1, std::min(shards, units));
}

std::vector<std::string> CorpusArguments(const CorpusFlags& f, const std::string& name) {
  std::vector<std::string> a;
  if (!f.manifest.empty()) a = {"--manifest", Absolute(f.manifest)};
  else a = {"--objects", Absolute(f.objects_dir)};
  if (!f.hand.empty()) a.insert(a.end(), {"--hand", Absolute(f.hand)});
  else a.insert(a.end(), {"--template", Absolute(f.templ)});
  if (f.density > 0.0) a.insert(a.end(), {"--density", Number(f.density)});
  a.insert(a.end(), {"--corpus", name});
  return a;
}

std::string SelfExecutable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("simulate") : exe.string();
}

ShardedJob CorpusShardedJob(const std::string& tool, const std::string& job_name, const CorpusFlags& flags,
                            const std::string& name, const Manifest& manifest, const std::string& slurm_dir,
                            int shards, int threads, const std::vector<std::string>& args,
                            const std::vector<std::string>& task_args) {
  ShardedJob sj;
  sj.name = job_name;
  sj.dir = slurm_dir;
  sj.shards = shards;
  sj.cpus_per_task = threads > 0 ? threads : 1;
  sj.sbatch_args = flags.sbatch_args;
  std::vector<std::string> common = {SelfExecutable()};
  const std::vector<std::string> corpus = CorpusArguments(flags, name);
  common.insert(common.end(), corpus.begin(), corpus.end());
  common.insert(common.end(), args.begin(), args.end());
  sj.merge_command = common;
  sj.merge_command.push_back("--merge");
  sj.task_command = common;
  sj.task_command.insert(sj.task_command.end(), task_args.begin(), task_args.end());
  sj.task_command.insert(sj.task_command.end(), {"--threads", std::to_string(sj.cpus_per_task), "--shard"});
  nlohmann::json objects = nlohmann::json::array();
  for (const ManifestEntry& e : manifest.entries) objects.push_back({e.name, e.mesh, e.mass, e.density});
  sj.signature = nlohmann::json{{"tool", tool}, {"task", sj.task_command}, {"objects", objects}}.dump();
  return sj;
}

}  // namespace graspsim
