// The immutable, validated scene: what is simulated, a hand, an object and their contact
// (docs/design.md section 4). A scene file also gives the run's options (core/run_options.h),
// which travel beside the scene (SceneFile) and which every stage takes explicitly. Every field
// maps to one YAML key; defaults are the documented ones. The run parameters' keys, units,
// meanings and checks are described in core/scene_params.h.
#pragma once

#include <string>
#include <vector>

#include "core/convex_decomposition.h"
#include "core/hand.h"
#include "core/mesh.h"
#include "core/mesh_repair.h"
#include "core/run_options.h"
#include "core/types.h"
#include "core/warnings.h"

namespace graspsim {

struct ContactParams {
  double friction{1.0};      // Coulomb mu between hand pads and object
  int friction_edges{8};     // edges of the linearized friction cone
};

// The object (docs/design.md section 4, "Object meshes: convex parts or one surface"): either a
// union of closed convex parts, used part by part, or one repaired surface.
struct SceneObject {
  std::string mesh_path;        // absolute path of the mesh file
  double scale{1.0};
  Mesh mesh;                    // object frame (= mesh frame, scale applied); a surface object's one part is `surface`
  double mass{0.0};             // kg
  Pose pose{Pose::Identity()};  // object frame in the world (z up)
  MassProperties mass_properties;
  BoundingBox bbox;             // object frame
  double rho{0.0};              // largest com-to-vertex distance (m)
  bool convex_parts{true};      // every part of the mesh closed and convex; false: a surface object
  MeshPart surface;             // surface objects: the repaired surface (object frame); empty otherwise
  MeshRepairReport repair;      // surface objects: what the import did; all zero otherwise
  std::string mass_source{"mesh"};  // com and inertia from "mesh", "filled copy" (open surface) or "scene"
  DecompositionOptions decomposition;  // surface objects: how the dynamics body is decomposed (cache_dir unused)
};

struct Scene {
  std::string name;
  std::string path;                  // the scene file
  std::vector<std::string> files_read;
  Hand hand;
  SceneObject object;
  ContactParams contact;
  std::vector<std::string> warnings;  // every warning given while loading, in order
};

// A scene file read: the scene and the run's options it gives.
struct SceneFile {
  Scene scene;
  RunOptions options;
};

// Loads a scene YAML and all it names; bad input throws InputError (file, line), warnings go to
// `warn` and `warnings`. With tendons, quasistatic.tendon_force is the hand's largest max_force.
SceneFile LoadSceneFile(const std::string& path, const WarningSink& warn = {});
// LoadSceneFile's scene alone, for callers that need no options.
Scene LoadScene(const std::string& path, const WarningSink& warn = {});

// The options of a scene given without a file (defaults) for `hand`: with tendons,
// tendon_force is the hand's largest max_force; InputError naming `source` when the default
// tendon_force exceeds the hand's max_force.
RunOptions HandRunOptions(const Hand& hand, const std::string& source);

// Builds a scene object from a mesh in memory (tests, generated objects). A mesh of closed convex
// parts keeps its parts; any other is repaired into one surface (RepairSurface), with warnings
// for what was repaired, for holes (mass properties from FilledCopy) and non-manifold edges.
// Bad meshes throw InputError naming `source`.
SceneObject MakeSceneObject(Mesh mesh, double mass, const std::string& source, const WarningSink& warn = {});

}  // namespace graspsim
