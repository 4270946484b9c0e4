#include "core/given_poses.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/yaml_reader.h"

namespace graspsim {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

[[noreturn]] void Fail(const PoseSource& source, const std::string& message) {
  throw InputError(source.file, message, source.line);
}

// A finite number from text, or InputError naming `what`.
double ReadNumber(const std::string& text, const std::string& what, const PoseSource& source) {
  const std::string t = Trim(text);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size()) Fail(source, what + " '" + t + "' is not a number");
  if (!std::isfinite(v)) Fail(source, what + " is " + t + ": it must be finite");
  return v;
}

// The numbers of a whitespace-separated text.
std::vector<double> ReadNumbers(const std::string& text, const std::string& what, const PoseSource& source) {
  std::istringstream in(text);
  std::vector<double> out;
  for (std::string word; in >> word;) out.push_back(ReadNumber(word, what, source));
  return out;
}

Pose FromParts(const Vec3& t, Eigen::Quaterniond q, const PoseSource& source, const std::string& what) {
  const double norm = q.norm();
  if (!(std::abs(norm - 1.0) <= kQuaternionTolerance))
    Fail(source, what + " quaternion has norm " + Num(norm) + ": a rotation needs a unit quaternion (within " +
                     Num(kQuaternionTolerance) + ")");
  q.normalize();
  Pose pose = Pose::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = t;
  return pose;
}

// A pose read, with the line it starts on.
struct ReadPose {
  Candidate candidate;
  int line{-1};
};

// The "poses" entries of a JSON / YAML pose list.
struct ListDefaults {
  bool graspit{false};
  bool advance{false};
};

Candidate ReadYamlPose(const YamlReader& r, int index, const Scene& scene, const ListDefaults& defaults) {
  r.RequireMap();
  r.AllowOnly({"id", "pose", "matrix", "transform", "joints", "approach", "advance"});
  const PoseSource source{r.File(), r.Line()};
  int id = index;
  if (r.Has("id")) {
    id = r.Integer("id", index);
    if (id < 0) r.Fail("id", "must be a non-negative integer");
  }
  const int forms = int(r.Has("pose")) + int(r.Has("matrix")) + int(r.Has("transform"));
  if (forms != 1) r.Fail("", "a pose needs exactly one of 'pose' (x y z qw qx qy qz), 'matrix' (4 x 4) or 'transform'");
  Pose pose = Pose::Identity();
  if (r.Has("pose")) {
    const PoseSource at{r.File(), r.LineOf("pose")};
    const YAML::Node& node = r.node()["pose"];
    pose = node.IsScalar() ? PoseFromText(node.Scalar(), at) : PoseFromXyzQuat(r.Numbers("pose", {}), at);
  } else if (r.Has("matrix")) {
    const YamlReader m = r.Child("matrix");
    if (!m.node().IsSequence()) r.Fail("matrix", "must be a list of 4 rows of 4 numbers");
    std::vector<std::vector<double>> rows;
    for (size_t i = 0; i < m.node().size(); ++i) {
      const YAML::Node& row = m.node()[i];
      if (!row.IsSequence()) r.Fail("matrix", "must be a list of 4 rows of 4 numbers");
      std::vector<double> values;
      for (const YAML::Node& v : row) {
        if (!v.IsScalar()) r.Fail("matrix", "must be a list of 4 rows of 4 numbers");
        values.push_back(ReadNumber(v.Scalar(), "a matrix entry", {r.File(), r.LineOf("matrix")}));
      }
      rows.push_back(values);
    }
    pose = PoseFromMatrix(rows, {r.File(), r.LineOf("matrix")});
  } else {
    if (!defaults.graspit) r.Fail("transform", "GraspIt!'s transform text needs frame: graspit");
    pose = PoseFromGraspitTransform(r.String("transform"), {r.File(), r.LineOf("transform")});
  }
  if (defaults.graspit)  // GraspIt! writes millimetres; the transform text is converted already
    pose = r.Has("transform") ? PalmFromBase(scene.hand, pose) : PalmFromBaseInMillimetres(scene.hand, pose);
  VecX posture;
  if (r.Has("joints")) {
    const YamlReader j = r.Child("joints");
    const Hand& hand = scene.hand;
    if (j.node().IsMap()) {
      posture = hand.RestPosture();
      for (const auto& kv : j.node()) {
        const std::string name = kv.first.Scalar();
        const int index_j = hand.JointIndex(name);
        if (index_j < 0) j.Fail(name, "the hand '" + hand.name + "' has no joint '" + name + "'");
        posture[index_j] = j.Number(name);
      }
    } else {
      const std::vector<double> values = r.Numbers("joints", {});
      if (static_cast<int>(values.size()) != hand.NumJoints())
        r.Fail("joints", "has " + std::to_string(values.size()) + " values; the hand '" + hand.name + "' has " +
                             std::to_string(hand.NumJoints()) + " joints (or give a map of joint names)");
      posture = Eigen::Map<const VecX>(values.data(), values.size());
    }
  }
  const Vec3 approach = r.Vector3("approach", Vec3::Zero());  // object frame, in either frame of the list
  if (r.Has("approach") && !(approach.norm() > 1e-9)) r.Fail("approach", "must be a finite, non-zero vector");
  bool advance = defaults.advance;
  if (r.Has("advance")) {
    const YAML::Node& a = r.node()["advance"];
    if (!a.IsScalar() || (a.Scalar() != "true" && a.Scalar() != "false")) r.Fail("advance", "must be true or false");
    advance = a.Scalar() == "true";
  }
  return GivenCandidate(scene, id, pose, posture, approach, advance, source);
}

std::vector<ReadPose> ReadYamlList(const std::string& path, const Scene& scene, bool advance) {
  const YAML::Node root = LoadYamlFile(path);
  ListDefaults defaults;
  defaults.advance = advance;
  YAML::Node poses = root;
  if (root.IsMap()) {
    const YamlReader r(root, path, "");
    r.AllowOnly({"frame", "advance", "poses"});
    const std::string frame = r.String("frame", "palm");
    if (frame != "palm" && frame != "graspit") r.Fail("frame", "must be palm or graspit, not '" + frame + "'");
    defaults.graspit = frame == "graspit";
    if (defaults.graspit && !scene.hand.graspit)
      r.Fail("frame", "frame graspit needs a GraspIt! robot; the hand '" + scene.hand.name + "' is not one");
    if (r.Has("advance")) {
      const std::string a = r.String("advance");
      if (a != "true" && a != "false") r.Fail("advance", "must be true or false");
      defaults.advance = a == "true";
    }
    if (!r.Has("poses")) r.Fail("", "a pose list needs 'poses'");
    poses = root["poses"];
  }
  if (!poses.IsSequence()) throw InputError(path, "'poses' must be a list", poses.Mark().line + 1);
  std::vector<ReadPose> out;
  for (size_t i = 0; i < poses.size(); ++i)
    out.push_back({ReadYamlPose(YamlReader(poses[i], path, "poses[" + std::to_string(i) + "]"), static_cast<int>(i),
                                scene, defaults),
                   poses[i].Mark().line + 1});
  return out;
}

std::vector<ReadPose> ReadCsvList(const std::string& path, const Scene& scene, bool advance) {
  std::ifstream in(path);
  std::error_code ec;
  if (!in || !std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "cannot open file (missing, unreadable or not a regular file)");
  std::vector<std::string> header;
  int header_line = -1;
  std::vector<ReadPose> out;
  static const std::vector<std::string> kPose = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  static const std::vector<std::string> kApproach = {"approach_x", "approach_y", "approach_z"};
  std::map<std::string, int> column;
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::string text = Trim(raw);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsvLine(text);
    const PoseSource source{path, line};
    if (header.empty()) {
      header = cells;
      header_line = line;
      for (size_t c = 0; c < cells.size(); ++c) {
        const std::string& name = cells[c];
        const bool known = name == "id" || name == "advance" || scene.hand.JointIndex(name) >= 0 ||
                           std::find(kPose.begin(), kPose.end(), name) != kPose.end() ||
                           std::find(kApproach.begin(), kApproach.end(), name) != kApproach.end();
        if (!known)
          Fail(source, "unknown column '" + name + "': a pose list has id, x, y, z, qw, qx, qy, qz, approach_x, "
                       "approach_y, approach_z, advance and the hand's joint names");
        if (!column.emplace(name, static_cast<int>(c)).second) Fail(source, "column '" + name + "' is given twice");
      }
      for (const std::string& name : kPose)
        if (!column.count(name)) Fail(source, "the header has no column '" + name + "'");
      const int approach_columns = static_cast<int>(column.count("approach_x") + column.count("approach_y") +
                                                    column.count("approach_z"));
      if (approach_columns != 0 && approach_columns != 3)
        Fail(source, "an approach needs all of approach_x, approach_y, approach_z");
      continue;
    }
    if (cells.size() != header.size())
      Fail(source, "has " + std::to_string(cells.size()) + " cells; the header (line " +
                       std::to_string(header_line) + ") has " + std::to_string(header.size()));
    auto cell = [&](const std::string& name) { return cells[column.at(name)]; };
    std::vector<double> v;
    for (const std::string& name : kPose) v.push_back(ReadNumber(cell(name), "'" + name + "'", source));
    const Pose pose = PoseFromXyzQuat(v, source);
    int id = static_cast<int>(out.size());
    if (column.count("id")) {
      const double d = ReadNumber(cell("id"), "'id'", source);
      if (d < 0 || d != std::floor(d) || d > 1e9) Fail(source, "'id' " + cell("id") + " is not a non-negative integer");
      id = static_cast<int>(d);
    }
    Vec3 approach = Vec3::Zero();  // empty cells: the palm's +z
    if (column.count("approach_x") && !(cell("approach_x").empty() && cell("approach_y").empty() && cell("approach_z").empty())) {
      for (int k = 0; k < 3; ++k) approach[k] = ReadNumber(cell(kApproach[k]), "'" + kApproach[k] + "'", source);
      if (!(approach.norm() > 1e-9)) Fail(source, "the approach must be a finite, non-zero vector");
    }
    bool adv = advance;
    if (column.count("advance")) {
      const std::string a = cell("advance");
      if (a != "true" && a != "false" && a != "1" && a != "0")
        Fail(source, "'advance' '" + a + "' is not true or false");
      adv = a == "true" || a == "1";
    }
    VecX posture;
    for (const auto& [name, c] : column) {
      const int j = scene.hand.JointIndex(name);
      if (j < 0) continue;
      if (posture.size() == 0) posture = scene.hand.RestPosture();
      posture[j] = ReadNumber(cells[c], "joint '" + name + "'", source);
    }
    out.push_back({GivenCandidate(scene, id, pose, posture, approach, adv, source), line});
  }
  if (header.empty()) throw InputError(path, "file is empty: a pose list needs a header and one row per pose");
  return out;
}

}  // namespace

Candidate GivenCandidate(const Scene& scene, int id, const Pose& palm_in_object, const VecX& posture,
                         const Vec3& approach, bool advance, const PoseSource& source) {
  const Hand& hand = scene.hand;
  if (!palm_in_object.matrix().allFinite()) Fail(source, "the pose is not finite");
  Candidate c;
  c.id = id;
  c.face = "pose";
  c.given = true;
  c.advance = advance;
  c.start = palm_in_object;
  c.face_point = palm_in_object.translation();
  if (approach == Vec3::Zero()) {
    c.approach = palm_in_object.linear().col(2);
  } else {
    if (!approach.allFinite() || !(approach.norm() > 1e-9)) Fail(source, "the approach must be a finite, non-zero vector");
    c.approach = approach.normalized();
  }
  if (posture.size() > 0) {
    if (posture.size() != hand.NumJoints())
      Fail(source, "the posture has " + std::to_string(posture.size()) + " angles; the hand '" + hand.name + "' has " +
                       std::to_string(hand.NumJoints()) + " joints");
    for (int j = 0; j < hand.NumJoints(); ++j) {
      const Joint& joint = hand.joints[j];
      const double q = posture[j];
      if (!std::isfinite(q)) Fail(source, "joint '" + joint.name + "' is not finite");
      if (q < joint.lower - 1e-9 || q > joint.upper + 1e-9)
        Fail(source, "joint '" + joint.name + "' at " + Num(q) + " rad (" + Num(Rad2Deg(q)) +
                         " deg) is beyond its limits " + Num(joint.lower) + ".." + Num(joint.upper) + " rad (" +
                         Num(Rad2Deg(joint.lower)) + ".." + Num(Rad2Deg(joint.upper)) + " deg)");
    }
    c.posture = hand.Clamp(posture);
  }
  return c;
}

Pose PoseFromXyzQuat(const std::vector<double>& v, const PoseSource& source) {
  if (v.size() != 7)
    Fail(source, "a pose is 7 numbers, x y z qw qx qy qz (metres, a unit quaternion); got " + std::to_string(v.size()));
  for (double x : v)
    if (!std::isfinite(x)) Fail(source, "the pose is not finite");
  return FromParts(Vec3(v[0], v[1], v[2]), Eigen::Quaterniond(v[3], v[4], v[5], v[6]), source, "the pose's");
}

Pose PoseFromText(const std::string& text, const PoseSource& source) {
  return PoseFromXyzQuat(ReadNumbers(text, "a pose number", source), source);
}

Pose PoseFromMatrix(const std::vector<std::vector<double>>& rows, const PoseSource& source) {
  if (rows.size() != 4) Fail(source, "a pose matrix is 4 rows of 4 numbers");
  Eigen::Matrix4d m;
  for (int i = 0; i < 4; ++i) {
    if (rows[i].size() != 4) Fail(source, "a pose matrix is 4 rows of 4 numbers");
    for (int k = 0; k < 4; ++k) m(i, k) = rows[i][k];
  }
  if (!m.allFinite()) Fail(source, "the pose matrix is not finite");
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9) Fail(source, "the pose matrix's last row must be 0 0 0 1");
  const Mat3 r = m.topLeftCorner<3, 3>();
  const double off = (r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(off <= kQuaternionTolerance))
    Fail(source, "the pose matrix's rotation is not orthonormal (R^T R off the identity by " + Num(off) + ")");
  if (!(r.determinant() > 0)) Fail(source, "the pose matrix's rotation is a reflection (det < 0)");
  return FromParts(m.topRightCorner<3, 1>(), Eigen::Quaterniond(r).normalized(), source, "the matrix's");
}

Pose PoseFromGraspitTransform(const std::string& text, const PoseSource& source) {
  const size_t open = text.find('('), close = text.find(')'), lb = text.find('[', close == std::string::npos ? 0 : close),
               rb = text.find(']', lb == std::string::npos ? 0 : lb);
  if (open == std::string::npos || close == std::string::npos || lb == std::string::npos || rb == std::string::npos ||
      !Trim(text.substr(0, open)).empty() || !Trim(text.substr(close + 1, lb - close - 1)).empty() ||
      !Trim(text.substr(rb + 1)).empty())
    Fail(source, "GraspIt!'s transform is \"(qw qx qy qz)[x y z]\" (mm), not '" + text + "'");
  const std::vector<double> q = ReadNumbers(text.substr(open + 1, close - open - 1), "a quaternion number", source);
  const std::vector<double> t = ReadNumbers(text.substr(lb + 1, rb - lb - 1), "a translation number", source);
  if (q.size() != 4 || t.size() != 3)
    Fail(source, "GraspIt!'s transform is \"(qw qx qy qz)[x y z]\": 4 and 3 numbers, not " + std::to_string(q.size()) +
                     " and " + std::to_string(t.size()));
  return FromParts(1e-3 * Vec3(t[0], t[1], t[2]), Eigen::Quaterniond(q[0], q[1], q[2], q[3]), source,
                   "the transform's");
}

Pose PalmFromBase(const Hand& hand, const Pose& base_in_object) { return base_in_object * hand.base_in_palm.inverse(); }

Pose PalmFromBaseInMillimetres(const Hand& hand, Pose base_in_object_mm) {
  base_in_object_mm.translation() *= 1e-3;
  return PalmFromBase(hand, base_in_object_mm);
}

std::string FarPoseWarning(const Scene& scene, const Candidate& candidate, const PoseSource& source) {
  const BoundingBox& box = scene.object.bbox;
  const Vec3 p = candidate.start.translation();
  const Vec3 outside = (p - box.max).cwiseMax(box.min - p).cwiseMax(Vec3::Zero());
  const double gap = outside.norm();
  const VecX q = candidate.posture.size() > 0 ? candidate.posture : scene.hand.RestPosture();
  const double reach = HandReach(scene.hand, q);
  if (!(gap > reach)) return "";
  std::string where = source.file;
  if (source.line > 0) where += ":" + std::to_string(source.line);
  return where + ": pose " + std::to_string(candidate.id) + " puts the palm " + Num(gap) +
         " m from the object's bounding box, beyond the hand's reach of " + Num(reach) +
         " m: it will touch nothing" + (candidate.advance ? " unless the approach meets the object" : "");
}

std::vector<Candidate> ReadPoseList(const std::string& path, const Scene& scene, bool advance,
                                    const WarningSink& warn) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const std::vector<ReadPose> read = ext == ".csv" ? ReadCsvList(path, scene, advance) : ReadYamlList(path, scene, advance);
  if (read.empty()) throw InputError(path, "the pose list holds no pose");
  std::map<int, int> first_line;
  std::vector<Candidate> poses;
  for (const ReadPose& p : read) {
    const auto [it, fresh] = first_line.emplace(p.candidate.id, p.line);
    if (!fresh)
      throw InputError(path, "pose id " + std::to_string(p.candidate.id) + " is given twice, on lines " +
                                 std::to_string(it->second) + " and " + std::to_string(p.line), p.line);
    if (warn) {
      const std::string w = FarPoseWarning(scene, p.candidate, {path, p.line});
      if (!w.empty()) warn(w);
    }
    poses.push_back(p.candidate);
  }
  return poses;
}

}  // namespace graspsim
