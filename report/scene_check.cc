#include "report/scene_check.h"

#include <cstdarg>
#include <cstdio>
#include <string>

#include "core/scene_params.h"
#include "experiment/size_check.h"

namespace graspsim {
namespace {

std::string Format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  return buf;
}

}  // namespace

void PrintSceneCheck(const Scene& scene, const RunOptions& options, std::ostream& out,
                     const Decomposition* decomposition) {
  const Hand& hand = scene.hand;
  const SceneObject& obj = scene.object;
  out << "scene " << scene.name << " (" << scene.path << "): OK\n";
  out << "files read:\n";
  for (const std::string& f : scene.files_read) out << "  " << f << "\n";
  out << Format("hand %s: %d links, %d joints, %zu fingers, max tendon force %.1f N\n",
                hand.name.c_str(), hand.NumLinks(), hand.NumJoints(), hand.fingers.size(), hand.max_force);
  if (hand.torque_ratio > 0.0)
    out << Format("  design: torque ratio %.3f, stiffness ratio %.3f\n", hand.torque_ratio,
                  hand.stiffness_ratio);
  out << Format("  %-14s %-12s %9s %9s %9s %12s %14s %12s\n", "joint", "finger", "lower", "upper",
                "rest", "moment_arm", "stiffness", "free@alpha");
  out << Format("  %-14s %-12s %9s %9s %9s %12s %14s %12s\n", "", "", "(deg)", "(deg)", "(deg)", "(mm)",
                "(N m/rad)", "(deg)");
  const VecX free_q = hand.FreePosture(options.quasistatic.tendon_force);
  for (int j = 0; j < hand.NumJoints(); ++j) {
    const Joint& jt = hand.joints[j];
    out << Format("  %-14s %-12s %9.1f %9.1f %9.1f %12.2f %14.4f %12.1f\n", jt.name.c_str(),
                  hand.fingers[jt.finger].name.c_str(), Rad2Deg(jt.lower), Rad2Deg(jt.upper),
                  Rad2Deg(jt.rest), jt.moment_arm * 1e3, jt.stiffness, Rad2Deg(free_q[j]));
  }
  out << Format("  (free@alpha: the unobstructed posture at the tendon force %.1f N)\n",
                options.quasistatic.tendon_force);
  for (const Tendon& t : hand.tendons) {
    std::string arms;
    for (int j = 0; j < hand.NumJoints(); ++j)
      if (t.moment_arm[j] != 0.0) arms += Format(" %s %.2f mm", hand.joints[j].name.c_str(), t.moment_arm[j] * 1e3);
    out << Format("  tendon %s: max force %.1f N, moment arms%s\n", t.name.c_str(), t.max_force, arms.c_str());
  }
  if (!hand.tendons.empty())
    out << "  (the joints' moment_arm column is the one-tendon form's; each tendon pulls min(alpha, its max force))\n";
  const Vec3 size = obj.bbox.Size() * 1e3;
  const Vec3 com = obj.mass_properties.com * 1e3;
  out << Format("object %s: %zu parts, %d vertices, %d triangles\n", obj.mesh_path.c_str(),
                obj.mesh.parts.size(), obj.mesh.NumVertices(), obj.mesh.NumTriangles());
  out << Format("  bounding box: %.1f x %.1f x %.1f mm (min %.1f %.1f %.1f, max %.1f %.1f %.1f mm)\n",
                size.x(), size.y(), size.z(), obj.bbox.min.x() * 1e3, obj.bbox.min.y() * 1e3,
                obj.bbox.min.z() * 1e3, obj.bbox.max.x() * 1e3, obj.bbox.max.y() * 1e3,
                obj.bbox.max.z() * 1e3);
  out << Format("  mass %.3f kg, volume %.1f cm^3, centre of mass (%.1f, %.1f, %.1f) mm, rho %.1f mm\n",
                obj.mass, obj.mass_properties.volume * 1e6, com.x(), com.y(), com.z(), obj.rho * 1e3);
  if (obj.convex_parts)
    out << "  geometry: convex parts" << (obj.mass_source == "scene" ? ", mass properties from scene" : "") << "\n";
  else
    out << "  geometry: one surface (" << obj.repair.Summary() << "), mass properties from " << obj.mass_source << "\n";
  if (!obj.convex_parts && decomposition) {
    const double bound = DeviationBound(obj.surface);
    out << Format("  dynamics body: convex decomposition, %zu parts, deviation %.2f mm, %s the bound %.2f mm (%s in "
                  "%.2f s)\n",
                  decomposition->hulls.size(), decomposition->deviation * 1e3,
                  decomposition->deviation <= bound ? "within" : "BEYOND", bound * 1e3,
                  decomposition->from_cache ? "loaded from the cache" : "computed", decomposition->seconds);
  }
  out << "  size: " << SizeEstimateText(EstimateSize(scene, options.planner)) << "\n";
  const Mat3& I = obj.mass_properties.inertia;
  out << Format("  inertia about com (kg m^2): xx %.3e yy %.3e zz %.3e xy %.3e xz %.3e yz %.3e\n", I(0, 0),
                I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  for (const ParamSection& section : SceneParamSections()) {
    out << section.name << ":\n";
    for (const SceneParam& p : section.params) {
      const std::string value = ParamValueText(p.get(scene.contact, options)) + (p.unit.empty() ? "" : " " + p.unit);
      out << Format("  %-22s %-28s %s\n", p.key.c_str(), value.c_str(), p.meaning.c_str());
    }
  }
  if (!scene.warnings.empty()) {
    out << "warnings:\n";
    for (const std::string& w : scene.warnings) out << "  " << w << "\n";
  }
}

}  // namespace graspsim
