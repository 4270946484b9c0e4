#include "corpus/corpus_simulate.h"

#include <filesystem>
#include <iostream>

#include "core/error.h"
#include "corpus/corpus_run.h"
#include "corpus/corpus_summary.h"
#include "experiment/progress.h"
#include "corpus/slurm.h"
#include "corpus/slurm_shards.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

void PrintTotals(const CorpusTotals& t, const std::string& dir) {
  std::cout << "corpus: " << t.objects << " objects (" << t.failed << " failed to load): #G " << t.touching
            << ", stable " << t.stable << ", #QS " << t.ranked;
  if (t.checked > 0) std::cout << ", held " << t.held << " of " << t.checked << " checked";
  std::cout << "\n  wrote " << dir << "/summary.{md,json} and " << dir << "/<object>/\n";
}

}  // namespace

int SimulateCorpus(const CorpusFlags& flags, const PipelineOptions& given, const std::string& out_dir,
                   const std::string& cache_dir, bool fresh) {
  CheckCorpusFlags(flags);
  if (fresh && (flags.OnSlurm() || flags.shard >= 0 || flags.merge))
    throw InputError("--fresh", "runs a corpus again locally; on Slurm remove OUT/<corpus> instead");
  const Manifest manifest = LoadCorpusManifest(flags);
  const std::string name = CorpusName(flags, manifest);
  CorpusJob job{manifest, LoadCorpusTemplate(flags), fs::absolute(out_dir).lexically_normal().string() + "/" + name,
                given};
  job.options.quiet = true;  // one progress line for the corpus, not one per object
  job.fresh = fresh;
  job.options.cache_dir = fs::absolute(cache_dir).lexically_normal().string();
  const int objects = static_cast<int>(manifest.entries.size());
  const int shards = CorpusShards(flags, objects);
  const std::string slurm_dir = job.dir + "/slurm";
  auto report = [&](const std::string& object, const std::string& error) {
    if (!error.empty()) std::cerr << "simulate: warning: " << object << " not run: " << error << "\n";
  };

  if (flags.shard >= 0) {  // a Slurm array task
    RunCorpusShard(job, flags.shard, shards, report);
    MarkShardDone(slurm_dir, flags.shard);
    return 0;
  }
  if (flags.merge) {  // the Slurm merge job
    const std::vector<int> missing = MissingShards(slurm_dir, shards);
    if (!missing.empty()) {
      std::cerr << "simulate: error: " << missing.size() << " shard(s) not done (first: shard " << missing[0]
                << "); rerun with --slurm to resume them\n";
      return 1;
    }
    PrintTotals(WriteCorpusSummary(manifest, job.dir, job.templ.path), job.dir);
    MarkMergeDone(slurm_dir);
    return 0;
  }
  if (flags.OnSlurm()) {
    std::vector<std::string> args = {"--out", fs::absolute(out_dir).lexically_normal().string(), "--dynamics",
                                      OptionToString(given.dynamics), "--shards", std::to_string(shards), "--quiet"};
    if (given.limit >= 0) args.insert(args.end(), {"--limit", std::to_string(given.limit)});
    const ShardedJob sj = CorpusShardedJob("simulate", "graspsim-" + name, flags, name, manifest, slurm_dir, shards,
                                           given.threads, args, {"--cache", job.options.cache_dir});
    SubmitOptions so;
    so.dry_run = flags.dry_run;
    so.wait = !flags.no_wait;
    int code = 1;
    try {
      code = SubmitShardedJob(sj, so, std::cout, std::cerr);
    } catch (const SlurmError& e) {
      std::cerr << "simulate: error: " << e.what() << "\n";
      return 1;
    }
    if (code == 0 && so.wait && !so.dry_run) std::cout << "  wrote " << job.dir << "/summary.{md,json} and " << job.dir << "/<object>/\n";
    return code;
  }
  // Locally: every object, then the summary from the files written.
  Progress progress(name + ": objects", objects, given.quiet);
  const int resumed = RunCorpusShard(job, 0, 1, [&](const std::string& object, const std::string& error) {
    report(object, error);
    progress.Tick();
  });
  progress.Done();
  if (resumed > 0)
    std::cout << "corpus: " << resumed << " of " << objects << " objects done by an earlier run with the same "
              << "inputs, not run again\n";
  PrintTotals(WriteCorpusSummary(manifest, job.dir, job.templ.path), job.dir);
  return 0;
}

}  // namespace graspsim
