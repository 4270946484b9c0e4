// Scene loading and validation (docs/design.md section 4).
#include "core/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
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

// "'a', 'b' or 'c'".
std::string ChoiceList(const std::vector<std::string>& choices) {
  std::string out;
  for (size_t i = 0; i < choices.size(); ++i)
    out += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + ("'" + choices[i] + "'");
  return out;
}

// Reads one described parameter from its section's map, the current value as the default.
ParamValue ReadParam(const YamlReader& r, const SceneParam& p, const ParamValue& current) {
  const ParamCheck& c = p.check;
  switch (c.kind) {
    case ParamCheck::Kind::kPositive:
      return r.Positive(p.key, std::get<double>(current));
    case ParamCheck::Kind::kNonNegative:
      return r.NonNegative(p.key, std::get<double>(current));
    case ParamCheck::Kind::kIntegerAtLeast: {
      const int v = r.Integer(p.key, std::get<int>(current));
      if (v < c.min) r.Fail(p.key, "must be at least " + std::to_string(c.min));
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

void ReadSection(const YamlReader& r, const ParamSection& section, Scene* scene) {
  std::set<std::string> keys;
  for (const SceneParam& p : section.params) keys.insert(p.key);
  r.AllowOnly(keys);
  for (const SceneParam& p : section.params) p.set(scene, ReadParam(r, p, p.get(*scene)));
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
  std::set<std::string> keys = {"name", "hand", "object"};
  for (const ParamSection& section : SceneParamSections()) keys.insert(section.name);
  r.AllowOnly(keys);
  const fs::path dir = fs::path(path).parent_path();
  scene.name = r.String("name");
  if (scene.name.empty() || scene.name.find('/') != std::string::npos)
    r.Fail("name", "must be a non-empty name without '/'");
  scene.hand = LoadHand(Resolve(dir, r.String("hand")), &scene.files_read);
  ReadObject(r.Child("object"), dir, warn, &scene);
  for (const ParamSection& section : SceneParamSections())
    if (r.Has(section.name)) ReadSection(r.Child(section.name), section, &scene);
  if (scene.quasistatic.tendon_force > scene.hand.max_force + 1e-9)
    r.Fail("quasistatic", "tendon_force exceeds the hand's max_force (" +
                              std::to_string(scene.hand.max_force) + " N)");
  return scene;
}

}  // namespace graspsim
