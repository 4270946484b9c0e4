// Fuzz target: URDF XML through ParseUrdf, or a hand YAML through LoadHand.
// First byte: bit 0 picks the mode (0 URDF, 1 hand YAML); in URDF mode bit 1 asks for the palm
// link 'palm'. The rest is the file. Its folder holds sdm.urdf (for the hand YAML's `urdf`) and
// box.stl (for URDF <mesh> geometry). Bad input must end as an InputError naming a file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/hand_io.h"
#include "core/urdf_io.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

// Set up on first use, removed at exit.
const graspsim::fuzz::FuzzDir& UrdfDir() {
  static const graspsim::fuzz::FuzzDir dir(
      "urdf", {{"scenes/hands/sdm.urdf", "sdm.urdf"}, {"tests/data/meshes/box_20x30x40_mm.stl", "box.stl"}});
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspsim;
  if (size == 0) return 0;
  const uint8_t mode = data[0];
  std::vector<std::string> files_read;
  try {
    if ((mode & 1) == 0) {
      const std::string xml(reinterpret_cast<const char*>(data + 1), size - 1);
      const std::string source = UrdfDir().Path("input.urdf");
      ParseUrdf(xml, source, (mode & 2) ? "palm" : "", UrdfDir().path(), &files_read);
    } else {
      const std::string path = UrdfDir().Write("hand.yaml", data + 1, size - 1);
      LoadHand(path, &files_read);
    }
  } catch (const InputError& e) {
    fuzz::CheckInputError(e);
  }
  return 0;
}
