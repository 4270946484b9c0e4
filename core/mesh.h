// Triangle meshes made of named parts (one OBJ group each, convex for objects),
// bounding boxes and closed-mesh mass properties.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace graspsim {

// One closed (ideally convex) piece of a mesh: its own vertices and CCW-outward triangles.
struct MeshPart {
  std::string name;
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

struct Mesh {
  std::vector<MeshPart> parts;

  int NumVertices() const;
  int NumTriangles() const;
  bool Empty() const { return NumTriangles() == 0; }
};

struct BoundingBox {
  Vec3 min{Vec3::Zero()};
  Vec3 max{Vec3::Zero()};
  Vec3 Center() const { return 0.5 * (min + max); }
  Vec3 Size() const { return max - min; }
};

// Mass properties of a solid of uniform density.
struct MassProperties {
  double mass{0.0};             // kg
  double volume{0.0};           // m^3
  Vec3 com{Vec3::Zero()};       // centre of mass, mesh frame (m)
  Mat3 inertia{Mat3::Zero()};   // inertia tensor about the com, mesh-frame axes (kg m^2)
};

BoundingBox ComputeBoundingBox(const Mesh& mesh);
BoundingBox ComputeBoundingBox(const MeshPart& part);

// True when every edge is shared by exactly two triangles with opposite orientation.
bool IsClosed(const MeshPart& part);
// True when no vertex lies outside any face's plane by more than `tolerance` (m).
bool IsConvex(const MeshPart& part, double tolerance = 1e-6);

// Volume, com and inertia of a closed mesh (divergence theorem) of total `mass`, uniform density.
// Throws InputError naming `source` if a part is open, the volume is not positive, or mass <= 0.
MassProperties ComputeMassProperties(const Mesh& mesh, double mass, const std::string& source);

// Signed volume, first and second moments of one closed part (density 1). Used by the above.
void PartMoments(const MeshPart& part, double* volume, Vec3* first, Mat3* second);
// The enclosed volume of a closed part (m^3): PartMoments' volume, negative when it faces inward.
double PartVolume(const MeshPart& part);

// Mass properties of total `mass` (kg) from the density-1 moments PartMoments gives (summed over
// parts): volume (m^3), first moment (m^4) and second moment (m^5) about the origin. The volume
// must be positive. Used by ComputeMassProperties.
MassProperties MassPropertiesFromMoments(double mass, double volume, const Vec3& first, const Mat3& second);

// Largest distance from `point` to a mesh vertex (the paper's rho, with point = com).
double MaxVertexDistance(const Mesh& mesh, const Vec3& point);

// Applies `pose` to every vertex, and `scale` first.
void TransformMesh(const Pose& pose, double scale, Mesh* mesh);

// Closed primitive meshes (one part each), centred at the origin, z the cylinder axis.
MeshPart MakeBoxPart(const Vec3& size, const std::string& name = "box");
MeshPart MakeCylinderPart(double radius, double length, int segments, const std::string& name = "cylinder");
MeshPart MakeSpherePart(double radius, int rings, int segments, const std::string& name = "sphere");

// Convex hull of a point set as a closed part (Bullet's btConvexHullComputer).
// Throws std::invalid_argument when the points are flat (no volume).
MeshPart ConvexHullPart(const std::vector<Vec3>& points, const std::string& name);

}  // namespace graspsim
