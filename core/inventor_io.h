// Open Inventor (.iv) and VRML (.wrl) geometry through Coin3D: every shape of the scene graph as
// triangles, with the transforms above it applied (docs/design.md section 19).
#pragma once

#include <string>

#include "core/mesh.h"

namespace graspsim {

// True for the file names this reader takes (.iv, .wrl, .vrml; any case).
bool IsInventorFile(const std::string& path);

// Reads an Inventor or VRML file (VRML 1.0 and 2.0): one part per shape node (named after the
// node, else "shape<i>"), each vertex in the file's root frame (every Translation, Rotation,
// Scale, Transform and MatrixTransform above the shape applied, Separators scoping them),
// coincident vertices of a part merged, then multiplied by `scale`. A mirroring transform
// reverses the winding. Throws InputError naming `path` when the file is missing, Coin3D cannot
// read it (Coin3D's own message and line are kept) or it holds no triangle.
Mesh LoadInventorMesh(const std::string& path, double scale = 1.0);

}  // namespace graspsim
