// Output files written whole or not at all: a temporary file beside the target, then rename.
// Every file graspsim writes goes through WriteFileAtomic, so RemoveStaleTemporaries knows the
// one temporary-name pattern there is.
#pragma once

#include <string>

namespace graspsim {

// Writes `content` to `path` atomically; creates the parent directories. Throws
// std::runtime_error naming the path on failure (and leaves no temporary file behind).
void WriteFileAtomic(const std::string& path, const std::string& content);

// Removes temporary files left by an interrupted WriteFileAtomic in `dir` (non-recursive).
void RemoveStaleTemporaries(const std::string& dir);

}  // namespace graspsim
