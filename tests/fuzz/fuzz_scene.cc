// Fuzz target: a scene YAML through LoadScene, in a folder that also holds the shipped hand
// (hands/sdm.yaml, hands/sdm.urdf) and two small object meshes, STL as assimp reads it fastest
// (box.stl, convex; l_shape.stl, not convex). Bad input must end as an InputError naming a
// file; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/scene.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

// Set up on first use, removed at exit.
const graspsim::fuzz::FuzzDir& SceneDir() {
  static const graspsim::fuzz::FuzzDir dir("scene", {{"scenes/hands/sdm.yaml", "hands/sdm.yaml"},
                                                     {"scenes/hands/sdm.urdf", "hands/sdm.urdf"},
                                                     {"tests/data/meshes/box_20x30x40_mm.stl", "box.stl"},
                                                     {"tests/fuzz/data/l_shape.stl", "l_shape.stl"}});
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspsim;
  const std::string path = SceneDir().Write("scene.yaml", data, size);
  size_t warnings = 0;
  try {
    const Scene scene = LoadScene(path, [&](const std::string&) { ++warnings; });
    if (scene.warnings.size() != warnings) fuzz::FuzzDir::Die("warnings kept differ from those given");
  } catch (const InputError& e) {
    fuzz::CheckInputError(e);
  }
  return 0;
}
