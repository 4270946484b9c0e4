// Fuzz target: a mesh file through LoadMesh (assimp), then the object pipeline (MakeSceneObject).
// The first byte picks the file's extension (.obj .stl .ply .off), the rest is the file.
// Bad input must end as an InputError naming the file; anything else escaping is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/scene.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspsim;
  if (size == 0) return 0;
  static const fuzz::FuzzDir dir("mesh");
  static const char* const kExtensions[] = {".obj", ".stl", ".ply", ".off"};
  const std::string path = dir.Write(std::string("input") + kExtensions[data[0] % 4], data + 1, size - 1);
  int warnings = 0;
  try {
    Mesh mesh = LoadMesh(path);
    const SceneObject object =
        MakeSceneObject(std::move(mesh), 1.0, path, [&](const std::string&) { ++warnings; });
    if (!(object.rho > 0.0)) fuzz::FuzzDir::Die("object accepted with rho " + std::to_string(object.rho));
  } catch (const InputError& e) {
    fuzz::CheckInputError(e, path);
  }
  return 0;
}
