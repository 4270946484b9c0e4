// Resuming a corpus run object by object (docs/design.md section 18): <object>/done.json is
// written after the object's files and holds the signature of what made them (the software
// version, the manifest entry, the contents of the mesh and of every file the template read, the
// run's dynamics mode and limit). A rerun skips an object whose done.json has the run's
// signature and whose files are there, and redoes every other one.
#pragma once

#include <string>

#include "corpus/manifest.h"

namespace graspsim {

struct CorpusJob;

// The signature (JSON text) of `entry`'s outputs under `job`.
std::string ObjectSignature(const CorpusJob& job, const ManifestEntry& entry);

// True when `object_dir` holds complete outputs made under `signature`; `*error` is then the
// message of error.json when the mesh did not load, else empty.
bool ObjectDone(const std::string& object_dir, const std::string& signature, std::string* error);

// Marks the outputs of `object_dir` complete (after they are written), or no longer so (before
// they are rewritten).
void MarkObjectDone(const std::string& object_dir, const std::string& signature);
void ClearObjectDone(const std::string& object_dir);

}  // namespace graspsim
