// Scenes of a corpus's objects (docs/design.md section 18): one template gives the hand and the
// run parameters, each manifest entry the object (mesh and mass, or density x volume).
#pragma once

#include <string>

#include "core/scene.h"
#include "core/warnings.h"
#include "corpus/manifest.h"

namespace graspsim {

struct CorpusTemplate {
  Scene scene;         // the hand; its object is replaced for each entry
  RunOptions options;  // the run options of every corpus scene
  std::string path;    // the template scene, or the hand file
};

// From `hand_path` (a hand YAML, default run parameters) or `template_path` (a scene YAML whose
// object is replaced); exactly one is non-empty. Bad input throws InputError naming the file.
CorpusTemplate LoadCorpusTemplate(const std::string& hand_path, const std::string& template_path,
                                  const WarningSink& warn = {});

// The scene of `entry`: the template's hand and parameters, the entry's mesh as the object
// (named after the entry, its path the mesh's). A mesh that does not load throws InputError.
Scene CorpusScene(const CorpusTemplate& t, const ManifestEntry& entry, const WarningSink& warn = {});

}  // namespace graspsim
