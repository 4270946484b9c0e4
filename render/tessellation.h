// The CPU side of a picture: RenderScene items turned into triangle and line vertex lists
// (world coordinates, 8-bit colours), and the back-to-front order of translucent triangles.
// Internal to render/: the Renderer draws these lists with OpenGL; no GL here.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "core/types.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/render_scene.h"

namespace graspsim {

// A lit triangle corner: position, unit normal, RGBA colour.
struct Vertex {
  float p[3];
  float n[3];
  uint8_t c[4];
};

// An unlit line end: position, RGBA colour.
struct LineVertex {
  float p[3];
  uint8_t c[4];
};

// Triangles and lines of one drawing pass (the normal pass or the on-top pass).
struct Pass {
  std::vector<Vertex> opaque;       // three vertices per triangle
  std::vector<Vertex> translucent;  // alpha < 1, three vertices per triangle
  std::map<double, std::vector<LineVertex>> lines;  // by width (px), two vertices per line

  // Empties every list (their storage is kept for the next picture).
  void Clear();
  // True if the pass has no triangle and no line.
  bool Empty() const;
  // Appends a triangle to the opaque or the translucent list, by the colour's alpha.
  void AddTriangle(const Vec3 p[3], const Vec3 n[3], const Color& color);
  // Appends a line `width_px` pixels wide (of the picture as drawn).
  void AddLine(const Vec3& a, const Vec3& b, const Color& color, double width_px);
};

// Unit vectors orthogonal to `axis` (unit) and to each other.
void OrthonormalPair(const Vec3& axis, Vec3* u, Vec3* v);
// Adds a posed mesh with flat or crease-limited smooth normals (smoothing joins parts).
void AddMesh(const MeshItem& item, Pass* pass);
// A unit sphere as triangles (three points each) whose vertex normals are their positions.
std::vector<Vec3> UnitSphereTriangles(int segments);
// Adds `sphere` as `unit` (from UnitSphereTriangles) scaled and moved.
void AddSphere(const Sphere& sphere, const std::vector<Vec3>& unit, Pass* pass);
// Adds an arrow: a capped cylinder shaft and a capped cone head; nothing for a zero vector.
void AddArrow(const Arrow& arrow, int segments, Pass* pass);
// Adds the side of a friction cone: facets shown up to 10 segments, smooth above.
void AddFrictionCone(const FrictionCone& cone, Pass* pass);
// Adds the 12 edges of a box as lines.
void AddWireBox(const WireBox& box, Pass* pass);
// Fills both passes (cleared first) from `scene`; line widths are multiplied by `supersample`.
void BuildPasses(const RenderScene& scene, const std::vector<Vec3>& unit_sphere,
                 int arrow_segments, int supersample, Pass* normal_pass, Pass* top_pass);
// Sorts triangles back to front by the eye-space depth of their centroids (`scratch`: storage).
void SortBackToFront(const Mat4& view, std::vector<Vertex>* vertices,
                     std::vector<Vertex>* scratch);

}  // namespace graspsim
