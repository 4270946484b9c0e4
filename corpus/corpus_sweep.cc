#include "corpus/corpus_sweep.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "corpus/corpus_run.h"
#include "corpus/slurm.h"
#include "corpus/slurm_shards.h"
#include "report/sweep_outputs.h"
#include "experiment/sweep_state.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Unit {
  int object;
  double torque_ratio;
  double stiffness_ratio;
};

// Every (object, cell) pair, object-major, torque then stiffness: the order of RunSweep's cells.
std::vector<Unit> Units(int objects, const SweepOptions& o) {
  std::vector<Unit> out;
  for (int i = 0; i < objects; ++i)
    for (double tr : o.torque.Values())
      for (double sr : o.stiffness.Values()) out.push_back({i, tr, sr});
  return out;
}

std::string ShardFile(const std::string& slurm_dir, int shard) {
  return slurm_dir + "/shard_" + std::to_string(shard) + ".json";
}

void PrintResult(const SweepSummary& s, size_t cells, size_t objects, size_t failed, const std::string& dir) {
  std::printf("sweep: %zu cells over %zu object(s) (%zu failed to load)\n", cells, objects, failed);
  std::printf("best design (average of normalized counts %.2f): torque ratio %.2f, stiffness ratio %.2f\n",
              s.best_average, s.best_torque_ratio, s.best_stiffness_ratio);
  std::printf("wrote %s/{sweep.csv,sweep.json,best.txt,heatmap_*.png}\n", dir.c_str());
}

}  // namespace

int SweepCorpus(const CorpusFlags& flags, SweepOptions options) {
  CheckCorpusFlags(flags);
  const Manifest manifest = LoadCorpusManifest(flags);
  const CorpusTemplate templ = LoadCorpusTemplate(flags);
  const std::string name = CorpusName(flags, manifest);
  const std::string root = fs::absolute(options.out_dir).lexically_normal().string();
  options.out_dir = root + "/" + name;
  const std::string slurm_dir = options.out_dir + "/slurm";
  const std::vector<Unit> units = Units(static_cast<int>(manifest.entries.size()), options);
  const int shards = CorpusShards(flags, static_cast<int>(units.size()));

  if (flags.shard >= 0) {  // a Slurm array task: its units, an object prepared once for its cells
    json cells = json::array(), failed = json::array();
    const std::vector<int> mine = ShardObjects(static_cast<int>(units.size()), flags.shard, shards);
    for (size_t k = 0; k < mine.size();) {
      const int object = units[mine[k]].object;
      std::vector<std::pair<double, double>> ratios;
      for (; k < mine.size() && units[mine[k]].object == object; ++k)
        ratios.emplace_back(units[mine[k]].torque_ratio, units[mine[k]].stiffness_ratio);
      const ManifestEntry& entry = manifest.entries[object];
      try {
        const SceneFile scene{CorpusScene(templ, entry), templ.options};
        for (const SweepCell& c : RunCells(scene, options, ratios)) cells.push_back(json::parse(CellJsonText(c)));
      } catch (const InputError& e) {
        failed.push_back({{"object", entry.name}, {"message", e.what()}});
      }
    }
    WriteFileAtomic(ShardFile(slurm_dir, flags.shard), json{{"cells", cells}, {"failed", failed}}.dump() + "\n");
    MarkShardDone(slurm_dir, flags.shard);
    return 0;
  }
  if (flags.merge) {  // the merge job: every shard's cells in order, the outputs of a local run
    std::vector<SweepCell> cells;
    std::vector<SweepFailure> failed;
    double seconds = 0.0;
    for (int s = 0; s < shards; ++s) {
      std::ifstream in(ShardFile(slurm_dir, s));
      if (!in) {
        std::cerr << "sweep: error: shard " << s << " not done (" << ShardFile(slurm_dir, s)
                  << " missing); rerun with --slurm to resume\n";
        return 1;
      }
      const json j = json::parse(in);
      for (const json& c : j.at("cells")) {
        cells.push_back({c.at("object"), c.at("torque_ratio"), c.at("stiffness_ratio"), c.at("stable"),
                         c.at("candidates"), c.at("seconds")});
        seconds += cells.back().seconds;
      }
      for (const json& f : j.at("failed")) {
        const std::string object = f.at("object");
        if (failed.empty() || failed.back().object != object) failed.push_back({object, f.at("message")});
      }
    }
    if (cells.empty()) {
      std::cerr << "sweep: error: no object of the corpus loaded\n";
      return 1;
    }
    const SweepSummary s = WriteSweepOutputs(cells, options, seconds, failed);
    PrintResult(s, cells.size(), manifest.entries.size() - failed.size(), failed.size(), options.out_dir);
    MarkMergeDone(slurm_dir);
    return 0;
  }
  if (flags.OnSlurm()) {
    const ShardedJob sj = CorpusShardedJob(
        "sweep", "graspsim-sweep-" + name, flags, name, manifest, slurm_dir, shards, options.threads,
        {"--out", root, "--torque", options.torque.ToString(), "--stiffness", options.stiffness.ToString(),
         "--candidates", std::to_string(options.candidates), "--shards", std::to_string(shards), "--quiet"},
        {});
    SubmitOptions so;
    so.dry_run = flags.dry_run;
    so.wait = !flags.no_wait;
    try {
      return SubmitShardedJob(sj, so, std::cout, std::cerr);
    } catch (const SlurmError& e) {
      std::cerr << "sweep: error: " << e.what() << "\n";
      return 1;
    }
  }
  // Locally: the objects that load, through RunSweep (resumable), the others recorded.
  std::vector<SceneFile> scenes;
  std::vector<SweepFailure> failed;
  for (const ManifestEntry& e : manifest.entries) {
    try {
      scenes.push_back({CorpusScene(templ, e), templ.options});
    } catch (const InputError& ex) {
      std::cerr << "sweep: warning: " << e.name << " not run: " << ex.what() << "\n";
      failed.push_back({e.name, ex.what()});
    }
  }
  if (scenes.empty()) {
    std::cerr << "sweep: error: no object of the corpus loaded\n";
    return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<SweepCell> cells = RunSweep(scenes, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  PrintResult(WriteSweepOutputs(cells, options, wall, failed), cells.size(), scenes.size(), failed.size(),
              options.out_dir);
  return 0;
}

}  // namespace graspsim
