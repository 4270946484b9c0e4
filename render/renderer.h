// Off-screen rendering of a RenderScene into an Image with OSMesa (no window, no DISPLAY).
//
// Fixed-function OpenGL: the camera's ViewMatrix and ProjectionMatrix (camera.h) are loaded
// as they are, so ProjectToPixel tells exactly where a world point lands. Two directional
// lights fixed to the camera plus ambient light; per-face normals (kFlat) or crease-limited
// vertex normals (kSmooth) computed on the CPU. Anti-aliasing by supersampling: the picture
// is drawn at `supersample` times the size and box-filtered down. Text labels are drawn by
// FreeType onto the final image.
//
// Threads: an OSMesa context is current on one thread at a time. Render() makes the
// renderer's context current on the calling thread and releases it before returning, so one
// Renderer may be reused for any number of pictures, from any thread, one call at a time.
// A Renderer is not safe for concurrent calls; different Renderers on different threads may
// render concurrently (context creation and destruction are serialized internally).
#pragma once

#include <memory>
#include <string>

#include "render/camera.h"
#include "render/image.h"
#include "render/render_scene.h"

namespace graspsim {

struct RenderOptions {
  int width{800};                       // final image size (pixels)
  int height{600};
  int supersample{3};                   // 1..4: drawn at this multiple, box-filtered down
  Color background{1.0, 1.0, 1.0, 1.0}; // alpha < 1 gives a translucent PNG background
  // Lights, in the camera frame (x right, y up, z toward the viewer): direction toward each.
  Vec3 key_light{-0.45, 0.65, 1.0};
  double key_intensity{0.70};           // diffuse intensity of the key light, [0, 1]
  Vec3 fill_light{0.75, -0.25, 0.55};
  double fill_intensity{0.30};
  double ambient{0.28};                 // ambient intensity, [0, 1]
  double specular{0.18};                // specular intensity of the key light, [0, 1]
  double shininess{32.0};               // specular exponent, [0, 128]
  int sphere_segments{20};              // tessellation of spheres (rings = half), >= 6
  int arrow_segments{20};               // tessellation of arrow shafts and heads, >= 6
  std::string font_path{kDefaultFontPath};  // loaded on the first labelled picture

  // False (with the reason) for sizes < 1, supersampled size above 16384, bad lights...
  bool IsValid(std::string* error) const;
};

// Description of the OpenGL implementation behind a Renderer.
struct GlInfo {
  std::string vendor;
  std::string renderer;  // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;   // e.g. "4.5 (Compatibility Profile) Mesa 22.3.6"
  double max_line_width{1.0};
};

class Renderer {
 public:
  // Creates the OSMesa context (RGBA, 24-bit depth) and its framebuffer. Throws
  // std::invalid_argument for invalid options, std::runtime_error if OSMesa fails.
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `scene` seen by `camera` (aspect = width / height of the options). The result is a
  // deterministic function of the scene, the camera and the options. Throws
  // std::invalid_argument for an invalid camera, std::runtime_error on GL or font failure.
  Image Render(const RenderScene& scene, const Camera& camera);

  const RenderOptions& options() const;
  const GlInfo& gl_info() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim
