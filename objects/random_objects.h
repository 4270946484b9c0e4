// Random closed non-convex test objects for corpora (`make_objects --random N`, docs/design.md
// section 18): surfaces of revolution about z, each one welded closed triangle surface of genus 0
// with normals outward, in three families (a cup with an open cavity, a solid vase with a waist,
// a solid spool of two flanges on a thin core), their cross-sections lobed by r(1 + c cos(m a))
// and stretched in y. Deterministic: object i is a function of (seed, i) alone.
#pragma once

#include <cstdint>
#include <string>

#include "core/mesh.h"

namespace graspsim {

struct RandomObject {
  std::string name;         // random_0000, random_0001, ...
  std::string description;  // one line: family and sizes
  Mesh mesh;                // metres, z up, origin on the axis at the bottom; one part
  double volume{0.0};       // m^3
};

// Object `index` of the corpus of `seed`.
RandomObject MakeRandomObject(std::uint64_t seed, int index);

// The density (kg/m^3) the manifest's masses are computed with: mass = density x volume.
constexpr double kRandomObjectDensity = 800.0;

}  // namespace graspsim
