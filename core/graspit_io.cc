// GraspIt! body and robot XML (tinyxml) -> graspsim's Mesh and Hand (docs/design.md section 19).
// The only file that sees a tinyxml type.
#include "core/graspit_io.h"

#include <Eigen/Eigenvalues>
#include <tinyxml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "core/inventor_io.h"
#include "core/mesh_io.h"
#include "core/scene.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// GraspIt!'s force unit (g mm / s^2) in newtons, and its <springStiffness> unit (N mm/rad) in N m/rad.
constexpr double kGraspitNewton = 1e-6;
constexpr double kGraspitStiffness = 1e-3;
// GraspIt!'s mass for a body XML without <mass> (DynamicBody::defaultMass), grams.
constexpr double kGraspitDefaultMass = 300.0;

// One XML file, its parse tree and the helpers that throw InputError naming it and the line.
class XmlFile {
 public:
  explicit XmlFile(const std::string& path) : path_(path), doc_(path.c_str()) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      throw InputError(path, "cannot open GraspIt! XML file (missing, unreadable or not a regular file)");
    if (!doc_.LoadFile())
      throw InputError(path, std::string("invalid XML: ") + doc_.ErrorDesc(), doc_.ErrorRow() > 0 ? doc_.ErrorRow() : -1);
    if (!doc_.RootElement()) throw InputError(path, "invalid XML: no root element");
  }
  const std::string& path() const { return path_; }
  const TiXmlElement& root() const { return *doc_.RootElement(); }

  [[noreturn]] void Fail(const TiXmlNode& at, const std::string& message) const {
    throw InputError(path_, message, at.Row() > 0 ? at.Row() : -1);
  }
  std::string Where(const TiXmlElement& e) const { return "<" + std::string(e.Value()) + ">"; }

  static std::string Text(const TiXmlElement& e) {
    const char* t = e.GetText();
    std::string s = t ? t : "";
    const size_t b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
  }
  // The element's text as `count` whitespace-separated finite numbers (count 0: any number of them).
  std::vector<double> Numbers(const TiXmlElement& e, size_t count, const std::string& what) const {
    std::istringstream in(Text(e));
    std::vector<double> out;
    std::string word;
    while (in >> word) out.push_back(ParseNumber(e, word, what));
    if (count > 0 && out.size() != count)
      Fail(e, Where(e) + " must hold " + std::to_string(count) + " numbers (" + what + "), got " +
                  std::to_string(out.size()));
    return out;
  }
  double Number(const TiXmlElement& e, const std::string& what) const { return Numbers(e, 1, what)[0]; }
  double ParseNumber(const TiXmlElement& e, const std::string& word, const std::string& what) const {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(word.c_str(), &end);
    if (word.empty() || end != word.c_str() + word.size() || errno == ERANGE || !std::isfinite(v))
      Fail(e, Where(e) + ": '" + word + "' is not a number (" + what + ")");
    return v;
  }

 private:
  std::string path_;
  TiXmlDocument doc_;
};

const TiXmlElement* Child(const TiXmlElement& parent, const char* name) { return parent.FirstChildElement(name); }

std::vector<const TiXmlElement*> Children(const TiXmlElement& parent, const char* name) {
  std::vector<const TiXmlElement*> out;
  for (const TiXmlElement* e = parent.FirstChildElement(name); e; e = e->NextSiblingElement(name)) out.push_back(e);
  return out;
}

// Warns once per file (`warned` holds the names already reported) for each child element of
// `parent` whose name is not in `known` (what is read, and what is left out on purpose).
void WarnUnknownChildren(const XmlFile& xml, const TiXmlElement& parent, const std::set<std::string>& known,
                         const WarningSink& warn, std::set<std::string>* warned) {
  if (!warn) return;
  for (const TiXmlElement* e = parent.FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Value();
    if (known.count(name) || !warned->insert(name).second) continue;
    warn(xml.path() + ":" + std::to_string(e->Row()) + ": <" + name + "> is not read (docs/design.md section 19)");
  }
}

// <transform>: <translation>x y z</translation> and <rotation>angle_deg axis</rotation> children,
// composed in order (each in the frame the previous ones give), lengths times `metres_per_unit`.
Pose ReadTransform(const XmlFile& xml, const TiXmlElement& transform, double metres_per_unit) {
  Pose total = Pose::Identity();
  for (const TiXmlElement* e = transform.FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Value();
    Pose step = Pose::Identity();
    if (kind == "translation") {
      const std::vector<double> v = xml.Numbers(*e, 3, "x y z in mm");
      step.translation() = metres_per_unit * Vec3(v[0], v[1], v[2]);
    } else if (kind == "rotation") {
      std::istringstream in(XmlFile::Text(*e));
      std::string angle, axis, extra;
      in >> angle >> axis;
      if (axis.empty() || (in >> extra)) xml.Fail(*e, "<rotation> must be 'angle_deg axis' (axis x, y or z)");
      const double a = Deg2Rad(xml.ParseNumber(*e, angle, "angle in degrees"));
      Vec3 u;
      if (axis == "x") {
        u = Vec3::UnitX();
      } else if (axis == "y") {
        u = Vec3::UnitY();
      } else if (axis == "z") {
        u = Vec3::UnitZ();
      } else {
        xml.Fail(*e, "<rotation> axis must be x, y or z, got '" + axis + "'");
      }
      step.linear() = Eigen::AngleAxisd(a, u).toRotationMatrix();
    } else {
      xml.Fail(*e, "<transform> element <" + kind + "> is not read (only <translation> and <rotation>)");
    }
    total = total * step;
  }
  return total;
}

// Resolves `name` (a file named in `xml`) against `dirs`, in order; the first that exists, else
// the first candidate (whose loader then names it as missing).
std::string ResolveIn(const std::string& name, const std::vector<fs::path>& dirs) {
  const fs::path p(name);
  if (p.is_absolute()) return p.lexically_normal().string();
  std::error_code ec;
  for (const fs::path& d : dirs)
    if (fs::exists(d / p, ec)) return (d / p).lexically_normal().string();
  return (dirs.front() / p).lexically_normal().string();
}

// A revolute joint's theta: GraspIt!'s "dN", "dN*ratio", "dN+offset", "dN*ratio+offset" (offset in
// degrees, may be negative: "+-65" or "-65"). `dof` N, `ratio` the coupling ratio (1 when absent).
struct ThetaExpression {
  int dof{0};
  double ratio{1.0};
  double offset_deg{0.0};
};

bool ParseTheta(const std::string& text, ThetaExpression* out) {
  std::string s;
  for (char ch : text)
    if (!std::isspace(static_cast<unsigned char>(ch))) s += ch;
  if (s.size() < 2 || s[0] != 'd' || !std::isdigit(static_cast<unsigned char>(s[1]))) return false;
  size_t i = 1;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  if (i - 1 > 6) return false;
  out->dof = std::stoi(s.substr(1, i - 1));
  auto number = [&](double* v) {
    const char* begin = s.c_str() + i;
    char* end = nullptr;
    errno = 0;
    *v = std::strtod(begin, &end);
    if (end == begin || errno == ERANGE || !std::isfinite(*v)) return false;
    i += static_cast<size_t>(end - begin);
    return true;
  };
  if (i < s.size() && s[i] == '*') {
    ++i;
    if (!number(&out->ratio)) return false;
  }
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    if (s[i] == '+') ++i;  // "+-65" and "-65" alike: strtod reads the sign
    if (!number(&out->offset_deg)) return false;
  }
  return i == s.size();
}

Mat3 SymmetricInertia(const XmlFile& xml, const TiXmlElement& e, const WarningSink& warn) {
  const std::vector<double> v = xml.Numbers(e, 9, "the 3x3 inertia matrix per unit mass, mm^2, row by row");
  Mat3 m;
  m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  const Mat3 sym = 0.5 * (m + m.transpose());
  const double asym = (m - m.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-9 * std::max(1.0, m.cwiseAbs().maxCoeff()) && warn)
    warn(xml.path() + ":" + std::to_string(e.Row()) +
         ": <inertia_matrix> is not symmetric (largest difference " + std::to_string(asym) +
         " mm^2); its symmetric part is used");
  return sym;
}

// Mass (kg), com (m) and inertia (kg m^2, about the com) of a body in its own frame: the XML's
// values where given, else from its geometry (`mesh`, metres) at uniform density.
void BodyInertial(const GraspitBody& body, const Mesh& mesh, const WarningSink& warn, Link* link) {
  double grams = kGraspitDefaultMass;
  if (body.mass) {
    grams = *body.mass;
  } else if (warn) {
    warn(body.xml_path + ": no <mass>; GraspIt!'s default of 300 g is used");
  }
  link->mass = grams * kGraspitKilogram;
  MassProperties computed;
  if (!body.cog || !body.inertia) computed = MakeSceneObject(mesh, link->mass, body.geometry_path, warn).mass_properties;
  link->com = body.cog ? Vec3(*body.cog * kGraspitMetre) : computed.com;
  link->inertia = body.inertia ? Mat3(link->mass * *body.inertia * kGraspitMetre * kGraspitMetre) : computed.inertia;
  if (!(Eigen::SelfAdjointEigenSolver<Mat3>(link->inertia).eigenvalues().minCoeff() > 0.0))
    throw InputError(body.xml_path, "<inertia_matrix> must be positive definite", body.inertia_line);
}

// Moves a link's shapes and inertial (given in frame F) into the frame in which F is `pose`.
void ExpressIn(const Pose& pose, Link* link) {
  for (Shape& s : link->shapes) s.origin = pose * s.origin;
  link->com = pose * link->com;
  link->inertia = pose.linear() * link->inertia * pose.linear().transpose();
}

// A body XML named by a robot XML, read with its geometry, as a link in its GraspIt! body frame.
Link ReadLinkBody(const std::string& path, const std::string& name, std::vector<std::string>* files_read,
                  const WarningSink& warn) {
  const GraspitBody body = ReadGraspitBody(path, warn);
  if (files_read) files_read->push_back(path);
  Link link;
  link.name = name;
  Shape shape;
  shape.type = Shape::Type::kMesh;
  shape.mesh = LoadGraspitGeometry(body, body.geometry_scaling);
  if (files_read) files_read->push_back(body.geometry_path);
  BodyInertial(body, shape.mesh, warn, &link);
  link.shapes.push_back(std::move(shape));
  return link;
}

Pose Translation(const Vec3& t) {
  Pose p = Pose::Identity();
  p.translation() = t;
  return p;
}

Pose Rotation(double angle, const Vec3& axis) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  return p;
}

// GraspIt!'s approach frame (Robot::loadFromXml): origin at the reference location, z along the
// direction, x the palm's x made orthogonal to z (its y when z is within acos(0.9) of x).
Pose ApproachFrame(const XmlFile& xml, const TiXmlElement& approach) {
  const TiXmlElement* location = Child(approach, "referenceLocation");
  const TiXmlElement* direction = Child(approach, "direction");
  if (!location || !direction)
    xml.Fail(approach, "<approachDirection> needs a <referenceLocation> and a <direction>");
  const std::vector<double> o = xml.Numbers(*location, 3, "x y z in mm");
  const std::vector<double> d = xml.Numbers(*direction, 3, "x y z");
  const Vec3 z = Vec3(d[0], d[1], d[2]);
  if (!(z.norm() > 0.0)) xml.Fail(*direction, "<direction> must not be zero");
  const Vec3 zu = z.normalized();
  Vec3 x = std::abs(zu.x()) > 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 y = zu.cross(x).normalized();
  x = y.cross(zu);
  Pose frame = Pose::Identity();
  frame.linear().col(0) = x;
  frame.linear().col(1) = y;
  frame.linear().col(2) = zu;
  frame.translation() = kGraspitMetre * Vec3(o[0], o[1], o[2]);
  return frame;
}

double RequiredNumber(const XmlFile& xml, const TiXmlElement& parent, const char* name, const std::string& what) {
  const TiXmlElement* e = Child(parent, name);
  if (!e) xml.Fail(parent, xml.Where(parent) + " needs a <" + std::string(name) + "> (" + what + ")");
  return xml.Number(*e, what);
}

}  // namespace

std::string ExpandGraspitVariable(const std::string& path, const std::string& source) {
  for (const std::string prefix : {"${GRASPIT}", "$GRASPIT"}) {
    if (path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = path.substr(prefix.size());
    if (!rest.empty() && rest[0] != '/') break;  // $GRASPITX: not the variable
    const char* value = std::getenv("GRASPIT");
    if (!value || !*value)
      throw InputError(source, "'" + path + "' needs the GRASPIT environment variable (the GraspIt! folder), which is not set");
    return std::string(value) + rest;
  }
  return path;
}

GraspitBody ReadGraspitBody(const std::string& xml_path, const WarningSink& warn) {
  const XmlFile xml(xml_path);
  const TiXmlElement& root = xml.root();
  GraspitBody body;
  body.xml_path = xml_path;
  std::set<std::string> warned;
  WarnUnknownChildren(xml, root,
                      {"material", "youngs", "mass", "cog", "inertia_matrix", "geometryFile", "geometryScaling",
                       "geometryOffset", "useFlockOfBirds"},
                      warn, &warned);
  const TiXmlElement* geometry = Child(root, "geometryFile");
  if (!geometry) xml.Fail(root, "no <geometryFile>: a GraspIt! body names its geometry file");
  const std::string name = XmlFile::Text(*geometry);
  if (name.empty()) xml.Fail(*geometry, "<geometryFile> is empty");
  body.geometry_path = ResolveIn(name, {fs::path(xml_path).parent_path()});
  body.geometry_line = geometry->Row();
  std::error_code ec;
  if (!fs::is_regular_file(body.geometry_path, ec))
    xml.Fail(*geometry, "<geometryFile>: geometry file '" + body.geometry_path + "' not found");
  const char* type = geometry->Attribute("type");
  if (type && std::string(type) != "Inventor" && std::string(type) != "off" && std::string(type) != "ply")
    xml.Fail(*geometry, "<geometryFile> type '" + std::string(type) + "' is not one of Inventor, off, ply");
  if (const TiXmlElement* s = Child(root, "geometryScaling")) {
    body.geometry_scaling = xml.Number(*s, "scale factor");
    body.scaling_line = s->Row();
    if (!(body.geometry_scaling > 0.0)) xml.Fail(*s, "<geometryScaling> must be positive");
  }
  if (const TiXmlElement* o = Child(root, "geometryOffset")) {
    const TiXmlElement* t = Child(*o, "transform");
    if (!t) xml.Fail(*o, "<geometryOffset> needs a <transform>");
    body.geometry_offset = ReadTransform(xml, *t, 1.0);
  }
  if (const TiXmlElement* m = Child(root, "mass")) {
    body.mass = xml.Number(*m, "mass in grams");
    body.mass_line = m->Row();
    if (!(*body.mass > 0.0)) xml.Fail(*m, "<mass> must be positive (grams), got " + XmlFile::Text(*m));
  }
  if (const TiXmlElement* c = Child(root, "cog")) {
    const std::vector<double> v = xml.Numbers(*c, 3, "x y z in mm");
    body.cog = Vec3(v[0], v[1], v[2]);
    body.cog_line = c->Row();
  }
  if (const TiXmlElement* i = Child(root, "inertia_matrix")) {
    body.inertia = SymmetricInertia(xml, *i, warn);
    body.inertia_line = i->Row();
  }
  return body;
}

Mesh LoadGraspitGeometry(const GraspitBody& body, double geometry_scaling, double metres_per_unit) {
  // GraspIt! scales the geometry, then offsets it (the offset in GraspIt! units); then to metres.
  Mesh mesh = IsInventorFile(body.geometry_path) ? LoadInventorMesh(body.geometry_path, geometry_scaling)
                                                 : LoadMesh(body.geometry_path, geometry_scaling);
  TransformMesh(body.geometry_offset, 1.0, &mesh);
  TransformMesh(Pose::Identity(), metres_per_unit, &mesh);
  return mesh;
}

Hand LoadGraspitRobot(const std::string& xml_path, std::vector<std::string>* files_read, const WarningSink& warn) {
  const XmlFile xml(xml_path);
  if (files_read) files_read->push_back(xml_path);
  const TiXmlElement& root = xml.root();
  if (std::string(root.Value()) != "robot") xml.Fail(root, "the root element must be <robot>, not <" + std::string(root.Value()) + ">");
  std::set<std::string> warned;
  WarnUnknownChildren(xml, root,
                      {"palm", "dof", "chain", "approachDirection", "eigenGrasps", "virtualContacts",
                       "disableCollision", "cyberGlove", "flockOfBirds", "filter"},
                      warn, &warned);
  // Link files: GraspIt! looks in the robot's iv/ folder; the robot's own folder is tried next.
  const fs::path dir = fs::path(xml_path).parent_path();
  const std::vector<fs::path> link_dirs = {dir / "iv", dir};

  Hand hand;
  hand.name = fs::path(xml_path).stem().string();
  hand.urdf_path = xml_path;
  hand.max_force = 40.0;

  // DOFs: one maps onto the one tendon, several onto one tendon each (docs/design.md section 19).
  const std::vector<const TiXmlElement*> dofs = Children(root, "dof");
  if (dofs.empty()) xml.Fail(root, "no <dof>: a GraspIt! robot has at least one degree of freedom");
  double max_effort = 0.0;
  std::vector<double> dof_effort(dofs.size(), 0.0);
  for (size_t n = 0; n < dofs.size(); ++n) {
    const TiXmlElement& dof = *dofs[n];
    const char* type = dof.Attribute("type");
    const std::string t = type ? type : "";
    if (t != "r" && t != "b" && t != "c")
      xml.Fail(dof, "<dof> " + std::to_string(n) + ": type '" + t + "' is not r (rigid), b (breakaway) or c (compliant)");
    if (t != "c" && warn)
      warn(xml_path + ":" + std::to_string(dof.Row()) + ": <dof type=\"" + t + "\"> " + std::to_string(n) +
           " is read as a compliant DOF: its joints are driven by the tendon against their springs");
    if (const TiXmlElement* e = Child(dof, "maxEffort")) {
      const double f = xml.Number(*e, "force in GraspIt! units, 1e-6 N");
      if (!(f > 0.0)) xml.Fail(*e, "<maxEffort> must be positive");
      max_effort = std::max(max_effort, f * kGraspitNewton);
      dof_effort[n] = f * kGraspitNewton;
    }
  }
  if (max_effort > 0.0) hand.max_force = max_effort;
  // Several DOFs: tendon "dof<n>" of max force the DOF's <maxEffort> (else 40 N) drives its joints.
  if (dofs.size() > 1)
    for (size_t n = 0; n < dofs.size(); ++n)
      hand.tendons.push_back(Tendon{"dof" + std::to_string(n), dof_effort[n] > 0.0 ? dof_effort[n] : 40.0, VecX()});
  for (const Tendon& t : hand.tendons) hand.max_force = t.max_force > hand.max_force ? t.max_force : hand.max_force;

  Pose hand_in_palm = Pose::Identity();
  if (const TiXmlElement* approach = Child(root, "approachDirection")) hand_in_palm = ApproachFrame(xml, *approach);
  const Pose palm_in_hand = hand_in_palm.inverse();
  hand.base_in_palm = palm_in_hand;
  hand.graspit = true;

  const TiXmlElement* palm = Child(root, "palm");
  if (!palm) xml.Fail(root, "no <palm>: a GraspIt! robot names its palm's body XML");
  if (XmlFile::Text(*palm).empty()) xml.Fail(*palm, "<palm> is empty");
  hand.links.push_back(ReadLinkBody(ResolveIn(XmlFile::Text(*palm), link_dirs), "palm", files_read, warn));
  ExpressIn(palm_in_hand, &hand.links[0]);

  const std::vector<const TiXmlElement*> chains = Children(root, "chain");
  if (chains.empty()) xml.Fail(root, "no <chain>: a hand has at least one finger");
  for (size_t i = 0; i < chains.size(); ++i) {
    const TiXmlElement& chain = *chains[i];
    const std::string ci = "chain" + std::to_string(i);
    WarnUnknownChildren(xml, chain, {"transform", "joint", "link"}, warn, &warned);
    const std::vector<const TiXmlElement*> joints = Children(chain, "joint");
    const std::vector<const TiXmlElement*> links = Children(chain, "link");
    if (joints.empty()) xml.Fail(chain, "<chain> " + std::to_string(i) + " has no <joint>");
    for (const TiXmlElement* l : links) {
      const char* type = l->Attribute("dynamicJointType");
      if (!type) xml.Fail(*l, "<link> needs a dynamicJointType attribute");
      if (std::string(type) != "Revolute")
        xml.Fail(*l, "<link dynamicJointType=\"" + std::string(type) +
                         "\"> is not read (only Revolute: each revolute joint moves one link)");
    }
    if (links.size() != joints.size())
      xml.Fail(chain, "<chain> " + std::to_string(i) + " has " + std::to_string(joints.size()) + " <joint>s and " +
                          std::to_string(links.size()) + " <link>s: each revolute joint moves one link");
    Pose before = palm_in_hand;  // the frame the next joint's DH transform starts from, in its parent link
    if (const TiXmlElement* t = Child(chain, "transform")) before = before * ReadTransform(xml, *t, kGraspitMetre);
    const int finger = static_cast<int>(hand.fingers.size());
    hand.fingers.push_back(Finger{ci + "_link0", {}, {}});
    int parent_link = 0;
    for (size_t j = 0; j < joints.size(); ++j) {
      const TiXmlElement& je = *joints[j];
      const std::string name = ci + "_joint" + std::to_string(j);
      const char* type = je.Attribute("type");
      const std::string t = type ? type : "";
      if (t == "Prismatic")
        xml.Fail(je, "<joint type=\"Prismatic\"> (" + name + "): prismatic joints are not supported (only Revolute)");
      if (t != "Revolute") xml.Fail(je, "<joint> (" + name + "): unknown joint type '" + t + "' (only Revolute)");
      WarnUnknownChildren(xml, je,
                          {"theta", "d", "a", "alpha", "minValue", "maxValue", "viscousFriction", "CoulombFriction",
                           "springStiffness", "restValue"},
                          warn, &warned);
      const TiXmlElement* theta_e = Child(je, "theta");
      if (!theta_e) xml.Fail(je, "<joint> (" + name + ") needs a <theta> (a DOF expression such as d0*0.6+45)");
      ThetaExpression theta;
      if (!ParseTheta(XmlFile::Text(*theta_e), &theta))
        xml.Fail(*theta_e, "<theta> '" + XmlFile::Text(*theta_e) + "' of " + name +
                               " does not parse (expected dN, dN*ratio, dN+offset or dN*ratio+offset; offset in degrees)");
      if (theta.dof >= static_cast<int>(dofs.size()))
        xml.Fail(*theta_e, "<theta> of " + name + " names d" + std::to_string(theta.dof) + " but the robot has " +
                               std::to_string(dofs.size()) + " <dof>");
      const double d = RequiredNumber(xml, je, "d", "mm");
      const double a = RequiredNumber(xml, je, "a", "mm");
      const double alpha = RequiredNumber(xml, je, "alpha", "degrees");
      const double lower = RequiredNumber(xml, je, "minValue", "degrees");
      const double upper = RequiredNumber(xml, je, "maxValue", "degrees");
      if (!(lower <= upper)) xml.Fail(je, "<joint> (" + name + "): minValue exceeds maxValue");
      double k = 0.0;
      if (const TiXmlElement* e = Child(je, "springStiffness")) {
        k = xml.Number(*e, "N mm/rad");
        if (k < 0.0) xml.Fail(*e, "<springStiffness> must not be negative");
      }
      double rest = 0.0;
      if (const TiXmlElement* e = Child(je, "restValue")) rest = xml.Number(*e, "rad");

      // GraspIt!'s DH transform Rz(theta) Tz(d) Tx(a) Rx(alpha), theta = q + offset: the joint
      // frame is Tz(d) Rz(offset) after the previous link's frame, and the link's GraspIt! frame
      // is Tx(a) Rx(alpha) after the joint's moved frame.
      Joint jt;
      jt.name = name;
      jt.parent_link = parent_link;
      jt.origin = before * Translation(Vec3(0, 0, d * kGraspitMetre)) * Rotation(Deg2Rad(theta.offset_deg), Vec3::UnitZ());
      jt.axis = Vec3::UnitZ();
      jt.lower = Deg2Rad(lower);
      jt.upper = Deg2Rad(upper);
      jt.finger = finger;
      jt.moment_arm = kGraspitMomentArm * theta.ratio;
      if (!hand.tendons.empty()) {  // the DOF's own tendon
        for (Tendon& tendon : hand.tendons) tendon.moment_arm.conservativeResize(hand.NumJoints() + 1);
        for (Tendon& tendon : hand.tendons) tendon.moment_arm[hand.NumJoints()] = 0.0;
        hand.tendons[theta.dof].moment_arm[hand.NumJoints()] = jt.moment_arm;
        jt.moment_arm = 0.0;
      }
      jt.stiffness = k * kGraspitStiffness;
      jt.rest = rest;
      const Pose after = Translation(Vec3(a * kGraspitMetre, 0, 0)) * Rotation(Deg2Rad(alpha), Vec3::UnitX());

      const std::string link_file = XmlFile::Text(*links[j]);
      if (link_file.empty()) xml.Fail(*links[j], "<link> is empty");
      Link link = ReadLinkBody(ResolveIn(link_file, link_dirs), ci + "_link" + std::to_string(j), files_read, warn);
      ExpressIn(after, &link);
      const int joint_index = hand.NumJoints();
      const int link_index = hand.NumLinks();
      link.parent_joint = joint_index;
      link.finger = finger;
      jt.child_link = link_index;
      hand.links[parent_link].child_joints.push_back(joint_index);
      hand.links.push_back(std::move(link));
      hand.joints.push_back(jt);
      hand.fingers[finger].joints.push_back(joint_index);
      hand.fingers[finger].links.push_back(link_index);
      before = after;
      parent_link = link_index;
    }
  }
  return hand;
}

}  // namespace graspsim
