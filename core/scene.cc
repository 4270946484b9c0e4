// Scene loading and validation (docs/design.md section 4).
#include "core/scene.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>

#include "core/candidates.h"
#include "core/error.h"
#include "core/graspit_io.h"
#include "core/hand_io.h"
#include "core/mesh_io.h"
#include "core/scene_params.h"
#include "core/yaml_reader.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

std::string Resolve(const fs::path& dir, const std::string& relative) {
  const fs::path p(relative);
  return (p.is_absolute() ? p : dir / p).lexically_normal().string();
}

std::string Kgm2(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", x);
  return buf;
}

// What is wrong with an inertia tensor (kg m^2, about the com), or "" when nothing: it must be
// positive definite and its moments must satisfy the triangle inequalities (each at most the sum
// of the other two), on the diagonal and on the principal axes, to a relative 1e-9 of the trace.
std::string InertiaProblem(const Mat3& inertia) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
  const Vec3 principal = eig.eigenvalues();
  if (!(principal.minCoeff() > 0.0)) {
    return "must be positive definite (principal moments " + Kgm2(principal[0]) + ", " + Kgm2(principal[1]) + ", " +
           Kgm2(principal[2]) + " kg m^2)";
  }
  const double slack = 1e-9 * inertia.trace();
  const char* names[3] = {"ixx", "iyy", "izz"};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    if (inertia(j, j) + inertia(k, k) < inertia(i, i) - slack)
      return std::string("violates the triangle inequality ") + names[j] + " + " + names[k] + " >= " + names[i] + " (" +
             Kgm2(inertia(j, j)) + " + " + Kgm2(inertia(k, k)) + " < " + Kgm2(inertia(i, i)) + " kg m^2)";
    if (principal[j] + principal[k] < principal[i] - slack)
      return "violates the triangle inequality on its principal moments (" + Kgm2(principal[0]) + ", " +
             Kgm2(principal[1]) + ", " + Kgm2(principal[2]) + " kg m^2: each must be at most the sum of the other two)";
  }
  return "";
}

// object.inertia: [ixx, iyy, izz, ixy, ixz, iyz] (kg m^2, about the com, object-frame axes), the
// tensor's entries as in URDF, checked by InertiaProblem.
Mat3 ReadInertia(const YamlReader& r) {
  const std::vector<double> v = r.Numbers("inertia", {});
  if (v.size() != 6) r.Fail("inertia", "must be a list of 6 numbers [ixx, iyy, izz, ixy, ixz, iyz] (kg m^2)");
  Mat3 inertia;
  inertia << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  const std::string problem = InertiaProblem(inertia);
  if (!problem.empty()) r.Fail("inertia", problem);
  return inertia;
}

// object.decomposition: how a one-surface object's dynamics body is split into convex parts.
void ReadDecomposition(const YamlReader& object, const WarningSink& warn, SceneObject* obj) {
  const YamlReader r = object.Child("decomposition");
  r.AllowOnly({"concavity", "min_clusters", "max_vertices_per_hull"});
  DecompositionOptions& d = obj->decomposition;
  d.concavity = r.Number("concavity", d.concavity);
  d.min_clusters = r.Integer("min_clusters", d.min_clusters);
  d.max_vertices_per_hull = r.Integer("max_vertices_per_hull", d.max_vertices_per_hull);
  std::string error;
  if (!d.IsValid(&error)) object.Fail("decomposition", error);
  if (obj->convex_parts)
    warn(obj->mesh_path + ": object.decomposition ignored: the object is a union of closed convex parts, used as they are");
}

// The com of a solid lies within its bounding box.
bool InsideBox(const Vec3& com, const BoundingBox& bbox) {
  const Vec3 margin = Vec3::Constant(1e-9 * bbox.Size().norm());
  return !((com.array() < (bbox.min - margin).array()).any() || (com.array() > (bbox.max + margin).array()).any());
}

// object.graspit: a GraspIt! object XML (docs/design.md section 19). The scene's mass, scale, com
// and inertia override the file's; its cog and inertia hold only at the file's own scaling.
SceneObject ReadGraspitObject(const YamlReader& r, const fs::path& dir, const WarningSink& keep, Scene* scene) {
  const std::string xml_path = Resolve(dir, ExpandGraspitVariable(r.String("graspit"), scene->path));
  const GraspitBody body = ReadGraspitBody(xml_path, keep);
  scene->files_read.push_back(xml_path);
  double mass = 0.3;  // GraspIt!'s default, 300 g
  if (r.Has("mass")) {
    mass = r.Number("mass");
    if (!(mass > 0.0)) r.Fail("mass", "must be positive");
  } else if (body.mass) {
    mass = *body.mass * kGraspitKilogram;
  } else if (keep) {
    keep(xml_path + ": no <mass> and no object.mass; GraspIt!'s default of 300 g is used");
  }
  const double scaling = r.Has("scale") ? r.Positive("scale", 1.0) : body.geometry_scaling;
  const bool own_scaling = scaling == body.geometry_scaling;
  if (!own_scaling && (body.cog || body.inertia) && keep)
    keep(xml_path + ": object.scale replaces <geometryScaling>; the file's <cog> and <inertia_matrix> are not used");
  Mesh mesh = LoadGraspitGeometry(body, scaling);
  scene->files_read.push_back(body.geometry_path);
  SceneObject obj = MakeSceneObject(std::move(mesh), mass, body.geometry_path, keep);
  obj.mesh_path = body.geometry_path;
  obj.scale = scaling * kGraspitMetre;
  if (own_scaling && body.cog) {
    const Vec3 com = *body.cog * kGraspitMetre;
    if (!InsideBox(com, obj.bbox)) throw InputError(xml_path, "<cog> lies outside the object's bounding box", body.cog_line);
    obj.mass_properties.com = com;
    obj.rho = MaxVertexDistance(obj.mesh, com);
  }
  if (own_scaling && body.inertia) {
    const Mat3 inertia = mass * *body.inertia * kGraspitMetre * kGraspitMetre;
    const std::string problem = InertiaProblem(inertia);
    if (!problem.empty()) throw InputError(xml_path, "<inertia_matrix> times the mass " + problem, body.inertia_line);
    obj.mass_properties.inertia = inertia;
  }
  if (own_scaling && (body.cog || body.inertia)) obj.mass_source = "graspit";
  return obj;
}

// The object's mass against the hand (docs/design.md section 4, "Parameter ranges"): the contact
// forces are of the order of the hand's largest tendon force F, so a weight m g above F is held,
// if at all, by friction at its limit, and one above 100 F by no grasp; an object under 1 g is
// lighter than a finger link by more than the solvers resolve well.
void CheckObjectMass(const YamlReader& r, double mass, const Hand& hand, const WarningSink& warn) {
  const double force = hand.max_force;
  ParamRange range;
  range.refuse_above = 100.0 * force / kStandardGravity;
  range.warn_below = 1e-3;
  range.warn_above = force / kStandardGravity;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g N", force);
  range.reason = std::string("the hand's largest tendon force is ") + buf +
                 "; a weight above it is held by friction at its limit if at all, above 100 times it by no "
                 "grasp, and an object under 1 g is lighter than the solvers resolve against finger links";
  const RangeVerdict v = CheckRange(range, mass, "kg");
  if (v.level == RangeVerdict::Level::kRefuse) r.Fail("mass", v.message);
  if (v.level == RangeVerdict::Level::kWarn && warn) warn(r.Located("mass", v.message));
}

// Steps a joint's natural period needs at the least (docs/design.md section 4, "Parameter ranges"):
// the SDM hand's stiffest joint (67 ms) keeps the mug's verdicts at 2 ms (33 steps) and begins to
// lose them at 3 ms (22 steps).
constexpr double kStepsPerJointPeriod = 25.0;

// dynamics.timestep against the hand's stiffest joint: the natural period 2 pi sqrt(I / k) of each
// joint swinging its child link (I about the joint axis; the link frame is the joint frame), a
// lower bound of the period with the rest of the finger; a warning when the shortest has fewer than
// kStepsPerJointPeriod steps.
void CheckStepAgainstJoints(const YamlReader& r, const Hand& hand, double timestep, const WarningSink& warn) {
  double period = std::numeric_limits<double>::infinity();
  const Joint* stiffest = nullptr;
  double inertia = 0.0;
  for (const Joint& jt : hand.joints) {
    const Link& link = hand.links[jt.child_link];
    const Vec3& c = link.com;
    const Mat3 about = link.inertia + link.mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    const double i = jt.axis.dot(about * jt.axis);
    const double t = 2.0 * kPi * std::sqrt(i / jt.stiffness);
    if (t < period) {
      period = t;
      stiffest = &jt;
      inertia = i;
    }
  }
  if (!stiffest || !(timestep * kStepsPerJointPeriod > period) || !warn) return;
  char buf[320];
  std::snprintf(buf, sizeof(buf),
                "%g s gives fewer than %g steps per natural period of the hand's stiffest joint '%s' (%.1f ms: "
                "stiffness %g N m/rad on %.3g kg m^2); at most %.2g s",
                timestep, kStepsPerJointPeriod, stiffest->name.c_str(), period * 1e3, stiffest->stiffness, inertia,
                period / kStepsPerJointPeriod);
  warn(r.Located("timestep", buf));
}

void ReadObject(const YamlReader& r, const fs::path& dir, const WarningSink& keep, Scene* scene) {
  r.AllowOnly({"mesh", "graspit", "mass", "scale", "pose", "com", "inertia", "decomposition"});
  const bool graspit = r.Has("graspit");
  if (graspit && r.Has("mesh")) r.Fail("graspit", "give one of 'mesh' and 'graspit'");
  std::optional<Vec3> com;
  std::optional<Mat3> inertia;
  auto read_overrides = [&] {
    if (r.Has("com")) com = r.Vector3("com", Vec3::Zero());
    if (r.Has("inertia")) inertia = ReadInertia(r);
  };
  if (graspit) {
    read_overrides();
    scene->object = ReadGraspitObject(r, dir, keep, scene);
  } else {
    const std::string mesh_path = Resolve(dir, r.String("mesh"));
    const double mass = r.Number("mass");
    if (!(mass > 0.0)) r.Fail("mass", "must be positive");
    const double scale = r.Positive("scale", 1.0);
    read_overrides();
    Mesh mesh = LoadMesh(mesh_path, scale);
    scene->files_read.push_back(mesh_path);
    scene->object = MakeSceneObject(std::move(mesh), mass, mesh_path, keep);
    scene->object.mesh_path = mesh_path;
    scene->object.scale = scale;
  }
  SceneObject& obj = scene->object;
  CheckObjectMass(r, obj.mass, scene->hand, keep);
  if (com) {
    if (!InsideBox(*com, obj.bbox)) r.Fail("com", "lies outside the object's bounding box");
    obj.mass_properties.com = *com;
    obj.rho = MaxVertexDistance(obj.mesh, *com);
  }
  if (inertia) obj.mass_properties.inertia = *inertia;
  if (com || inertia) obj.mass_source = "scene";
  if (r.Has("decomposition")) ReadDecomposition(r, keep, &obj);
  if (r.Has("pose")) {
    const YamlReader p = r.Child("pose");
    p.AllowOnly({"xyz", "rpy_deg"});
    const Vec3 rpy = p.Vector3("rpy_deg", Vec3::Zero());
    scene->object.pose = PoseFromXyzRpy(p.Vector3("xyz", Vec3::Zero()),
                                        Vec3(Deg2Rad(rpy.x()), Deg2Rad(rpy.y()), Deg2Rad(rpy.z())));
  }
}

// "'a', 'b' or 'c'".
std::string ChoiceList(const std::vector<std::string>& choices) {
  std::string out;
  for (size_t i = 0; i < choices.size(); ++i)
    out += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + ("'" + choices[i] + "'");
  return out;
}

// The range check of a number read for `p` (ParamRange): refused with InputError, or warned.
void CheckParamRange(const YamlReader& r, const SceneParam& p, double value, const WarningSink& warn) {
  const RangeVerdict v = CheckRange(p.check.range, value, p.unit);
  if (v.level == RangeVerdict::Level::kRefuse) r.Fail(p.key, v.message);
  if (v.level == RangeVerdict::Level::kWarn && warn) warn(r.Located(p.key, v.message));
}

// Reads one described parameter from its section's map, the current value as the default; a
// number given in the file is also checked against its range.
ParamValue ReadParam(const YamlReader& r, const SceneParam& p, const ParamValue& current, const WarningSink& warn) {
  const ParamCheck& c = p.check;
  const bool given = r.Has(p.key);
  switch (c.kind) {
    case ParamCheck::Kind::kPositive:
    case ParamCheck::Kind::kNonNegative: {
      const double v = c.kind == ParamCheck::Kind::kPositive ? r.Positive(p.key, std::get<double>(current))
                                                             : r.NonNegative(p.key, std::get<double>(current));
      if (given) CheckParamRange(r, p, v, warn);
      return v;
    }
    case ParamCheck::Kind::kIntegerAtLeast: {
      const int v = r.Integer(p.key, std::get<int>(current));
      if (v < c.min) r.Fail(p.key, "must be at least " + std::to_string(c.min));
      if (given) CheckParamRange(r, p, v, warn);
      return v;
    }
    case ParamCheck::Kind::kIntegerWithin: {
      const int v = r.Integer(p.key, std::get<int>(current));
      if (v < c.min || v > c.max)
        r.Fail(p.key, c.subject + " must be within " + std::to_string(c.min) + ".." + std::to_string(c.max) +
                          (p.unit.empty() ? "" : " " + p.unit));
      return v;
    }
    case ParamCheck::Kind::kOneOf: {
      const std::string v = r.String(p.key, std::get<std::string>(current));
      if (std::find(c.choices.begin(), c.choices.end(), v) == c.choices.end())
        r.Fail(p.key, "must be " + ChoiceList(c.choices) + ", got '" + v + "'");
      return v;
    }
    case ParamCheck::Kind::kNumberList: {
      std::vector<double> v = r.Numbers(p.key, std::get<std::vector<double>>(current));
      if (v.empty()) r.Fail(p.key, "must not be empty");
      return v;
    }
    case ParamCheck::Kind::kFaceList: {
      std::vector<std::string> v = r.Strings(p.key, std::get<std::vector<std::string>>(current));
      std::string names;
      for (const std::string& f : c.choices) names += (names.empty() ? "" : ", ") + f;
      for (const std::string& f : v)
        if (std::find(c.choices.begin(), c.choices.end(), f) == c.choices.end())
          r.Fail(p.key, "unknown face '" + f + "' (use " + names + ")");
      return v;
    }
  }
  r.Fail(p.key, "unsupported parameter kind");
}

void ReadSection(const YamlReader& r, const ParamSection& section, const WarningSink& warn, SceneFile* file) {
  std::set<std::string> keys;
  for (const SceneParam& p : section.params) keys.insert(p.key);
  r.AllowOnly(keys);
  ContactParams& contact = file->scene.contact;
  for (const SceneParam& p : section.params)
    p.set(&contact, &file->options, ReadParam(r, p, p.get(contact, file->options), warn));
}

// Parts with more triangles than this are tested for convexity against their hull (the direct
// test of IsConvex is quadratic).
constexpr size_t kDirectConvexityTriangles = 4000;

// IsConvex's test (no vertex more than `tolerance` (m) outside any face's plane), each face's
// farthest vertex found by climbing the edges of the vertices' convex hull: on a convex polytope
// a vertex no neighbour improves on is the farthest.
bool HullSupportsEveryFace(const MeshPart& part, double tolerance) {
  MeshPart hull;
  try {
    hull = ConvexHullPart(part.vertices, "hull");
  } catch (const std::invalid_argument&) {
    return false;  // flat
  }
  std::vector<std::vector<int>> next(hull.vertices.size());
  for (const Eigen::Vector3i& t : hull.triangles)
    for (int k = 0; k < 3; ++k) next[t[k]].push_back(t[(k + 1) % 3]);
  const double size = ComputeBoundingBox(part).Size().norm();
  const double min_double_area = 1e-12 * size * size;
  int at = 0;
  for (const Eigen::Vector3i& t : part.triangles) {
    const Vec3& a = part.vertices[t[0]];
    const Vec3 n = (part.vertices[t[1]] - a).cross(part.vertices[t[2]] - a);
    const double norm = n.norm();
    if (norm <= min_double_area) continue;  // sliver, as IsConvex
    const Vec3 unit = n / norm;
    double best = unit.dot(hull.vertices[at] - a);
    for (bool moved = true; moved;) {
      moved = false;
      for (int v : next[at]) {
        const double d = unit.dot(hull.vertices[v] - a);
        if (d > best) {
          best = d;
          at = v;
          moved = true;
        }
      }
    }
    if (best > tolerance) return false;
  }
  return true;
}

bool IsConvexPart(const MeshPart& part, double tolerance) {
  return part.triangles.size() <= kDirectConvexityTriangles ? IsConvex(part, tolerance)
                                                             : HullSupportsEveryFace(part, tolerance);
}

// True when every part is closed with positive volume (what ComputeMassProperties needs).
bool PartsClosed(const Mesh& mesh, std::string* why) {
  for (const MeshPart& part : mesh.parts) {
    if (!IsClosed(part)) {
      *why = "part '" + part.name + "' is not closed";
      return false;
    }
    double volume = 0.0;
    Vec3 first;
    Mat3 second;
    PartMoments(part, &volume, &first, &second);
    if (!(volume > 0.0)) {
      *why = "part '" + part.name + "' is inside out";
      return false;
    }
  }
  return true;
}

std::string Holes(int n) { return std::to_string(n) + (n == 1 ? " hole" : " holes"); }

}  // namespace

SceneObject MakeSceneObject(Mesh mesh, double mass, const std::string& source, const WarningSink& warn) {
  if (mesh.Empty()) throw InputError(source, "mesh has no triangles");
  for (const MeshPart& part : mesh.parts)
    for (const Vec3& v : part.vertices)
      if (!v.allFinite()) throw InputError(source, "mesh part '" + part.name + "' has a non-finite vertex");
  if (!(mass > 0.0) || !std::isfinite(mass))
    throw InputError(source, "object mass must be positive and finite (got " + std::to_string(mass) + " kg)");
  SceneObject obj;
  obj.mesh_path = source;
  obj.mass = mass;
  std::string why;
  if (PartsClosed(mesh, &why)) {
    // Closed convex parts: used part by part, mass properties summed over them.
    obj.mass_properties = ComputeMassProperties(mesh, mass, source);
    obj.bbox = ComputeBoundingBox(mesh);
    obj.rho = MaxVertexDistance(mesh, obj.mass_properties.com);
    const double tolerance = 1e-6 * (1.0 + obj.rho);
    const auto concave = std::find_if(mesh.parts.begin(), mesh.parts.end(),
                                      [&](const MeshPart& part) { return !IsConvexPart(part, tolerance); });
    if (concave == mesh.parts.end()) {
      if (!(obj.rho > 0.0)) throw InputError(source, "degenerate mesh (all vertices at one point)");
      obj.mesh = std::move(mesh);
      return obj;
    }
    why = "part '" + concave->name + "' is not convex";
  }

  // One surface, repaired.
  MeshRepairReport report;
  MeshPart surface = RepairSurface(mesh, MeshRepairOptions{}, source, &report);
  double volume = 0.0;
  Vec3 first;
  Mat3 second;
  PartMoments(report.holes > 0 ? FilledCopy(surface) : surface, &volume, &first, &second);
  if (!(volume > 0.0))
    throw InputError(source, "the mesh encloses no volume (" + std::to_string(volume) + " m^3)");
  auto say = [&](const std::string& message) {
    if (warn) warn(source + ": " + message);
  };
  if (mesh.parts.size() > 1) say(why + "; the " + std::to_string(mesh.parts.size()) + " parts are used as one surface");
  if (report.Repaired()) say("repaired: " + report.Summary());
  if (report.holes > 0) say("open mesh with " + Holes(report.holes) + "; mass properties from a filled copy");
  if (report.non_manifold_edges > 0)
    say(std::to_string(report.non_manifold_edges) + " non-manifold edge" + (report.non_manifold_edges == 1 ? "" : "s") +
        " (shared by more than two triangles)");
  obj.convex_parts = false;
  obj.mass_properties = MassPropertiesFromMoments(mass, volume, first, second);
  obj.mass_source = report.holes > 0 ? "filled copy" : "mesh";
  obj.mesh.parts.assign(1, surface);
  obj.bbox = ComputeBoundingBox(surface);
  obj.rho = MaxVertexDistance(obj.mesh, obj.mass_properties.com);
  obj.surface = std::move(surface);
  obj.repair = report;
  return obj;
}

SceneFile LoadSceneFile(const std::string& path, const WarningSink& warn) {
  const YAML::Node root = LoadYamlFile(path);
  SceneFile file;
  Scene& scene = file.scene;
  QuasistaticOptions& qs = file.options.quasistatic;
  scene.path = path;
  scene.files_read.push_back(path);
  const YamlReader r(root, path, "");
  std::set<std::string> keys = {"name", "hand", "object"};
  for (const ParamSection& section : SceneParamSections()) keys.insert(section.name);
  r.AllowOnly(keys);
  const fs::path dir = fs::path(path).parent_path();
  scene.name = r.String("name");
  if (scene.name.empty() || scene.name.find('/') != std::string::npos)
    r.Fail("name", "must be a non-empty name without '/'");
  const WarningSink keep = [&](const std::string& message) {
    scene.warnings.push_back(message);
    if (warn) warn(message);
  };
  scene.hand = LoadHand(Resolve(dir, r.String("hand")), &scene.files_read, keep);
  ReadObject(r.Child("object"), dir, keep, &scene);
  const std::string reach = ReachWarning(scene.hand, scene.object);
  if (!reach.empty()) keep(reach);
  for (const ParamSection& section : SceneParamSections())
    if (r.Has(section.name)) ReadSection(r.Child(section.name), section, keep, &file);
  CheckStepAgainstJoints(r.Has("dynamics") ? r.Child("dynamics") : YamlReader(YAML::Node(YAML::NodeType::Map), path, "dynamics"),
                         scene.hand, file.options.dynamics.timestep, keep);
  if (!scene.hand.tendons.empty()) {
    // Each tendon has its own max_force; the ramp ends at the largest (docs/design.md section 4).
    if (r.Has("quasistatic") && r.Child("quasistatic").Has("tendon_force"))
      r.Child("quasistatic").Fail("tendon_force", "is set by the hand's tendons (each its own max_force); remove it");
    qs.tendon_force = scene.hand.max_force;
  }
  if (qs.tendon_force > scene.hand.max_force + 1e-9)
    r.Fail("quasistatic", "tendon_force exceeds the hand's max_force (" +
                              std::to_string(scene.hand.max_force) + " N)");
  return file;
}

Scene LoadScene(const std::string& path, const WarningSink& warn) { return LoadSceneFile(path, warn).scene; }

RunOptions HandRunOptions(const Hand& hand, const std::string& source) {
  RunOptions options;
  QuasistaticOptions& qs = options.quasistatic;
  if (!hand.tendons.empty()) qs.tendon_force = hand.max_force;  // the ramp's end
  if (qs.tendon_force > hand.max_force + 1e-9)
    throw InputError(source, "the default tendon_force (" + std::to_string(qs.tendon_force) +
                                 " N) exceeds the hand's max_force (" + std::to_string(hand.max_force) + " N)");
  return options;
}

}  // namespace graspsim
