// Output files written whole or not at all: a temporary file beside the target, then rename.
// Every file graspsim writes goes through WriteFileAtomic, so RemoveStaleTemporaries knows the
// one temporary-name pattern there is.
#pragma once

#include <string>

namespace graspsim {

// Writes `content` to `path` atomically; creates the parent directories. Every step (the
// folder, creating, writing and closing the temporary, the rename) is checked; on failure the
// previous file at `path` is left as it was, the temporary removed, and std::runtime_error
// thrown as "<path>: cannot write file: <step>: <the system's reason>" (e.g. "No space left on
// device", "Permission denied", "File too large").
void WriteFileAtomic(const std::string& path, const std::string& content);

// Removes temporary files left by an interrupted WriteFileAtomic in `dir` (non-recursive).
void RemoveStaleTemporaries(const std::string& dir);

}  // namespace graspsim
