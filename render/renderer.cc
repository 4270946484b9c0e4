#include "render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/font.h"
#include "render/tessellation.h"

namespace graspsim {
namespace {

// Mesa's OSMesa shares its framebuffer (colour and depth surfaces) between all contexts of
// equal formats and size, and keeps one current context per thread. Every use of a context,
// from creation to release, holds this lock, which makes Renderers safe across threads.
std::mutex& OsMesaMutex() {
  static std::mutex mutex;
  return mutex;
}

// Draws triangles (three vertices each) with their normals and colours, from client arrays.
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

// Draws lines (two vertices each) with their colours, `width` pixels wide.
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
  BuildPasses(scene, im.unit_sphere, im.options.arrow_segments, im.options.supersample,
              &im.normal_pass, &im.top_pass);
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
