#include "dynamics/mujoco/mujoco_world.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "core/principal_frame.h"
#include "dynamics/mujoco/mujoco_pretest.h"

namespace graspsim::internal {
namespace {

// Shared by every scene (docs/design.md section 7a): no per-object values.
constexpr double kMinLinkMass = 1e-4;     // kg, as the Bullet world's kMinMass
constexpr double kImpRatio = 10.0;        // elliptic cone: frictional to normal impedance ratio
constexpr double kSolrefSteps = 2.0;      // contact time constant in time steps: the stiffest MuJoCo
                                          // does not clamp (timeconst >= 2 dt)
constexpr double kSolverTolerance = 1e-10;
constexpr int kMaxContacts = 300;         // contacts per step (njmax: 4 constraint rows each)

std::mutex& LoadMutex() {
  static std::mutex m;
  return m;
}

void QuietWarning(const char*) {}  // warnings are read from mjData::warning instead

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string Vec(const Vec3& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

std::string Quat(const Mat3& r) {
  Eigen::Quaterniond q(r);
  q.normalize();
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

std::string PoseAttrs(const Pose& p) {
  return "pos=\"" + Vec(p.translation()) + "\" quat=\"" + Quat(p.linear()) + "\"";
}

std::string Inertial(const PrincipalFrame& f, double mass) {
  return "<inertial " + PoseAttrs(f.pose) + " mass=\"" + Num(mass) + "\" diaginertia=\"" + Vec(f.moments) + "\"/>";
}

std::string VertexList(const std::vector<Vec3>& vs) {
  std::string out;
  for (const Vec3& v : vs) out += (out.empty() ? "" : " ") + Vec(v);
  return out;
}

struct Mjcf {
  std::ostringstream assets, body;
  int meshes{0};
  std::vector<std::string> object_geoms;
};

// The link's collision shapes as geoms (hand class: contacts with the object only).
void LinkGeoms(const Link& link, int l, Mjcf* x) {
  for (size_t s = 0; s < link.shapes.size(); ++s) {
    const Shape& sh = link.shapes[s];
    const std::string name = "l" + std::to_string(l) + "s" + std::to_string(s);
    x->body << "<geom name=\"" << name << "\" class=\"hand\" " << PoseAttrs(sh.origin) << " ";
    switch (sh.type) {
      case Shape::Type::kBox: x->body << "type=\"box\" size=\"" << Vec(0.5 * sh.box_size) << "\"/>\n"; break;
      case Shape::Type::kCylinder:
        x->body << "type=\"cylinder\" size=\"" << Num(sh.radius) << " " << Num(0.5 * sh.length) << "\"/>\n";
        break;
      case Shape::Type::kSphere: x->body << "type=\"sphere\" size=\"" << Num(sh.radius) << "\"/>\n"; break;
      case Shape::Type::kMesh: {
        std::vector<Vec3> vs;
        for (const MeshPart& p : sh.mesh.parts) vs.insert(vs.end(), p.vertices.begin(), p.vertices.end());
        const std::string mesh = "m" + std::to_string(x->meshes++);
        x->assets << "<mesh name=\"" << mesh << "\" vertex=\"" << VertexList(vs) << "\"/>\n";
        x->body << "type=\"mesh\" mesh=\"" << mesh << "\"/>\n";
        break;
      }
    }
  }
}

void EmitLink(const SceneGeometry& geometry, int l, Mjcf* x) {
  const Hand& hand = geometry.scene().hand;
  const Link& link = hand.links[l];
  x->body << Inertial(geometry.link_frame(l), std::max(link.mass, kMinLinkMass)) << "\n";
  LinkGeoms(link, l, x);
  for (int j : link.child_joints) {
    const Joint& jt = hand.joints[j];
    x->body << "<body name=\"link" << jt.child_link << "\" " << PoseAttrs(jt.origin) << ">\n";
    x->body << "<joint name=\"j" << j << "\" type=\"hinge\" axis=\"" << Vec(jt.axis.normalized()) << "\"";
    if (jt.upper > jt.lower)
      x->body << " limited=\"true\" range=\"" << Num(jt.lower) << " " << Num(jt.upper) << "\"";
    else
      x->body << " limited=\"false\"";
    x->body << "/>\n";
    EmitLink(geometry, jt.child_link, x);
    x->body << "</body>\n";
  }
}

std::string MakeMjcf(const SceneGeometry& geometry, const DynamicsOptions& options, double* table_z) {
  const Scene& scene = geometry.scene();
  const DynamicsOptions& dp = options;
  const double mu = scene.contact.friction;
  Mjcf x;
  x.body << "<body name=\"link0\" pos=\"0 0 0\">\n";
  EmitLink(geometry, 0, &x);
  x.body << "</body>\n";

  // The object: a free body in the object frame, com and principal inertia as core gives them.
  const Pose& op = scene.object.pose;
  x.body << "<body name=\"object\" " << PoseAttrs(op) << ">\n<freejoint name=\"object\"/>\n";
  x.body << Inertial(geometry.object_frame(), scene.object.mass_properties.mass) << "\n";
  // The object's convex pieces: its parts, or a surface object's decomposition hulls.
  const std::vector<MeshPart>& pieces = geometry.object_pieces();
  double z0 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].vertices.size() < 4) continue;
    for (const Vec3& v : pieces[i].vertices) z0 = std::min(z0, (op * v).z());
    const std::string mesh = "m" + std::to_string(x.meshes++);
    const std::string name = "o" + std::to_string(i);
    x.assets << "<mesh name=\"" << mesh << "\" vertex=\"" << VertexList(pieces[i].vertices) << "\"/>\n";
    x.body << "<geom name=\"" << name << "\" class=\"object\" type=\"mesh\" mesh=\"" << mesh << "\"/>\n";
    x.object_geoms.push_back(name);
  }
  x.body << "</body>\n";
  *table_z = z0;

  const double solref = kSolrefSteps * dp.timestep;
  const double margin = options.contact_distance;
  std::ostringstream s;
  s << "<mujoco model=\"graspsim\">\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"" << Num(kMinLinkMass)
    << "\" boundinertia=\"" << Num(kMinInertia) << "\"/>\n"
    << "<option timestep=\"" << Num(dp.timestep) << "\" gravity=\"0 0 0\" integrator=\"Euler\" cone=\"elliptic\""
    << " impratio=\"" << Num(kImpRatio) << "\" solver=\"Newton\" iterations=\"" << std::max(1, dp.solver_iterations)
    << "\" tolerance=\"" << Num(kSolverTolerance) << "\">\n"
    << "<flag multiccd=\"enable\"/>\n</option>\n"
    << "<size nconmax=\"" << kMaxContacts << "\" njmax=\"" << 4 * kMaxContacts << "\"/>\n"
    << "<default>\n"
    << "<geom condim=\"3\" friction=\"" << Num(mu) << " 0 0\" solref=\"" << Num(solref) << " 1\" margin=\""
    << Num(margin) << "\" gap=\"" << Num(margin) << "\"/>\n"
    << "<default class=\"hand\"><geom contype=\"1\" conaffinity=\"0\"/></default>\n"
    << "<default class=\"object\"><geom contype=\"2\" conaffinity=\"1\"/></default>\n"
    << "</default>\n"
    << "<asset>\n" << x.assets.str() << "</asset>\n"
    << "<worldbody>\n" << x.body.str()
    << "<body name=\"table\" pos=\"0 0 " << Num(z0) << "\"><geom name=\"table\" type=\"plane\" size=\"1 1 0.1\""
    << " contype=\"0\" conaffinity=\"0\" margin=\"0\" gap=\"0\"/></body>\n"
    << "</worldbody>\n<contact>\n";
  for (const std::string& g : x.object_geoms)
    s << "<pair geom1=\"table\" geom2=\"" << g << "\" condim=\"3\" friction=\"" << Num(options.table_friction) << " "
      << Num(options.table_friction) << " 0 0 0\" solref=\"" << Num(solref) << " 1\"/>\n";
  s << "</contact>\n</mujoco>\n";
  return s.str();
}

Pose PoseOf(const mjtNum* pos, const mjtNum* mat) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(pos[0], pos[1], pos[2]);
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = mat[3 * i + j];
  p.linear() = r;
  return p;
}

constexpr double kTableAway = 1e4;  // m, how far down a removed table goes

}  // namespace

MujocoModel::MujocoModel(const SceneGeometry& geometry, const DynamicsOptions& options)
    : geometry_(geometry), options_(options) {
  const Scene& scene = geometry.scene();
  xml_ = MakeMjcf(geometry, options, &table_z_);
  char error[1000] = "";
  {
    std::lock_guard<std::mutex> lock(LoadMutex());
    static bool quiet = (mju_user_warning = QuietWarning, true);
    (void)quiet;
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    const char* name = "graspsim.xml";
    if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml_.size())) != 0) {
      mj_deleteVFS(vfs.get());
      throw std::runtime_error("MuJoCo: the model does not fit the virtual file system");
    }
    const int f = mj_findFileVFS(vfs.get(), name);
    std::memcpy(vfs->filedata[f], xml_.data(), xml_.size());
    model_ = mj_loadXML(name, vfs.get(), error, sizeof(error));
    mj_deleteVFS(vfs.get());
  }
  if (!model_) throw std::runtime_error(std::string("MuJoCo rejected the scene's model: ") + error);

  const Hand& hand = scene.hand;
  link_body_.assign(hand.links.size(), -1);
  for (size_t l = 0; l < hand.links.size(); ++l)
    link_body_[l] = mj_name2id(model_, mjOBJ_BODY, ("link" + std::to_string(l)).c_str());
  for (int j = 0; j < hand.NumJoints(); ++j) {
    const int id = mj_name2id(model_, mjOBJ_JOINT, ("j" + std::to_string(j)).c_str());
    joint_qpos_.push_back(model_->jnt_qposadr[id]);
    joint_dof_.push_back(model_->jnt_dofadr[id]);
  }
  if (options.separation_pretest) pretest_ = std::make_unique<MujocoPretest>(model_);
  object_body_ = mj_name2id(model_, mjOBJ_BODY, "object");
  object_qpos_ = model_->jnt_qposadr[mj_name2id(model_, mjOBJ_JOINT, "object")];
  table_geom_ = mj_name2id(model_, mjOBJ_GEOM, "table");
  table_body_ = mj_name2id(model_, mjOBJ_BODY, "table");
  geom_link_.assign(model_->ngeom, -1);
  geom_object_.assign(model_->ngeom, 0);
  for (int g = 0; g < model_->ngeom; ++g) {
    const int b = model_->geom_bodyid[g];
    if (b == object_body_) geom_object_[g] = 1;
    for (size_t l = 0; l < link_body_.size(); ++l)
      if (link_body_[l] == b && g != table_geom_) geom_link_[g] = static_cast<int>(l);
  }
}

MujocoModel::~MujocoModel() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

MujocoWorld::MujocoWorld(MujocoModel* model, const Pose& palm_in_object, const VecX& q, bool with_table)
    : m_(*model), model_(model->model_) {
  const Scene& scene = m_.geometry_.scene();
  mjModel* m = model_;
  palm_in_world_ = scene.object.pose * palm_in_object;
  const int palm = m_.link_body_[0];
  const Vec3 t = palm_in_world_.translation();
  Eigen::Quaterniond pq(palm_in_world_.linear());
  pq.normalize();
  for (int i = 0; i < 3; ++i) m->body_pos[3 * palm + i] = t[i];
  m->body_quat[4 * palm + 0] = pq.w();
  m->body_quat[4 * palm + 1] = pq.x();
  m->body_quat[4 * palm + 2] = pq.y();
  m->body_quat[4 * palm + 3] = pq.z();
  m->opt.gravity[0] = m->opt.gravity[1] = m->opt.gravity[2] = 0.0;
  // (A static body's pose is read at every step; a world geom's is not.)
  m->body_pos[3 * m_.table_body_ + 2] = with_table ? m_.table_z_ : m_.table_z_ - kTableAway;
  if (!m_.data_) m_.data_ = mj_makeData(m);
  if (!m_.data_) throw std::runtime_error("MuJoCo: mj_makeData failed");
  data_ = m_.data_;
  mj_resetData(m, data_);
  for (size_t j = 0; j < m_.joint_qpos_.size(); ++j) data_->qpos[m_.joint_qpos_[j]] = q[j];
  const MujocoPretest::Scope pretest(m_.pretest_.get());
  mj_step1(m, data_);
}

MujocoWorld::~MujocoWorld() = default;

// A change of the model takes effect in the next step: mj_step1 runs again first.
void MujocoWorld::SetGravityVector(const Vec3& g) {
  for (int k = 0; k < 3; ++k) model_->opt.gravity[k] = g[k];
  stale_ = true;
}

void MujocoWorld::RemoveTable() {
  model_->body_pos[3 * m_.table_body_ + 2] = m_.table_z_ - kTableAway;
  stale_ = true;
}

void MujocoWorld::JointState(VecX* q, VecX* qd) const {
  const int n = static_cast<int>(m_.joint_qpos_.size());
  q->resize(n);
  qd->resize(n);
  for (int j = 0; j < n; ++j) {
    (*q)[j] = data_->qpos[m_.joint_qpos_[j]];
    (*qd)[j] = data_->qvel[m_.joint_dof_[j]];
  }
}

void MujocoWorld::SetJointTorques(const VecX& tau, const VecX& damping) {
  for (size_t j = 0; j < m_.joint_dof_.size(); ++j) {
    data_->qfrc_applied[m_.joint_dof_[j]] = tau[j];
    model_->dof_damping[m_.joint_dof_[j]] = damping[j];
  }
}

void MujocoWorld::ApplyObjectWrench(const Vec3& force, const Vec3& torque) {
  mjtNum* x = data_->xfrc_applied + 6 * m_.object_body_;
  for (int i = 0; i < 3; ++i) {
    x[i] += force[i];
    x[3 + i] += torque[i];
  }
}

bool MujocoWorld::Step() {
  const MujocoPretest::Scope pretest(m_.pretest_.get());
  if (stale_) mj_step1(model_, data_);
  stale_ = false;
  mj_step2(model_, data_);
  last_force_ = ComputeHandForce();
  std::fill(data_->xfrc_applied, data_->xfrc_applied + 6 * model_->nbody, 0.0);
  auto failed = [this]() {
    if (data_->warning[mjWARN_CONTACTFULL].number > 0 || data_->warning[mjWARN_CNSTRFULL].number > 0) {
      error_ = "MuJoCo: more than " + std::to_string(kMaxContacts) + " contacts";
      return true;
    }
    if (data_->warning[mjWARN_BADQACC].number > 0 || data_->warning[mjWARN_BADQPOS].number > 0 ||
        data_->warning[mjWARN_BADQVEL].number > 0) {
      error_ = "non-finite object state (MuJoCo: bad qpos, qvel or qacc)";
      return true;
    }
    return false;
  };
  if (failed()) return false;
  mj_step1(model_, data_);
  for (int i = 0; i < 7; ++i)
    if (!std::isfinite(data_->qpos[m_.object_qpos_ + i])) {
      error_ = "non-finite object state";
      return false;
    }
  return !failed();
}

BodyState MujocoWorld::ObjectBody() const {
  BodyState s;
  const int b = m_.object_body_;
  const Pose p = PoseOf(data_->xipos + 3 * b, data_->ximat + 9 * b);
  s.com = p.translation();
  s.rotation = p.linear();
  mjtNum v[6];
  mj_objectVelocity(model_, data_, mjOBJ_BODY, b, v, 0);
  s.angular_velocity = Vec3(v[0], v[1], v[2]);
  s.velocity = Vec3(v[3], v[4], v[5]);
  return s;
}

Pose MujocoWorld::ObjectWorld() const {
  const int b = m_.object_body_;
  return PoseOf(data_->xpos + 3 * b, data_->xmat + 9 * b);
}

std::vector<Pose> MujocoWorld::LinkPosesWorld() const {
  std::vector<Pose> poses;
  for (int b : m_.link_body_) poses.push_back(PoseOf(data_->xpos + 3 * b, data_->xmat + 9 * b));
  return poses;
}

double MujocoWorld::ScanContacts(double touch_distance, std::vector<char>* touching) {
  touching->assign(m_.link_body_.size(), 0);
  double deepest = 0.0;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    int link = -1;
    if (m_.geom_object_[c.geom1]) link = m_.geom_link_[c.geom2];
    else if (m_.geom_object_[c.geom2]) link = m_.geom_link_[c.geom1];
    if (link < 0) continue;
    if (c.dist <= touch_distance) (*touching)[link] = 1;
    deepest = std::max(deepest, -static_cast<double>(c.dist));
  }
  return deepest;
}

Vec3 MujocoWorld::HandForceOnObject() const { return last_force_; }

// Between mj_step2 and the next mj_step1, while efc_force belongs to d->contact.
Vec3 MujocoWorld::ComputeHandForce() const {
  Vec3 total = Vec3::Zero();
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    int sign = 0;  // the contact frame's force acts on geom2 (normal from geom1 to geom2)
    if (m_.geom_object_[c.geom2] && m_.geom_link_[c.geom1] >= 0) sign = 1;
    else if (m_.geom_object_[c.geom1] && m_.geom_link_[c.geom2] >= 0) sign = -1;
    if (sign == 0 || c.efc_address < 0) continue;
    mjtNum f[6];
    mj_contactForce(model_, data_, i, f);
    // Contact frame rows: normal, first and second tangent (world).
    Vec3 w = Vec3::Zero();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) w[k] += f[r] * c.frame[3 * r + k];
    total += sign * w;
  }
  return total;
}

int MujocoWorld::NumHandObjectContacts() const {
  int n = 0;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if ((m_.geom_object_[c.geom1] && m_.geom_link_[c.geom2] >= 0) ||
        (m_.geom_object_[c.geom2] && m_.geom_link_[c.geom1] >= 0))
      ++n;
  }
  return n;
}

double MujocoWorld::object_mass() const { return model_->body_mass[m_.object_body_]; }

}  // namespace graspsim::internal
