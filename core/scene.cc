// Scene loading and validation (DESIGN.md section 4).
#include "core/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/hand_io.h"
#include "core/mesh_io.h"
#include "core/yaml_reader.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

std::string Resolve(const fs::path& dir, const std::string& relative) {
  const fs::path p(relative);
  return (p.is_absolute() ? p : dir / p).lexically_normal().string();
}

void ReadObject(const YamlReader& r, const fs::path& dir, const WarningSink& warn, Scene* scene) {
  r.AllowOnly({"mesh", "mass", "scale", "pose"});
  const std::string mesh_path = Resolve(dir, r.String("mesh"));
  const double mass = r.Number("mass");
  if (!(mass > 0.0)) r.Fail("mass", "must be positive");
  const double scale = r.Positive("scale", 1.0);
  Mesh mesh = LoadMesh(mesh_path, scale);
  scene->files_read.push_back(mesh_path);
  const WarningSink keep = [&](const std::string& message) {
    scene->warnings.push_back(message);
    if (warn) warn(message);
  };
  scene->object = MakeSceneObject(std::move(mesh), mass, mesh_path, keep);
  scene->object.mesh_path = mesh_path;
  scene->object.scale = scale;
  if (r.Has("pose")) {
    const YamlReader p = r.Child("pose");
    p.AllowOnly({"xyz", "rpy_deg"});
    const Vec3 rpy = p.Vector3("rpy_deg", Vec3::Zero());
    scene->object.pose = PoseFromXyzRpy(p.Vector3("xyz", Vec3::Zero()),
                                        Vec3(Deg2Rad(rpy.x()), Deg2Rad(rpy.y()), Deg2Rad(rpy.z())));
  }
}

void ReadContact(const YamlReader& r, ContactParams* c) {
  r.AllowOnly({"friction", "friction_edges"});
  c->friction = r.Positive("friction", c->friction);
  c->friction_edges = r.Integer("friction_edges", c->friction_edges);
  if (c->friction_edges < 3) r.Fail("friction_edges", "must be at least 3");
}

void ReadQuasistatic(const YamlReader& r, QuasistaticParams* q) {
  r.AllowOnly({"tendon_force", "unbalanced_threshold", "epsilon_min", "contact_tolerance"});
  q->tendon_force = r.Positive("tendon_force", q->tendon_force);
  q->unbalanced_threshold = r.Positive("unbalanced_threshold", q->unbalanced_threshold);
  q->epsilon_min = r.NonNegative("epsilon_min", q->epsilon_min);
  q->contact_tolerance = r.Positive("contact_tolerance", q->contact_tolerance);
}

void ReadPlanner(const YamlReader& r, PlannerParams* p) {
  r.AllowOnly({"spacing", "rolls_deg", "faces", "top", "standoff"});
  p->spacing = r.Positive("spacing", p->spacing);
  p->rolls_deg = r.Numbers("rolls_deg", p->rolls_deg);
  if (p->rolls_deg.empty()) r.Fail("rolls_deg", "must not be empty");
  p->faces = r.Strings("faces", p->faces);
  static const std::vector<std::string> kFaces = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (const std::string& f : p->faces)
    if (std::find(kFaces.begin(), kFaces.end(), f) == kFaces.end())
      r.Fail("faces", "unknown face '" + f + "' (use +x, -x, +y, -y, +z, -z)");
  p->top = r.Integer("top", p->top);
  if (p->top < 1) r.Fail("top", "must be at least 1");
  p->standoff = r.Positive("standoff", p->standoff);
}

void ReadDynamics(const YamlReader& r, DynamicsParams* d) {
  r.AllowOnly({"timestep", "close_time", "hold_time", "support", "solver_iterations", "joint_damping"});
  d->timestep = r.Positive("timestep", d->timestep);
  d->close_time = r.Positive("close_time", d->close_time);
  d->hold_time = r.Positive("hold_time", d->hold_time);
  const std::string support = r.String("support", "virtual");
  if (support == "virtual") d->support = Support::kVirtual;
  else if (support == "table") d->support = Support::kTable;
  else r.Fail("support", "must be 'virtual' or 'table', got '" + support + "'");
  d->solver_iterations = r.Integer("solver_iterations", d->solver_iterations);
  if (d->solver_iterations < 1) r.Fail("solver_iterations", "must be at least 1");
  d->joint_damping = r.NonNegative("joint_damping", d->joint_damping);
}

void ReadRender(const YamlReader& r, RenderParams* p) {
  r.AllowOnly({"width", "height"});
  p->width = r.Integer("width", p->width);
  p->height = r.Integer("height", p->height);
  if (p->width < 16 || p->height < 16 || p->width > 8192 || p->height > 8192)
    r.Fail("width", "image size must be within 16..8192 pixels");
}

}  // namespace

SceneObject MakeSceneObject(Mesh mesh, double mass, const std::string& source, const WarningSink& warn) {
  if (mesh.Empty()) throw InputError(source, "mesh has no triangles");
  for (const MeshPart& part : mesh.parts)
    for (const Vec3& v : part.vertices)
      if (!v.allFinite()) throw InputError(source, "mesh part '" + part.name + "' has a non-finite vertex");
  SceneObject obj;
  obj.mesh_path = source;
  obj.mass = mass;
  obj.mass_properties = ComputeMassProperties(mesh, mass, source);
  obj.bbox = ComputeBoundingBox(mesh);
  obj.rho = MaxVertexDistance(mesh, obj.mass_properties.com);
  // Collision queries and the dynamic check use each part's convex hull.
  for (const MeshPart& part : mesh.parts)
    if (part.triangles.size() <= 4000 && !IsConvex(part, 1e-6 * (1.0 + obj.rho)) && warn)
      warn(source + ": part '" + part.name + "' is not convex; collisions and dynamics use its convex hull");
  if (!(obj.rho > 0.0)) throw InputError(source, "degenerate mesh (all vertices at one point)");
  obj.mesh = std::move(mesh);
  return obj;
}

Scene LoadScene(const std::string& path, const WarningSink& warn) {
  const YAML::Node root = LoadYamlFile(path);
  Scene scene;
  scene.path = path;
  scene.files_read.push_back(path);
  const YamlReader r(root, path, "");
  r.AllowOnly({"name", "hand", "object", "contact", "quasistatic", "planner", "dynamics", "render"});
  const fs::path dir = fs::path(path).parent_path();
  scene.name = r.String("name");
  if (scene.name.empty() || scene.name.find('/') != std::string::npos)
    r.Fail("name", "must be a non-empty name without '/'");
  scene.hand = LoadHand(Resolve(dir, r.String("hand")), &scene.files_read);
  ReadObject(r.Child("object"), dir, warn, &scene);
  if (r.Has("contact")) ReadContact(r.Child("contact"), &scene.contact);
  if (r.Has("quasistatic")) ReadQuasistatic(r.Child("quasistatic"), &scene.quasistatic);
  if (r.Has("planner")) ReadPlanner(r.Child("planner"), &scene.planner);
  if (r.Has("dynamics")) ReadDynamics(r.Child("dynamics"), &scene.dynamics);
  if (r.Has("render")) ReadRender(r.Child("render"), &scene.render);
  if (scene.quasistatic.tendon_force > scene.hand.max_force + 1e-9)
    r.Fail("quasistatic", "tendon_force exceeds the hand's max_force (" +
                              std::to_string(scene.hand.max_force) + " N)");
  return scene;
}

}  // namespace graspsim
