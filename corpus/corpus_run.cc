#include "corpus/corpus_run.h"

#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/given_poses.h"
#include "corpus/corpus_resume.h"
#include "report/results_io.h"

namespace graspsim {

std::vector<int> ShardObjects(int num_objects, int shard, int shards) {
  std::vector<int> out;
  const long long begin = static_cast<long long>(shard) * num_objects / shards;
  const long long end = static_cast<long long>(shard + 1) * num_objects / shards;
  for (long long i = begin; i < end; ++i) out.push_back(static_cast<int>(i));
  return out;
}

int RunCorpusShard(const CorpusJob& job, int shard, int shards,
                   const std::function<void(const std::string&, const std::string&)>& on_object) {
  namespace fs = std::filesystem;
  int resumed = 0;
  for (int i : ShardObjects(static_cast<int>(job.manifest.entries.size()), shard, shards)) {
    const ManifestEntry& entry = job.manifest.entries[i];
    const std::string dir = job.dir + "/" + entry.name;
    RemoveStaleTemporaries(dir);
    const std::string signature = ObjectSignature(job, entry);
    std::string error;
    if (!job.fresh && ObjectDone(dir, signature, &error)) {
      ++resumed;
      if (on_object) on_object(entry.name, error);
      continue;
    }
    ClearObjectDone(dir);
    Scene scene;
    PipelineOptions options = job.options;
    try {
      scene = CorpusScene(job.templ, entry);
      if (!entry.poses.empty()) {  // the object's given poses (a far pose is not warned per object)
        options.poses = ReadPoseList(entry.poses, scene, false, {});
        options.poses_source = entry.poses;
      }
    } catch (const InputError& e) {
      error = e.what();
    }
    if (!error.empty()) {
      for (const char* f : {"results.json", "candidates.csv", "table2.md"}) fs::remove(dir + "/" + f);
      const nlohmann::json j = {{"object", entry.name}, {"mesh", entry.mesh}, {"message", error}};
      WriteFileAtomic(dir + "/error.json", j.dump(1) + "\n");
    } else {
      const SceneRun run = RunScene(scene, job.templ.options, options);
      fs::remove(dir + "/error.json");
      WriteSceneOutputs(scene, job.templ.options, run, options, dir);
    }
    MarkObjectDone(dir, signature);
    if (on_object) on_object(entry.name, error);
  }
  return resumed;
}

}  // namespace graspsim
