#include "report/grasp_gltf.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace graspsim {
namespace {

constexpr Color kAxisColors[3] = {{0.85, 0.15, 0.15, 1.0}, {0.15, 0.65, 0.20, 1.0}, {0.15, 0.30, 0.90, 1.0}};

GltfNode& AddNode(GltfDocument* doc, const std::string& name, int parent = -1, const Pose& frame = Pose::Identity()) {
  GltfNode node;
  node.name = name;
  node.parent = parent;
  node.frame = frame;
  doc->nodes.push_back(std::move(node));
  return doc->nodes.back();
}

}  // namespace

GltfDocument GraspGltf(const Scene& scene, const Pose& palm, const VecX& q, const std::vector<QsContact>& contacts,
                       const GraspGltfOptions& options) {
  GltfDocument doc;
  const double size = scene.object.bbox.Size().norm();
  if (options.object) {
    GltfNode& node = AddNode(&doc, "object");
    if (options.object_parts) {
      for (size_t i = 0; i < options.object_parts->size(); ++i) {
        Mesh part;
        part.parts.push_back((*options.object_parts)[i]);
        node.items.AddMesh(part, Pose::Identity(), PartColor(static_cast<int>(i))).shading = Shading::kFlat;
      }
    } else {
      node.items.AddMesh(scene.object.mesh, Pose::Identity(), kObjectColor);
    }
  }
  if (options.hand) {
    std::vector<Pose> poses;
    ForwardKinematics(scene.hand, palm, q, &poses);
    AddNode(&doc, "hand");
    const int hand = static_cast<int>(doc.nodes.size()) - 1;
    for (int l = 0; l < scene.hand.NumLinks(); ++l) {
      const Link& link = scene.hand.links[l];
      const Color color = link.finger < 0 ? kPalmColor : FingerColor(link.finger);
      GltfNode& node = AddNode(&doc, "hand/" + link.name, hand, poses[l]);
      for (const Shape& s : link.shapes) node.items.AddMesh(s.ToMesh(), poses[l], color).shading = Shading::kFlat;
    }
  }
  if (options.contacts && !contacts.empty()) {
    GltfNode& node = AddNode(&doc, "contacts");
    for (const QsContact& c : contacts) {
      node.items.AddSphere(c.point, 0.012 * size, kContactColor);
      node.items.AddSegment(c.point - 0.12 * size * c.normal, c.point, kNormalColor);
    }
  }
  if (options.cones && !contacts.empty()) {
    GltfNode& node = AddNode(&doc, "cones");
    for (const QsContact& c : contacts)
      node.items.AddFrictionCone(c.point, -c.normal, c.mu, 0.08 * size, scene.contact.friction_edges);
  }
  if (options.palm_frame) {
    GltfNode& node = AddNode(&doc, "palm_frame", -1, palm);
    for (int k = 0; k < 3; ++k)
      node.items.AddSegment(palm.translation(), palm.translation() + 0.25 * size * palm.linear().col(k), kAxisColors[k]);
  }
  return doc;
}

GltfDocument ObjectGltf(const Scene& scene, const std::vector<MeshPart>* pieces,
                        const std::vector<Candidate>& candidates) {
  GraspGltfOptions only_object;
  only_object.hand = only_object.contacts = only_object.cones = only_object.palm_frame = false;
  GltfDocument doc = GraspGltf(scene, Pose::Identity(), scene.hand.RestPosture(), {}, only_object);
  if (pieces) {
    only_object.object_parts = pieces;
    GltfDocument parts = GraspGltf(scene, Pose::Identity(), scene.hand.RestPosture(), {}, only_object);
    GltfNode& node = AddNode(&doc, "decomposition");
    node.items = std::move(parts.nodes.front().items);
  }
  if (!candidates.empty()) {
    GltfNode& node = AddNode(&doc, "candidates");
    node.items.AddWireBox(scene.object.bbox, Pose::Identity());
    const double size = scene.object.bbox.Size().norm();
    std::set<std::pair<std::string, std::tuple<long, long, long>>> seen;
    for (const Candidate& c : candidates) {
      if (c.given) continue;
      const auto key = std::make_pair(c.face, std::make_tuple(std::lround(c.face_point.x() * 1e4),
                                                              std::lround(c.face_point.y() * 1e4),
                                                              std::lround(c.face_point.z() * 1e4)));
      if (!seen.insert(key).second) continue;
      const Vec3 end = c.face_point - 0.02 * size * c.approach;
      node.items.AddSegment(end - 0.18 * size * c.approach, end, kApproachColor);
    }
  }
  return doc;
}

GltfDocument DynamicGltf(const Scene& scene, const Placement& placement, const std::vector<DynamicSample>& samples,
                         bool with_object) {
  if (samples.empty()) throw std::invalid_argument("DynamicGltf: a run without samples (GraspSimulator::Record)");
  const Pose& palm = placement.palm_in_object;
  GraspGltfOptions options;
  options.contacts = options.cones = false;
  GltfDocument doc = GraspGltf(scene, palm, samples.front().q, {}, options);
  doc.animation_name = "dynamics";
  std::vector<double> times;
  for (const DynamicSample& s : samples) times.push_back(s.time);
  GltfTrack object{0, times, {}};
  for (const DynamicSample& s : samples) object.frames.push_back(palm * s.object_in_palm);
  doc.nodes[0].frame = object.frames.front();
  if (!with_object) doc.nodes[0].items = RenderScene();
  doc.tracks.push_back(std::move(object));
  std::vector<std::vector<Pose>> link_frames(scene.hand.NumLinks());
  std::vector<Pose> poses;
  for (const DynamicSample& s : samples) {
    ForwardKinematics(scene.hand, palm, s.q, &poses);
    for (int l = 0; l < scene.hand.NumLinks(); ++l) link_frames[l].push_back(poses[l]);
  }
  for (int l = 0; l < scene.hand.NumLinks(); ++l)  // nodes 2...: the links, after "object" and "hand"
    doc.tracks.push_back({l + 2, times, std::move(link_frames[l])});
  return doc;
}

}  // namespace graspsim
