#include "objects/random_objects.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "objects/revolve.h"

namespace graspsim {
namespace {

constexpr int kSegments = 24;  // around the axis

// splitmix64: a fixed generator, so the objects are the same with every standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * (Next() >> 11) * (1.0 / 9007199254740992.0); }
  int Integer(int lo, int hi) { return lo + static_cast<int>(Next() % static_cast<std::uint64_t>(hi - lo + 1)); }

 private:
  std::uint64_t state_;
};

// Profiles (objects/revolve.h) in mm, from a point on the axis to a point on the axis, the solid on
// their left (outward along the bottom, up the outside, ..., back to the axis).

void LineTo(double r, double z, int steps, Profile* p) {
  const Eigen::Vector2d from = p->back(), to(r, z);
  for (int s = 1; s <= steps; ++s) p->push_back(from + (to - from) * s / steps);
}

double Round(double x) { return std::round(x * 1e9) / 1e9 + 0.0; }  // 1 nm, no -0

// Revolves `profile` (mm) in kSegments, the cross-section lobed and stretched (RevolveShape),
// into one closed part in metres, rounded to 1 nm.
MeshPart RevolveLobed(const Profile& profile, double lobe, int lobes, double phase, double stretch) {
  MeshPart part;
  Revolve(profile, kSegments, {}, &part, {lobe, lobes, phase, stretch});
  for (Vec3& v : part.vertices) v = Vec3(Round(v.x() * 1e-3), Round(v.y() * 1e-3), Round(v.z() * 1e-3));
  return part;
}

std::string Format(const char* format, double a, double b, double c, double d) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), format, a, b, c, d);
  return buf;
}

}  // namespace

RandomObject MakeRandomObject(std::uint64_t seed, int index) {
  Random rng(seed * 0x100000001b3ull + static_cast<std::uint64_t>(index) * 0x9e3779b97f4a7c15ull + 1);
  rng.Next();
  const int family = rng.Integer(0, 2);
  const double radius = rng.Uniform(25.0, 42.0), height = rng.Uniform(55.0, 130.0);
  Profile p = {{0.0, 0.0}};
  std::string what;
  if (family == 0) {  // cup: an open cavity, the rim a flat ring
    const double wall = rng.Uniform(4.0, 8.0), bottom = rng.Uniform(5.0, 12.0);
    LineTo(radius, 0.0, 2, &p);
    LineTo(radius, height, 6, &p);
    LineTo(radius - wall, height, 1, &p);
    LineTo(radius - wall, bottom, 6, &p);
    LineTo(0.0, bottom, 2, &p);
    what = Format("cup: radius %.1f mm, height %.1f mm, wall %.1f mm, bottom %.1f mm", radius, height, wall, bottom);
  } else if (family == 1) {  // vase: solid, its radius dips to a waist
    const double waist = rng.Uniform(0.45, 0.75), at = rng.Uniform(0.35, 0.65), top = rng.Uniform(0.6, 1.0);
    LineTo(radius, 0.0, 2, &p);
    const int steps = 10;
    for (int s = 1; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      // Piecewise cosine blends: 1 at the bottom, `waist` at height `at`, `top` at the top.
      const double r = t < at ? waist + (1.0 - waist) * 0.5 * (1.0 + std::cos(kPi * t / at))
                              : waist + (top - waist) * 0.5 * (1.0 - std::cos(kPi * (t - at) / (1.0 - at)));
      p.emplace_back(radius * r, height * t);
    }
    LineTo(0.0, height, 2, &p);
    what = Format("vase: radius %.1f mm, height %.1f mm, waist %.2f at %.2f of the height", radius, height, waist, at);
  } else {  // spool: two flanges on a thin core
    const double core = rng.Uniform(0.35, 0.6) * radius, flange = rng.Uniform(0.15, 0.3) * height;
    LineTo(radius, 0.0, 2, &p);
    LineTo(radius, flange, 1, &p);
    LineTo(core, flange, 1, &p);
    LineTo(core, height - flange, 4, &p);
    LineTo(radius, height - flange, 1, &p);
    LineTo(radius, height, 1, &p);
    LineTo(0.0, height, 2, &p);
    what = Format("spool: radius %.1f mm, height %.1f mm, core radius %.1f mm, flanges %.1f mm", radius, height, core,
                  flange);
  }
  const double lobe = rng.Uniform(0.0, 0.12), phase = rng.Uniform(0.0, 2.0 * kPi), stretch = rng.Uniform(0.75, 1.0);
  const int lobes = rng.Integer(3, 5);
  RandomObject object;
  char name[32];
  std::snprintf(name, sizeof(name), "random_%04d", index);
  object.name = name;
  char shape[96];
  std::snprintf(shape, sizeof(shape), "; %d lobes of %.2f, y stretched %.2f", lobes, lobe, stretch);
  object.description = what + shape;
  MeshPart part = RevolveLobed(p, lobe, lobes, phase, stretch);
  part.name = object.name;
  Vec3 first;
  Mat3 second;
  PartMoments(part, &object.volume, &first, &second);
  object.mesh.parts.push_back(std::move(part));
  return object;
}

}  // namespace graspsim
