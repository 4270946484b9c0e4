// The tinygltf adapter: tinygltf's types stay in this file.
#include "render/gltf.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "core/atomic_file.h"
#include "render/tessellation.h"

namespace graspsim {
namespace {

// Tessellation as a picture draws it: the renderer's sphere and arrow resolutions.
constexpr int kSphereSegments = 12;
constexpr int kArrowSegments = 12;

using Rgba = std::array<uint8_t, 4>;

// glTF's baseColorFactor is linear; the palette is sRGB.
double SrgbToLinear(uint8_t c) {
  const double v = c / 255.0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// The triangles (or lines) of one colour in one node, indexed.
struct Batch {
  std::vector<float> positions;  // xyz per vertex
  std::vector<float> normals;    // xyz per vertex (triangles only)
  std::vector<uint32_t> indices;
  std::unordered_map<std::string, uint32_t> index_of;  // the bytes of (position, normal)

  void Add(const float p[3], const float* n) {
    std::string key(reinterpret_cast<const char*>(p), 3 * sizeof(float));
    if (n) key.append(reinterpret_cast<const char*>(n), 3 * sizeof(float));
    auto [it, inserted] = index_of.emplace(key, static_cast<uint32_t>(positions.size() / 3));
    if (inserted) {
      positions.insert(positions.end(), p, p + 3);
      if (n) normals.insert(normals.end(), n, n + 3);
    }
    indices.push_back(it->second);
  }
};

// The model under construction: one buffer, its views and accessors, a material per colour.
class ModelBuilder {
 public:
  ModelBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "graspsim";
    model_.buffers.emplace_back();
  }

  int Material(const Rgba& c, bool lines) {
    const auto key = std::make_pair(c, lines);
    if (auto it = materials_.find(key); it != materials_.end()) return it->second;
    tinygltf::Material m;
    char name[48];
    std::snprintf(name, sizeof(name), "%s#%02x%02x%02x%02x", lines ? "line" : "surface", c[0], c[1], c[2], c[3]);
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {SrgbToLinear(c[0]), SrgbToLinear(c[1]), SrgbToLinear(c[2]),
                                              c[3] / 255.0};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 0.7;
    m.doubleSided = true;  // open meshes and insides, as in the pictures
    if (c[3] < 255) m.alphaMode = "BLEND";
    if (lines) {
      m.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
      unlit_ = true;
    }
    model_.materials.push_back(m);
    return materials_[key] = static_cast<int>(model_.materials.size()) - 1;
  }

  // A primitive of `batch` (TRIANGLES with normals, or LINES).
  tinygltf::Primitive Primitive(const Batch& batch, int material, bool lines) {
    tinygltf::Primitive p;
    p.mode = lines ? TINYGLTF_MODE_LINE : TINYGLTF_MODE_TRIANGLES;
    p.material = material;
    p.attributes["POSITION"] = FloatAccessor(batch.positions, true);
    if (!lines) p.attributes["NORMAL"] = FloatAccessor(batch.normals, false);
    p.indices = IndexAccessor(batch.indices);
    return p;
  }

  // Animation data: key times (with the min and max glTF requires) and VEC3 or VEC4 values.
  int TimeAccessor(const std::vector<float>& times) {
    tinygltf::Accessor a;
    a.bufferView = View(times.data(), times.size() * sizeof(float), 0);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = times.size();
    a.minValues = {*std::min_element(times.begin(), times.end())};
    a.maxValues = {*std::max_element(times.begin(), times.end())};
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int VectorAccessor(const std::vector<float>& values, int width) {
    tinygltf::Accessor a;
    a.bufferView = View(values.data(), values.size() * sizeof(float), 0);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = width == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
    a.count = values.size() / width;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  tinygltf::Model Finish() {
    if (unlit_) model_.extensionsUsed.push_back("KHR_materials_unlit");
    model_.buffers[0].data = std::move(data_);
    return std::move(model_);
  }

  tinygltf::Model& model() { return model_; }

 private:
  int View(const void* bytes, size_t size, int target) {
    while (data_.size() % 4) data_.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data_.size();
    v.byteLength = size;
    v.target = target;
    const auto* b = static_cast<const unsigned char*>(bytes);
    data_.insert(data_.end(), b, b + size);
    model_.bufferViews.push_back(v);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  int FloatAccessor(const std::vector<float>& xyz, bool bounds) {
    tinygltf::Accessor a;
    a.bufferView = View(xyz.data(), xyz.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = xyz.size() / 3;
    if (bounds) {  // required for POSITION
      a.minValues = {xyz[0], xyz[1], xyz[2]};
      a.maxValues = a.minValues;
      for (size_t i = 0; i < xyz.size(); ++i) {
        a.minValues[i % 3] = std::min<double>(a.minValues[i % 3], xyz[i]);
        a.maxValues[i % 3] = std::max<double>(a.maxValues[i % 3], xyz[i]);
      }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int IndexAccessor(const std::vector<uint32_t>& indices) {
    tinygltf::Accessor a;
    a.bufferView = View(indices.data(), indices.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = indices.size();
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  tinygltf::Model model_;
  std::vector<unsigned char> data_;
  std::map<std::pair<Rgba, bool>, int> materials_;
  bool unlit_{false};
};

// A point of the scene in a node's frame, as floats.
void Local(const Pose& to_local, const float p[3], float out[3]) {
  const Vec3 q = to_local * Vec3(p[0], p[1], p[2]);
  for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(q[k]);
}

// The node's items as primitives in its frame, or none when it has no items.
std::vector<tinygltf::Primitive> NodePrimitives(const GltfNode& node, const std::vector<Vec3>& unit_sphere,
                                                ModelBuilder* builder) {
  Pass normal_pass, top_pass;
  BuildPasses(node.items, unit_sphere, kArrowSegments, 1, &normal_pass, &top_pass);
  const Pose to_local = node.frame.inverse();
  const Eigen::Matrix3d rotate = to_local.linear();
  std::map<Rgba, Batch> triangles, lines;
  for (const Pass* pass : {&normal_pass, &top_pass}) {
    for (const std::vector<Vertex>* list : {&pass->opaque, &pass->translucent})
      for (const Vertex& v : *list) {
        float p[3], n[3];
        Local(to_local, v.p, p);
        const Vec3 nl = rotate * Vec3(v.n[0], v.n[1], v.n[2]);
        for (int k = 0; k < 3; ++k) n[k] = static_cast<float>(nl[k]);
        triangles[{v.c[0], v.c[1], v.c[2], v.c[3]}].Add(p, n);
      }
    for (const auto& [width, list] : pass->lines)
      for (const LineVertex& v : list) {
        float p[3];
        Local(to_local, v.p, p);
        lines[{v.c[0], v.c[1], v.c[2], v.c[3]}].Add(p, nullptr);
      }
  }
  std::vector<tinygltf::Primitive> primitives;
  for (const auto& [color, batch] : triangles)
    primitives.push_back(builder->Primitive(batch, builder->Material(color, false), false));
  for (const auto& [color, batch] : lines)
    primitives.push_back(builder->Primitive(batch, builder->Material(color, true), true));
  return primitives;
}

std::vector<double> Translation(const Pose& p) {
  return {p.translation().x(), p.translation().y(), p.translation().z()};
}

std::vector<double> Rotation(const Pose& p) {  // glTF's order: x, y, z, w
  const Eigen::Quaterniond q(p.linear());
  return {q.x(), q.y(), q.z(), q.w()};
}

tinygltf::Model BuildModel(const GltfDocument& document) {
  ModelBuilder builder;
  tinygltf::Model& model = builder.model();
  const std::vector<Vec3> unit_sphere = UnitSphereTriangles(kSphereSegments);
  tinygltf::Node root;
  root.name = document.root_name;
  root.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};  // -90 deg about x: z up becomes y up
  model.nodes.push_back(root);
  std::set<std::string> names{document.root_name};
  for (size_t i = 0; i < document.nodes.size(); ++i) {
    const GltfNode& node = document.nodes[i];
    if (node.parent < -1 || node.parent >= static_cast<int>(i))
      throw std::invalid_argument("glTF node '" + node.name + "': its parent must be an earlier node");
    if (!names.insert(node.name).second) throw std::invalid_argument("glTF node name '" + node.name + "' is repeated");
    tinygltf::Node n;
    n.name = node.name;
    // The node relative to its parent (the root's frame is the scene's).
    const Pose relative = node.parent < 0 ? node.frame : document.nodes[node.parent].frame.inverse() * node.frame;
    if (!relative.isApprox(Pose::Identity(), 1e-15)) {
      n.translation = Translation(relative);
      n.rotation = Rotation(relative);
    }
    std::vector<tinygltf::Primitive> primitives = NodePrimitives(node, unit_sphere, &builder);
    if (!primitives.empty()) {
      tinygltf::Mesh mesh;
      mesh.name = node.name;
      mesh.primitives = std::move(primitives);
      model.meshes.push_back(std::move(mesh));
      n.mesh = static_cast<int>(model.meshes.size()) - 1;
    }
    model.nodes.push_back(std::move(n));
    model.nodes[node.parent + 1].children.push_back(static_cast<int>(i) + 1);
  }
  if (!document.tracks.empty()) {
    tinygltf::Animation animation;
    animation.name = document.animation_name;
    for (const GltfTrack& track : document.tracks) {
      if (track.node < 0 || track.node >= static_cast<int>(document.nodes.size()) || track.times.empty() ||
          track.frames.size() != track.times.size())
        throw std::invalid_argument("glTF animation: a track needs a node and one frame per time");
      const GltfNode& node = document.nodes[track.node];
      const Pose parent = node.parent < 0 ? Pose::Identity() : document.nodes[node.parent].frame;
      std::vector<float> times(track.times.begin(), track.times.end()), translations, rotations;
      Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
      for (size_t k = 0; k < track.frames.size(); ++k) {
        const Pose relative = parent.inverse() * track.frames[k];
        Eigen::Quaterniond q(relative.linear());
        if (k > 0 && q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();  // the short way round
        previous = q;
        for (int i = 0; i < 3; ++i) translations.push_back(static_cast<float>(relative.translation()[i]));
        for (double c : {q.x(), q.y(), q.z(), q.w()}) rotations.push_back(static_cast<float>(c));
      }
      const int input = builder.TimeAccessor(times);
      for (const auto& [path, values, width] :
           {std::make_tuple("translation", &translations, 3), std::make_tuple("rotation", &rotations, 4)}) {
        tinygltf::AnimationSampler sampler;
        sampler.input = input;
        sampler.output = builder.VectorAccessor(*values, width);
        sampler.interpolation = "LINEAR";
        animation.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
        channel.target_node = track.node + 1;
        channel.target_path = path;
        animation.channels.push_back(channel);
      }
    }
    model.animations.push_back(std::move(animation));
  }
  tinygltf::Scene scene;
  scene.name = document.root_name;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return builder.Finish();
}

}  // namespace

std::string GltfBytes(const GltfDocument& document, bool binary) {
  tinygltf::Model model = BuildModel(document);
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary))
    throw std::runtime_error("tinygltf could not serialize the glTF document");
  return out.str();
}

bool IsGltfPath(const std::string& path, bool* binary) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  auto ends = [&](const std::string& e) { return lower.size() >= e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0; };
  const bool glb = ends(".glb"), gltf = ends(".gltf");
  if (binary) *binary = glb;
  return glb || gltf;
}

void WriteGltf(const GltfDocument& document, const std::string& path) {
  bool binary = false;
  if (!IsGltfPath(path, &binary)) throw std::invalid_argument(path + ": a glTF file ends .glb or .gltf");
  WriteFileAtomic(path, GltfBytes(document, binary));
}

}  // namespace graspsim
