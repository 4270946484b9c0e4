// URDF (urdfdom) -> Hand: kinematics, geometry and inertias. Fixed joints are merged into their
// parent link (geometry and inertia); urdfdom's console messages are captured for the errors.
#include "core/urdf_io.h"

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "core/mesh_io.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// Collects urdfdom's messages so they can be put in the InputError.
class CaptureOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) text_ += (text_.empty() ? "" : "; ") + text;
  }
  std::string text_;
};

std::mutex& UrdfMutex() {
  static std::mutex m;
  return m;
}

Pose ToPose(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  out.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                     .normalized()
                     .toRotationMatrix();
  return out;
}

std::string ResolveMeshPath(const std::string& filename, const std::string& base_dir) {
  std::string f = filename;
  const std::string file_scheme = "file://";
  const std::string package_scheme = "package://";
  if (f.rfind(file_scheme, 0) == 0) f = f.substr(file_scheme.size());
  if (f.rfind(package_scheme, 0) == 0) {
    // package://pkg/rel/path: looked up relative to the URDF's folder, with and without `pkg`.
    std::string rest = f.substr(package_scheme.size());
    const size_t slash = rest.find('/');
    const std::string without_pkg = slash == std::string::npos ? rest : rest.substr(slash + 1);
    // The non-throwing form: a name the file system refuses (too long, say) is simply not there,
    // and the mesh loader then names the file it cannot open.
    std::error_code ec;
    if (fs::exists(fs::path(base_dir) / without_pkg, ec)) return (fs::path(base_dir) / without_pkg).string();
    return (fs::path(base_dir) / rest).string();
  }
  if (fs::path(f).is_absolute()) return f;
  return (fs::path(base_dir) / f).string();
}

Shape ToShape(const urdf::Geometry& g, const Pose& origin, const std::string& where,
              const std::string& source, const std::string& mesh_base_dir,
              std::vector<std::string>* files_read) {
  Shape s;
  s.origin = origin;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      s.type = Shape::Type::kBox;
      s.box_size = Vec3(b.dim.x, b.dim.y, b.dim.z);
      if (!(s.box_size.minCoeff() > 0.0)) throw InputError(source, where + ": box size must be positive");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      s.type = Shape::Type::kCylinder;
      s.radius = c.radius;
      s.length = c.length;
      if (!(s.radius > 0.0 && s.length > 0.0))
        throw InputError(source, where + ": cylinder radius and length must be positive");
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.type = Shape::Type::kSphere;
      s.radius = static_cast<const urdf::Sphere&>(g).radius;
      if (!(s.radius > 0.0)) throw InputError(source, where + ": sphere radius must be positive");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      s.type = Shape::Type::kMesh;
      const std::string path = ResolveMeshPath(m.filename, mesh_base_dir);
      if (m.scale.x != m.scale.y || m.scale.x != m.scale.z)
        throw InputError(source, where + ": non-uniform mesh scale is not supported");
      s.mesh = LoadMesh(path, m.scale.x);
      if (files_read) files_read->push_back(path);
      break;
    }
  }
  return s;
}

// Shapes of one URDF link (collision geometry, else visual), in the link frame.
std::vector<Shape> LinkShapes(const urdf::Link& link, const std::string& source,
                              const std::string& mesh_base_dir, std::vector<std::string>* files_read) {
  std::vector<Shape> out;
  const std::string where = "link '" + link.name + "'";
  for (const auto& c : link.collision_array)
    if (c && c->geometry)
      out.push_back(ToShape(*c->geometry, ToPose(c->origin), where + " <collision>", source,
                            mesh_base_dir, files_read));
  if (out.empty())
    for (const auto& v : link.visual_array)
      if (v && v->geometry)
        out.push_back(ToShape(*v->geometry, ToPose(v->origin), where + " <visual>", source,
                              mesh_base_dir, files_read));
  return out;
}

// Mass, com and inertia (about the com, link axes) of a URDF link; validated.
void LinkInertial(const urdf::Link& link, const std::string& source, Link* out) {
  const std::string where = "link '" + link.name + "' <inertial>";
  if (!link.inertial) {
    out->mass = 0.0;
    return;
  }
  const urdf::Inertial& in = *link.inertial;
  if (!std::isfinite(in.mass) || in.mass <= 0.0)
    throw InputError(source, where + ": mass must be positive and finite, got " + std::to_string(in.mass));
  Mat3 local;
  local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!local.allFinite()) throw InputError(source, where + ": inertia is not finite");
  const Pose origin = ToPose(in.origin);
  out->mass = in.mass;
  out->com = origin.translation();
  out->inertia = origin.linear() * local * origin.linear().transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(out->inertia);
  if (eig.eigenvalues().minCoeff() <= 0.0)
    throw InputError(source, where + ": inertia must be positive definite");
}

// Adds a rigid child (fixed joint, `offset` = child frame in the parent frame) into `parent`.
void MergeFixedChild(const Link& child, const Pose& offset, Link* parent) {
  for (Shape s : child.shapes) {
    s.origin = offset * s.origin;
    parent->shapes.push_back(s);
  }
  const double m = parent->mass + child.mass;
  if (child.mass <= 0.0) return;
  const Vec3 child_com = offset * child.com;
  const Vec3 com = (parent->mass * parent->com + child.mass * child_com) / m;
  auto shifted = [&](const Mat3& inertia, double mass, const Vec3& at) {
    const Vec3 d = at - com;
    return Mat3(inertia + mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  const Mat3 child_inertia = offset.linear() * child.inertia * offset.linear().transpose();
  parent->inertia = shifted(parent->inertia, parent->mass, parent->com) +
                    shifted(child_inertia, child.mass, child_com);
  parent->com = com;
  parent->mass = m;
}

struct UrdfBuilder {
  const urdf::ModelInterface& model;
  std::string source;
  std::string mesh_base_dir;
  std::vector<std::string>* files_read;
  Hand* hand;

  Link MakeLink(const urdf::Link& ul) {
    Link link;
    link.name = ul.name;
    link.shapes = LinkShapes(ul, source, mesh_base_dir, files_read);
    LinkInertial(ul, source, &link);
    return link;
  }

  // Folds every fixed-joint descendant of `ul` into `link` (recursively).
  void MergeFixedDescendants(const urdf::Link& ul, const Pose& offset, Link* link,
                             std::vector<const urdf::Link*>* movable_children,
                             std::vector<Pose>* movable_offsets) {
    for (const auto& cj : ul.child_joints) {
      const urdf::Link* child = model.getLink(cj->child_link_name).get();
      const Pose joint_origin = offset * ToPose(cj->parent_to_joint_origin_transform);
      if (cj->type == urdf::Joint::FIXED) {
        Link merged = MakeLink(*child);
        MergeFixedChild(merged, joint_origin, link);
        MergeFixedDescendants(*child, joint_origin, link, movable_children, movable_offsets);
      } else {
        movable_children->push_back(child);
        movable_offsets->push_back(joint_origin);
      }
    }
  }

  void AddSubtree(const urdf::Link& ul, int parent_joint, int finger) {
    const int index = hand->NumLinks();
    hand->links.push_back(MakeLink(ul));
    hand->links[index].parent_joint = parent_joint;
    hand->links[index].finger = finger;
    std::vector<const urdf::Link*> children;
    std::vector<Pose> offsets;
    MergeFixedDescendants(ul, Pose::Identity(), &hand->links[index], &children, &offsets);
    for (size_t c = 0; c < children.size(); ++c) {
      const urdf::Joint& uj = *children[c]->parent_joint;
      const std::string where = "joint '" + uj.name + "'";
      if (uj.type != urdf::Joint::REVOLUTE) {
        static const std::map<int, std::string> names = {
            {urdf::Joint::CONTINUOUS, "continuous"}, {urdf::Joint::PRISMATIC, "prismatic"},
            {urdf::Joint::FLOATING, "floating"},     {urdf::Joint::PLANAR, "planar"},
            {urdf::Joint::UNKNOWN, "unknown"}};
        const auto it = names.find(uj.type);
        throw InputError(source, where + ": unsupported joint type '" +
                                     (it == names.end() ? std::string("?") : it->second) +
                                     "' (only revolute joints with limits, and fixed joints, are supported)");
      }
      if (!uj.limits) throw InputError(source, where + ": revolute joint needs <limit lower upper>");
      Joint jt;
      jt.name = uj.name;
      jt.parent_link = index;
      jt.origin = offsets[c];
      jt.axis = Vec3(uj.axis.x, uj.axis.y, uj.axis.z);
      if (!(jt.axis.norm() > 0.0)) throw InputError(source, where + ": axis must not be zero");
      jt.axis.normalize();
      jt.lower = uj.limits->lower;
      jt.upper = uj.limits->upper;
      if (!(jt.lower <= jt.upper)) throw InputError(source, where + ": limit lower > upper");
      const int child_finger = finger >= 0 ? finger : static_cast<int>(hand->fingers.size());
      if (finger < 0) hand->fingers.push_back(Finger{children[c]->name, {}, {}});
      jt.finger = child_finger;
      const int joint_index = hand->NumJoints();
      hand->joints.push_back(jt);
      hand->links[index].child_joints.push_back(joint_index);
      hand->joints[joint_index].child_link = hand->NumLinks();
      hand->fingers[child_finger].joints.push_back(joint_index);
      hand->fingers[child_finger].links.push_back(hand->NumLinks());
      AddSubtree(*children[c], joint_index, child_finger);
    }
  }
};

// tinyxml 2.6, under urdfdom, parses nested elements by recursion without a limit, and the builder
// above recurses along the kinematic tree: deeper XML and more links than these are refused.
constexpr int kMaxXmlDepth = 100;
constexpr size_t kMaxLinks = 1000;

// Element nesting depth as tinyxml sees it: comments and CDATA skipped, quoted values in tags.
int XmlDepth(const std::string& xml) {
  int depth = 0, deepest = 0;
  for (size_t i = xml.find('<'); i != std::string::npos; i = xml.find('<', i + 1)) {
    const char next = i + 1 < xml.size() ? xml[i + 1] : '\0';
    size_t end = std::string::npos;
    if (xml.compare(i, 4, "<!--") == 0) {
      end = xml.find("-->", i);
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      end = xml.find("]]>", i);
    } else if (next == '!' || next == '?') {
      end = xml.find('>', i);
    } else {
      char quote = 0;
      for (end = i + 1; end < xml.size() && (quote != 0 || xml[end] != '>'); ++end) {
        if (quote == 0 && (xml[end] == '"' || xml[end] == '\'')) {
          quote = xml[end];
        } else if (xml[end] == quote) {
          quote = 0;
        }
      }
      if (next == '/') {
        --depth;
      } else if (end >= xml.size() || xml[end - 1] != '/') {
        deepest = std::max(deepest, ++depth);
      }
    }
    if (end == std::string::npos || end >= xml.size()) break;
    i = end;
  }
  return deepest;
}

}  // namespace

Hand ParseUrdf(const std::string& urdf_xml, const std::string& source, const std::string& palm_link,
               const std::string& mesh_base_dir, std::vector<std::string>* files_read) {
  if (XmlDepth(urdf_xml) > kMaxXmlDepth)
    throw InputError(source, "invalid URDF: elements nested deeper than " + std::to_string(kMaxXmlDepth));
  urdf::ModelInterfaceSharedPtr model;
  std::string messages;
  {
    std::lock_guard<std::mutex> lock(UrdfMutex());
    CaptureOutput capture;
    console_bridge::useOutputHandler(&capture);
    model = urdf::parseURDF(urdf_xml);
    console_bridge::restorePreviousOutputHandler();
    messages = capture.text_;
  }
  if (!model) throw InputError(source, "invalid URDF: " + (messages.empty() ? "parse failed" : messages));
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw InputError(source, "invalid URDF: no root link");
  if (model->links_.size() > kMaxLinks)
    throw InputError(source, "URDF has " + std::to_string(model->links_.size()) + " links, more than the " +
                                 std::to_string(kMaxLinks) + " supported");
  if (!palm_link.empty() && root->name != palm_link) {
    if (!model->getLink(palm_link))
      throw InputError(source, "palm link '" + palm_link + "' is not a <link> of the URDF");
    throw InputError(source, "palm link '" + palm_link + "' must be the URDF's root link (root is '" +
                                 root->name + "')");
  }
  Hand hand;
  hand.name = model->getName();
  UrdfBuilder builder{*model, source, mesh_base_dir, files_read, &hand};
  builder.AddSubtree(*root, -1, -1);
  if (hand.NumJoints() == 0) throw InputError(source, "URDF has no revolute joint: not a hand");
  return hand;
}

Hand LoadUrdf(const std::string& urdf_path, const std::string& palm_link,
              std::vector<std::string>* files_read) {
  std::error_code ec;
  std::ifstream in(urdf_path);
  if (!in || !fs::is_regular_file(urdf_path, ec))
    throw InputError(urdf_path, "cannot open URDF file (missing, unreadable or not a regular file)");
  std::stringstream text;
  text << in.rdbuf();
  if (files_read) files_read->push_back(urdf_path);
  Hand hand = ParseUrdf(text.str(), urdf_path, palm_link, fs::path(urdf_path).parent_path().string(),
                        files_read);
  hand.urdf_path = urdf_path;
  return hand;
}

}  // namespace graspsim
