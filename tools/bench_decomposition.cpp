// bench_decomposition: the convex decomposition of one non-convex surface (HACD, with its disk
// cache): parts, deviation, volumes, compute time and cache-load time. Prints figures only.
//
//   bench_decomposition [--obj FILE [--scale S] | --segments N --wall-pieces N] [--concavity C]
//                       [--min-clusters N] [--max-vertices N] [--no-extra-points]
//                       [--no-face-points] [--loads N] [--samples N]
//
// Without --obj it decomposes a thick-walled cup generated here: a revolved profile (outer
// radius 40 mm, height 100 mm, 5 mm wall, 8 mm bottom; by default 38 segments around and 14
// pieces up each wall), welded and closed, 3,040 triangles. An OBJ's groups are merged into one
// surface and its vertices welded where their coordinates are equal. The cache goes to a fresh
// temporary folder, removed at the end. Volumes are estimated on a grid of sample points over the
// box (--samples per axis): inside the surface by ray parity, inside the union by face planes.
// Compute time is wall time (DecomposeConvex's own figure) and processor time of the call.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/convex_decomposition.h"
#include "core/error.h"
#include "core/mesh.h"
#include "core/mesh_io.h"
#include "tools/cli.h"

namespace graspsim {
namespace {

// The cup: its profile in (r, z), m, from the outer bottom pole to the inner floor's pole, each
// straight run cut into pieces (`wall_pieces` for the two walls), turned in `segments` steps.
MeshPart MakeCup(int segments, int wall_pieces) {
  const double ro = 0.040, ri = 0.035, height = 0.100, bottom = 0.008;
  struct Run {
    double r0, z0, r1, z1;
    int pieces;
  };
  const Run runs[] = {{0.0, 0.0, ro, 0.0, 6},       {ro, 0.0, ro, height, wall_pieces}, {ro, height, ri, height, 2},
                      {ri, height, ri, bottom, wall_pieces}, {ri, bottom, 0.0, bottom, 5}};
  std::vector<Eigen::Vector2d> profile{{0.0, 0.0}};
  for (const Run& run : runs) {
    for (int k = 1; k <= run.pieces; ++k) {
      const double s = static_cast<double>(k) / run.pieces;
      profile.emplace_back(run.r0 + s * (run.r1 - run.r0), run.z0 + s * (run.z1 - run.z0));
    }
  }
  MeshPart cup;
  cup.name = "cup";
  const int rings = static_cast<int>(profile.size()) - 2;  // profile points off the axis
  cup.vertices.push_back(Vec3(0, 0, profile.front().y()));
  for (int i = 1; i <= rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * kPi * j / segments;
      cup.vertices.push_back(Vec3(profile[i].x() * std::cos(phi), profile[i].x() * std::sin(phi), profile[i].y()));
    }
  }
  cup.vertices.push_back(Vec3(0, 0, profile.back().y()));
  const int top_pole = static_cast<int>(cup.vertices.size()) - 1;
  const auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  // Outward (CCW seen from outside): the outer bottom faces -z, the inner floor +z.
  for (int j = 0; j < segments; ++j) cup.triangles.emplace_back(0, ring(1, j + 1), ring(1, j));
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      cup.triangles.emplace_back(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
      cup.triangles.emplace_back(ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
    }
  }
  for (int j = 0; j < segments; ++j) cup.triangles.emplace_back(top_pole, ring(rings, j), ring(rings, j + 1));
  return cup;
}

// Every group of `mesh` in one part, vertices with equal coordinates merged.
MeshPart Weld(const Mesh& mesh) {
  MeshPart out;
  out.name = "surface";
  std::map<std::array<double, 3>, int> index;
  for (const MeshPart& part : mesh.parts) {
    std::vector<int> map(part.vertices.size());
    for (size_t i = 0; i < part.vertices.size(); ++i) {
      const Vec3& v = part.vertices[i];
      const auto [it, added] =
          index.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<int>(out.vertices.size()));
      if (added) out.vertices.push_back(v);
      map[i] = it->second;
    }
    for (const Eigen::Vector3i& t : part.triangles) {
      const Eigen::Vector3i w(map[t[0]], map[t[1]], map[t[2]]);
      if (w[0] != w[1] && w[1] != w[2] && w[2] != w[0]) out.triangles.push_back(w);
    }
  }
  return out;
}

// Inside the closed surface: odd number of crossings of a ray in a fixed, generic direction.
bool InsideSurface(const MeshPart& s, const Vec3& p) {
  const Vec3 dir = Vec3(0.8191520443, 0.4226182617, 0.3877241460).normalized();
  int crossings = 0;
  for (const Eigen::Vector3i& t : s.triangles) {  // Moller-Trumbore
    const Vec3 &a = s.vertices[t[0]], &b = s.vertices[t[1]], &c = s.vertices[t[2]];
    const Vec3 e1 = b - a, e2 = c - a, h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) continue;
    const Vec3 q = p - a;
    const double u = q.dot(h) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 r = q.cross(e1);
    const double v = dir.dot(r) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    if (e2.dot(r) / det > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

bool InsideHull(const MeshPart& hull, const Vec3& p) {
  for (const Eigen::Vector3i& t : hull.triangles) {
    const Vec3& a = hull.vertices[t[0]];
    const Vec3 n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
    if (n.dot(p - a) > 0.0) return false;
  }
  return true;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

int Main(int argc, char** argv) {
  CLI::App app{"bench_decomposition: HACD convex decomposition of one surface, and its cache"};
  std::string obj;
  double scale = 1.0;
  DecompositionOptions options;
  bool no_extra = false, no_face = false;
  int loads = 20, samples = 40, segments = 38, wall_pieces = 14;
  app.add_option("--obj", obj, "mesh file (default: a generated thick-walled cup)");
  app.add_option("--segments", segments, "the cup's steps around")->check(CLI::Range(3, 100000));
  app.add_option("--wall-pieces", wall_pieces, "the cup's pieces up each wall")->check(CLI::Range(1, 100000));
  app.add_option("--scale", scale, "factor applied to the file's coordinates")->check(CLI::PositiveNumber);
  app.add_option("--concavity", options.concavity, "HACD concavity (bounding-box diagonal = 2000)")
      ->check(CLI::PositiveNumber);
  app.add_option("--min-clusters", options.min_clusters, "HACD's minimum number of parts")->check(CLI::PositiveNumber);
  app.add_option("--max-vertices", options.max_vertices_per_hull, "most vertices per part")
      ->check(CLI::Range(4, 1 << 30));
  app.add_flag("--no-extra-points", no_extra, "without HACD's extra distance points");
  app.add_flag("--no-face-points", no_face, "without HACD's face points");
  app.add_option("--loads", loads, "cache loads timed")->check(CLI::PositiveNumber);
  app.add_option("--samples", samples, "sample points per axis for the volumes (0: none)")
      ->check(CLI::NonNegativeNumber);
  if (const std::optional<int> code = ParseCommandLine(&app, argc, argv)) return *code;
  options.extra_distance_points = !no_extra;
  options.face_points = !no_face;
  std::string error;
  if (!options.IsValid(&error)) throw InputError("<command line>", error);

  const std::string source = obj.empty() ? std::string("<generated cup>") : obj;
  const MeshPart surface = obj.empty() ? MakeCup(segments, wall_pieces) : Weld(LoadMesh(obj, scale));
  double volume = 0.0;
  Vec3 first;
  Mat3 second;
  PartMoments(surface, &volume, &first, &second);
  const BoundingBox box = ComputeBoundingBox(surface);
  std::printf("surface %s: %zu vertices, %zu triangles, closed %s, volume %.3f cm^3, box %.1f x %.1f x %.1f mm\n",
              source.c_str(), surface.vertices.size(), surface.triangles.size(), IsClosed(surface) ? "yes" : "no",
              1e6 * volume, 1e3 * box.Size().x(), 1e3 * box.Size().y(), 1e3 * box.Size().z());
  std::printf("options: concavity %.1f, min_clusters %d, max_vertices_per_hull %d, extra points %s, face points %s\n",
              options.concavity, options.min_clusters, options.max_vertices_per_hull,
              options.extra_distance_points ? "on" : "off", options.face_points ? "on" : "off");

  const std::string tmpl_string = (std::filesystem::temp_directory_path() / "bench_decomposition_XXXXXX").string();
  std::vector<char> tmpl(tmpl_string.begin(), tmpl_string.end());
  tmpl.push_back('\0');
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot make a temporary folder");
  options.cache_dir = tmpl.data();
  struct Cleanup {
    std::string dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{options.cache_dir};

  const std::clock_t cpu_start = std::clock();
  const Decomposition d = DecomposeConvex(surface, options, source);
  const double cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  size_t max_vertices = 0;
  double hull_volume = 0.0;
  for (const MeshPart& h : d.hulls) {
    max_vertices = std::max(max_vertices, h.vertices.size());
    double v = 0.0;
    PartMoments(h, &v, &first, &second);
    hull_volume += v;
  }
  std::printf("decomposition: %zu parts (%d of them flat, thickened; %d flat left out), largest %zu vertices, "
              "deviation %.2f mm, sum of part volumes %.1f%% of the surface's\n",
              d.hulls.size(), d.flat_thickened, d.flat_dropped, max_vertices, 1e3 * d.deviation,
              100.0 * hull_volume / volume);
  std::printf("compute time: %.3f s wall, %.3f s processor\n", d.seconds, cpu_seconds);

  std::vector<double> load_times;
  for (int i = 0; i < loads; ++i) {
    const Decomposition c = DecomposeConvex(surface, options, source);
    if (!c.from_cache || c.hulls.size() != d.hulls.size()) throw std::runtime_error("cache not used");
    load_times.push_back(c.seconds);
  }
  const auto file_size = std::filesystem::file_size(DecompositionCachePath(surface, options));
  std::printf("cache load: median %.2f ms, max %.2f ms over %d loads (file %.1f kB)\n", 1e3 * Median(load_times),
              1e3 * *std::max_element(load_times.begin(), load_times.end()), loads, file_size / 1e3);

  if (samples > 0) {
    long solid = 0, solid_covered = 0, covered_outside = 0;
    const Vec3 step = box.Size() / samples;
    for (int i = 0; i < samples; ++i)
      for (int j = 0; j < samples; ++j)
        for (int k = 0; k < samples; ++k) {
          const Vec3 p = box.min + Vec3((i + 0.5) * step.x(), (j + 0.5) * step.y(), (k + 0.5) * step.z());
          const bool in_solid = InsideSurface(surface, p);
          const bool in_union =
              std::any_of(d.hulls.begin(), d.hulls.end(), [&](const MeshPart& h) { return InsideHull(h, p); });
          solid += in_solid;
          solid_covered += in_solid && in_union;
          covered_outside += !in_solid && in_union;
        }
    const double cell = step.prod();
    std::printf("volumes (%d^3 samples): solid outside every part %.1f%%; union outside the solid %.3f cm^3 "
                "(%.1f%% of the solid's volume)\n",
                samples, solid ? 100.0 * (solid - solid_covered) / solid : 0.0, 1e6 * covered_outside * cell,
                100.0 * covered_outside * cell / volume);
  }
  return 0;
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  return graspsim::RunTool("bench_decomposition", [&] { return graspsim::Main(argc, argv); });
}
