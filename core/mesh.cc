#include "core/mesh.h"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "core/error.h"

namespace graspsim {

int Mesh::NumVertices() const {
  int n = 0;
  for (const MeshPart& part : parts) n += static_cast<int>(part.vertices.size());
  return n;
}

int Mesh::NumTriangles() const {
  int n = 0;
  for (const MeshPart& part : parts) n += static_cast<int>(part.triangles.size());
  return n;
}

namespace {

BoundingBox EmptyBox() {
  BoundingBox box;
  box.min = Vec3::Constant(std::numeric_limits<double>::infinity());
  box.max = Vec3::Constant(-std::numeric_limits<double>::infinity());
  return box;
}

void GrowBox(const MeshPart& part, BoundingBox* box) {
  for (const Vec3& v : part.vertices) {
    box->min = box->min.cwiseMin(v);
    box->max = box->max.cwiseMax(v);
  }
}

// An empty mesh has the zero box at the origin rather than an inverted one.
BoundingBox ZeroIfEmpty(const BoundingBox& box) {
  return box.min.x() <= box.max.x() ? box : BoundingBox{};
}

bool IndicesValid(const MeshPart& part) {
  const int n = static_cast<int>(part.vertices.size());
  for (const Eigen::Vector3i& t : part.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n) return false;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return false;
  }
  return true;
}

// Twice the area vector of triangle t (its normal times twice its area).
Vec3 AreaVector(const MeshPart& part, const Eigen::Vector3i& t) {
  const Vec3& a = part.vertices[t[0]];
  return (part.vertices[t[1]] - a).cross(part.vertices[t[2]] - a);
}

}  // namespace

BoundingBox ComputeBoundingBox(const MeshPart& part) {
  BoundingBox box = EmptyBox();
  GrowBox(part, &box);
  return ZeroIfEmpty(box);
}

BoundingBox ComputeBoundingBox(const Mesh& mesh) {
  BoundingBox box = EmptyBox();
  for (const MeshPart& part : mesh.parts) GrowBox(part, &box);
  return ZeroIfEmpty(box);
}

bool IsClosed(const MeshPart& part) {
  if (part.triangles.empty() || !IndicesValid(part)) return false;
  // Each directed edge must occur once, and its reverse once: then every undirected edge is
  // shared by exactly two triangles that traverse it in opposite directions.
  std::map<std::pair<int, int>, int> directed;
  for (const Eigen::Vector3i& t : part.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (++directed[{t[k], t[(k + 1) % 3]}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first}) == 0) return false;
  }
  return true;
}

bool IsConvex(const MeshPart& part, double tolerance) {
  if (part.triangles.empty() || !IndicesValid(part)) return false;
  const double size = ComputeBoundingBox(part).Size().norm();
  const double min_double_area = 1e-12 * size * size;
  for (const Eigen::Vector3i& t : part.triangles) {
    const Vec3 n = AreaVector(part, t);
    const double norm = n.norm();
    if (norm <= min_double_area) continue;  // sliver: its plane is not well defined
    const Vec3 unit = n / norm;
    const Vec3& a = part.vertices[t[0]];
    for (const Vec3& v : part.vertices) {
      if (unit.dot(v - a) > tolerance) return false;
    }
  }
  return true;
}

// Each triangle (a, b, c) with the reference point r spans a tetrahedron of signed volume
// V = (a-r).((b-r)x(c-r))/6, whose moments about r are V (a+b+c)/4 and
// V/20 (a a^T + b b^T + c c^T + s s^T), s = a+b+c (all relative to r; the canonical tetrahedron
// has int x^2 = 1/60, int xy = 1/120). By the divergence theorem their sum over a closed,
// outward-oriented surface is the solid's moment (the tetrahedron formulas of F. Tonon,
// J. Math. Stat. 1(1), 2004, in matrix form).
// The moments are accumulated about the part's first vertex for accuracy, then shifted to the origin.
void PartMoments(const MeshPart& part, double* volume, Vec3* first, Mat3* second) {
  double v_sum = 0.0;
  Vec3 f_sum = Vec3::Zero();
  Mat3 s_sum = Mat3::Zero();
  const Vec3 r = part.vertices.empty() ? Vec3::Zero() : part.vertices.front();
  for (const Eigen::Vector3i& t : part.triangles) {
    const Vec3 a = part.vertices[t[0]] - r;
    const Vec3 b = part.vertices[t[1]] - r;
    const Vec3 c = part.vertices[t[2]] - r;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Vec3 s = a + b + c;
    v_sum += v;
    f_sum += v * s / 4.0;
    s_sum += (v / 20.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() +
                           s * s.transpose());
  }
  // Shift from r to the origin: x = r + y.
  *volume = v_sum;
  *first = f_sum + v_sum * r;
  *second = s_sum + r * f_sum.transpose() + f_sum * r.transpose() + v_sum * r * r.transpose();
}

double PartVolume(const MeshPart& part) {
  double volume = 0.0;
  Vec3 first;
  Mat3 second;
  PartMoments(part, &volume, &first, &second);
  return volume;
}

namespace {

std::string PartLabel(const MeshPart& part, size_t index) {
  return "part " + std::to_string(index) + " '" + part.name + "'";
}

}  // namespace

MassProperties ComputeMassProperties(const Mesh& mesh, double mass, const std::string& source) {
  if (!(mass > 0.0) || !std::isfinite(mass)) {
    throw InputError(source, "object mass must be positive and finite (got " +
                                 std::to_string(mass) + " kg)");
  }
  if (mesh.parts.empty()) throw InputError(source, "mesh has no parts");
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (size_t i = 0; i < mesh.parts.size(); ++i) {
    const MeshPart& part = mesh.parts[i];
    if (!IsClosed(part)) {
      throw InputError(source, "mesh " + PartLabel(part, i) +
                                   " is not closed (every edge must join exactly two "
                                   "consistently oriented triangles)");
    }
    double v = 0.0;
    Vec3 f;
    Mat3 s;
    PartMoments(part, &v, &f, &s);
    if (!(v > 0.0)) {
      throw InputError(source, "mesh " + PartLabel(part, i) + " has non-positive volume (" +
                                   std::to_string(v) + " m^3; inward-facing triangles?)");
    }
    volume += v;
    first += f;
    second += s;
  }
  return MassPropertiesFromMoments(mass, volume, first, second);
}

MassProperties MassPropertiesFromMoments(double mass, double volume, const Vec3& first, const Mat3& second) {
  MassProperties props;
  props.mass = mass;
  props.volume = volume;
  props.com = first / volume;
  const double density = mass / volume;
  // Covariance about the com, then I = tr(C) 1 - C.
  Mat3 c = density * (second - volume * props.com * props.com.transpose());
  c = 0.5 * (c + c.transpose());
  props.inertia = c.trace() * Mat3::Identity() - c;
  return props;
}

double MaxVertexDistance(const Mesh& mesh, const Vec3& point) {
  double max_sq = 0.0;
  for (const MeshPart& part : mesh.parts) {
    for (const Vec3& v : part.vertices) max_sq = std::max(max_sq, (v - point).squaredNorm());
  }
  return std::sqrt(max_sq);
}

// A negative scale mirrors the mesh; the winding is reversed then so triangles stay outward.
void TransformMesh(const Pose& pose, double scale, Mesh* mesh) {
  const bool mirrored = (scale < 0.0) != (pose.linear().determinant() < 0.0);
  for (MeshPart& part : mesh->parts) {
    for (Vec3& v : part.vertices) v = pose * (scale * v);
    if (mirrored) {
      for (Eigen::Vector3i& t : part.triangles) std::swap(t[1], t[2]);
    }
  }
}

MeshPart MakeBoxPart(const Vec3& size, const std::string& name) {
  MeshPart part;
  part.name = name;
  const Vec3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {  // vertex i has bit 0 -> +x, bit 1 -> +y, bit 2 -> +z
    part.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z());
  }
  // Two CCW (seen from outside) triangles per face.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6},   // -z, +z
                           {0, 1, 5, 4}, {2, 6, 7, 3},   // -y, +y
                           {0, 4, 6, 2}, {1, 3, 7, 5}};  // -x, +x
  for (const auto& q : quads) {
    part.triangles.emplace_back(q[0], q[1], q[2]);
    part.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return part;
}

MeshPart MakeCylinderPart(double radius, double length, int segments, const std::string& name) {
  if (segments < 3) throw std::invalid_argument("MakeCylinderPart: segments must be >= 3");
  MeshPart part;
  part.name = name;
  const double h = 0.5 * length;
  for (int i = 0; i < segments; ++i) {  // bottom ring 0..n-1, top ring n..2n-1
    const double a = 2.0 * kPi * i / segments;
    part.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -h);
  }
  for (int i = 0; i < segments; ++i) {
    const Vec3& b = part.vertices[i];
    part.vertices.emplace_back(b.x(), b.y(), h);
  }
  const int bottom = static_cast<int>(part.vertices.size());
  part.vertices.emplace_back(0.0, 0.0, -h);
  part.vertices.emplace_back(0.0, 0.0, h);
  const int top = bottom + 1;
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    part.triangles.emplace_back(i, j, segments + j);
    part.triangles.emplace_back(i, segments + j, segments + i);
    part.triangles.emplace_back(bottom, j, i);
    part.triangles.emplace_back(top, segments + i, segments + j);
  }
  return part;
}

MeshPart MakeSpherePart(double radius, int rings, int segments, const std::string& name) {
  if (rings < 2 || segments < 3) {
    throw std::invalid_argument("MakeSpherePart: need rings >= 2 and segments >= 3");
  }
  MeshPart part;
  part.name = name;
  part.vertices.emplace_back(0.0, 0.0, radius);  // north pole: 0
  for (int r = 1; r < rings; ++r) {              // ring r: 1 + (r-1) n .. 1 + r n - 1
    const double polar = kPi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * kPi * s / segments;
      part.vertices.emplace_back(radius * std::sin(polar) * std::cos(a),
                                 radius * std::sin(polar) * std::sin(a),
                                 radius * std::cos(polar));
    }
  }
  const int south = static_cast<int>(part.vertices.size());
  part.vertices.emplace_back(0.0, 0.0, -radius);
  auto at = [segments](int ring, int s) { return 1 + (ring - 1) * segments + s % segments; };
  for (int s = 0; s < segments; ++s) {
    part.triangles.emplace_back(0, at(1, s), at(1, s + 1));
    for (int r = 1; r + 1 < rings; ++r) {
      part.triangles.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      part.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
    part.triangles.emplace_back(south, at(rings - 1, s + 1), at(rings - 1, s));
  }
  return part;
}

namespace {


// Hull vertices are the input points themselves (Bullet reports which), so touching parts built
// from shared points share them exactly rather than up to Bullet's integer quantization.
std::vector<Vec3> HullVertices(const btConvexHullComputer& hull, const std::vector<Vec3>& points) {
  std::vector<Vec3> vertices;
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const int original = hull.original_vertex_index[i];
    if (original >= 0 && original < static_cast<int>(points.size())) {
      vertices.push_back(points[original]);
    } else {
      const btVector3& v = hull.vertices[i];
      vertices.emplace_back(v.x(), v.y(), v.z());
    }
  }
  return vertices;
}

// Fans each planar n-gon face of the hull into triangles.
std::vector<Eigen::Vector3i> HullTriangles(const btConvexHullComputer& hull) {
  std::vector<Eigen::Vector3i> triangles;
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int apex = first->getSourceVertex();
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace(); ; ) {
      const btConvexHullComputer::Edge* next = e->getNextEdgeOfFace();
      if (next == first) break;
      triangles.emplace_back(apex, e->getSourceVertex(), e->getTargetVertex());
      e = next;
    }
  }
  return triangles;
}

}  // namespace

MeshPart ConvexHullPart(const std::vector<Vec3>& points, const std::string& name) {
  if (points.size() < 4) throw std::invalid_argument("ConvexHullPart: fewer than 4 points");
  std::vector<double> coords;
  coords.reserve(3 * points.size());
  for (const Vec3& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * static_cast<int>(sizeof(double)),
               static_cast<int>(points.size()), 0.0, 0.0);
  MeshPart part;
  part.name = name;
  part.vertices = HullVertices(hull, points);
  part.triangles = HullTriangles(hull);
  const double size = ComputeBoundingBox(part).Size().maxCoeff();
  double volume = part.triangles.empty() ? 0.0 : PartVolume(part);
  if (volume < 0.0) {  // make the winding outward whatever Bullet's face convention
    for (Eigen::Vector3i& t : part.triangles) std::swap(t[1], t[2]);
    volume = -volume;
  }
  if (!(volume > 1e-9 * size * size * size) || !IsClosed(part)) {
    throw std::invalid_argument("ConvexHullPart '" + name + "': points are flat (no volume)");
  }
  return part;
}

}  // namespace graspsim
