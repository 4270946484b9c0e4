// Mesh files: reading through assimp (OBJ, STL, PLY, ...), writing OBJ with groups.
#pragma once

#include <string>

#include "core/mesh.h"

namespace graspsim {

// Reads a mesh; each assimp mesh/group becomes one part (its name kept), vertices merged,
// multiplied by `scale`. Throws InputError naming `path` when the file is missing, unreadable,
// or has no triangles.
Mesh LoadMesh(const std::string& path, double scale = 1.0);

// Writes `mesh` as OBJ, one `g` group per part, through WriteFileAtomic: whole or not at all,
// parent directories created. Throws std::runtime_error naming `path` when the write fails.
void WriteObj(const Mesh& mesh, const std::string& path, const std::string& header_comment = "");

}  // namespace graspsim
