#include "corpus/corpus_scene.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "core/hand_io.h"
#include "core/mesh_io.h"

namespace graspsim {

CorpusTemplate LoadCorpusTemplate(const std::string& hand_path, const std::string& template_path,
                                  const WarningSink& warn) {
  CorpusTemplate t;
  if (!template_path.empty()) {
    t.path = template_path;
    SceneFile file = LoadSceneFile(template_path, warn);
    t.scene = std::move(file.scene);
    t.options = file.options;
    // The template's own object is not part of any corpus scene.
    std::vector<std::string>& files = t.scene.files_read;
    files.erase(std::remove(files.begin(), files.end(), t.scene.object.mesh_path), files.end());
    t.scene.object = SceneObject();
    t.scene.warnings.clear();
    return t;
  }
  t.path = hand_path;
  t.scene.hand = LoadHand(hand_path, &t.scene.files_read);
  QuasistaticOptions& qs = t.options.quasistatic;
  if (!t.scene.hand.tendons.empty()) qs.tendon_force = t.scene.hand.max_force;  // the ramp's end
  if (qs.tendon_force > t.scene.hand.max_force + 1e-9) {
    char message[160];
    std::snprintf(message, sizeof(message), "the default tendon_force (%g N) exceeds the hand's max_force (%g N)",
                  qs.tendon_force, t.scene.hand.max_force);
    throw InputError(hand_path, message);
  }
  return t;
}

Scene CorpusScene(const CorpusTemplate& t, const ManifestEntry& entry, const WarningSink& warn) {
  Scene scene = t.scene;
  scene.name = entry.name;
  scene.path = entry.mesh;
  Mesh mesh = LoadMesh(entry.mesh);
  scene.files_read.push_back(entry.mesh);
  double mass = entry.mass;
  if (!(mass > 0.0)) {  // density x the volume of the object as built (a surface's after repair)
    const SceneObject unit = MakeSceneObject(mesh, 1.0, entry.mesh);
    mass = entry.density * unit.mass_properties.volume;
    if (!(mass > 0.0))
      throw InputError(entry.mesh, "the object encloses no volume: give its mass instead of a density");
  }
  const WarningSink keep = [&](const std::string& message) {
    scene.warnings.push_back(message);
    if (warn) warn(message);
  };
  scene.object = MakeSceneObject(std::move(mesh), mass, entry.mesh, keep);
  scene.object.mesh_path = entry.mesh;
  return scene;
}

}  // namespace graspsim
