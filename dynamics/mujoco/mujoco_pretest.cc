#include "dynamics/mujoco/mujoco_pretest.h"

#include <mujoco/mujoco.h>

#include <mutex>

namespace graspsim::internal {
namespace {

// Above MPR's tolerance (libccd's default, 1e-6 in its own units, here metres): a pair this much
// farther apart than the margin is surely reported as no contact.
constexpr double kTolerance = 1e-5;  // m

thread_local const MujocoPretest* t_active = nullptr;
mjfCollision g_box_mesh = nullptr, g_mesh_mesh = nullptr;  // MuJoCo's own

int TestedBoxMesh(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2, mjtNum margin) {
  const MujocoPretest* p = t_active;
  if (p && p->model() == m && p->Apart(d, g1, g2, margin + kTolerance)) return 0;
  return g_box_mesh(m, d, con, g1, g2, margin);
}

int TestedMeshMesh(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2, mjtNum margin) {
  const MujocoPretest* p = t_active;
  if (p && p->model() == m && p->Apart(d, g1, g2, margin + kTolerance)) return 0;
  return g_mesh_mesh(m, d, con, g1, g2, margin);
}

// A geom's pose in the world: rotation (MuJoCo's row-major xmat) and position.
Mat3 Rotation(const mjData* d, int g) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = d->geom_xmat[9 * g + 3 * i + j];
  return r;
}
Vec3 Position(const mjData* d, int g) { return Vec3(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]); }

}  // namespace

MujocoPretest::MujocoPretest(const mjModel* model) : model_(model), boxes_(model->ngeom) {
  static std::once_flag installed;
  std::call_once(installed, [] {
    g_box_mesh = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_MESH];
    g_mesh_mesh = mjCOLLISIONFUNC[mjGEOM_MESH][mjGEOM_MESH];
    mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_MESH] = TestedBoxMesh;
    mjCOLLISIONFUNC[mjGEOM_MESH][mjGEOM_MESH] = TestedMeshMesh;
  });
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_type[g] != mjGEOM_MESH) continue;
    const int mesh = model->geom_dataid[g];
    const float* v = model->mesh_vert + 3 * model->mesh_vertadr[mesh];
    std::vector<Vec3> points, normals;
    for (int i = 0; i < model->mesh_vertnum[mesh]; ++i) points.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    const int* face = model->mesh_face + 3 * model->mesh_faceadr[mesh];
    for (int f = 0; f < model->mesh_facenum[mesh]; ++f) {
      const Vec3& a = points[face[3 * f]];
      normals.push_back((points[face[3 * f + 1]] - a).cross(points[face[3 * f + 2]] - a));
      if (normals.back().norm() > 0) normals.back().normalize();
    }
    boxes_[g] = FitVertexBox(points, normals);
  }
}

MujocoPretest::Scope::Scope(const MujocoPretest* pretest) : previous_(t_active) { t_active = pretest; }
MujocoPretest::Scope::~Scope() { t_active = previous_; }

bool MujocoPretest::Apart(const mjData* d, int g1, int g2, double gap) const {
  const mjModel* m = model_;
  const Mat3 r1 = Rotation(d, g1), r2 = Rotation(d, g2);
  const Vec3 p1 = Position(d, g1), p2 = Position(d, g2);
  const OrientedBox& b2 = boxes_[g2];
  const Mat3 a2 = r2 * b2.axes;
  const Vec3 c2 = p2 + r2 * b2.center;
  const int mesh2 = m->geom_dataid[g2];
  const float* v2 = m->mesh_vert + 3 * m->mesh_vertadr[mesh2];
  const int n2 = m->mesh_vertnum[mesh2];
  if (m->geom_type[g1] == mjGEOM_BOX) {
    const Vec3 half(m->geom_size[3 * g1], m->geom_size[3 * g1 + 1], m->geom_size[3 * g1 + 2]);
    if (BoxesApart(half, r1, p1, b2.half, a2, c2, gap)) return true;
    // The mesh's vertices in the box frame.
    return PointsBeyondBox(v2, n2, r1.transpose() * r2, r1.transpose() * (p2 - p1), half, gap);
  }
  const OrientedBox& b1 = boxes_[g1];
  const Mat3 a1 = r1 * b1.axes;
  const Vec3 c1 = p1 + r1 * b1.center;
  if (BoxesApart(b1.half, a1, c1, b2.half, a2, c2, gap)) return true;
  const int mesh1 = m->geom_dataid[g1];
  const float* v1 = m->mesh_vert + 3 * m->mesh_vertadr[mesh1];
  const int n1 = m->mesh_vertnum[mesh1];
  // Each mesh's vertices in the other's box frame.
  return PointsBeyondBox(v2, n2, a1.transpose() * r2, a1.transpose() * (p2 - c1), b1.half, gap) ||
         PointsBeyondBox(v1, n1, a2.transpose() * r1, a2.transpose() * (p1 - c2), b2.half, gap);
}

}  // namespace graspsim::internal
