// The glTF export read back by an independent reader (assimp's glTF 2.0 importer): node names,
// triangle counts and positions against the scene, in both the binary and the JSON form.
#include "report/grasp_gltf.h"

#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "core/actuation.h"
#include "core/candidates.h"
#include "core/scene.h"
#include "dynamics/dynamic_grasp.h"
#include "quasistatic/analysis_stage.h"
#include "tests/core/test_util.h"

namespace graspsim {
namespace {

using test::TempDir;

const aiNode* FindNode(const aiNode* node, const std::string& name) {
  if (name == node->mName.C_Str()) return node;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (const aiNode* found = FindNode(node->mChildren[i], name)) return found;
  return nullptr;
}

aiMatrix4x4 GlobalTransform(const aiNode* node) {
  aiMatrix4x4 m = node->mTransformation;
  for (const aiNode* p = node->mParent; p; p = p->mParent) m = p->mTransformation * m;
  return m;
}

// The node's faces of its meshes of primitive `type` (triangles by default, or lines).
int Triangles(const aiScene* scene, const aiNode* node, unsigned type = aiPrimitiveType_TRIANGLE) {
  int n = 0;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    if (mesh->mPrimitiveTypes & type) n += mesh->mNumFaces;
  }
  return n;
}

// The node's vertices of its TRIANGLES (`lines` false) or LINES meshes, in the node's frame.
std::vector<Vec3> Vertices(const aiScene* scene, const aiNode* node, bool lines) {
  std::vector<Vec3> v;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    if (bool(mesh->mPrimitiveTypes & aiPrimitiveType_LINE) != lines) continue;
    for (unsigned k = 0; k < mesh->mNumVertices; ++k)
      v.emplace_back(mesh->mVertices[k].x, mesh->mVertices[k].y, mesh->mVertices[k].z);
  }
  return v;
}

struct Grasp {
  SceneFile file;
  QsResult result;
};

// The mug's candidate 12 closed by Algorithm 1 (it ends with contacts).
const Grasp& MugGrasp() {
  static const Grasp grasp = [] {
    Grasp g{LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug.yaml"), {}};
    const Scene& scene = g.file.scene;
    QsWorkspace ws(scene);
    QuasistaticOptions options = g.file.options.quasistatic;
    options.pose_samples = 0;
    g.result = AnalyzeCandidate(scene, options, GenerateCandidates(scene, g.file.options.planner)[12],
                                SceneActuation(scene, g.file.options), &ws).result;
    return g;
  }();
  return grasp;
}

void CheckFile(const std::string& path) {
  const Grasp& g = MugGrasp();
  const Scene& scene = g.file.scene;
  ASSERT_FALSE(g.result.contacts.empty());
  Assimp::Importer importer;
  const aiScene* file = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  ASSERT_NE(file, nullptr) << importer.GetErrorString();

  // The object: every triangle of the mesh, and its bounding box is the scene's.
  const aiNode* object = FindNode(file->mRootNode, "object");
  ASSERT_NE(object, nullptr);
  EXPECT_EQ(Triangles(file, object), scene.object.mesh.NumTriangles());
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& p : Vertices(file, object, false)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_LT((lo - scene.object.bbox.min).norm(), 1e-6) << lo.transpose();
  EXPECT_LT((hi - scene.object.bbox.max).norm(), 1e-6) << hi.transpose();

  // Each link at its pose: the node's global transform is the root's z-up to y-up turn times the
  // link's pose in the object frame.
  std::vector<Pose> poses;
  ForwardKinematics(scene.hand, g.result.palm_in_object, g.result.final_q, &poses);
  Eigen::Matrix4d y_up = Eigen::Matrix4d::Identity();
  y_up.block<3, 3>(0, 0) << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  ASSERT_NE(FindNode(file->mRootNode, "hand"), nullptr);
  for (int l = 0; l < scene.hand.NumLinks(); ++l) {
    const aiNode* link = FindNode(file->mRootNode, "hand/" + scene.hand.links[l].name);
    ASSERT_NE(link, nullptr) << scene.hand.links[l].name;
    EXPECT_GT(Triangles(file, link), 0);
    const aiMatrix4x4 m = GlobalTransform(link);
    const Eigen::Matrix4d want = y_up * poses[l].matrix();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(m[r][c], want(r, c), 1e-6) << scene.hand.links[l].name;
  }

  // The contacts: each point is the end of its normal's line; the cones have friction_edges facets.
  const aiNode* contacts = FindNode(file->mRootNode, "contacts");
  ASSERT_NE(contacts, nullptr);
  const std::vector<Vec3> line_ends = Vertices(file, contacts, true);
  for (const QsContact& c : g.result.contacts) {
    double nearest = 1.0;
    for (const Vec3& p : line_ends) nearest = std::min(nearest, (p - c.point).norm());
    EXPECT_LT(nearest, 1e-6) << c.link_name;
  }
  EXPECT_GT(Triangles(file, contacts), 0);  // the spheres
  const aiNode* cones = FindNode(file->mRootNode, "cones");
  ASSERT_NE(cones, nullptr);
  EXPECT_EQ(Triangles(file, cones), static_cast<int>(g.result.contacts.size()) * scene.contact.friction_edges);
  const aiNode* palm = FindNode(file->mRootNode, "palm_frame");
  ASSERT_NE(palm, nullptr);
  EXPECT_EQ(Vertices(file, palm, true).size(), 6u);  // three lines of their own colours
}

TEST(GraspGltfTest, AssimpReadsBackTheBinaryFile) {
  const Grasp& g = MugGrasp();
  TempDir dir;
  const std::string path = dir.path() + "/grasp.glb";
  const int repeats = 5;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i)
    WriteGltf(GraspGltf(g.file.scene, g.result.palm_in_object, g.result.final_q, g.result.contacts, {}), path);
  const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
  std::printf("glTF export of the mug's candidate 12 (%zu contacts): %.1f ms, %ju bytes\n", g.result.contacts.size(),
              ms, static_cast<uintmax_t>(std::filesystem::file_size(path)));
  std::ifstream in(path, std::ios::binary);
  std::string magic(4, '\0');
  in.read(magic.data(), 4);
  EXPECT_EQ(magic, "glTF");
  CheckFile(path);
}

TEST(GraspGltfTest, AssimpReadsBackTheJsonFile) {
  const Grasp& g = MugGrasp();
  TempDir dir;
  const std::string path = dir.path() + "/grasp.gltf";
  WriteGltf(GraspGltf(g.file.scene, g.result.palm_in_object, g.result.final_q, g.result.contacts, {}), path);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"version\": \"2.0\""), std::string::npos);
  EXPECT_NE(text.find("data:application/octet-stream;base64,"), std::string::npos);
  CheckFile(path);
}

// The dynamic check recorded at 50 Hz on Bullet: the same verdict and figures as without the
// recording, samples 20 steps apart, and an animation whose last keys are where the run ended.
TEST(GraspGltfTest, TheDynamicCheckReplayedAsAnAnimation) {
  SceneFile file = LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug.yaml");
  file.options.dynamics.engine = DynamicsEngine::kBullet;
  const Scene& scene = file.scene;
  QsWorkspace ws(scene);
  QuasistaticOptions options = file.options.quasistatic;
  options.pose_samples = 0;
  const Actuation actuation = SceneActuation(scene, file.options);
  const Placement placement =
      AnalyzeCandidate(scene, options, GenerateCandidates(scene, file.options.planner)[12], actuation, &ws).placement;
  GraspSimulator simulator(scene, file.options);
  const DynamicResult plain = simulator.Simulate(placement, actuation);
  const DynamicResult recorded = simulator.Record(placement, actuation, 50.0);
  EXPECT_TRUE(plain.samples.empty());
  EXPECT_EQ(recorded.verdict, plain.verdict);
  EXPECT_EQ(recorded.displacement, plain.displacement);
  EXPECT_EQ(recorded.rotation_deg, plain.rotation_deg);
  EXPECT_EQ(recorded.steps, plain.steps);
  const std::vector<DynamicSample>& samples = recorded.samples;
  ASSERT_EQ(samples.size(), static_cast<size_t>((recorded.steps + 19) / 20 + 1));
  EXPECT_EQ(samples.front().time, 0.0);
  EXPECT_NEAR(samples[1].time, 0.02, 1e-12);
  EXPECT_NEAR(samples.back().time, recorded.steps * file.options.dynamics.timestep, 1e-12);
  EXPECT_TRUE(samples.back().object_in_palm.isApprox(recorded.final_object_in_palm, 1e-12));
  EXPECT_TRUE(samples.back().q.isApprox(recorded.final_q, 1e-12));
  // The closing's samples, then the hold's (the first after the first hold step).
  EXPECT_FALSE(samples.front().hold);
  EXPECT_TRUE(samples.back().hold);
  for (size_t i = 1; i < samples.size(); ++i) EXPECT_LE(samples[i - 1].hold, samples[i].hold);
  // Without the object's mesh (the report's runs): the node is there, its mesh is not.
  const GltfDocument bare = DynamicGltf(scene, placement, samples, /*with_object=*/false);
  EXPECT_EQ(bare.nodes[0].name, "object");
  EXPECT_TRUE(bare.nodes[0].items.meshes.empty());
  EXPECT_EQ(bare.tracks.size(), static_cast<size_t>(scene.hand.NumLinks() + 1));

  TempDir dir;
  const std::string path = dir.path() + "/run.glb";
  const auto t0 = std::chrono::steady_clock::now();
  WriteGltf(DynamicGltf(scene, placement, samples), path);
  std::printf("the dynamic check as glTF (%zu samples, %s): %.1f ms, %ju bytes\n", samples.size(),
              VerdictName(recorded.verdict),
              1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              static_cast<uintmax_t>(std::filesystem::file_size(path)));
  Assimp::Importer importer;
  const aiScene* file_scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  ASSERT_NE(file_scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(file_scene->mNumAnimations, 1u);
  const aiAnimation* animation = file_scene->mAnimations[0];
  EXPECT_STREQ(animation->mName.C_Str(), "dynamics");
  EXPECT_EQ(animation->mNumChannels, static_cast<unsigned>(scene.hand.NumLinks() + 1));
  const aiNodeAnim* object = nullptr;
  for (unsigned i = 0; i < animation->mNumChannels; ++i)
    if (std::string(animation->mChannels[i]->mNodeName.C_Str()) == "object") object = animation->mChannels[i];
  ASSERT_NE(object, nullptr);
  ASSERT_EQ(object->mNumPositionKeys, samples.size());
  const Vec3 end = (placement.palm_in_object * recorded.final_object_in_palm).translation();
  const aiVector3D last = object->mPositionKeys[object->mNumPositionKeys - 1].mValue;
  EXPECT_LT((Vec3(last.x, last.y, last.z) - end).norm(), 1e-6);
}

// The report's object file: the mesh, the convex parts (each of its triangles) and the candidate
// set (the box's 12 edges and a line per face point, each outside the box), read back by assimp.
TEST(GraspGltfTest, TheObjectWithItsDecompositionAndCandidateSet) {
  const Grasp& g = MugGrasp();
  const Scene& scene = g.file.scene;
  const std::vector<Candidate> candidates = GenerateCandidates(scene, g.file.options.planner);
  TempDir dir;
  const std::string path = dir.path() + "/object.glb";
  WriteGltf(ObjectGltf(scene, &scene.object.mesh.parts, candidates), path);
  Assimp::Importer importer;
  const aiScene* file = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  ASSERT_NE(file, nullptr) << importer.GetErrorString();
  const aiNode* object = FindNode(file->mRootNode, "object");
  const aiNode* parts = FindNode(file->mRootNode, "decomposition");
  const aiNode* set = FindNode(file->mRootNode, "candidates");
  ASSERT_TRUE(object && parts && set);
  EXPECT_EQ(Triangles(file, object), scene.object.mesh.NumTriangles());
  EXPECT_EQ(Triangles(file, parts), scene.object.mesh.NumTriangles());  // the mug is its convex parts
  EXPECT_GE(parts->mNumMeshes, 8u);  // one primitive per part colour
  std::set<std::pair<std::string, std::tuple<long, long, long>>> points;
  for (const Candidate& c : candidates)
    points.insert({c.face, {std::lround(c.face_point.x() * 1e4), std::lround(c.face_point.y() * 1e4),
                            std::lround(c.face_point.z() * 1e4)}});
  ASSERT_LT(points.size(), candidates.size());  // two rolls per face point
  EXPECT_EQ(Triangles(file, set, aiPrimitiveType_LINE), static_cast<int>(points.size()) + 12);
  const BoundingBox& box = scene.object.bbox;
  int outside = 0;
  for (const Vec3& p : Vertices(file, set, true))
    outside += (p.array() < box.min.array() - 1e-9).any() || (p.array() > box.max.array() + 1e-9).any();
  EXPECT_EQ(outside, 2 * static_cast<int>(points.size()));  // the box's own corners lie on it
  // Without parts or candidates, the object alone.
  const GltfDocument alone = ObjectGltf(scene, nullptr, {});
  ASSERT_EQ(alone.nodes.size(), 1u);
  EXPECT_EQ(alone.nodes[0].name, "object");
}

TEST(GraspGltfTest, OptionsLeaveNodesOut) {
  const Grasp& g = MugGrasp();
  GraspGltfOptions options;
  options.hand = false;
  options.cones = false;
  const GltfDocument doc = GraspGltf(g.file.scene, g.result.palm_in_object, g.result.final_q, g.result.contacts, options);
  std::vector<std::string> names;
  for (const GltfNode& n : doc.nodes) names.push_back(n.name);
  EXPECT_EQ(names, (std::vector<std::string>{"object", "contacts", "palm_frame"}));
}

TEST(GraspGltfTest, BadPathsAndNodesAreRefused) {
  GltfDocument doc;
  EXPECT_THROW(WriteGltf(doc, "grasp.png"), std::invalid_argument);
  doc.nodes.resize(2);
  doc.nodes[0].name = doc.nodes[1].name = "twice";
  EXPECT_THROW(GltfBytes(doc, true), std::invalid_argument);
  doc.nodes[1].name = "other";
  doc.nodes[1].parent = 1;
  EXPECT_THROW(GltfBytes(doc, true), std::invalid_argument);
  bool binary = false;
  EXPECT_TRUE(IsGltfPath("a/B.GLB", &binary));
  EXPECT_TRUE(binary);
  EXPECT_TRUE(IsGltfPath("b.gltf", &binary));
  EXPECT_FALSE(binary);
  EXPECT_FALSE(IsGltfPath("c.png"));
}

}  // namespace
}  // namespace graspsim
