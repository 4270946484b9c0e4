// Fuzz target: a pose list (core/given_poses.h) read as CSV and as JSON / YAML for a scene of the
// shipped hand and a small box. Bad input must end as an InputError naming the list; anything
// else is a bug, and every pose read must be a rigid transform with a posture within the limits.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/given_poses.h"
#include "core/scene.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

// Set up on first use, removed at exit.
const graspsim::fuzz::FuzzDir& PosesDir() {
  static const graspsim::fuzz::FuzzDir dir("poses", {{"scenes/hands/sdm.yaml", "hands/sdm.yaml"},
                                                     {"scenes/hands/sdm.urdf", "hands/sdm.urdf"},
                                                     {"tests/data/meshes/box_20x30x40_mm.stl", "box.stl"}});
  return dir;
}

const graspsim::Scene& BoxScene() {
  static const graspsim::Scene scene = [] {
    const std::string text = "name: box\nhand: hands/sdm.yaml\nobject: {mesh: box.stl, mass: 0.1}\n";
    const std::string path = PosesDir().Write("scene.yaml", reinterpret_cast<const uint8_t*>(text.data()), text.size());
    return graspsim::LoadScene(path);
  }();
  return scene;
}

void CheckPoses(const std::vector<graspsim::Candidate>& poses, const graspsim::Scene& scene) {
  using graspsim::fuzz::FuzzDir;
  for (const graspsim::Candidate& c : poses) {
    const graspsim::Mat3 r = c.start.linear();
    if (!c.start.matrix().allFinite() || (r.transpose() * r - graspsim::Mat3::Identity()).norm() > 1e-9 ||
        !(r.determinant() > 0.0))
      FuzzDir::Die("a pose read is not a rigid transform");
    if (!c.approach.allFinite() || std::abs(c.approach.norm() - 1.0) > 1e-9) FuzzDir::Die("an approach is not a unit vector");
    if (c.id < 0) FuzzDir::Die("a negative id was read");
    for (int j = 0; j < c.posture.size(); ++j)
      if (!(c.posture[j] >= scene.hand.joints[j].lower && c.posture[j] <= scene.hand.joints[j].upper))
        FuzzDir::Die("a posture beyond a joint's limits was read");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace graspsim;
  const Scene& scene = BoxScene();
  for (const char* name : {"poses.csv", "poses.yaml"}) {
    const std::string path = PosesDir().Write(name, data, size);
    try {
      CheckPoses(ReadPoseList(path, scene, false, [](const std::string&) {}), scene);
    } catch (const InputError& e) {
      fuzz::CheckInputError(e, path);
    }
  }
  return 0;
}
