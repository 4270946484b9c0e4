#include "render/render_scene.h"

#include <cmath>

#include "render/tessellation.h"

namespace graspsim {
namespace {

void AddCircle(const Vec3& centre, const Vec3& axis, double radius, std::vector<Vec3>* points) {
  Vec3 u, v;
  OrthonormalPair(axis, &u, &v);
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4.0;
    // The circle's bounding octagon, so the circle lies inside the points' hull.
    points->push_back(centre + radius / std::cos(kPi / 8.0) * (std::cos(a) * u + std::sin(a) * v));
  }
}

}  // namespace

Color FingerColor(int finger) {
  // Tableau 10 without its red, which marks contacts.
  static const Color kPalette[8] = {
      Rgb8(78, 121, 167),  Rgb8(242, 142, 43),  Rgb8(89, 161, 79),  Rgb8(176, 122, 161),
      Rgb8(118, 183, 178), Rgb8(237, 201, 72), Rgb8(255, 157, 167), Rgb8(156, 117, 95)};
  const int n = 8;
  return kPalette[((finger % n) + n) % n];
}

Color PartColor(int part) {
  // Hue steps of the golden angle (137.5 deg) keep neighbours apart for any count; hues within
  // 25 deg of red (the contacts' colour) are moved out of that band.
  double hue = std::fmod(40.0 + 137.508 * std::max(part, 0), 360.0);
  if (hue < 25.0) hue += 25.0;
  if (hue > 335.0) hue -= 25.0;
  const double s = part % 2 == 0 ? 0.55 : 0.40, v = part % 3 == 0 ? 0.85 : 0.75;
  const double c = v * s, h = hue / 60.0, x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0)), m = v - c;
  double r = 0, g = 0, b = 0;
  if (h < 1) r = c, g = x;
  else if (h < 2) r = x, g = c;
  else if (h < 3) g = c, b = x;
  else if (h < 4) g = x, b = c;
  else if (h < 5) r = x, b = c;
  else r = c, b = x;
  return Color{r + m, g + m, b + m, 1.0};
}

MeshItem& RenderScene::AddMesh(const Mesh& mesh, const Pose& pose, const Color& color) {
  MeshItem item;
  item.mesh = mesh;
  item.pose = pose;
  item.color = color;
  meshes.push_back(std::move(item));
  return meshes.back();
}

Segment& RenderScene::AddSegment(const Vec3& from, const Vec3& to, const Color& color,
                                 double width_px) {
  segments.push_back(Segment{from, to, color, width_px, false});
  return segments.back();
}

Arrow& RenderScene::AddArrow(const Vec3& origin, const Vec3& vector, const Color& color,
                             double radius) {
  Arrow arrow;
  arrow.origin = origin;
  arrow.vector = vector;
  arrow.color = color;
  arrow.radius = radius;
  arrows.push_back(arrow);
  return arrows.back();
}

Sphere& RenderScene::AddSphere(const Vec3& center, double radius, const Color& color) {
  spheres.push_back(Sphere{center, radius, color, false});
  return spheres.back();
}

FrictionCone& RenderScene::AddFrictionCone(const Vec3& apex, const Vec3& axis, double mu,
                                           double height, int segments, const Color& color) {
  cones.push_back(FrictionCone{apex, axis, mu, height, segments, color, false});
  return cones.back();
}

WireBox& RenderScene::AddWireBox(const BoundingBox& box, const Pose& pose, const Color& color) {
  WireBox item;
  item.box = box;
  item.pose = pose;
  item.color = color;
  boxes.push_back(item);
  return boxes.back();
}

TextLabel& RenderScene::AddLabel(const std::string& text, const Vec2& pixel,
                                 const TextStyle& style) {
  TextLabel label;
  label.text = text;
  label.pixel = pixel;
  label.style = style;
  labels.push_back(std::move(label));
  return labels.back();
}

TextLabel& RenderScene::AddWorldLabel(const std::string& text, const Vec3& anchor,
                                      const TextStyle& style) {
  TextLabel& label = AddLabel(text, Vec2::Zero(), style);
  label.world_anchor = anchor;
  return label;
}

bool RenderScene::Empty() const {
  return meshes.empty() && segments.empty() && arrows.empty() && spheres.empty() &&
         cones.empty() && boxes.empty() && labels.empty();
}

std::vector<Vec3> SceneBoundPoints(const RenderScene& scene) {
  std::vector<Vec3> points;
  for (const MeshItem& item : scene.meshes) {
    for (const MeshPart& part : item.mesh.parts) {
      for (const Vec3& v : part.vertices) points.push_back(item.pose * v);
    }
  }
  for (const Segment& s : scene.segments) {
    points.push_back(s.from);
    points.push_back(s.to);
  }
  for (const Arrow& a : scene.arrows) {
    const double len = a.vector.norm();
    if (len <= 0.0) continue;
    const double r = (a.radius > 0.0 ? a.radius : 0.03 * len) * 2.2;
    AddCircle(a.origin, a.vector / len, r, &points);
    AddCircle(a.origin + a.vector, a.vector / len, r, &points);
  }
  for (const Sphere& s : scene.spheres) {
    for (int k = 0; k < 3; ++k) {
      points.push_back(s.center + s.radius * Vec3::Unit(k));
      points.push_back(s.center - s.radius * Vec3::Unit(k));
    }
  }
  for (const FrictionCone& c : scene.cones) {
    if (c.axis.norm() <= 0.0) continue;
    const Vec3 axis = c.axis.normalized();
    points.push_back(c.apex);
    AddCircle(c.apex + c.height * axis, axis, c.height * c.mu, &points);
  }
  for (const WireBox& b : scene.boxes) {
    for (const Vec3& p : BoxCorners(b.box, b.pose)) points.push_back(p);
  }
  return points;
}

}  // namespace graspsim
