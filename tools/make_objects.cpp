// make_objects: writes the paper's five test objects (mug, glass, flask, phone, toy airplane) as
// OBJ files of closed convex parts, one `g` group each, and three non-convex objects as single
// surfaces (cup_surface, mug_surface, bottle_surface: one group each, one welded closed triangle
// surface, normals outward), into scenes/objects/.
//
//   make_objects [--out DIR]
//   make_objects --random N --out DIR [--seed S]   N random closed non-convex surfaces of
//                                                 revolution (objects/random_objects.h) and
//                                                 DIR/manifest.csv listing them with their masses
//
// DIR defaults to scenes/objects of the first directory, from the working directory upwards,
// that has one. Output is deterministic; the committed files are this tool's output.
// Exit codes: 0 success, 2 bad input (flags), 1 internal failure (e.g. a file that cannot be written).
//
// Conventions of every object: metres, z up, the object frame is the mesh frame. The origin is on
// the bottom face: on the axis of revolution for the mug, glass and flask (so the mug's handle
// makes its box asymmetric in x), at the centre of the bounding box's bottom face for the phone
// and the airplane. Parts touch along shared faces but never overlap, so an object's mass
// properties are the sum of its parts' (uniform density from the mass in the scene file).
// A single-surface object shares each vertex between its triangles, every edge lies in exactly
// two triangles running along it in opposite directions, and V - E + F = 2 - 2 genus.
//
// Modelling choices (all sizes in mm, from docs/design.md section 4):
// - mug, 133 x 100 x 105, 200 g: hollow ceramic cup, 24 segments around, 6 mm wall, 8 mm bottom;
//   a half-ring handle on +x (8 segments, 10 mm x 12 mm section, 23 mm inner radius) whose ends
//   sit flat on the body's +x face (the 24-gon is turned half a step so a face is centred on +x).
// - glass, 104 x 104 x 184, 200 g: hollow tumbler tapering from 76 mm across at the bottom to
//   104 mm at the rim, 28 segments, 4 mm wall, solid 15 mm base.
// - flask, 136 x 136 x 207, 300 g: hollow Erlenmeyer flask, 4 mm glass: 5 mm bottom, 15 mm
//   vertical heel, cone from 136 mm to a 42 mm neck (32 segments), neck 50 mm tall and a 48 mm
//   lip 7 mm tall (24 segments).
// - phone, 57 x 52 x 203, 500 g: solid handset standing on its mouthpiece: a 28.5 x 36 mm
//   chamfered handle along z at the back (+x), round 52 mm earpiece and mouthpiece cups (24-gon
//   prisms, 28.5 mm deep) at its two ends facing -x.
// - plane, 431 x 358 x 114, 750 g: solid toy airplane resting on its belly, nose toward +y:
//   a 60 mm fuselage (24-gon, a flat face below, on top and on each side), an elliptical nose in
//   four slices, a tapered tail cone, tapered swept wings, tail planes and fin, each resting
//   flat on a fuselage face.
// The vessels are hollow because a hand grasps their outer surface and their mass lies in the
// walls; walls are a little thicker than real glass so that thin convex pieces stay robust in
// collision and dynamics. The phone and the airplane are solid.
//
// Single surfaces, revolved about z in 48 segments (vertices every 7.5 deg, one on +x), rims a
// half circle joining the outer and inner walls, origin on the axis at the bottom:
// - cup_surface, 80 x 80 x 100, 200 g: thick-walled cup with a cavity, outer radius 40, 5 mm wall,
//   8 mm bottom, 2.5 mm rim radius; 1634 vertices, 3264 triangles, genus 0.
// - mug_surface, 133 x 100 x 105, 200 g: the mug above as one surface: outer radius 50, 6 mm wall,
//   8 mm bottom, 3 mm rim radius, and a handle tube on +x of square section 10 x 13.05 mm (8
//   vertices around) along a C: out from the wall at z = 30 to x = 53, a half circle of radius 25
//   about (x, z) = (53, 55), back into the wall at z = 80, reaching x = 83. Each end ring is the
//   boundary of a hole of 2 x 2 outer-wall quads; 1864 vertices, 3728 triangles, genus 1.
// - bottle_surface, 70 x 70 x 215, 300 g: bottle with a 26 mm neck and an 18 mm mouth open into
//   its cavity: 4 mm wall (measured across), 6 mm bottom, body to z = 150, conical shoulder to
//   z = 185, neck to z = 213, 2 mm rim radius; 2066 vertices, 4128 triangles, genus 0.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh.h"
#include "core/mesh_io.h"
#include "core/atomic_file.h"
#include "tools/cli.h"
#include "corpus/manifest.h"
#include "objects/random_objects.h"
#include "objects/shipped_objects.h"

namespace graspsim {
namespace {

std::string Header(const GeneratedObject& object) {
  const BoundingBox box = ComputeBoundingBox(object.mesh);
  const Vec3 lo = box.min / kMetresPerMm, hi = box.max / kMetresPerMm, size = hi - lo;
  char dims[256];
  std::snprintf(dims, sizeof(dims),
                "bounding box %.1f x %.1f x %.1f mm: x [%.1f, %.1f], y [%.1f, %.1f], z [%.1f, %.1f]",
                size.x(), size.y(), size.z(), lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
  if (object.genus >= 0) {
    const MeshPart& part = object.mesh.parts[0];
    char surface[256];
    std::snprintf(surface, sizeof(surface),
                  "units: metres, z up; mass %.0f g (set in the scene file); one group: a welded closed "
                  "surface, %zu vertices, %zu triangles, genus %d, normals outward",
                  object.mass_kg * 1000.0, part.vertices.size(), part.triangles.size(), object.genus);
    return "Generated by tools/make_objects; do not edit, re-run the tool.\n" + object.description +
           "\n" + dims + "\n" + surface;
  }
  char mass[128];
  std::snprintf(mass, sizeof(mass), "mass %.0f g (set in the scene file), %zu convex parts",
                object.mass_kg * 1000.0, object.mesh.parts.size());
  return "Generated by tools/make_objects; do not edit, re-run the tool.\n" + object.description +
         "\n" + dims + "\nunits: metres, z up; " + mass +
         " (one group each, closed, touching but not overlapping)";
}

void PrintSummary(const GeneratedObject& object, const std::string& path) {
  const MassProperties props = ComputeMassProperties(object.mesh, object.mass_kg, path);
  const Vec3 size = ComputeBoundingBox(object.mesh).Size() / kMetresPerMm;
  // Printed to 0.1 mm; a component that rounds to zero prints as 0.0, not -0.0.
  const Vec3 com = (props.com / kMetresPerMm).unaryExpr([](double x) {
    return std::abs(x) < 0.05 ? 0.0 : x;
  });
  const double rho = MaxVertexDistance(object.mesh, props.com) / kMetresPerMm;
  if (object.genus >= 0) {
    std::fprintf(stderr,
                 "%-14s %6.1f x %6.1f x %6.1f mm, %4d triangles, genus %d, volume %7.1f cm^3, mass %.3f kg, "
                 "com (%.1f, %.1f, %.1f) mm, rho %.1f mm -> %s\n",
                 object.name.c_str(), size.x(), size.y(), size.z(), object.mesh.NumTriangles(),
                 object.genus, props.volume * 1e6, props.mass, com.x(), com.y(), com.z(), rho,
                 path.c_str());
    return;
  }
  std::fprintf(stderr,
               "%-6s %6.1f x %6.1f x %6.1f mm, %3zu parts, volume %7.1f cm^3, mass %.3f kg, "
               "com (%.1f, %.1f, %.1f) mm, rho %.1f mm -> %s\n",
               object.name.c_str(), size.x(), size.y(), size.z(), object.mesh.parts.size(),
               props.volume * 1e6, props.mass, com.x(), com.y(), com.z(), rho, path.c_str());
}

// scenes/objects of the first directory from the working directory upwards that has one.
std::string DefaultOutputDirectory() {
  namespace fs = std::filesystem;
  for (fs::path dir = fs::current_path(); ; dir = dir.parent_path()) {
    if (fs::is_directory(dir / "scenes" / "objects")) return (dir / "scenes" / "objects").string();
    if (dir == dir.parent_path()) return "";
  }
}

// make_objects --random N: N random objects and their manifest.csv in `out` (written last, so a
// folder with a manifest holds every object it lists).
int WriteRandomObjects(int count, std::uint64_t seed, const std::string& out) {
  std::vector<ManifestEntry> entries;
  for (int i = 0; i < count; ++i) {
    const RandomObject object = MakeRandomObject(seed, i);
    const MeshPart& part = object.mesh.parts[0];
    if (!IsClosed(part) || !(object.volume > 0.0) || EulerCharacteristic(part) != 2) {
      std::fprintf(stderr, "make_objects: %s: not a closed outward genus-0 surface\n", object.name.c_str());
      return 1;
    }
    const std::string file = object.name + ".obj";
    WriteObj(object.mesh, (std::filesystem::path(out) / file).string(),
             "Generated by tools/make_objects --random N --seed " + std::to_string(seed) +
                 " (N > " + std::to_string(i) + "); do not edit, re-run the tool.\n" + object.name + ": " + object.description +
                 "\nunits: metres, z up; one group: a welded closed surface, genus 0, normals outward");
    ManifestEntry e;
    e.name = object.name;
    e.mesh = file;
    e.mass = std::max(0.001, std::round(kRandomObjectDensity * object.volume * 1e4) / 1e4);
    entries.push_back(e);
  }
  char comment[200];
  std::snprintf(comment, sizeof(comment),
                "Generated by tools/make_objects --random %d --seed %llu; do not edit, re-run the tool.\n"
                "masses: %.0f kg/m^3 x the mesh volume",
                count, static_cast<unsigned long long>(seed), kRandomObjectDensity);
  WriteFileAtomic((std::filesystem::path(out) / "manifest.csv").string(), ManifestText(entries, comment));
  std::fprintf(stderr, "make_objects: %d random objects and manifest.csv in %s\n", count, out.c_str());
  return 0;
}

int Run(int argc, char** argv) {
  std::string out;
  long long random = -1;
  unsigned long long seed = 1;
  const char usage[] = "usage: make_objects [--out DIR] | make_objects --random N --out DIR [--seed S]\n";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    char* end = nullptr;
    if (arg == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (arg == "--random" && i + 1 < argc) {
      random = std::strtoll(argv[++i], &end, 10);
      if (*end != '\0' || random < 1 || random > 1000000) {
        std::fprintf(stderr, "make_objects: --random wants a count 1..1000000, not '%s'\n", argv[i]);
        return 2;
      }
    } else if (arg == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], &end, 10);
      if (*end != '\0' || argv[i][0] == '-' || argv[i][0] == '\0') {
        std::fprintf(stderr, "make_objects: --seed wants a non-negative integer, not '%s'\n", argv[i]);
        return 2;
      }
    } else {
      std::fprintf(stderr, "%s", usage);
      return arg == "--help" || arg == "-h" ? 0 : 2;
    }
  }
  if (random > 0) {
    if (out.empty()) {
      std::fprintf(stderr, "make_objects: --random needs --out DIR\n");
      return 2;
    }
    return WriteRandomObjects(static_cast<int>(random), seed, out);
  }
  if (out.empty()) out = DefaultOutputDirectory();
  if (out.empty()) {
    std::fprintf(stderr, "make_objects: no scenes/objects here or above; pass --out DIR\n");
    return 2;
  }
  for (const GeneratedObject& object : BuildShippedObjects()) {
    const std::string problem = CheckObject(object);
    if (!problem.empty()) {
      std::fprintf(stderr, "make_objects: %s: %s\n", object.name.c_str(), problem.c_str());
      return 1;
    }
    const std::string path = (std::filesystem::path(out) / (object.name + ".obj")).string();
    WriteObj(object.mesh, path, Header(object));
    PrintSummary(object, path);
  }
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("make_objects", [&] { return graspsim::Run(argc, argv); });
}
