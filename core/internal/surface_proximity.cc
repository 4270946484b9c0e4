// Exact link-surface distances through FCL (see surface_proximity.h).
//
// FCL 0.7's mesh-shape distance uses GJK (libccd) per bounding-volume leaf; with its default
// tolerance (1e-6) the distance can be tens of micrometres off, so the request asks for 1e-9.
// Mesh-shape distance has no signed form: when a link overlaps the surface, a collision query
// gives a contact point and normal, and its depth (a per-triangle estimate) is used as the
// negative distance. Queries go through the geometry-level calls: a CollisionObject would
// recompute (and write) the shared model's bounding box on every construction.
#include "core/internal/surface_proximity.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace graspsim::internal {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

// A distance below which the two nearest points do not give a direction (m).
constexpr double kDirectionless = 1e-7;

// The GJK tolerance of every distance query (m).
constexpr double kDistanceTolerance = 1e-9;

// A hinted triangle's distance plus this bounds the search (m): far above the GJK tolerance, so
// that the hinted triangle (and any nearer one) is still found by the search itself.
constexpr double kHintMargin = 1e-7;

Geometry ConvexHullGeometry(const std::vector<Vec3>& points) {
  const MeshPart hull = ConvexHullPart(points, "link hull");
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(hull.vertices.begin(), hull.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  for (const Eigen::Vector3i& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces,
                                        /*throw_if_invalid=*/false);
}

// The points of a link shape that lie flat on a flat face when the face touches: box corners,
// 8 points on each cylinder rim, the vertices of a mesh part's hull (shape frame).
std::vector<Vec3> Corners(const Shape& s, int mesh_part) {
  std::vector<Vec3> out;
  switch (s.type) {
    case Shape::Type::kBox:
      for (int i = 0; i < 8; ++i)
        out.emplace_back((i & 1 ? 0.5 : -0.5) * s.box_size.x(), (i & 2 ? 0.5 : -0.5) * s.box_size.y(),
                         (i & 4 ? 0.5 : -0.5) * s.box_size.z());
      break;
    case Shape::Type::kCylinder:
      for (int k = 0; k < 8; ++k)
        for (double z : {-0.5 * s.length, 0.5 * s.length})
          out.emplace_back(s.radius * std::cos(k * kPi / 4), s.radius * std::sin(k * kPi / 4), z);
      break;
    case Shape::Type::kSphere: break;
    case Shape::Type::kMesh: out = ConvexHullPart(s.mesh.parts.at(mesh_part).vertices, "link hull").vertices; break;
  }
  return out;
}

Geometry LinkGeometry(const Shape& s, int mesh_part) {
  switch (s.type) {
    case Shape::Type::kBox: return std::make_shared<fcl::Boxd>(s.box_size);
    case Shape::Type::kCylinder: return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case Shape::Type::kSphere: return std::make_shared<fcl::Sphered>(s.radius);
    case Shape::Type::kMesh: return ConvexHullGeometry(s.mesh.parts.at(mesh_part).vertices);
  }
  throw std::logic_error("unknown shape type");
}

// The distance (m) from link geometry `g` at `tf` to the triangle p1 p2 p3 (object frame) by the
// solver and tolerance of the BVH query's own leaf tests; false when they overlap or the solver
// gave nothing.
bool TriangleDistance(const fcl::CollisionGeometryd& g, const fcl::Transform3d& tf, const fcl::Vector3d& p1,
                      const fcl::Vector3d& p2, const fcl::Vector3d& p3, double* d) {
  fcl::detail::GJKSolver_libccd<double> solver;
  solver.distance_tolerance = kDistanceTolerance;
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  bool ok = false;
  switch (g.getNodeType()) {
    case fcl::GEOM_BOX:
      ok = solver.shapeTriangleDistance(static_cast<const fcl::Boxd&>(g), tf, p1, p2, p3, identity, d);
      break;
    case fcl::GEOM_CYLINDER:
      ok = solver.shapeTriangleDistance(static_cast<const fcl::Cylinderd&>(g), tf, p1, p2, p3, identity, d);
      break;
    case fcl::GEOM_SPHERE:
      ok = solver.shapeTriangleDistance(static_cast<const fcl::Sphered&>(g), tf, p1, p2, p3, identity, d);
      break;
    case fcl::GEOM_CONVEX:
      ok = solver.shapeTriangleDistance(static_cast<const fcl::Convexd&>(g), tf, p1, p2, p3, identity, d);
      break;
    default: return false;
  }
  return ok && std::isfinite(*d) && *d > 0.0;
}

}  // namespace

struct SurfaceProximity::Model {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> mesh;
  std::vector<Vec3> inward_normals;  // per triangle, into the object
  std::vector<Geometry> links;
  std::vector<std::vector<Vec3>> corners;  // per link shape, shape frame
  std::shared_ptr<fcl::Sphered> point;     // a probe for point-surface distances
};

SurfaceProximity::SurfaceProximity(const MeshPart& surface, const std::vector<const Shape*>& link_shapes,
                                   const std::vector<int>& mesh_part_of_shape)
    : model_(std::make_unique<Model>()) {
  model_->mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(surface.vertices.begin(), surface.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(surface.triangles.size());
  for (const Eigen::Vector3i& t : surface.triangles) {
    triangles.emplace_back(t[0], t[1], t[2]);
    const Vec3 n = (surface.vertices[t[1]] - surface.vertices[t[0]])
                       .cross(surface.vertices[t[2]] - surface.vertices[t[0]]);
    model_->inward_normals.push_back(n.norm() > 0.0 ? Vec3(-n.normalized()) : Vec3::UnitZ());
  }
  model_->mesh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  model_->mesh->addSubModel(vertices, triangles);
  model_->mesh->endModel();
  model_->mesh->computeLocalAABB();
  bounds_ = ComputeBoundingBox(surface);
  for (size_t i = 0; i < link_shapes.size(); ++i) {
    model_->links.push_back(LinkGeometry(*link_shapes[i], mesh_part_of_shape[i]));
    model_->corners.push_back(Corners(*link_shapes[i], mesh_part_of_shape[i]));
  }
  model_->point = std::make_shared<fcl::Sphered>(1e-12);
}

SurfaceProximity::~SurfaceProximity() = default;

int SurfaceProximity::NumTriangles() const { return model_->mesh->num_tris; }

bool SurfaceProximity::Closest(int shape, const Pose& shape_pose, ContactPoint* out, double bound, int* hint) const {
  const fcl::Transform3d link_tf(shape_pose.matrix());
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  fcl::DistanceRequestd request(/*enable_nearest_points=*/true);
  request.distance_tolerance = kDistanceTolerance;
  fcl::DistanceResultd result;
  // FCL keeps the smallest distance found so far in the result and prunes every bounding volume
  // at least that far: starting from `bound` prunes what lies beyond it from the start.
  if (bound < result.min_distance) result.min_distance = bound;
  // A hinted triangle at u: no volume nearer than u + margin is pruned, so the search still
  // visits, in its own order, every triangle that could be the answer (a volume is never farther
  // than its triangles), and finds the same first nearest one.
  bool hinted = false;
  if (hint && *hint >= 0 && *hint < model_->mesh->num_tris) {
    const fcl::Triangle& t = model_->mesh->tri_indices[*hint];
    double u = 0.0;
    if (TriangleDistance(*model_->links[shape], link_tf, model_->mesh->vertices[t[0]], model_->mesh->vertices[t[1]],
                         model_->mesh->vertices[t[2]], &u) &&
        u + kHintMargin < result.min_distance) {
      result.min_distance = u + kHintMargin;
      hinted = true;
    }
  }
  // The mesh first: FCL 0.7 reports the nearest points of a shape-mesh query in the order of
  // its internal mesh-shape call, so this order gives nearest_points[0] on the mesh.
  fcl::distance(model_->mesh.get(), identity, model_->links[shape].get(), link_tf, request, result);
  if (hinted && result.b1 == fcl::DistanceResultd::NONE) {
    // Not found below the hint's bound (never expected): the search without it.
    result = fcl::DistanceResultd();
    if (bound < result.min_distance) result.min_distance = bound;
    fcl::distance(model_->mesh.get(), identity, model_->links[shape].get(), link_tf, request, result);
  }
  if (hint && result.b1 != fcl::DistanceResultd::NONE) *hint = static_cast<int>(result.b1);
  out->part = 0;
  if (result.b1 == fcl::DistanceResultd::NONE && !(result.min_distance < bound)) return false;
  if (result.min_distance > 0.0) {
    out->distance = result.min_distance;
    out->point = result.nearest_points[0];
    out->link_point = result.nearest_points[1];
    const Vec3 d = out->point - out->link_point;
    const int triangle = static_cast<int>(result.b1);
    out->normal = d.norm() > kDirectionless || triangle < 0 ||
                          triangle >= static_cast<int>(model_->inward_normals.size())
                      ? Vec3(d.normalized())
                      : model_->inward_normals[triangle];
    return out->normal.allFinite();
  }
  // Overlapping: the deepest of the per-triangle contacts.
  fcl::CollisionRequestd creq(/*num_max_contacts=*/64, /*enable_contact=*/true);
  fcl::CollisionResultd cres;
  fcl::collide(model_->mesh.get(), identity, model_->links[shape].get(), link_tf, creq, cres);
  if (!cres.isCollision()) {
    // Touching at the tolerance of the distance query.
    out->distance = 0.0;
    out->point = result.nearest_points[0];
    out->link_point = result.nearest_points[1];
    const int triangle = static_cast<int>(result.b1);
    if (triangle < 0 || triangle >= static_cast<int>(model_->inward_normals.size())) return false;
    out->normal = model_->inward_normals[triangle];
    return true;
  }
  size_t deepest = 0;
  for (size_t i = 1; i < cres.numContacts(); ++i)
    if (cres.getContact(i).penetration_depth > cres.getContact(deepest).penetration_depth) deepest = i;
  const fcl::Contactd& c = cres.getContact(deepest);
  out->distance = -std::max(c.penetration_depth, 0.0);
  out->point = c.pos;
  out->link_point = c.pos;
  // The triangle's inward normal; FCL's own contact normal (from the object to the link,
  // reversed) if the triangle is not known.
  const int triangle = static_cast<int>(c.b1);
  out->normal = triangle >= 0 && triangle < static_cast<int>(model_->inward_normals.size())
                    ? model_->inward_normals[triangle]
                    : Vec3(-c.normal.normalized());
  return out->normal.allFinite();
}

void SurfaceProximity::AddPatchPoints(int shape, const Pose& shape_pose, double tolerance, double spacing,
                                      std::vector<ContactPoint>* contacts) const {
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  for (const Vec3& corner : model_->corners[shape]) {
    const Vec3 c = shape_pose * corner;
    fcl::Transform3d at = fcl::Transform3d::Identity();
    at.translation() = c;
    fcl::DistanceRequestd request(/*enable_nearest_points=*/true);
    request.distance_tolerance = kDistanceTolerance;
    fcl::DistanceResultd result;
    result.min_distance = std::nextafter(tolerance, std::numeric_limits<double>::infinity());  // prunes beyond it
    fcl::distance(model_->mesh.get(), identity, model_->point.get(), at, request, result);
    if (result.b1 == fcl::DistanceResultd::NONE || !(result.min_distance > 0.0) || result.min_distance > tolerance)
      continue;
    const Vec3 p = result.nearest_points[0];
    bool near = false;
    for (size_t i = 0; i < contacts->size(); ++i)
      near = near || ((*contacts)[i].point - p).norm() < spacing;
    if (near) continue;
    const int triangle = static_cast<int>(result.b1);
    if (triangle < 0 || triangle >= static_cast<int>(model_->inward_normals.size())) continue;
    ContactPoint cp;
    cp.part = 0;
    cp.point = p;
    cp.link_point = c;
    cp.distance = result.min_distance;
    const Vec3 d = p - c;
    cp.normal = d.norm() > kDirectionless ? Vec3(d.normalized()) : model_->inward_normals[triangle];
    // A point-mesh distance has no inside: a corner on the inner side of its nearest triangle has
    // sunk into the object, at minus that distance, the normal still into the object.
    if (d.norm() > kDirectionless && (c - p).dot(model_->inward_normals[triangle]) > 0.0) {
      cp.distance = -result.min_distance;
      cp.normal = (c - p).normalized();
    }
    contacts->push_back(cp);
  }
}

}  // namespace graspsim::internal
