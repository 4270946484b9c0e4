// The report's interactive 3D view of the top grasps (three.js): the glTF files it shows, the
// scripts it runs from the file system (no network), and its section of report.html
// (docs/design.md section 20).
#pragma once

#include <cstdint>
#include <string>

#include "core/scene.h"
#include "experiment/pipeline.h"

namespace graspsim {

struct ViewerFiles {
  int grasps{0};          // grasp files written
  int runs{0};            // recorded dynamic runs written (one per engine and top grasp)
  double seconds{0.0};    // the export of the object and the grasps, files included
  uintmax_t bytes{0};     // every file written, the scripts included
};

// Writes into `dir`: object.glb (the object alone, once), grasp_01.glb... (each top grasp's hand
// at its final posture with its contacts, cones and palm frame, without the object; both in the
// object frame, so a viewer lays them over each other), grasp_01_run_bullet.glb... (each engine's
// recorded dynamic check of the grasp, when the run kept it: DynamicGltf without the object's
// mesh, which the viewer hangs on the run's "object" node), and viewer/: three.js r111 with its
// GLTFLoader and OrbitControls (Debian's libjs-three), viewer.js, and grasps.js (the same .glb
// bytes as base64 with each grasp's figures, since a page opened from file:// cannot fetch files).
// Nothing is written for a run without top grasps.
ViewerFiles WriteGraspViewer(const Scene& scene, const SceneRun& run, const std::string& dir);

// The viewer's section of the scene's report.html (relative links into viewer/): canvas, grasp
// selector, toggles for the object, hand, contacts, cones and palm frame, the figures of the grasp
// shown, and a status line (#viewer-status) that the script fills after its first frame with the
// number of pixels drawn, or with the error met.
std::string GraspViewerHtml(const SceneRun& run);

}  // namespace graspsim
