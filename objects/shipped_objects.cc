#include "objects/shipped_objects.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "objects/revolve.h"

namespace graspsim {
namespace {

// Angle of vertex k of a regular n-gon turned by `phase`; k is taken modulo n so that the last
// segment ends on exactly the numbers the first one starts with.
double PolygonAngle(int k, int n, double phase) { return phase + 2.0 * kPi * (k % n) / n; }

// Vertex k of a regular n-gon of circumradius `radius`, in its own plane (u, v).
Eigen::Vector2d PolygonVertex(double radius, int k, int n, double phase) {
  const double a = PolygonAngle(k, n, phase);
  return {radius * Cos(a), radius * Sin(a)};
}

// A cross-section of a surface of revolution: height along the axis and circumradii.
struct Station {
  double axial;
  double inner;  // 0 for a solid section
  double outer;
};

// Maps (u, v) in a cross-section plane and the axial coordinate to object coordinates.
using AxisFrame = Vec3 (*)(const Eigen::Vector2d& uv, double axial, const Vec3& origin);

Vec3 AxisZ(const Eigen::Vector2d& uv, double axial, const Vec3& origin) {
  return origin + Vec3(uv.x(), uv.y(), axial);
}
// Axis along y, sections in the xz plane (u = x, v = z).
Vec3 AxisY(const Eigen::Vector2d& uv, double axial, const Vec3& origin) {
  return origin + Vec3(uv.x(), axial, uv.y());
}
// Axis along x, sections in the yz plane (u = y, v = z).
Vec3 AxisX(const Eigen::Vector2d& uv, double axial, const Vec3& origin) {
  return origin + Vec3(axial, uv.x(), uv.y());
}

// Segment k of n of a hollow n-gon wall between two stations: a convex hexahedron with planar
// faces (inner and outer trapezoids, two radial quadrilaterals, two end trapezoids).
std::vector<Vec3> WallSegmentPoints(const Station& a, const Station& b, int k, int n, double phase,
                                    AxisFrame frame, const Vec3& origin) {
  std::vector<Vec3> points;
  for (const Station& s : {a, b}) {
    for (double r : {s.inner, s.outer}) {
      for (int j : {k, k + 1}) points.push_back(frame(PolygonVertex(r, j, n, phase), s.axial, origin));
    }
  }
  return points;
}

// A solid n-gon frustum between two stations (their outer radii).
std::vector<Vec3> FrustumPoints(const Station& a, const Station& b, int n, double phase,
                                AxisFrame frame, const Vec3& origin) {
  std::vector<Vec3> points;
  for (const Station& s : {a, b}) {
    for (int j = 0; j < n; ++j) points.push_back(frame(PolygonVertex(s.outer, j, n, phase), s.axial, origin));
  }
  return points;
}

std::string Numbered(const std::string& prefix, int k) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "_%02d", k);
  return prefix + buffer;
}

void AddPart(const std::string& name, const std::vector<Vec3>& points, Mesh* mesh) {
  mesh->parts.push_back(ConvexHullPart(points, name));
}

// n wall segments between two stations, named prefix_00, prefix_01, ...
void AddWall(const std::string& prefix, const Station& a, const Station& b, int n, double phase,
             AxisFrame frame, const Vec3& origin, Mesh* mesh) {
  for (int k = 0; k < n; ++k) {
    AddPart(Numbered(prefix, k), WallSegmentPoints(a, b, k, n, phase, frame, origin), mesh);
  }
}

// ---- mug ----

// Half-ring handle in the xz plane centred on the body's +x face at height `centre_z`, from
// straight down (-90 deg) to straight up (+90 deg): each end face lies in the plane x = face_x.
void AddMugHandle(double face_x, double centre_z, double inner, double outer, double half_width,
                  int segments, Mesh* mesh) {
  for (int j = 0; j < segments; ++j) {
    std::vector<Vec3> points;
    for (int end : {j, j + 1}) {
      const double a = -0.5 * kPi + kPi * end / segments;
      for (double r : {inner, outer}) {
        for (double y : {-half_width, half_width}) {
          points.emplace_back(face_x + r * Cos(a), y, centre_z + r * Sin(a));
        }
      }
    }
    AddPart(Numbered("handle", j), points, mesh);
  }
}

Mesh BuildMug() {
  const int n = 24;
  const double phase = kPi / n;                  // a face, not a vertex, centred on +x
  const double apothem_to_radius = 1.0 / std::cos(kPi / n);
  const double outer = 50.0 * apothem_to_radius;  // faces 50 mm from the axis: 100 mm across
  const double inner = 44.0 * apothem_to_radius;  // 6 mm wall
  const double bottom = 8.0, height = 105.0;
  Mesh mesh;
  AddPart("bottom", FrustumPoints({0, 0, outer}, {bottom, 0, outer}, n, phase, AxisZ, Vec3::Zero()),
          &mesh);
  AddWall("wall", {bottom, inner, outer}, {height, inner, outer}, n, phase, AxisZ, Vec3::Zero(),
          &mesh);
  // The +x face spans |y| <= outer sin(pi/n) = 6.6 mm; the 12 mm handle sits within it and
  // reaches x = 50 + 33 = 83 mm, 133 mm from the body's -x face.
  AddMugHandle(50.0, 55.0, 23.0, 33.0, 6.0, 8, &mesh);
  return mesh;
}

// ---- glass ----

Mesh BuildGlass() {
  const int n = 28;
  const double height = 184.0, base = 15.0, wall = 4.0;
  const double bottom_radius = 38.0, top_radius = 52.0;
  auto outer = [&](double z) { return bottom_radius + (top_radius - bottom_radius) * z / height; };
  Mesh mesh;
  AddPart("base", FrustumPoints({0, 0, outer(0)}, {base, 0, outer(base)}, n, 0.0, AxisZ, Vec3::Zero()),
          &mesh);
  AddWall("wall", {base, outer(base) - wall, outer(base)}, {height, top_radius - wall, top_radius},
          n, 0.0, AxisZ, Vec3::Zero(), &mesh);
  return mesh;
}

// ---- flask ----

Mesh BuildFlask() {
  const int n_body = 32, n_neck = 24;
  const double glass = 4.0;
  const double body_radius = 68.0, neck_radius = 21.0, lip_radius = 24.0;
  const double bottom = 5.0, heel_top = 20.0, cone_top = 150.0, neck_top = 200.0, height = 207.0;
  // The cone's wall is `glass` thick along its normal: horizontally glass / cos(half angle).
  const double half_angle = std::atan((body_radius - neck_radius) / (cone_top - heel_top));
  const double cone_wall = glass / std::cos(half_angle);
  const double neck_inner = neck_radius - glass;
  const Vec3 o = Vec3::Zero();
  Mesh mesh;
  AddPart("bottom", FrustumPoints({0, 0, body_radius}, {bottom, 0, body_radius}, n_body, 0.0, AxisZ, o),
          &mesh);
  const Station heel_low{bottom, body_radius - cone_wall, body_radius};
  const Station heel_high{heel_top, body_radius - cone_wall, body_radius};
  const Station cone_high{cone_top, neck_radius - cone_wall, neck_radius};
  AddWall("heel", heel_low, heel_high, n_body, 0.0, AxisZ, o, &mesh);
  AddWall("cone", heel_high, cone_high, n_body, 0.0, AxisZ, o, &mesh);
  AddWall("neck", {cone_top, neck_inner, neck_radius}, {neck_top, neck_inner, neck_radius}, n_neck,
          0.0, AxisZ, o, &mesh);
  AddWall("lip", {neck_top, neck_inner, lip_radius}, {height, neck_inner, lip_radius}, n_neck, 0.0,
          AxisZ, o, &mesh);
  return mesh;
}

// ---- phone ----

Mesh BuildPhone() {
  const double depth = 57.0, height = 203.0, cup_radius = 26.0;
  const double handle_half_width = 18.0, chamfer = 5.0;
  const double back = 0.5 * depth;  // handle x in [0, back], cups x in [-back, 0]
  Mesh mesh;
  // Cups: 24-gon prisms along x, vertices at quarter turns, so 52 mm in y and z.
  const int n = 24;
  for (const auto& [name, centre_z] : {std::pair<const char*, double>{"mouthpiece", cup_radius},
                                       std::pair<const char*, double>{"earpiece", height - cup_radius}}) {
    AddPart(name, FrustumPoints({-back, 0, cup_radius}, {0.0, 0, cup_radius}, n, 0.0, AxisX,
                                Vec3(0, 0, centre_z)), &mesh);
  }
  // Handle: an octagon (a rectangle with chamfered corners) in the xy plane, extruded along z.
  const double w = handle_half_width, c = chamfer;
  const Eigen::Vector2d section[8] = {{0, -w + c}, {c, -w}, {back - c, -w}, {back, -w + c},
                                      {back, w - c}, {back - c, w}, {c, w}, {0, w - c}};
  std::vector<Vec3> points;
  for (double z : {0.0, height}) {
    for (const Eigen::Vector2d& p : section) points.emplace_back(p.x(), p.y(), z);
  }
  AddPart("handle", points, &mesh);
  return mesh;
}

// ---- airplane ----

// A flat slab (wing, tail plane or fin) from a root quadrilateral lying on a fuselage face to a
// tip rectangle: the hull of the four root and four tip corners.
void AddSlab(const std::string& name, const std::vector<Vec3>& root, const std::vector<Vec3>& tip,
             Mesh* mesh) {
  std::vector<Vec3> points = root;
  points.insert(points.end(), tip.begin(), tip.end());
  AddPart(name, points, mesh);
}

struct Fuselage {
  int n{24};
  double phase{kPi / 24};  // faces centred below, above and on both sides
  double radius{30.0};     // circumradius of the main section
  double centre_z{0.0};    // axis height: the bottom face at z = 0
  double tail_start{-110.0}, tail_end{-179.0}, tail_radius{12.0};
  double RadiusAt(double y) const {  // along the tail cone, linear; elsewhere `radius`
    if (y >= tail_start) return radius;
    return radius + (tail_radius - radius) * (y - tail_start) / (tail_end - tail_start);
  }
  double Apothem(double y) const { return RadiusAt(y) * std::cos(kPi / n); }
  double FaceHalfWidth(double y) const { return RadiusAt(y) * std::sin(kPi / n); }
};

void AddFuselage(const Fuselage& f, double nose_start, double nose_end, Mesh* mesh) {
  const Vec3 axis(0, 0, f.centre_z);
  // Nose: elliptical profile r = R sqrt(1 - s^2), s in [0, 1] along the nose, blunt 6 mm tip.
  const double stations[] = {0.0, 0.4, 0.7, 0.9, 1.0};
  for (int i = 0; i + 1 < 5; ++i) {
    auto station = [&](double s) {
      const double r = std::max(f.radius * std::sqrt(1.0 - s * s), 6.0);
      return Station{nose_start + s * (nose_end - nose_start), 0.0, r};
    };
    AddPart(Numbered("nose", i),
            FrustumPoints(station(stations[i]), station(stations[i + 1]), f.n, f.phase, AxisY, axis),
            mesh);
  }
  AddPart("fuselage", FrustumPoints({f.tail_start, 0, f.radius}, {nose_start, 0, f.radius}, f.n,
                                    f.phase, AxisY, axis), mesh);
  AddPart("tail_cone", FrustumPoints({f.tail_end, 0, f.tail_radius}, {f.tail_start, 0, f.radius},
                                     f.n, f.phase, AxisY, axis), mesh);
}

// Root corners on the fuselage's side face (x = +-apothem) between y0 and y1, full face height.
std::vector<Vec3> SideRoot(const Fuselage& f, double side, double y0, double y1) {
  std::vector<Vec3> root;
  for (double y : {y0, y1}) {
    for (double dz : {-1.0, 1.0}) {
      root.emplace_back(side * f.Apothem(y), y, f.centre_z + dz * f.FaceHalfWidth(y));
    }
  }
  return root;
}

// Tip rectangle in the plane x = tip_x, chord y0..y1, thickness 2 half_thickness about the axis.
std::vector<Vec3> SideTip(const Fuselage& f, double tip_x, double y0, double y1, double half_thickness) {
  std::vector<Vec3> tip;
  for (double y : {y0, y1}) {
    for (double dz : {-1.0, 1.0}) tip.emplace_back(tip_x, y, f.centre_z + dz * half_thickness);
  }
  return tip;
}

Mesh BuildPlane() {
  const double span = 431.0, length = 358.0, height = 114.0;
  Fuselage f;
  f.centre_z = f.Apothem(0.0);
  Mesh mesh;
  AddFuselage(f, 139.0, 0.5 * length, &mesh);
  // Wings: root chord y in [-40, 60] on the side faces, tip chord [-35, 5] at x = +-span/2.
  for (double side : {1.0, -1.0}) {
    AddSlab(side > 0 ? "wing_right" : "wing_left", SideRoot(f, side, -40.0, 60.0),
            SideTip(f, side * 0.5 * span, -35.0, 5.0, 2.0), &mesh);
  }
  // Tail planes on the tail cone's side faces, 170 mm span.
  for (double side : {1.0, -1.0}) {
    AddSlab(side > 0 ? "tailplane_right" : "tailplane_left", SideRoot(f, side, -170.0, -120.0),
            SideTip(f, side * 85.0, -175.0, -155.0, 1.5), &mesh);
  }
  // Fin on the tail cone's top face, up to the object's full height.
  std::vector<Vec3> root, tip;
  for (double y : {-175.0, -115.0}) {
    for (double side : {-1.0, 1.0}) {
      root.emplace_back(side * f.FaceHalfWidth(y), y, f.centre_z + f.Apothem(y));
    }
  }
  for (double y : {-178.0, -155.0}) {
    for (double side : {-1.0, 1.0}) tip.emplace_back(side * 1.5, y, height);
  }
  AddSlab("fin", root, tip, &mesh);
  return mesh;
}

// ---- single-surface objects ----
//
// Each is one welded triangle surface (one group): vertices are shared by index, every edge lies
// in exactly two triangles that run along it in opposite directions, normals point outward.

// Appends `segments` equal steps from the profile's last point to `to` (which ends exactly there).
void LineTo(const Eigen::Vector2d& to, int segments, Profile* profile) {
  const Eigen::Vector2d from = profile->back();
  for (int s = 1; s < segments; ++s) profile->push_back(from + (to - from) * s / segments);
  profile->push_back(to);
}

// Appends an arc about `centre` from the angle `from` (the profile's last point) to `to`.
void ArcTo(const Eigen::Vector2d& centre, double radius, double from, double to, int segments,
           Profile* profile) {
  for (int s = 1; s <= segments; ++s) {
    const double a = from + (to - from) * s / segments;
    profile->push_back(centre + radius * Eigen::Vector2d(Cos(a), Sin(a)));
  }
}

// Index of the profile point equal to `point` (built with LineTo, so compared exactly).
int ProfileIndex(const Profile& profile, const Eigen::Vector2d& point) {
  for (size_t i = 0; i < profile.size(); ++i) {
    if (profile[i] == point) return static_cast<int>(i);
  }
  throw std::logic_error("profile point (" + std::to_string(point.x()) + ", " +
                         std::to_string(point.y()) + ") missing");
}

void AddQuad(int a, int b, int c, int d, MeshPart* part) {  // a b c d counter-clockwise outside
  part->triangles.emplace_back(a, b, c);
  part->triangles.emplace_back(a, c, d);
}

// Removes vertices no triangle uses, keeping the order of the others.
void DropUnusedVertices(MeshPart* part) {
  std::vector<int> index(part->vertices.size(), -1);
  for (const Eigen::Vector3i& t : part->triangles) {
    for (int k = 0; k < 3; ++k) index[t[k]] = 0;
  }
  std::vector<Vec3> kept;
  for (size_t v = 0; v < part->vertices.size(); ++v) {
    if (index[v] < 0) continue;
    index[v] = static_cast<int>(kept.size());
    kept.push_back(part->vertices[v]);
  }
  for (Eigen::Vector3i& t : part->triangles) {
    for (int k = 0; k < 3; ++k) t[k] = index[t[k]];
  }
  part->vertices = std::move(kept);
}

Mesh SurfaceMesh(const std::string& name, MeshPart part) {
  part.name = name;
  DropUnusedVertices(&part);
  Mesh mesh;
  mesh.parts.push_back(std::move(part));
  return mesh;
}

constexpr int kSurfaceSegments = 48;  // around the axis: 7.5 deg steps, vertices at quarter turns

// Cup: outer radius 40, height 100, 5 mm wall, 8 mm bottom, rim a half circle of radius 2.5
// joining the walls (its top at z = 100). Profile: 3 + 12 + 6 + 11 + 3 = 35 steps.
Mesh BuildCupSurface() {
  Profile p = {{0.0, 0.0}};
  LineTo({40.0, 0.0}, 3, &p);                      // outer bottom
  LineTo({40.0, 97.5}, 12, &p);                    // outer wall
  ArcTo({37.5, 97.5}, 2.5, 0.0, kPi, 6, &p);       // rim
  LineTo({35.0, 8.0}, 11, &p);                     // inner wall
  LineTo({0.0, 8.0}, 3, &p);                       // inner bottom
  MeshPart part;
  Revolve(p, kSurfaceSegments, {}, &part);
  return SurfaceMesh("cup_surface", std::move(part));
}

// Mug: the body of `mug` revolved (outer radius 50, height 105, 6 mm wall, 8 mm bottom, rim a
// half circle of radius 3), and a handle tube on +x of square section, 10 mm in the handle's
// plane (xz) by 2 * 50 sin(7.5 deg) = 13.05 mm in y, 8 vertices around (corners and side
// midpoints). Its centre line runs from the wall at z = 30 straight out to x = 53, around a
// half circle of radius 25 about (x, z) = (53, 55) in 16 steps, and straight back into the wall
// at z = 80; the outer face reaches x = 53 + 25 + 5 = 83. Each end ring is the boundary of a
// hole of 2 x 2 wall quads (angles -7.5..7.5 deg, z 25..35 and 75..85): one genus-1 surface.
Mesh BuildMugSurface() {
  const int n = kSurfaceSegments;
  const double radius = 50.0;
  Profile p = {{0.0, 0.0}};
  LineTo({radius, 0.0}, 3, &p);  // outer bottom
  // Outer wall, with rows at the handle's holes: z 25, 30, 35 and 75, 80, 85.
  LineTo({radius, 25.0}, 3, &p);
  LineTo({radius, 30.0}, 1, &p);
  LineTo({radius, 35.0}, 1, &p);
  LineTo({radius, 75.0}, 5, &p);
  LineTo({radius, 80.0}, 1, &p);
  LineTo({radius, 85.0}, 1, &p);
  LineTo({radius, 102.0}, 2, &p);
  ArcTo({47.0, 102.0}, 3.0, 0.0, kPi, 6, &p);  // rim
  LineTo({44.0, 8.0}, 11, &p);                 // inner wall
  LineTo({0.0, 8.0}, 3, &p);                   // inner bottom
  auto row = [&](double z) { return ProfileIndex(p, {radius, z}); };
  std::vector<std::pair<int, int>> holes;
  for (double z : {25.0, 30.0, 75.0, 80.0}) {
    for (int k : {n - 1, 0}) holes.emplace_back(row(z), k);
  }
  MeshPart part;
  const std::vector<std::vector<int>> ring = Revolve(p, n, holes, &part);

  // The tube's section, counter-clockwise seen against the direction of travel: (a, b) in units
  // of the half sizes, a along the outward radius of the handle's half circle, b along y.
  const int section[8][2] = {{1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}};
  const double half_a = 5.0;
  const double half_b = radius * Sin(PolygonAngle(1, n, 0.0));  // y of the wall's vertex k = 1
  const double stub_x = 53.0, centre_z = 55.0, bend = 25.0;
  const int steps = 16;
  std::vector<std::vector<int>> tube;
  // The lower end ring on the wall: the radius of the half circle points down there (z = 30 - a).
  const int lower[3] = {row(35.0), row(30.0), row(25.0)}, upper[3] = {row(75.0), row(80.0), row(85.0)};
  auto wall_ring = [&](const int* rows) {
    std::vector<int> r;
    for (const auto& s : section) r.push_back(ring[rows[s[0] + 1]][(n + s[1]) % n]);
    return r;
  };
  tube.push_back(wall_ring(lower));
  for (int j = 0; j <= steps; ++j) {
    const double phi = kPi * (static_cast<double>(j) / steps - 0.5);
    std::vector<int> r;
    for (const auto& s : section) {
      const double reach = bend + s[0] * half_a;
      part.vertices.emplace_back(stub_x + reach * Cos(phi), s[1] * half_b, centre_z + reach * Sin(phi));
      r.push_back(static_cast<int>(part.vertices.size()) - 1);
    }
    tube.push_back(r);
  }
  tube.push_back(wall_ring(upper));  // the radius points up there (z = 80 + a)
  for (size_t l = 0; l + 1 < tube.size(); ++l) {
    for (int s = 0; s < 8; ++s) {
      AddQuad(tube[l][s], tube[l][(s + 1) % 8], tube[l + 1][(s + 1) % 8], tube[l + 1][s], &part);
    }
  }
  return SurfaceMesh("mug_surface", std::move(part));
}

// Bottle: 70 mm across, 215 mm tall, 4 mm wall (measured across, also on the shoulder), 6 mm
// bottom: body to z = 150, a conical shoulder to a 26 mm neck at z = 185, the neck to z = 213
// and a rim of radius 2 (top at z = 215) around an 18 mm mouth open into the cavity.
// Profile: 3 + 10 + 4 + 3 + 4 + 3 + 4 + 10 + 3 = 44 steps.
Mesh BuildBottleSurface() {
  Profile p = {{0.0, 0.0}};
  LineTo({35.0, 0.0}, 3, &p);                  // outer bottom
  LineTo({35.0, 150.0}, 10, &p);               // outer body
  LineTo({13.0, 185.0}, 4, &p);                // outer shoulder
  LineTo({13.0, 213.0}, 3, &p);                // outer neck
  ArcTo({11.0, 213.0}, 2.0, 0.0, kPi, 4, &p);  // rim
  LineTo({9.0, 185.0}, 3, &p);                 // inner neck
  LineTo({31.0, 150.0}, 4, &p);                // inner shoulder
  LineTo({31.0, 6.0}, 10, &p);                 // inner body
  LineTo({0.0, 6.0}, 3, &p);                   // inner bottom
  MeshPart part;
  Revolve(p, kSurfaceSegments, {}, &part);
  return SurfaceMesh("bottle_surface", std::move(part));
}

// ---- generation, checks and output ----

// Rounds coordinates to 1 nm, which keeps the files short (0.052, not 0.052000000000000005).
// Vertices shared by touching parts are equal doubles, so they stay equal; the shift is far
// below the 1e-6 m convexity tolerance and below assimp's single-precision reading (~1e-8 m).
void RoundToNanometres(Mesh* mesh) {
  for (MeshPart& part : mesh->parts) {
    for (Vec3& v : part.vertices) {
      for (int k = 0; k < 3; ++k) v[k] = std::round(v[k] * 1e9) / 1e9 + 0.0;  // + 0.0: no -0
    }
  }
}

// A surface object: one closed, consistently oriented part of the given genus with positive
// volume (normals outward), the box as required (0.1 mm). Returns the first problem, or "".
std::string CheckSurface(const GeneratedObject& object) {
  if (object.mesh.parts.size() != 1) return "not one part";
  const MeshPart& part = object.mesh.parts[0];
  if (!IsClosed(part)) return "surface is not closed and consistently oriented";
  if (EulerCharacteristic(part) != 2 - 2 * object.genus) return "Euler characteristic is not 2 - 2 genus";
  double volume;
  Vec3 first;
  Mat3 second;
  PartMoments(part, &volume, &first, &second);
  if (!(volume > 0.0)) return "normals do not point outward";
  const Vec3 size_mm = ComputeBoundingBox(object.mesh).Size() / kMetresPerMm;
  if ((size_mm - object.size_mm).cwiseAbs().maxCoeff() > 0.1) return "bounding box off by > 0.1 mm";
  return "";
}

}  // namespace

std::vector<GeneratedObject> BuildShippedObjects() {
  std::vector<GeneratedObject> objects = {
      {"mug", "mug: hollow cup (24 segments, 6 mm wall, 8 mm bottom), half-ring handle on +x;\n"
       "origin on the cup's axis at the bottom",
       Vec3(133, 100, 105), 0.200, BuildMug()},
      {"glass", "glass: hollow tumbler tapering from 76 to 104 mm across (28 segments, 4 mm wall,\n"
       "solid 15 mm base); origin on its axis at the bottom",
       Vec3(104, 104, 184), 0.200, BuildGlass()},
      {"flask", "flask: hollow Erlenmeyer flask, 4 mm wall: bottom, heel and cone (32 segments), 42 mm neck\n"
       "and 48 mm lip (24 segments); origin on its axis at the bottom",
       Vec3(136, 136, 207), 0.300, BuildFlask()},
      {"phone", "phone: solid handset standing on its mouthpiece: chamfered handle at +x, round ear- and\n"
       "mouthpiece cups facing -x; origin at the bottom centre",
       Vec3(57, 52, 203), 0.500, BuildPhone()},
      {"plane", "plane: solid toy airplane on its belly, nose +y, wings along x: 60 mm fuselage (24-gon),\n"
       "nose, tail cone, wings, tail planes and fin; origin at the bottom centre",
       Vec3(431, 358, 114), 0.750, BuildPlane()},
      {"cup_surface", "cup_surface: thick-walled cup with a cavity, revolved in 48 segments: outer radius 40 mm,\n"
       "height 100 mm, 5 mm wall, 8 mm bottom, rim a half circle of radius 2.5 mm;\n"
       "origin on its axis at the bottom",
       Vec3(80, 80, 100), 0.200, BuildCupSurface(), 0},
      {"mug_surface", "mug_surface: the mug as one surface: body revolved in 48 segments (outer radius 50 mm,\n"
       "height 105 mm, 6 mm wall, 8 mm bottom, rim a half circle of radius 3 mm) and a handle tube on +x\n"
       "(square section 10 x 13.05 mm, centre line from the wall at z = 30 mm out to x = 53 mm, a half\n"
       "circle of radius 25 mm about (x, z) = (53, 55) mm, back into the wall at z = 80 mm) whose ends\n"
       "are stitched into two holes in the outer wall; origin on the body's axis at the bottom",
       Vec3(133, 100, 105), 0.200, BuildMugSurface(), 1},
      {"bottle_surface", "bottle_surface: bottle revolved in 48 segments: 70 mm across, 4 mm wall, 6 mm bottom,\n"
       "body to z = 150 mm, conical shoulder to a 26 mm neck at z = 185 mm, neck to z = 213 mm,\n"
       "rim a half circle of radius 2 mm around an 18 mm mouth open into the cavity;\n"
       "origin on its axis at the bottom",
       Vec3(70, 70, 215), 0.300, BuildBottleSurface(), 0},
  };
  for (GeneratedObject& object : objects) {
    TransformMesh(Pose::Identity(), kMetresPerMm, &object.mesh);
    RoundToNanometres(&object.mesh);
  }
  return objects;
}

// V - E + F of a closed part (each edge in two triangles: E = 3 F / 2).
int EulerCharacteristic(const MeshPart& part) {
  return static_cast<int>(part.vertices.size()) - 3 * static_cast<int>(part.triangles.size()) / 2 +
         static_cast<int>(part.triangles.size());
}

// Every part closed and convex, the box as required (2 mm): returns the first problem, or "".
std::string CheckObject(const GeneratedObject& object) {
  if (object.genus >= 0) return CheckSurface(object);
  for (const MeshPart& part : object.mesh.parts) {
    if (!IsClosed(part)) return "part " + part.name + " is not closed";
    if (!IsConvex(part)) return "part " + part.name + " is not convex";
  }
  const Vec3 size_mm = ComputeBoundingBox(object.mesh).Size() / kMetresPerMm;
  if ((size_mm - object.size_mm).cwiseAbs().maxCoeff() > 2.0) return "bounding box off by > 2 mm";
  return "";
}

}  // namespace graspsim
