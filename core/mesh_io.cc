#include "core/mesh_io.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"

namespace graspsim {
namespace {

// Node transforms may carry scale or shear, so they are affine, not rigid.
using Affine = Eigen::Affine3d;

Affine ToAffine(const aiMatrix4x4& m) {
  Affine affine = Affine::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) affine.matrix()(r, c) = m[r][c];
  }
  return affine;
}

// Appends the triangles of `mesh` to `part`, each vertex moved by `transform` and merged with
// an earlier vertex at exactly the same position (assimp keeps copies that differ only in
// normals or texture coordinates, e.g. in every STL file). Faces that are not triangles
// (points, lines) are skipped; a mirroring transform reverses the winding.
void AppendTriangles(const aiMesh& mesh, const Affine& transform, MeshPart* part,
                     std::map<std::array<double, 3>, int>* index_of) {
  const bool mirrored = transform.linear().determinant() < 0.0;
  std::vector<int> merged(mesh.mNumVertices);
  for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
    const aiVector3D& a = mesh.mVertices[i];
    const Vec3 v = transform * Vec3(a.x, a.y, a.z);
    const auto [it, inserted] =
        index_of->emplace(std::array<double, 3>{v.x(), v.y(), v.z()},
                          static_cast<int>(part->vertices.size()));
    if (inserted) part->vertices.push_back(v);
    merged[i] = it->second;
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    Eigen::Vector3i t(merged[face.mIndices[0]], merged[face.mIndices[1]], merged[face.mIndices[2]]);
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;  // collapsed by the merge
    if (mirrored) std::swap(t[1], t[2]);
    part->triangles.push_back(t);
  }
}

std::string PartName(const aiMesh& mesh, const aiNode& node, size_t index) {
  if (mesh.mName.length > 0) return mesh.mName.C_Str();
  if (node.mName.length > 0) return node.mName.C_Str();
  return "part" + std::to_string(index);
}

// One part per distinct mesh name under a node: assimp's OBJ reader splits a group into one
// mesh per material, and those pieces belong together.
void CollectParts(const aiScene& scene, const aiNode& node, const Affine& parent, Mesh* out) {
  const Affine transform = parent * ToAffine(node.mTransformation);
  std::map<std::string, size_t> part_of_name;
  std::map<size_t, std::map<std::array<double, 3>, int>> index_of_part;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const std::string name = PartName(mesh, node, out->parts.size());
    auto [it, inserted] = part_of_name.emplace(name, out->parts.size());
    if (inserted) {
      out->parts.emplace_back();
      out->parts.back().name = name;
    }
    AppendTriangles(mesh, transform, &out->parts[it->second], &index_of_part[it->second]);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    CollectParts(scene, *node.mChildren[c], transform, out);
  }
}

void DropEmptyParts(Mesh* mesh) {
  std::vector<MeshPart> kept;
  for (MeshPart& part : mesh->parts) {
    if (!part.triangles.empty()) kept.push_back(std::move(part));
  }
  mesh->parts = std::move(kept);
}

}  // namespace

Mesh LoadMesh(const std::string& path, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw InputError(path, "mesh scale must be positive and finite (got " +
                               std::to_string(scale) + ")");
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "mesh file not found");
  if (!std::ifstream(path).good()) throw InputError(path, "mesh file cannot be opened");
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path, std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  // Checked before the vertices are joined by position: a NaN would compare equal to any vertex.
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& in = *scene->mMeshes[m];
    for (unsigned i = 0; i < in.mNumVertices; ++i) {
      const aiVector3D& v = in.mVertices[i];
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw InputError(path, "mesh '" + std::string(in.mName.C_Str()) + "' has a non-finite vertex");
    }
  }
  Mesh mesh;
  CollectParts(*scene, *scene->mRootNode, Affine::Identity(), &mesh);
  DropEmptyParts(&mesh);
  if (mesh.Empty()) throw InputError(path, "mesh has no triangles");
  for (MeshPart& part : mesh.parts) {
    for (Vec3& v : part.vertices) v *= scale;
  }
  return mesh;
}

namespace {

// Shortest decimal text that reads back as the same double.
std::string FormatDouble(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

// OBJ names end at whitespace; an empty name would make `g` ungrouped.
std::string GroupName(const std::string& name, size_t index) {
  std::string out = name.empty() ? "part" + std::to_string(index) : name;
  for (char& c : out) {
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return out;
}

void WriteComment(const std::string& comment, std::ostream* out) {
  if (comment.empty()) return;
  size_t start = 0;
  while (start <= comment.size()) {
    size_t end = comment.find('\n', start);
    if (end == std::string::npos) end = comment.size();
    *out << "# " << comment.substr(start, end - start) << "\n";
    start = end + 1;
  }
}

void WriteParts(const Mesh& mesh, std::ostream* out) {
  int base = 1;  // OBJ indices are 1-based and global to the file
  for (size_t i = 0; i < mesh.parts.size(); ++i) {
    const MeshPart& part = mesh.parts[i];
    *out << "g " << GroupName(part.name, i) << "\n";
    for (const Vec3& v : part.vertices) {
      *out << "v " << FormatDouble(v.x()) << " " << FormatDouble(v.y()) << " "
           << FormatDouble(v.z()) << "\n";
    }
    for (const Eigen::Vector3i& t : part.triangles) {
      *out << "f " << base + t[0] << " " << base + t[1] << " " << base + t[2] << "\n";
    }
    base += static_cast<int>(part.vertices.size());
  }
}

}  // namespace

void WriteObj(const Mesh& mesh, const std::string& path, const std::string& header_comment) {
  std::ostringstream text;
  WriteComment(header_comment, &text);
  WriteParts(mesh, &text);
  WriteFileAtomic(path, text.str());
}

}  // namespace graspsim
