#include "core/mesh_io.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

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

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "face F refers to vertex I but the file has N vertices (first to last)", F counted from 1 and
// I as the file numbers it (OBJ from 1, OFF and PLY from 0).
std::string IndexMessage(long long face, long long index, long long vertices, int first) {
  return "face " + std::to_string(face) + " refers to vertex " + std::to_string(index) + " but the file has " +
         std::to_string(vertices) + " vertices" +
         (vertices > 0 ? " (" + std::to_string(first) + " to " + std::to_string(vertices - 1 + first) + ")" : "");
}

// The first face without vertices or with one out of range in what assimp read (a PLY file's
// faces as the file has them), or "" when there is none.
std::string BadFace(const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    const std::string where = scene.mNumMeshes > 1 ? "mesh '" + std::string(mesh.mName.C_Str()) + "': " : "";
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr || mesh.mVertices == nullptr)
        return where + "face " + std::to_string(f + 1) + " has no vertices";
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh.mNumVertices)
          return where + IndexMessage(f + 1, face.mIndices[k], mesh.mNumVertices, 0);
    }
  }
  return "";
}

// The words of a line up to a '#' comment.
std::vector<std::string> Words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line.substr(0, line.find('#')));
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The integer at the start of `word` (an OBJ index ends at '/'); false when there is none.
bool LeadingInteger(const std::string& word, long long* value) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data() + (word[0] == '+' ? 1 : 0), end, *value);
  return ec == std::errc() && (ptr == end || *ptr == '/');
}

// An ASCII STL file's first facet without three vertices, which assimp 5.2 refuses without
// saying which (fewer) or reads without its extra corners (more): "" when there is none, else
// the message with *line its 'endloop' line (from 1).
std::string StlFacetProblem(const std::string& text, int* line) {
  const size_t start = text.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || Lower(text.substr(start, 5)) != "solid" || text.find('\0') != std::string::npos)
    return "";  // binary, or not STL
  std::istringstream in(text);
  long long facets = 0, corners = 0;
  int n = 0;
  for (std::string l; std::getline(in, l);) {
    ++n;
    const std::vector<std::string> w = Words(l);
    if (w.empty()) continue;
    const std::string word = Lower(w[0]);
    if (word == "facet") {
      ++facets;
      corners = 0;
    } else if (word == "vertex") {
      ++corners;
    } else if (word == "endloop" && corners != 3) {
      *line = n;
      return "facet " + std::to_string(facets) + " has " + std::to_string(corners) +
             " vertices; an STL facet has 3";
    }
  }
  return "";
}

// An ASCII OBJ or OFF file's first face index beyond its vertices, which assimp 5.2 refuses
// without saying where (OBJ) or silently replaces by the last vertex (OFF): "" when there is
// none or the file is not read this far, else the message with *line its line (from 1).
std::string FaceIndexProblem(const std::string& text, bool obj, int* line) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  if (obj) {
    long long vertices = 0, before = 0, faces = 0;
    for (const std::string& l : lines) {
      const std::vector<std::string> w = Words(l);
      if (!w.empty() && w[0] == "v") ++vertices;
    }
    for (size_t n = 0; n < lines.size(); ++n) {
      const std::vector<std::string> w = Words(lines[n]);
      if (w.empty()) continue;
      if (w[0] == "v") ++before;
      if (w[0] != "f") continue;
      ++faces;
      for (size_t k = 1; k < w.size(); ++k) {
        long long index = 0;
        if (!LeadingInteger(w[k], &index)) break;
        *line = static_cast<int>(n + 1);
        if (index == 0) return "face " + std::to_string(faces) + " refers to vertex 0 (OBJ counts vertices from 1)";
        if (index > vertices) return IndexMessage(faces, index, vertices, 1);
        if (-index > before)
          return "face " + std::to_string(faces) + " refers to vertex " + std::to_string(index) + ", " +
                 std::to_string(-index) + " back, but only " + std::to_string(before) + " vertices precede it";
      }
    }
    return "";
  }
  // OFF: a header word (OFF, COFF, NOFF, ...), the vertex, face and edge counts, one vertex a
  // line, then one face a line: its corner count and that many indices from 0.
  size_t n = 0;
  std::vector<std::string> counts;
  for (; n < lines.size() && counts.size() < 3; ++n) {
    std::vector<std::string> w = Words(lines[n]);
    if (counts.empty() && !w.empty() && w[0].size() >= 3 && w[0].compare(w[0].size() - 3, 3, "OFF") == 0) {
      if (w[0].find('n') != std::string::npos || (w.size() > 1 && w[1] == "BINARY")) return "";
      w.erase(w.begin());
    }
    counts.insert(counts.end(), w.begin(), w.end());
  }
  long long vertices = 0, faces = 0;
  if (counts.size() < 2 || !LeadingInteger(counts[0], &vertices) || !LeadingInteger(counts[1], &faces)) return "";
  for (long long v = 0; n < lines.size() && v < vertices; ++n)
    if (!Words(lines[n]).empty()) ++v;
  for (long long f = 0; n < lines.size() && f < faces; ++n) {
    const std::vector<std::string> w = Words(lines[n]);
    if (w.empty()) continue;
    ++f;
    long long corners = 0;
    if (!LeadingInteger(w[0], &corners)) return "";
    for (long long k = 1; k <= corners && k < static_cast<long long>(w.size()); ++k) {
      long long index = 0;
      if (!LeadingInteger(w[k], &index)) return "";
      if (index < 0 || index >= vertices) {
        *line = static_cast<int>(n + 1);
        return IndexMessage(f, index, vertices, 0);
      }
    }
  }
  return "";
}

// True when a run of digits in `token` is a number above `limit`.
bool CountAbove(const std::string& token, uintmax_t limit) {
  for (size_t at = token.find_first_of("0123456789"); at != std::string::npos;) {
    const size_t end = std::min(token.find_first_not_of("0123456789", at), token.size());
    if (end - at > 18 || std::stoull(token.substr(at, end - at)) > limit) return true;
    at = token.find_first_of("0123456789", end);
  }
  return false;
}

// assimp 5.2's OFF reader, followed as far as needed to refuse what it mishandles: it allocates
// the counts of its header, copies each line into 4096 bytes with no room left for the end of a
// longer one, and drops a face line without a vertex count in 1..9 by decrementing its face
// count, which more such lines than faces wrap around. `text` ends with '\0', as its buffer.
std::string OffProblem(const std::string& text, const std::string& limit) {
  const char* car = text.c_str();
  const char* const end = car + text.size() + 1;
  const auto line_end = [](char c) { return c == '\r' || c == '\n' || c == '\0' || c == '\f'; };
  const auto next_token = [&] {
    while (*car == ' ' || *car == '\t' || *car == '\r' || *car == '\n') ++car;
    while (car < end && (*car == '#' || *car == '\n' || *car == '\r')) {
      while (*car != '\r' && *car != '\n' && *car != '\0') ++car;
      while (*car == ' ' || *car == '\t' || *car == '\r' || *car == '\n') ++car;
    }
  };
  const auto number = [](const char*& p) {  // wrapping as assimp's strtoul10
    unsigned value = 0;
    for (; *p >= '0' && *p <= '9'; ++p) value = value * 10 + static_cast<unsigned>(*p - '0');
    return value;
  };
  next_token();
  if (car < end - 2 && car[0] == 'S' && car[1] == 'T') car += 2;
  for (const char flag : {'C', 'N', '4'})
    if (car < end - 1 && car[0] == flag) ++car;
  const bool dimension = car < end - 1 && car[0] == 'n';
  if (dimension) ++car;
  if (car < end - 3 && car[0] == 'O' && car[1] == 'F' && car[2] == 'F') car += 3;
  next_token();
  if (dimension && number(car) > 3) return "";  // refused by assimp
  next_token();
  const unsigned vertices = number(car);
  next_token();
  const unsigned faces = number(car);
  next_token();
  number(car);
  next_token();
  if (vertices > text.size() || faces > text.size())
    return "OFF header declares " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
           " faces" + limit;
  unsigned read = 0, dropped = 0;
  for (unsigned line = 0; *car != '\0' && read < faces; ++line) {
    const char* const start = car;
    while (!line_end(*car)) ++car;
    if (car - start >= 4096) return "OFF line longer than 4095 characters (the reader's limit)";
    const char* p = start;
    while (*p == ' ' || *p == '\t') ++p;
    const unsigned count = number(p);
    if (line >= vertices && (count == 0 || count > 9) && ++dropped > faces)
      return "OFF file has more face lines without a vertex count in 1..9 than the " +
             std::to_string(faces) + " faces its header declares";
    if (line >= vertices && count > 0 && count <= 9) ++read;
    while (line_end(*car) && *car != '\0') ++car;
  }
  return "";
}

// The header of a PLY file, held to the format's grammar before assimp 5.2 reads it: its reader
// follows headers it cannot parse into out-of-bounds reads, sizes its vertex and face arrays by
// the first 'vertex' and the first 'face' or 'tristrips' element and writes every later one's
// entries past their end, and allocates what an element count declares. Lines end at \n, \r, \f
// or \0 (as assimp ends them); words are separated by spaces and tabs. Lines of other words
// (comments, obj_info, text such as Blender's "Created by ...") are passed over, as assimp passes
// them over, but not between an element's properties: there assimp ends the element's property
// list, and the properties after the line belong to nothing. Empty when it may go on.
std::string PlyHeaderProblem(std::string text, uintmax_t size, const std::string& limit, size_t head_bytes) {
  for (char& c : text)
    if (c == '\r' || c == '\f' || c == '\0') c = '\n';
  static const std::set<std::string> kTypes = {"char",  "uchar",  "short",  "ushort", "int",    "uint",
                                               "float", "double", "int8",   "uint8",  "int16",  "uint16",
                                               "int32", "uint32", "float32", "float64"};
  const auto words_of = [](const std::string& line) {
    std::vector<std::string> words;
    for (size_t at = line.find_first_not_of(" \t"); at != std::string::npos;) {
      const size_t end = std::min(line.find_first_of(" \t", at), line.size());
      words.push_back(line.substr(at, end - at));
      at = line.find_first_not_of(" \t", end);
    }
    return words;
  };
  const auto printable = [](const std::string& word) {
    return std::all_of(word.begin(), word.end(), [](char c) { return c > ' ' && c < 127; });
  };
  std::istringstream lines(text);
  int line_number = 0;
  bool format = false, in_element = false;
  std::string element;                    // the last element's name
  std::string other;                      // the last other line since it, "line N ('word')"
  std::map<std::string, int> first_line;  // "vertex", "face": the line that declared it
  for (std::string line; std::getline(lines, line);) {
    ++line_number;
    const std::vector<std::string> w = words_of(line);
    const std::string at = "PLY header line " + std::to_string(line_number);
    if (line_number == 1) {
      if (w.size() != 1 || Lower(w[0]) != "ply") return at + ": the first line must be 'ply' alone";
      continue;
    }
    if (line.empty()) continue;  // skipped by assimp's line reader
    const bool text = w.empty() || w[0] == "comment" || w[0] == "obj_info";
    const bool keyword = !text && (w[0] == "end_header" || w[0] == "format" || w[0] == "element" ||
                                   w[0] == "property");
    if (!text && !std::all_of(w.begin(), w.end(), printable))
      return at + ": a character that is not printable ASCII outside a comment";
    if (!keyword) {
      if (!text && !format) return at + ": '" + w[0] + "' before the 'format' line";
      if (other.empty())
        other = "line " + std::to_string(line_number) + (w.empty() ? std::string(" (blank)") : " ('" + w[0] + "')");
      continue;
    }
    if (w[0] == "end_header") {
      if (w.size() != 1) return at + ": 'end_header' must stand alone";
      if (!format) return at + ": 'end_header' before a 'format' line";
      if (first_line.count("vertex") == 0) return at + ": 'end_header' before a 'vertex' element";
      return "";
    }
    if (w[0] == "format") {
      other.clear();
      static const std::set<std::string> kFormats = {"ascii", "binary_little_endian", "binary_big_endian"};
      if (format) return at + ": a second 'format' line";
      if (in_element) return at + ": 'format' after an element";
      if (w.size() != 3 || kFormats.count(w[1]) == 0 || w[2] != "1.0")
        return at + ": expected 'format ascii|binary_little_endian|binary_big_endian 1.0'";
      format = true;
    } else if (w[0] == "element") {
      if (w.size() != 3 || w[2].find_first_not_of("0123456789") != std::string::npos)
        return at + ": expected 'element NAME COUNT'";
      if (CountAbove(w[2], size)) return "PLY element '" + w[1] + "' declares " + w[2] + " entries" + limit;
      in_element = true;
      element = w[1];
      other.clear();
      const std::string kind = w[1] == "vertex" ? "vertex" : w[1] == "face" || w[1] == "tristrips" ? "face" : "";
      if (kind.empty()) continue;
      const auto [it, first] = first_line.emplace(kind, line_number);
      if (!first)
        return at + " declares a second " +
               (kind == "vertex" ? std::string("'vertex' element") : "'face' or 'tristrips' element") +
               " (the first is on line " + std::to_string(it->second) + "); one of each is supported";
    } else if (w[0] == "property") {
      if (!in_element) return at + ": a property before any element";
      if (!other.empty())
        return at + ": a property of element '" + element + "' after " + other +
               ": assimp ends an element's properties at any other line; put such lines after them";
      const bool list = w.size() == 5 && w[1] == "list" && kTypes.count(w[2]) && kTypes.count(w[3]);
      if (!list && !(w.size() == 3 && kTypes.count(w[1])))
        return at + ": expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'";
    }
  }
  return "PLY header has no 'end_header' line in its first " + std::to_string(head_bytes) + " bytes";
}

// assimp 5.2 reads a PLY header until an 'end_header' line (forever when there is none), and
// allocates the counts an OFF or PLY header declares before reading them: such files are
// refused before assimp sees them. Empty when the file may go to assimp.
std::string HeaderProblem(const std::string& path) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  const bool off = Lower(std::filesystem::path(path).extension().string()) == ".off";
  constexpr size_t kHeadBytes = size_t{1} << 20;  // a PLY header, or the whole of an OFF file
  std::ifstream in(path, std::ios::binary);
  std::string head(static_cast<size_t>(off ? size : std::min<uintmax_t>(size, kHeadBytes)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  const std::string limit = " (a header may declare at most one element per byte of the file, " +
                            std::to_string(size) + ")";
  const size_t start = head.find_first_not_of(std::string("\r\n\f\0", 4));
  if (start != std::string::npos && Lower(head.substr(start, 3)) == "ply")
    return PlyHeaderProblem(head.substr(start), size, limit, kHeadBytes);
  if (off || Lower(head.substr(0, 3)) == "off") {
    if (!off) {  // read by assimp's OFF reader when no other claims it: all of it is needed
      std::ifstream whole(path, std::ios::binary);
      head.assign(std::istreambuf_iterator<char>(whole), std::istreambuf_iterator<char>());
    }
    return OffProblem(head, limit);
  }
  return "";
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
  const std::string header_problem = HeaderProblem(path);
  if (!header_problem.empty()) throw InputError(path, "cannot read mesh: " + header_problem);
  const std::string extension = Lower(std::filesystem::path(path).extension().string());
  if (extension == ".obj" || extension == ".off" || extension == ".stl") {
    std::ifstream whole(path, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(whole), std::istreambuf_iterator<char>()};
    int line = -1;
    const std::string problem =
        extension == ".stl" ? StlFacetProblem(text, &line) : FaceIndexProblem(text, extension == ".obj", &line);
    if (!problem.empty()) throw InputError(path, "cannot read mesh: " + problem, line);
  }
  Assimp::Importer importer;
  // Read, check the faces, then post-process: assimp's steps fail on a face without vertices
  // or with one out of range.
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene != nullptr && scene->mRootNode != nullptr) {
    const std::string bad_face = BadFace(*scene);
    if (!bad_face.empty()) throw InputError(path, "cannot read mesh: " + bad_face);
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  }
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
