// The shipped test objects (`make_objects`, docs/design.md section 4): the paper's five objects
// (mug, glass, flask, phone, toy airplane) as closed convex parts, and three non-convex objects
// as single welded surfaces (cup_surface, mug_surface, bottle_surface). Sizes and modelling
// choices are described in tools/make_objects.cpp, which writes them to scenes/objects/.
#pragma once

#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/types.h"

namespace graspsim {

// Dimensions in the generators are millimetres; meshes are scaled to metres when built.
constexpr double kMetresPerMm = 0.001;

struct GeneratedObject {
  std::string name;
  std::string description;  // lines for the file header
  Vec3 size_mm;             // bounding box of docs/design.md section 4
  double mass_kg{0.0};      // mass of docs/design.md section 4 (scene files repeat it)
  Mesh mesh;                // in metres once built
  int genus{-1};            // -1: closed convex parts; >= 0: one welded closed surface of this genus
};

// Every shipped object, in metres, rounded to nanometres; deterministic.
std::vector<GeneratedObject> BuildShippedObjects();

// V - E + F of a closed part (each edge in two triangles: E = 3 F / 2).
int EulerCharacteristic(const MeshPart& part);

// The first problem of a generated object (parts not closed or not convex, a surface of the
// wrong genus or inside out, a bounding box off its size), or "".
std::string CheckObject(const GeneratedObject& object);

}  // namespace graspsim
