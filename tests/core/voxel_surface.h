// Test shapes built from grid cells: the closed, welded, outward surface of a union of cubes,
// and the L-shaped bar the decomposition and dynamics tests share.
#pragma once

#include <array>
#include <map>
#include <set>
#include <string>

#include "core/mesh.h"

namespace graspsim::test {

// The closed, welded, outward surface of a union of grid cells of side `cell` (m): every cell face
// not shared with another filled cell, as two triangles; corners shared by index.
inline MeshPart VoxelSurface(const std::set<std::array<int, 3>>& cells, double cell, const std::string& name) {
  MeshPart part;
  part.name = name;
  std::map<std::array<int, 3>, int> index;
  const auto vertex = [&](std::array<int, 3> g) {
    const auto [it, added] = index.emplace(g, static_cast<int>(part.vertices.size()));
    if (added) part.vertices.push_back(cell * Vec3(g[0], g[1], g[2]));
    return it->second;
  };
  for (const std::array<int, 3>& c : cells) {
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, d = (a + 2) % 3;
      for (int side : {-1, 1}) {
        std::array<int, 3> n = c;
        n[a] += side;
        if (cells.count(n)) continue;
        std::array<int, 3> p0 = c;
        if (side > 0) p0[a] += 1;
        std::array<int, 3> p1 = p0, p2 = p0, p3 = p0;
        p1[b] += 1;
        p2[b] += 1;
        p2[d] += 1;
        p3[d] += 1;
        // p0 p1 p2 p3 turn about +a (e_b x e_d = e_a): outward for side +1, reversed for -1.
        const int i0 = vertex(p0), i1 = vertex(p1), i2 = vertex(p2), i3 = vertex(p3);
        if (side > 0) {
          part.triangles.emplace_back(i0, i1, i2);
          part.triangles.emplace_back(i0, i2, i3);
        } else {
          part.triangles.emplace_back(i0, i2, i1);
          part.triangles.emplace_back(i0, i3, i2);
        }
      }
    }
  }
  return part;
}

// The L: a 40 x 10 x 10 mm bar along x (x 0..40, y 0..10) and a 10 x 30 x 10 mm bar on it along y
// (x 0..10, y 10..40), z 0..10, in 5 mm cells: one closed surface. Volume 7,000 mm^3.
inline MeshPart LShape() {
  std::set<std::array<int, 3>> cells;
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 2; ++j) cells.insert({i, j, k});
    for (int i = 0; i < 2; ++i)
      for (int j = 2; j < 8; ++j) cells.insert({i, j, k});
  }
  return VoxelSurface(cells, 0.005, "l_shape");
}

}  // namespace graspsim::test
