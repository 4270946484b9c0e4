// The report's interactive 3D view of the top grasps and the misses (three.js): the glTF files it shows, the
// scripts it runs from the file system (no network), and its section of report.html
// (docs/design.md section 20).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.h"
#include "experiment/pipeline.h"

namespace graspsim {

struct ViewerFiles {
  int grasps{0};          // top grasps' files written
  int misses{0};          // misses' files written (those MissesScore lists)
  int runs{0};            // recorded dynamic runs shown (one per engine, of the top grasps and the misses)
  double seconds{0.0};    // the export of the object, the grasps and the runs, files included
  uintmax_t bytes{0};     // the files written (object.glb, grasp_*.glb, miss_*.glb, viewer/grasps.js)
};

// Writes into `dir`: object.glb (the object alone, once, with its convex decomposition and the
// candidate set), grasp_01.glb... (each top grasp's hand at
// its final posture with its contacts, cones and palm frame, without the object; both in the object
// frame, so a viewer lays them over each other), miss_01.glb... (the same of each miss the report
// lists, MissesScore's: its stable-but-dropped grasps, then its held-but-unstable ones, at the misses
// variant's closed posture), and viewer/grasps.js: the same .glb bytes as base64 with each grasp's
// figures (a page opened from file:// cannot fetch files) and each recorded dynamic run of the
// grasp (DynamicGltf without the object's mesh, which the viewer hangs on the run's "object" node),
// held there only. Nothing is written for a run without top grasps or misses.
// object.glb also holds the dynamics body `pieces` (when given) and the candidate set
// (ObjectGltf), which the view's toggles show on demand.
ViewerFiles WriteGraspViewer(const Scene& scene, const SceneRun& run, const std::string& dir,
                             const std::vector<MeshPart>* pieces = nullptr);

// Writes the pages' scripts into `dir`/viewer/: Chart.js (Debian's libjs-chart.js) and charts.js,
// and with `viewer` three.js r111 with its GLTFLoader and OrbitControls (libjs-three) and
// viewer.js. Returns the bytes written.
uintmax_t WriteReportScripts(const std::string& dir, bool viewer = true);

// The page's first script (in its head): every error, rejected promise or console.error sets
// <html data-error="..."> and the first status line's state (#viewer-status, else #charts-status).
std::string PageErrorHookHtml();

// The viewer's section of the scene's report.html (relative links into viewer/): canvas, grasp
// selector (the top grasps, then the misses), toggles for the object, hand, contacts, cones and
// palm frame, the play bar of a grasp with recorded runs, the figures of the grasp shown, and a
// status line (#viewer-status) that the script fills after its first frame with the number of
// pixels drawn and the load time (data-loaded-ms), or with the error met. Empty without grasps.
std::string GraspViewerHtml(const SceneRun& run);

// The same section for the page over several objects (in their parent folder, its own viewer/
// scripts): an object selector, each object's <name>/viewer/grasps.js loaded when chosen. Empty
// when no run has grasps to show.
std::string CombinedGraspViewerHtml(const std::vector<const SceneRun*>& runs);

}  // namespace graspsim
