#include "render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "render/font.h"

namespace graspsim {
namespace {

// Mesa's OSMesa shares its framebuffer (colour and depth surfaces) between all contexts of
// equal formats and size, and keeps one current context per thread. Every use of a context,
// from creation to release, holds this lock, which makes Renderers safe across threads.
std::mutex& OsMesaMutex() {
  static std::mutex mutex;
  return mutex;
}

struct Vertex {
  float p[3];
  float n[3];
  uint8_t c[4];
};

struct LineVertex {
  float p[3];
  uint8_t c[4];
};

void ToBytes(const Color& c, uint8_t out[4]) {
  const double v[4] = {c.r, c.g, c.b, c.a};
  for (int k = 0; k < 4; ++k) {
    out[k] = static_cast<uint8_t>(std::lround(std::clamp(v[k], 0.0, 1.0) * 255.0));
  }
}

bool IsTranslucent(const Color& c) { return c.a < 254.5 / 255.0; }

// Triangles and lines of one drawing pass (the normal pass or the on-top pass).
struct Pass {
  std::vector<Vertex> opaque;
  std::vector<Vertex> translucent;
  std::map<double, std::vector<LineVertex>> lines;  // by width (px)

  void Clear() {
    opaque.clear();
    translucent.clear();
    for (auto& [width, vertices] : lines) vertices.clear();
  }
  bool Empty() const {
    if (!opaque.empty() || !translucent.empty()) return false;
    for (const auto& [width, vertices] : lines) {
      if (!vertices.empty()) return false;
    }
    return true;
  }

  void AddTriangle(const Vec3 p[3], const Vec3 n[3], const Color& color) {
    std::vector<Vertex>& out = IsTranslucent(color) ? translucent : opaque;
    for (int k = 0; k < 3; ++k) {
      Vertex v;
      for (int i = 0; i < 3; ++i) {
        v.p[i] = static_cast<float>(p[k][i]);
        v.n[i] = static_cast<float>(n[k][i]);
      }
      ToBytes(color, v.c);
      out.push_back(v);
    }
  }

  void AddLine(const Vec3& a, const Vec3& b, const Color& color, double width_px) {
    std::vector<LineVertex>& out = lines[width_px];
    for (const Vec3* p : {&a, &b}) {
      LineVertex v;
      for (int i = 0; i < 3; ++i) v.p[i] = static_cast<float>((*p)[i]);
      ToBytes(color, v.c);
      out.push_back(v);
    }
  }
};

void OrthonormalPair(const Vec3& axis, Vec3* u, Vec3* v) {
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  *u = axis.cross(helper).normalized();
  *v = axis.cross(*u);
}

// Adds a posed mesh with flat or crease-limited smooth normals. Smoothing joins corners at the
// same position across parts too, so that a mesh made of convex parts (a mug's wall cut into
// slices) looks as round as one piece; faces where parts touch are far from the crease and
// stay out of it.
void AddMesh(const MeshItem& item, Pass* pass) {
  std::vector<Vec3> world;                // every part's vertices, in the world
  std::vector<Eigen::Vector3i> triangles;  // into `world`
  for (const MeshPart& part : item.mesh.parts) {
    const int base = static_cast<int>(world.size());
    const int nv = static_cast<int>(part.vertices.size());
    for (const Vec3& v : part.vertices) world.push_back(item.pose * v);
    for (const Eigen::Vector3i& tri : part.triangles) {
      for (int k = 0; k < 3; ++k) {
        if (tri[k] < 0 || tri[k] >= nv) {
          throw std::invalid_argument("Render: mesh part '" + part.name +
                                      "' has a triangle index out of range");
        }
      }
      triangles.push_back(tri + Eigen::Vector3i::Constant(base));
    }
  }
  const size_t nt = triangles.size();
  // Area-weighted face normals (cross products) and their unit directions.
  std::vector<Vec3> area_normal(nt), unit_normal(nt);
  for (size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3i& tri = triangles[t];
    area_normal[t] = (world[tri[1]] - world[tri[0]]).cross(world[tri[2]] - world[tri[0]]);
    const double len = area_normal[t].norm();
    unit_normal[t] = len > 0.0 ? Vec3(area_normal[t] / len) : Vec3::UnitZ();
  }
  // Corners at the same position (to 1e-6 of the mesh's size) share one welded vertex.
  std::vector<int> weld(world.size());
  std::vector<std::vector<int>> faces_of_vertex;
  if (item.shading == Shading::kSmooth && !world.empty()) {
    Vec3 lo = world.front(), hi = world.front();
    for (const Vec3& v : world) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const double quantum = std::max((hi - lo).norm(), 1e-9) * 1e-6;
    std::map<std::array<long long, 3>, int> ids;
    for (size_t i = 0; i < world.size(); ++i) {
      const std::array<long long, 3> key = {std::llround((world[i].x() - lo.x()) / quantum),
                                            std::llround((world[i].y() - lo.y()) / quantum),
                                            std::llround((world[i].z() - lo.z()) / quantum)};
      weld[i] = ids.emplace(key, static_cast<int>(ids.size())).first->second;
    }
    faces_of_vertex.resize(ids.size());
    for (size_t t = 0; t < nt; ++t) {
      for (int k = 0; k < 3; ++k) faces_of_vertex[weld[triangles[t][k]]].push_back(static_cast<int>(t));
    }
  }
  const double cos_crease = std::cos(Deg2Rad(item.crease_deg));
  for (size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3i& tri = triangles[t];
    Vec3 p[3], n[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = world[tri[k]];
      n[k] = unit_normal[t];
      if (item.shading == Shading::kSmooth) {
        Vec3 sum = Vec3::Zero();
        for (int f : faces_of_vertex[weld[tri[k]]]) {
          if (unit_normal[f].dot(unit_normal[t]) >= cos_crease) sum += area_normal[f];
        }
        if (sum.norm() > 0.0) n[k] = sum.normalized();
      }
    }
    pass->AddTriangle(p, n, item.color);
  }
}

// A unit sphere as triangles whose vertex normals are their positions.
std::vector<Vec3> UnitSphereTriangles(int segments) {
  const int rings = std::max(3, segments / 2);
  auto point = [&](int ring, int seg) {
    const double theta = kPi * ring / rings, phi = 2.0 * kPi * seg / segments;
    return Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  std::vector<Vec3> tris;
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const Vec3 a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1), d = point(r, s + 1);
      if (r > 0) tris.insert(tris.end(), {a, b, d});
      if (r < rings - 1) tris.insert(tris.end(), {d, b, c});
    }
  }
  return tris;
}

void AddSphere(const Sphere& sphere, const std::vector<Vec3>& unit, Pass* pass) {
  for (size_t i = 0; i + 2 < unit.size(); i += 3) {
    Vec3 p[3], n[3];
    for (int k = 0; k < 3; ++k) {
      n[k] = unit[i + k];
      p[k] = sphere.center + sphere.radius * unit[i + k];
    }
    pass->AddTriangle(p, n, sphere.color);
  }
}

// Side of a cone (or of a cylinder when r0 == r1) from `base` along `axis` (unit) for `length`,
// radius r0 at the base and r1 at the far end, smooth or with one normal per facet.
void AddConeSide(const Vec3& base, const Vec3& axis, double length, double r0, double r1,
                 int segments, bool smooth, const Color& color, Pass* pass) {
  Vec3 u, v;
  OrthonormalPair(axis, &u, &v);
  auto radial = [&](double a) { return Vec3(std::cos(a) * u + std::sin(a) * v); };
  // Outward normal of a surface whose radius changes by (r1 - r0) over `length`.
  auto normal = [&](double a) {
    return Vec3(length * radial(a) - (r1 - r0) * axis).normalized();
  };
  const Vec3 top = base + length * axis;
  for (int s = 0; s < segments; ++s) {
    const double a0 = 2.0 * kPi * s / segments, a1 = 2.0 * kPi * (s + 1) / segments;
    const double am = 0.5 * (a0 + a1);
    const Vec3 b0 = base + r0 * radial(a0), b1 = base + r0 * radial(a1);
    const Vec3 t0 = top + r1 * radial(a0), t1 = top + r1 * radial(a1);
    const Vec3 n0 = smooth ? normal(a0) : normal(am), n1 = smooth ? normal(a1) : normal(am);
    const Vec3 nm = normal(am);
    if (r0 > 0.0) {
      const Vec3 p[3] = {b0, b1, t1};
      const Vec3 n[3] = {n0, n1, r1 > 0.0 ? n1 : nm};
      pass->AddTriangle(p, n, color);
    }
    if (r1 > 0.0) {
      const Vec3 p[3] = {b0, t1, t0};
      const Vec3 n[3] = {r0 > 0.0 ? n0 : nm, n1, n0};
      pass->AddTriangle(p, n, color);
    }
  }
}

// A flat disc facing `normal` (unit).
void AddDisc(const Vec3& centre, const Vec3& normal, double radius, int segments,
             const Color& color, Pass* pass) {
  Vec3 u, v;
  OrthonormalPair(normal, &u, &v);
  for (int s = 0; s < segments; ++s) {
    const double a0 = 2.0 * kPi * s / segments, a1 = 2.0 * kPi * (s + 1) / segments;
    const Vec3 p[3] = {centre, centre + radius * (std::cos(a0) * u + std::sin(a0) * v),
                       centre + radius * (std::cos(a1) * u + std::sin(a1) * v)};
    const Vec3 n[3] = {normal, normal, normal};
    pass->AddTriangle(p, n, color);
  }
}

void AddArrow(const Arrow& arrow, int segments, Pass* pass) {
  const double length = arrow.vector.norm();
  if (!(length > 0.0)) return;
  const Vec3 axis = arrow.vector / length;
  const double r = arrow.radius > 0.0 ? arrow.radius : 0.03 * length;
  const double head = std::clamp(arrow.head_fraction, 0.0, 1.0) * length;
  const double shaft = length - head;
  const double head_radius = 2.2 * r;
  if (shaft > 0.0) {
    AddConeSide(arrow.origin, axis, shaft, r, r, segments, true, arrow.color, pass);
    AddDisc(arrow.origin, -axis, r, segments, arrow.color, pass);
  }
  if (head > 0.0) {
    const Vec3 head_base = arrow.origin + shaft * axis;
    AddConeSide(head_base, axis, head, head_radius, 0.0, segments, true, arrow.color, pass);
    AddDisc(head_base, -axis, head_radius, segments, arrow.color, pass);
  }
}

void AddFrictionCone(const FrictionCone& cone, Pass* pass) {
  const double len = cone.axis.norm();
  if (!(len > 0.0) || !(cone.height > 0.0) || cone.segments < 3) return;
  // A linearized cone (few segments) shows its facets; a fine one is smooth.
  const bool smooth = cone.segments > 10;
  AddConeSide(cone.apex, cone.axis / len, cone.height, 0.0, cone.height * cone.mu,
              cone.segments, smooth, cone.color, pass);
}

void AddWireBox(const WireBox& box, Pass* pass) {
  const std::vector<Vec3> c = BoxCorners(box.box, box.pose);
  // Corner i has bit 0 = x max, bit 1 = y max, bit 2 = z max: edges join corners one bit apart.
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (!(i & bit)) pass->AddLine(c[i], c[i | bit], box.color, box.width_px);
    }
  }
}

// Back-to-front order of translucent triangles by the eye-space depth of their centroids.
void SortBackToFront(const Mat4& view, std::vector<Vertex>* vertices, std::vector<Vertex>* scratch) {
  const size_t n = vertices->size() / 3;
  std::vector<std::pair<double, size_t>> order(n);
  for (size_t t = 0; t < n; ++t) {
    double z = 0.0;
    for (int k = 0; k < 3; ++k) {
      const float* p = (*vertices)[3 * t + k].p;
      z += view(2, 0) * p[0] + view(2, 1) * p[1] + view(2, 2) * p[2] + view(2, 3);
    }
    order[t] = {z, t};  // eye z is negative in front of the camera: most negative is farthest
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  scratch->resize(vertices->size());
  for (size_t i = 0; i < n; ++i) {
    std::copy_n(vertices->begin() + 3 * order[i].second, 3, scratch->begin() + 3 * i);
  }
  vertices->swap(*scratch);
}

void DrawTriangles(const std::vector<Vertex>& vertices) {
  if (vertices.empty()) return;
  const GLsizei stride = sizeof(Vertex);
  glVertexPointer(3, GL_FLOAT, stride, vertices.front().p);
  glNormalPointer(GL_FLOAT, stride, vertices.front().n);
  glColorPointer(4, GL_UNSIGNED_BYTE, stride, vertices.front().c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  glDisableClientState(GL_NORMAL_ARRAY);
}

void DrawLines(const std::vector<LineVertex>& vertices, double width) {
  if (vertices.empty()) return;
  glLineWidth(static_cast<GLfloat>(width));
  const GLsizei stride = sizeof(LineVertex);
  glVertexPointer(3, GL_FLOAT, stride, vertices.front().p);
  glColorPointer(4, GL_UNSIGNED_BYTE, stride, vertices.front().c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices.size()));
}

}  // namespace

bool RenderOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = "RenderOptions: " + why;
    return false;
  };
  if (width < 1 || height < 1) return fail("width and height must be >= 1");
  if (supersample < 1 || supersample > 4) return fail("supersample must be in 1..4");
  if (static_cast<long>(width) * supersample > 16384 ||
      static_cast<long>(height) * supersample > 16384) {
    return fail("width and height times supersample must be <= 16384");
  }
  if (key_light.norm() <= 0.0 || fill_light.norm() <= 0.0) return fail("zero light direction");
  for (double v : {key_intensity, fill_intensity, ambient, specular}) {
    if (!(v >= 0.0 && v <= 1.0)) return fail("light intensities must be in [0, 1]");
  }
  if (!(shininess >= 0.0 && shininess <= 128.0)) return fail("shininess must be in [0, 128]");
  if (sphere_segments < 6 || arrow_segments < 6) return fail("segments must be >= 6");
  return true;
}

struct Renderer::Impl {
  RenderOptions options;
  GlInfo info;
  OSMesaContext context{nullptr};
  Image hires;  // the OSMesa colour buffer, supersampled, top row first
  std::vector<Vec3> unit_sphere;
  Pass normal_pass, top_pass;
  std::vector<Vertex> scratch;
  std::unique_ptr<Font> font;  // loaded on the first labelled picture

  int HiresWidth() const { return options.width * options.supersample; }
  int HiresHeight() const { return options.height * options.supersample; }

  // Caller holds OsMesaMutex().
  void MakeCurrent() {
    if (!OSMesaMakeCurrent(context, hires.rgba.data(), GL_UNSIGNED_BYTE, HiresWidth(),
                           HiresHeight())) {
      throw std::runtime_error("Renderer: OSMesaMakeCurrent failed");
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // the buffer's first row is the top row
  }
  static void Release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
  static void QueryGlInfo(GlInfo* info);  // with the context current

  // Makes the context current for a scope (the caller holds OsMesaMutex()) and releases it
  // on the way out, exceptions included.
  class Current {
   public:
    explicit Current(Impl* impl) { impl->MakeCurrent(); }
    ~Current() { Release(); }
    Current(const Current&) = delete;
    Current& operator=(const Current&) = delete;
  };

  void BuildPasses(const RenderScene& scene) {
    normal_pass.Clear();
    top_pass.Clear();
    for (const MeshItem& item : scene.meshes) AddMesh(item, item.on_top ? &top_pass : &normal_pass);
    for (const Sphere& s : scene.spheres) {
      AddSphere(s, unit_sphere, s.on_top ? &top_pass : &normal_pass);
    }
    for (const Arrow& a : scene.arrows) {
      AddArrow(a, options.arrow_segments, a.on_top ? &top_pass : &normal_pass);
    }
    for (const FrictionCone& c : scene.cones) AddFrictionCone(c, c.on_top ? &top_pass : &normal_pass);
    const double ss = options.supersample;
    for (const Segment& s : scene.segments) {
      (s.on_top ? top_pass : normal_pass).AddLine(s.from, s.to, s.color, s.width_px * ss);
    }
    for (WireBox b : scene.boxes) {
      b.width_px *= ss;
      AddWireBox(b, b.on_top ? &top_pass : &normal_pass);
    }
  }

  void SetUpState(const Camera& camera) {
    glViewport(0, 0, HiresWidth(), HiresHeight());
    const Color& bg = options.background;
    glClearColor(static_cast<GLfloat>(bg.r), static_cast<GLfloat>(bg.g),
                 static_cast<GLfloat>(bg.b), static_cast<GLfloat>(bg.a));
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    const Mat4 projection =
        ProjectionMatrix(camera, static_cast<double>(options.width) / options.height);
    glLoadMatrixd(projection.data());  // Eigen's default storage is column-major, as GL's
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();  // lights are given in the camera frame

    const GLfloat ambient[4] = {static_cast<GLfloat>(options.ambient),
                                static_cast<GLfloat>(options.ambient),
                                static_cast<GLfloat>(options.ambient), 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // open meshes lit from inside too
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    SetLight(GL_LIGHT0, options.key_light, options.key_intensity, options.specular);
    SetLight(GL_LIGHT1, options.fill_light, options.fill_intensity, 0.0);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, static_cast<GLfloat>(options.shininess));
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_DEPTH_TEST);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

    const Mat4 view = ViewMatrix(camera);
    glLoadMatrixd(view.data());
  }

  static void SetLight(GLenum light, const Vec3& direction, double diffuse, double specular) {
    const Vec3 d = direction.normalized();
    const GLfloat position[4] = {static_cast<GLfloat>(d.x()), static_cast<GLfloat>(d.y()),
                                 static_cast<GLfloat>(d.z()), 0.0f};
    const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const GLfloat dif[4] = {static_cast<GLfloat>(diffuse), static_cast<GLfloat>(diffuse),
                            static_cast<GLfloat>(diffuse), 1.0f};
    const GLfloat spec[4] = {static_cast<GLfloat>(specular), static_cast<GLfloat>(specular),
                             static_cast<GLfloat>(specular), 1.0f};
    glLightfv(light, GL_POSITION, position);
    glLightfv(light, GL_AMBIENT, black);
    glLightfv(light, GL_DIFFUSE, dif);
    glLightfv(light, GL_SPECULAR, spec);
  }

  void DrawPass(Pass* pass, const Mat4& view) {
    // Opaque surfaces, pushed back slightly so that lines on them stay visible.
    glEnable(GL_LIGHTING);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    DrawTriangles(pass->opaque);
    glDisable(GL_POLYGON_OFFSET_FILL);
    // Lines, unlit.
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    for (const auto& [width, vertices] : pass->lines) {
      DrawLines(vertices, std::clamp(width, 1.0, info.max_line_width));
    }
    // Translucent surfaces last, back to front, without writing depth.
    if (!pass->translucent.empty()) {
      SortBackToFront(view, &pass->translucent, &scratch);
      glEnable(GL_LIGHTING);
      glDepthMask(GL_FALSE);
      DrawTriangles(pass->translucent);
      glDepthMask(GL_TRUE);
    }
    glDisable(GL_BLEND);
  }

  void DrawLabels(const RenderScene& scene, const Camera& camera, Image* image) {
    if (scene.labels.empty()) return;
    if (!font) font = std::make_unique<Font>(options.font_path);
    for (const TextLabel& label : scene.labels) {
      Vec2 at = label.pixel;
      if (label.world_anchor) {
        Vec2 projected;
        if (!ProjectToPixel(camera, options.width, options.height, *label.world_anchor,
                            &projected)) {
          continue;  // behind the camera
        }
        at += projected;
      }
      if (label.background) {
        PixelRect box = font->Bounds(label.text, at.x(), at.y(), label.style);
        const int pad = 3;
        FillRect({box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad},
                 *label.background, image);
      }
      font->Draw(label.text, at.x(), at.y(), label.style, image);
    }
  }
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>()) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  Impl& im = *impl_;
  im.options = options;
  im.hires = Image(im.HiresWidth(), im.HiresHeight());
  im.unit_sphere = UnitSphereTriangles(options.sphere_segments);

  std::lock_guard<std::mutex> lock(OsMesaMutex());
  im.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!im.context) throw std::runtime_error("Renderer: OSMesaCreateContextExt failed");
  try {
    const Impl::Current current(&im);
    Impl::QueryGlInfo(&im.info);
  } catch (...) {
    OSMesaDestroyContext(im.context);
    im.context = nullptr;
    throw;
  }
}

void Renderer::Impl::QueryGlInfo(GlInfo* info) {
  auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  info->vendor = text(GL_VENDOR);
  info->renderer = text(GL_RENDERER);
  info->version = text(GL_VERSION);
  GLfloat range[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  info->max_line_width = range[1];
}

Renderer::~Renderer() {
  if (impl_ && impl_->context) {
    std::lock_guard<std::mutex> lock(OsMesaMutex());
    OSMesaDestroyContext(impl_->context);
  }
}

Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&& other) noexcept {
  if (this != &other) {
    if (impl_ && impl_->context) {
      std::lock_guard<std::mutex> lock(OsMesaMutex());
      OSMesaDestroyContext(impl_->context);
    }
    impl_ = std::move(other.impl_);
  }
  return *this;
}

const RenderOptions& Renderer::options() const { return impl_->options; }
const GlInfo& Renderer::gl_info() const { return impl_->info; }

Image Renderer::Render(const RenderScene& scene, const Camera& camera) {
  if (!impl_) throw std::logic_error("Renderer: used after move");
  std::string error;
  if (!camera.IsValid(&error)) throw std::invalid_argument("Renderer: " + error);
  Impl& im = *impl_;
  im.BuildPasses(scene);
  const Mat4 view = ViewMatrix(camera);
  {
    std::lock_guard<std::mutex> lock(OsMesaMutex());
    const Impl::Current current(&im);
    while (glGetError() != GL_NO_ERROR) {
    }
    im.SetUpState(camera);
    im.DrawPass(&im.normal_pass, view);
    if (!im.top_pass.Empty()) {
      glClear(GL_DEPTH_BUFFER_BIT);
      im.DrawPass(&im.top_pass, view);
    }
    glFinish();  // OSMesa copies the picture into im.hires
    const GLenum gl_error = glGetError();
    if (gl_error != GL_NO_ERROR) {
      throw std::runtime_error("Renderer: OpenGL error " + std::to_string(gl_error));
    }
  }
  Image image = Downsample(im.hires, im.options.supersample);
  im.DrawLabels(scene, camera, &image);
  return image;
}

}  // namespace graspsim
