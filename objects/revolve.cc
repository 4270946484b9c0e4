#include "objects/revolve.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

double Cos(double angle) {
  const double c = std::cos(angle);
  return std::abs(c) < 1e-12 ? 0.0 : c;
}

double Sin(double angle) {
  const double s = std::sin(angle);
  return std::abs(s) < 1e-12 ? 0.0 : s;
}

std::vector<std::vector<int>> Revolve(const Profile& profile, int n, const std::vector<std::pair<int, int>>& skip,
                                      MeshPart* part, const RevolveShape& shape) {
  std::vector<std::vector<int>> ring(profile.size());
  for (size_t i = 0; i < profile.size(); ++i) {
    const Eigen::Vector2d& p = profile[i];
    if (p.x() == 0.0) {
      part->vertices.emplace_back(0.0, 0.0, p.y());
      ring[i].assign(n, static_cast<int>(part->vertices.size()) - 1);
      continue;
    }
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * kPi * (k % n) / n;
      const double r = p.x() * (1.0 + shape.lobe * std::cos(shape.lobes * a + shape.phase));
      part->vertices.emplace_back(r * Cos(a), shape.stretch * r * Sin(a), p.y());
      ring[i].push_back(static_cast<int>(part->vertices.size()) - 1);
    }
  }
  for (size_t i = 0; i + 1 < profile.size(); ++i) {
    for (int k = 0; k < n; ++k) {
      if (std::find(skip.begin(), skip.end(), std::pair<int, int>(static_cast<int>(i), k)) != skip.end()) continue;
      const int a = ring[i][k], b = ring[i][(k + 1) % n];
      const int c = ring[i + 1][(k + 1) % n], d = ring[i + 1][k];
      if (a == b) {
        part->triangles.emplace_back(a, c, d);  // fan around the pole at point i
      } else if (c == d) {
        part->triangles.emplace_back(a, b, c);  // fan around the pole at point i + 1
      } else {
        part->triangles.emplace_back(a, b, c);
        part->triangles.emplace_back(a, c, d);
      }
    }
  }
  return ring;
}

}  // namespace graspsim
