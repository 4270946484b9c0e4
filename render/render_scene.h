// What a picture shows: a list of items in world coordinates (metres), built by the caller
// for every picture and drawn by a Renderer. Plain data; no GL here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/types.h"
#include "render/camera.h"
#include "render/font.h"
#include "render/image.h"

namespace graspsim {

// Palette shared by the pictures: one colour per finger, the palm, the object, overlays.
Color FingerColor(int finger);  // finger 0, 1, 2... cycles through 8 distinct colours
Color PartColor(int part);      // object part 0, 1, 2...: hues a golden angle apart, never red
inline constexpr Color kPalmColor{0.42, 0.44, 0.48, 1.0};
inline constexpr Color kObjectColor{0.80, 0.78, 0.74, 1.0};  // neutral warm grey
inline constexpr Color kContactColor{0.90, 0.10, 0.10, 1.0};
inline constexpr Color kNormalColor{0.10, 0.30, 0.90, 1.0};
inline constexpr Color kConeColor{1.00, 0.80, 0.10, 0.35};
inline constexpr Color kApproachColor{0.10, 0.65, 0.20, 1.0};
inline constexpr Color kBoxColor{0.25, 0.25, 0.25, 1.0};

enum class Shading {
  kFlat,    // one normal per triangle
  kSmooth,  // vertex normals averaged over faces within crease_deg of each other
};

// Items with on_top = true are drawn after everything else over a cleared depth buffer: they
// stay visible through the meshes (still occluding each other correctly).
struct MeshItem {
  Mesh mesh;                     // in its own frame
  Pose pose{Pose::Identity()};   // mesh frame in the world
  Color color{kObjectColor};     // alpha < 1: drawn translucent after the opaque items
  Shading shading{Shading::kSmooth};
  double crease_deg{40.0};       // kSmooth: faces meeting at a larger angle keep a sharp edge
  bool on_top{false};
};

// A line of constant pixel width (in the final image).
struct Segment {
  Vec3 from{Vec3::Zero()};
  Vec3 to{Vec3::Zero()};
  Color color{kBoxColor};
  double width_px{2.0};
  bool on_top{false};
};

// A solid, lit arrow from `origin` to `origin + vector`: cylinder shaft and cone head.
struct Arrow {
  Vec3 origin{Vec3::Zero()};
  Vec3 vector{Vec3::UnitZ()};  // m
  Color color{kNormalColor};
  double radius{0.0};          // shaft radius (m); 0 = 3% of the length
  double head_fraction{0.25};  // head length / total length; head radius = 2.2 x shaft radius
  bool on_top{false};
};

struct Sphere {
  Vec3 center{Vec3::Zero()};
  double radius{0.004};  // m
  Color color{kContactColor};
  bool on_top{false};
};

// A friction cone of half-angle atan(mu), apex at the contact point, opening along `axis`
// for `height` metres. With segments = friction_edges it is the linearized cone (a pyramid).
struct FrictionCone {
  Vec3 apex{Vec3::Zero()};
  Vec3 axis{Vec3::UnitZ()};  // any length; normalized
  double mu{1.0};
  double height{0.02};       // m
  int segments{16};          // >= 3
  Color color{kConeColor};   // usually translucent
  bool on_top{false};
};

// The 12 edges of a box (e.g. the object's bounding box in the object frame, posed).
struct WireBox {
  BoundingBox box;
  Pose pose{Pose::Identity()};
  Color color{kBoxColor};
  double width_px{1.5};
  bool on_top{false};
};

// Text composited onto the final image. The anchor is `pixel`, plus the projection of
// `world_anchor` when set (the label then follows a world point; hidden when that point is
// behind the camera).
struct TextLabel {
  std::string text;  // UTF-8; '\n' separates lines
  Vec2 pixel{0.0, 0.0};
  std::optional<Vec3> world_anchor;
  TextStyle style;
  std::optional<Color> background;  // a filled box behind the text, padded by 3 px
};

struct RenderScene {
  std::vector<MeshItem> meshes;
  std::vector<Segment> segments;
  std::vector<Arrow> arrows;
  std::vector<Sphere> spheres;
  std::vector<FrictionCone> cones;
  std::vector<WireBox> boxes;
  std::vector<TextLabel> labels;

  MeshItem& AddMesh(const Mesh& mesh, const Pose& pose, const Color& color);
  Segment& AddSegment(const Vec3& from, const Vec3& to, const Color& color, double width_px = 2.0);
  Arrow& AddArrow(const Vec3& origin, const Vec3& vector, const Color& color, double radius = 0.0);
  Sphere& AddSphere(const Vec3& center, double radius, const Color& color);
  FrictionCone& AddFrictionCone(const Vec3& apex, const Vec3& axis, double mu, double height,
                                int segments = 16, const Color& color = kConeColor);
  WireBox& AddWireBox(const BoundingBox& box, const Pose& pose, const Color& color = kBoxColor);
  TextLabel& AddLabel(const std::string& text, const Vec2& pixel, const TextStyle& style = {});
  TextLabel& AddWorldLabel(const std::string& text, const Vec3& anchor,
                           const TextStyle& style = {});

  bool Empty() const;
};

// World-space points that bound every 3D item (mesh vertices, box corners, arrow and segment
// ends, sphere and cone extents); labels are not included. For framing a camera.
std::vector<Vec3> SceneBoundPoints(const RenderScene& scene);

}  // namespace graspsim
