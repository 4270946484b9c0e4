#include "render/tessellation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace graspsim {
namespace {

// A colour's components clamped to [0, 1] and rounded to 0..255.
void ToBytes(const Color& c, uint8_t out[4]) {
  const double v[4] = {c.r, c.g, c.b, c.a};
  for (int k = 0; k < 4; ++k) {
    out[k] = static_cast<uint8_t>(std::lround(std::clamp(v[k], 0.0, 1.0) * 255.0));
  }
}

// True if the colour's alpha does not round to 255.
bool IsTranslucent(const Color& c) { return c.a < 254.5 / 255.0; }

// Side of a cone (or of a cylinder when r0 == r1) from `base` along `axis` (unit) for `length`,
// radius r0 at the base and r1 at the far end, smooth or with one normal per facet.
void AddConeSide(const Vec3& base, const Vec3& axis, double length, double r0, double r1,
                 int segments, bool smooth, const Color& color, Pass* pass) {
  Vec3 u, v;
  OrthonormalPair(axis, &u, &v);
  auto radial = [&](double a) { return Vec3(std::cos(a) * u + std::sin(a) * v); };
  // Outward normal of a surface whose radius changes by (r1 - r0) over `length`.
  auto normal = [&](double a) {
    return Vec3(length * radial(a) - (r1 - r0) * axis).normalized();
  };
  const Vec3 top = base + length * axis;
  for (int s = 0; s < segments; ++s) {
    const double a0 = 2.0 * kPi * s / segments, a1 = 2.0 * kPi * (s + 1) / segments;
    const double am = 0.5 * (a0 + a1);
    const Vec3 b0 = base + r0 * radial(a0), b1 = base + r0 * radial(a1);
    const Vec3 t0 = top + r1 * radial(a0), t1 = top + r1 * radial(a1);
    const Vec3 n0 = smooth ? normal(a0) : normal(am), n1 = smooth ? normal(a1) : normal(am);
    const Vec3 nm = normal(am);
    if (r0 > 0.0) {
      const Vec3 p[3] = {b0, b1, t1};
      const Vec3 n[3] = {n0, n1, r1 > 0.0 ? n1 : nm};
      pass->AddTriangle(p, n, color);
    }
    if (r1 > 0.0) {
      const Vec3 p[3] = {b0, t1, t0};
      const Vec3 n[3] = {r0 > 0.0 ? n0 : nm, n1, n0};
      pass->AddTriangle(p, n, color);
    }
  }
}

// A flat disc facing `normal` (unit).
void AddDisc(const Vec3& centre, const Vec3& normal, double radius, int segments,
             const Color& color, Pass* pass) {
  Vec3 u, v;
  OrthonormalPair(normal, &u, &v);
  for (int s = 0; s < segments; ++s) {
    const double a0 = 2.0 * kPi * s / segments, a1 = 2.0 * kPi * (s + 1) / segments;
    const Vec3 p[3] = {centre, centre + radius * (std::cos(a0) * u + std::sin(a0) * v),
                       centre + radius * (std::cos(a1) * u + std::sin(a1) * v)};
    const Vec3 n[3] = {normal, normal, normal};
    pass->AddTriangle(p, n, color);
  }
}

}  // namespace

void OrthonormalPair(const Vec3& axis, Vec3* u, Vec3* v) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  *u = axis.cross(helper).normalized();
  *v = axis.cross(*u);
}


void Pass::Clear() {
  opaque.clear();
  translucent.clear();
  for (auto& [width, vertices] : lines) vertices.clear();
}

bool Pass::Empty() const {
  if (!opaque.empty() || !translucent.empty()) return false;
  for (const auto& [width, vertices] : lines) {
    if (!vertices.empty()) return false;
  }
  return true;
}

void Pass::AddTriangle(const Vec3 p[3], const Vec3 n[3], const Color& color) {
  std::vector<Vertex>& out = IsTranslucent(color) ? translucent : opaque;
  for (int k = 0; k < 3; ++k) {
    Vertex v;
    for (int i = 0; i < 3; ++i) {
      v.p[i] = static_cast<float>(p[k][i]);
      v.n[i] = static_cast<float>(n[k][i]);
    }
    ToBytes(color, v.c);
    out.push_back(v);
  }
}

void Pass::AddLine(const Vec3& a, const Vec3& b, const Color& color, double width_px) {
  std::vector<LineVertex>& out = lines[width_px];
  for (const Vec3* p : {&a, &b}) {
    LineVertex v;
    for (int i = 0; i < 3; ++i) v.p[i] = static_cast<float>((*p)[i]);
    ToBytes(color, v.c);
    out.push_back(v);
  }
}

// Adds a posed mesh with flat or crease-limited smooth normals. Smoothing joins corners at the
// same position across parts too, so that a mesh made of convex parts (a mug's wall cut into
// slices) looks as round as one piece; faces where parts touch are far from the crease and
// stay out of it.
void AddMesh(const MeshItem& item, Pass* pass) {
  std::vector<Vec3> world;                // every part's vertices, in the world
  std::vector<Eigen::Vector3i> triangles;  // into `world`
  for (const MeshPart& part : item.mesh.parts) {
    const int base = static_cast<int>(world.size());
    const int nv = static_cast<int>(part.vertices.size());
    for (const Vec3& v : part.vertices) world.push_back(item.pose * v);
    for (const Eigen::Vector3i& tri : part.triangles) {
      for (int k = 0; k < 3; ++k) {
        if (tri[k] < 0 || tri[k] >= nv) {
          throw std::invalid_argument("Render: mesh part '" + part.name +
                                      "' has a triangle index out of range");
        }
      }
      triangles.push_back(tri + Eigen::Vector3i::Constant(base));
    }
  }
  const size_t nt = triangles.size();
  // Area-weighted face normals (cross products) and their unit directions.
  std::vector<Vec3> area_normal(nt), unit_normal(nt);
  for (size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3i& tri = triangles[t];
    area_normal[t] = (world[tri[1]] - world[tri[0]]).cross(world[tri[2]] - world[tri[0]]);
    const double len = area_normal[t].norm();
    unit_normal[t] = len > 0.0 ? Vec3(area_normal[t] / len) : Vec3::UnitZ();
  }
  // Corners at the same position (to 1e-6 of the mesh's size) share one welded vertex.
  std::vector<int> weld(world.size());
  std::vector<std::vector<int>> faces_of_vertex;
  if (item.shading == Shading::kSmooth && !world.empty()) {
    Vec3 lo = world.front(), hi = world.front();
    for (const Vec3& v : world) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const double quantum = std::max((hi - lo).norm(), 1e-9) * 1e-6;
    std::map<std::array<long long, 3>, int> ids;
    for (size_t i = 0; i < world.size(); ++i) {
      const std::array<long long, 3> key = {std::llround((world[i].x() - lo.x()) / quantum),
                                            std::llround((world[i].y() - lo.y()) / quantum),
                                            std::llround((world[i].z() - lo.z()) / quantum)};
      weld[i] = ids.emplace(key, static_cast<int>(ids.size())).first->second;
    }
    faces_of_vertex.resize(ids.size());
    for (size_t t = 0; t < nt; ++t) {
      for (int k = 0; k < 3; ++k) faces_of_vertex[weld[triangles[t][k]]].push_back(static_cast<int>(t));
    }
  }
  const double cos_crease = std::cos(Deg2Rad(item.crease_deg));
  for (size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3i& tri = triangles[t];
    Vec3 p[3], n[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = world[tri[k]];
      n[k] = unit_normal[t];
      if (item.shading == Shading::kSmooth) {
        Vec3 sum = Vec3::Zero();
        for (int f : faces_of_vertex[weld[tri[k]]]) {
          if (unit_normal[f].dot(unit_normal[t]) >= cos_crease) sum += area_normal[f];
        }
        if (sum.norm() > 0.0) n[k] = sum.normalized();
      }
    }
    pass->AddTriangle(p, n, item.color);
  }
}

// A unit sphere as triangles whose vertex normals are their positions.
std::vector<Vec3> UnitSphereTriangles(int segments) {
  const int rings = std::max(3, segments / 2);
  auto point = [&](int ring, int seg) {
    const double theta = kPi * ring / rings, phi = 2.0 * kPi * seg / segments;
    return Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  std::vector<Vec3> tris;
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const Vec3 a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1), d = point(r, s + 1);
      if (r > 0) tris.insert(tris.end(), {a, b, d});
      if (r < rings - 1) tris.insert(tris.end(), {d, b, c});
    }
  }
  return tris;
}

void AddSphere(const Sphere& sphere, const std::vector<Vec3>& unit, Pass* pass) {
  for (size_t i = 0; i + 2 < unit.size(); i += 3) {
    Vec3 p[3], n[3];
    for (int k = 0; k < 3; ++k) {
      n[k] = unit[i + k];
      p[k] = sphere.center + sphere.radius * unit[i + k];
    }
    pass->AddTriangle(p, n, sphere.color);
  }
}

void AddArrow(const Arrow& arrow, int segments, Pass* pass) {
  const double length = arrow.vector.norm();
  if (!(length > 0.0)) return;
  const Vec3 axis = arrow.vector / length;
  const double r = arrow.radius > 0.0 ? arrow.radius : 0.03 * length;
  const double head = std::clamp(arrow.head_fraction, 0.0, 1.0) * length;
  const double shaft = length - head;
  const double head_radius = 2.2 * r;
  if (shaft > 0.0) {
    AddConeSide(arrow.origin, axis, shaft, r, r, segments, true, arrow.color, pass);
    AddDisc(arrow.origin, -axis, r, segments, arrow.color, pass);
  }
  if (head > 0.0) {
    const Vec3 head_base = arrow.origin + shaft * axis;
    AddConeSide(head_base, axis, head, head_radius, 0.0, segments, true, arrow.color, pass);
    AddDisc(head_base, -axis, head_radius, segments, arrow.color, pass);
  }
}

void AddFrictionCone(const FrictionCone& cone, Pass* pass) {
  const double len = cone.axis.norm();
  if (!(len > 0.0) || !(cone.height > 0.0) || cone.segments < 3) return;
  // A linearized cone (few segments) shows its facets; a fine one is smooth.
  const bool smooth = cone.segments > 10;
  AddConeSide(cone.apex, cone.axis / len, cone.height, 0.0, cone.height * cone.mu,
              cone.segments, smooth, cone.color, pass);
}

void AddWireBox(const WireBox& box, Pass* pass) {
  const std::vector<Vec3> c = BoxCorners(box.box, box.pose);
  // Corner i has bit 0 = x max, bit 1 = y max, bit 2 = z max: edges join corners one bit apart.
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (!(i & bit)) pass->AddLine(c[i], c[i | bit], box.color, box.width_px);
    }
  }
}

void BuildPasses(const RenderScene& scene, const std::vector<Vec3>& unit_sphere,
                 int arrow_segments, int supersample, Pass* normal_pass, Pass* top_pass) {
  normal_pass->Clear();
  top_pass->Clear();
  auto pass = [&](bool on_top) { return on_top ? top_pass : normal_pass; };
  for (const MeshItem& item : scene.meshes) AddMesh(item, pass(item.on_top));
  for (const Sphere& s : scene.spheres) AddSphere(s, unit_sphere, pass(s.on_top));
  for (const Arrow& a : scene.arrows) AddArrow(a, arrow_segments, pass(a.on_top));
  for (const FrictionCone& c : scene.cones) AddFrictionCone(c, pass(c.on_top));
  const double ss = supersample;
  for (const Segment& s : scene.segments) {
    pass(s.on_top)->AddLine(s.from, s.to, s.color, s.width_px * ss);
  }
  for (WireBox b : scene.boxes) {
    b.width_px *= ss;
    AddWireBox(b, pass(b.on_top));
  }
}

// Back-to-front order of translucent triangles by the eye-space depth of their centroids.
void SortBackToFront(const Mat4& view, std::vector<Vertex>* vertices, std::vector<Vertex>* scratch) {
  const size_t n = vertices->size() / 3;
  std::vector<std::pair<double, size_t>> order(n);
  for (size_t t = 0; t < n; ++t) {
    double z = 0.0;
    for (int k = 0; k < 3; ++k) {
      const float* p = (*vertices)[3 * t + k].p;
      z += view(2, 0) * p[0] + view(2, 1) * p[1] + view(2, 2) * p[2] + view(2, 3);
    }
    order[t] = {z, t};  // eye z is negative in front of the camera: most negative is farthest
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  scratch->resize(vertices->size());
  for (size_t i = 0; i < n; ++i) {
    std::copy_n(vertices->begin() + 3 * order[i].second, 3, scratch->begin() + 3 * i);
  }
  vertices->swap(*scratch);
}

}  // namespace graspsim
