// Off-screen rendering: pixels land where the camera's projection says, renders are
// deterministic, no X server is needed, items and options do what they say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <thread>

#include "core/mesh.h"
#include "render/camera.h"
#include "render/font.h"
#include "render/png.h"
#include "render/renderer.h"
#include "tests/render/render_test_util.h"

namespace graspsim {
namespace {

using render_test::CountDifferentPixels;
using render_test::Headless;
using render_test::SameColor;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
const Color kBackground{1.0, 1.0, 1.0, 1.0};
const Color kRed{0.85, 0.15, 0.1, 1.0};

Pose BoxPose() {
  return Pose(Eigen::Translation3d(0.2, -0.1, 0.3) *
              Eigen::AngleAxisd(Deg2Rad(-20.0), Vec3::UnitZ()) *
              Eigen::AngleAxisd(Deg2Rad(10.0), Vec3::UnitX()));
}

Mesh UnitBox() {
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(Vec3(1.0, 1.0, 1.0), "box"));
  return mesh;
}

Camera KnownCamera() {
  Camera cam;
  cam.eye = Vec3(3.0, -4.0, 2.5);
  cam.target = Vec3(-0.3, 0.3, 0.0);  // off the box centre: the box is not centred
  cam.up = Vec3::UnitZ();
  cam.fov_y_deg = 35.0;
  cam.near_clip = 1.0;
  cam.far_clip = 20.0;
  return cam;
}

RenderOptions SmallOptions(int supersample = 2) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.supersample = supersample;
  o.background = kBackground;
  return o;
}

RenderScene BoxScene() {
  RenderScene scene;
  scene.AddMesh(UnitBox(), BoxPose(), kRed).shading = Shading::kFlat;
  return scene;
}

// 2D convex hull (counter-clockwise in a y-up sense, monotone chain).
std::vector<Vec2> ConvexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance from q to a convex polygon's boundary: negative inside.
double SignedDistance(const std::vector<Vec2>& hull, const Vec2& q) {
  double inside = -1e300;  // max over edges of the outward distance
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const Vec2 e = (b - a).normalized();
    const Vec2 outward(e.y(), -e.x());  // hull is counter-clockwise
    inside = std::max(inside, (q - a).dot(outward));
  }
  return inside;
}

std::vector<Vec2> ProjectedCorners(const Camera& cam, const Pose& pose) {
  BoundingBox unit;
  unit.min = Vec3::Constant(-0.5);
  unit.max = Vec3::Constant(0.5);
  std::vector<Vec2> corners;
  for (const Vec3& c : BoxCorners(unit, pose)) {
    Vec2 px;
    EXPECT_TRUE(ProjectToPixel(cam, kWidth, kHeight, c, &px));
    corners.push_back(px);
  }
  return corners;
}

TEST(RendererTest, ReportsTheGlImplementation) {
  Headless();
  Renderer renderer(SmallOptions());
  const GlInfo& info = renderer.gl_info();
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_NE(info.version.find("Mesa"), std::string::npos) << info.version;
  EXPECT_GE(info.max_line_width, 1.0);
  std::printf("GL: %s | %s | %s, lines up to %.0f px\n", info.vendor.c_str(),
              info.renderer.c_str(), info.version.c_str(), info.max_line_width);
}

// The box's pixels are where ProjectToPixel puts its corners: inside the projected hull they
// are box-coloured, outside it background. Flipped or shifted pictures would fail this.
TEST(RendererTest, BoxPixelsAreWhereTheCameraProjectsThem) {
  Headless();
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  Renderer renderer(SmallOptions());
  const Camera cam = KnownCamera();
  const Image image = renderer.Render(BoxScene(), cam);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.rgba.size(), static_cast<size_t>(kWidth) * kHeight * 4);
  const std::string dir = render_test::PictureDir();
  if (!dir.empty()) WritePng(image, dir + "/box.png");

  const std::vector<Vec2> corners = ProjectedCorners(cam, BoxPose());
  const std::vector<Vec2> hull = ConvexHull(corners);
  ASSERT_GE(hull.size(), 4u);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const Vec2& c : corners) {
    xmin = std::min(xmin, c.x());
    xmax = std::max(xmax, c.x());
    ymin = std::min(ymin, c.y());
    ymax = std::max(ymax, c.y());
  }
  // The box is well inside the picture and not centred.
  ASSERT_GT(xmin, 5);
  ASSERT_LT(xmax, kWidth - 5);
  ASSERT_GT(ymin, 5);
  ASSERT_LT(ymax, kHeight - 5);
  ASSERT_GT(std::abs(0.5 * (xmin + xmax) - 0.5 * kWidth) + std::abs(0.5 * (ymin + ymax) - 0.5 * kHeight), 5.0);

  int inside = 0, outside = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double d = SignedDistance(hull, Vec2(x + 0.5, y + 0.5));
      const uint8_t* p = image.Pixel(x, y);
      if (d < -1.5) {
        ++inside;
        ASSERT_FALSE(SameColor(p, kBackground, 10)) << "inside pixel " << x << "," << y;
        ASSERT_GT(p[0], p[1] + 20) << "not red at " << x << "," << y;  // lit red, any shade
      } else if (d > 1.5) {
        ++outside;
        ASSERT_TRUE(SameColor(p, kBackground, 0)) << "outside pixel " << x << "," << y;
      }
    }
  }
  EXPECT_GT(inside, 2000);
  EXPECT_GT(outside, 20000);
  // Outside the 2D bounding rectangle of the corners, everything is background.
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (x + 0.5 < xmin - 2 || x + 0.5 > xmax + 2 || y + 0.5 < ymin - 2 || y + 0.5 > ymax + 2) {
        ASSERT_TRUE(SameColor(image.Pixel(x, y), kBackground, 0)) << x << "," << y;
      }
    }
  }
}

TEST(RendererTest, TwoRendersAreByteIdentical) {
  Headless();
  const Camera cam = KnownCamera();
  RenderScene scene = BoxScene();
  scene.AddSphere(Vec3(0.2, -0.6, 0.3), 0.1, kContactColor);
  scene.AddFrictionCone(Vec3(0.2, -0.6, 0.3), Vec3(0, -1, 0), 0.5, 0.4);
  scene.AddArrow(Vec3(-1, -1, 0), Vec3(0.5, 0.2, 0.6), kNormalColor);
  Renderer renderer(SmallOptions());
  const Image a = renderer.Render(scene, cam);
  const Image b = renderer.Render(scene, cam);
  EXPECT_EQ(a.rgba, b.rgba);
  Renderer other(SmallOptions());
  EXPECT_EQ(other.Render(scene, cam).rgba, a.rgba);
}

TEST(RendererTest, WorksWithoutAndWithABogusDisplay) {
  Headless();
  ::setenv("DISPLAY", ":97", 1);  // no X server there: OSMesa must not try to use it
  Renderer renderer(SmallOptions(1));
  const Image with_bogus = renderer.Render(BoxScene(), KnownCamera());
  ::unsetenv("DISPLAY");
  const Image without = renderer.Render(BoxScene(), KnownCamera());
  EXPECT_EQ(with_bogus.rgba, without.rgba);
  EXPECT_GT(CountDifferentPixels(without, Image(kWidth, kHeight, kBackground)), 1000);
}

TEST(RendererTest, FlatShadingGivesEachVisibleFaceItsOwnShade) {
  Headless();
  Renderer renderer(SmallOptions());
  const Camera cam = KnownCamera();
  const Image image = renderer.Render(BoxScene(), cam);
  // Centres of the faces that look toward the eye.
  std::set<int> shades;
  int visible = 0;
  const Pose pose = BoxPose();
  for (int axis = 0; axis < 3; ++axis) {
    for (double s : {-1.0, 1.0}) {
      const Vec3 n = pose.linear() * (s * Vec3::Unit(axis));
      const Vec3 c = pose * (0.5 * s * Vec3::Unit(axis));
      if (n.dot(cam.eye - c) <= 0.1) continue;
      Vec2 px;
      ASSERT_TRUE(ProjectToPixel(cam, kWidth, kHeight, c, &px));
      const uint8_t* p = image.Pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
      shades.insert(p[0]);
      ++visible;
    }
  }
  EXPECT_EQ(visible, 3);
  EXPECT_EQ(static_cast<int>(shades.size()), 3);
}

// Smooth shading joins parts: a cylinder cut into two parts (its triangles dealt alternately,
// each part with its own copy of the vertices) looks like the one-piece cylinder.
TEST(RendererTest, SmoothShadingIsTheSameAcrossParts) {
  Headless();
  const MeshPart whole = MakeCylinderPart(0.4, 1.0, 24, "cylinder");
  Mesh one, two;
  one.parts.push_back(whole);
  two.parts.resize(2);
  for (int p = 0; p < 2; ++p) two.parts[p].vertices = whole.vertices;
  for (size_t t = 0; t < whole.triangles.size(); ++t) {
    two.parts[t % 2].triangles.push_back(whole.triangles[t]);
  }
  const Camera cam = KnownCamera();
  Renderer renderer(SmallOptions());
  RenderScene a, b;
  a.AddMesh(one, BoxPose(), kObjectColor);
  b.AddMesh(two, BoxPose(), kObjectColor);
  const Image ia = renderer.Render(a, cam), ib = renderer.Render(b, cam);
  int max_diff = 0;
  for (size_t i = 0; i < ia.rgba.size(); ++i) {
    max_diff = std::max(max_diff, std::abs(ia.rgba[i] - ib.rgba[i]));
  }
  EXPECT_LE(max_diff, 2);
  a.meshes[0].shading = Shading::kFlat;
  EXPECT_GT(CountDifferentPixels(renderer.Render(a, cam), ia), 1000);
}

TEST(RendererTest, SupersamplingSmoothsEdges) {
  Headless();
  auto colours = [](const Image& im) {
    std::set<uint32_t> set;
    for (size_t i = 0; i < im.rgba.size(); i += 4) {
      set.insert(im.rgba[i] | im.rgba[i + 1] << 8 | im.rgba[i + 2] << 16);
    }
    return set.size();
  };
  Renderer aliased(SmallOptions(1));
  Renderer smooth(SmallOptions(3));
  const size_t n1 = colours(aliased.Render(BoxScene(), KnownCamera()));
  const size_t n3 = colours(smooth.Render(BoxScene(), KnownCamera()));
  EXPECT_LE(n1, 8u);  // background and three flat faces (plus rounding)
  EXPECT_GT(n3, 4 * n1);  // edge pixels mix the colours
}

TEST(RendererTest, OneRendererServesManyPicturesInAnyOrder) {
  Headless();
  Renderer renderer(SmallOptions());
  const Camera cam = KnownCamera();
  RenderScene other;
  other.AddSphere(Vec3(0, 0, 0.2), 0.5, FingerColor(2));
  const Image a1 = renderer.Render(BoxScene(), cam);
  const Image b = renderer.Render(other, cam);
  const Image empty = renderer.Render(RenderScene(), cam);
  const Image a2 = renderer.Render(BoxScene(), cam);
  EXPECT_EQ(a1.rgba, a2.rgba);
  EXPECT_GT(CountDifferentPixels(a1, b), 1000);
  EXPECT_EQ(empty.rgba, Image(kWidth, kHeight, kBackground).rgba);
}

TEST(RendererTest, RenderersOnTwoThreadsMatchSerialRenders) {
  Headless();
  const Camera cam = KnownCamera();
  RenderScene sphere;
  sphere.AddSphere(Vec3(0, 0, 0.2), 0.5, FingerColor(1));
  Image serial_box, serial_sphere;
  {
    Renderer r(SmallOptions());
    serial_box = r.Render(BoxScene(), cam);
    serial_sphere = r.Render(sphere, cam);
  }
  Image threaded_box, threaded_sphere;
  std::thread t1([&] {
    Renderer r(SmallOptions());
    for (int i = 0; i < 3; ++i) threaded_box = r.Render(BoxScene(), cam);
  });
  std::thread t2([&] {
    Renderer r(SmallOptions());
    for (int i = 0; i < 3; ++i) threaded_sphere = r.Render(sphere, cam);
  });
  t1.join();
  t2.join();
  EXPECT_EQ(threaded_box.rgba, serial_box.rgba);
  EXPECT_EQ(threaded_sphere.rgba, serial_sphere.rgba);
}

TEST(RendererTest, OnTopItemsShowThroughMeshes) {
  Headless();
  const Camera cam = KnownCamera();
  const Vec3 centre = BoxPose().translation();  // a sphere hidden inside the box
  RenderScene scene = BoxScene();
  scene.AddSphere(centre, 0.2, Color{0.1, 0.2, 0.9, 1.0});
  Renderer renderer(SmallOptions());
  Vec2 px;
  ASSERT_TRUE(ProjectToPixel(cam, kWidth, kHeight, centre, &px));
  const int x = static_cast<int>(px.x()), y = static_cast<int>(px.y());
  const Image hidden = renderer.Render(scene, cam);
  EXPECT_GT(hidden.Pixel(x, y)[0], hidden.Pixel(x, y)[2]);  // the red box
  scene.spheres.back().on_top = true;
  const Image shown = renderer.Render(scene, cam);
  EXPECT_GT(shown.Pixel(x, y)[2], shown.Pixel(x, y)[0] + 50);  // the blue sphere
}

TEST(RendererTest, TranslucentConeBlendsWithWhatIsBehind) {
  Headless();
  const Camera cam = KnownCamera();
  RenderScene scene = BoxScene();
  // A cone between the eye and the box, opening toward the eye.
  const Vec3 centre = BoxPose().translation();
  const Vec3 toward_eye = (cam.eye - centre).normalized();
  const Vec3 apex = centre + 0.8 * toward_eye;
  scene.AddFrictionCone(apex, toward_eye, 0.4, 0.6, 24, Color{0.1, 0.9, 0.1, 0.5});
  Renderer renderer(SmallOptions());
  const Image image = renderer.Render(scene, cam);
  Vec2 px;
  ASSERT_TRUE(ProjectToPixel(cam, kWidth, kHeight, apex + 0.3 * toward_eye, &px));
  const uint8_t* p = image.Pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
  EXPECT_GT(p[0], 60);   // red of the box shows through
  EXPECT_GT(p[1], 60);   // green of the cone over it
  EXPECT_EQ(p[3], 255);
}

TEST(RendererTest, LinesAndWireBoxesAreDrawn) {
  Headless();
  const Camera cam = KnownCamera();
  RenderScene scene;
  BoundingBox unit;
  unit.min = Vec3::Constant(-0.5);
  unit.max = Vec3::Constant(0.5);
  scene.AddWireBox(unit, BoxPose(), Color{0, 0, 0, 1}).width_px = 2.0;
  Renderer renderer(SmallOptions());
  const Image image = renderer.Render(scene, cam);
  // The midpoint of every box edge is dark; the box centre (no face drawn) stays background.
  const auto c = BoxCorners(unit, BoxPose());
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) continue;
      Vec2 px;
      ASSERT_TRUE(ProjectToPixel(cam, kWidth, kHeight, 0.5 * (c[i] + c[i | bit]), &px));
      const uint8_t* p = image.Pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
      EXPECT_LT(p[0], 160) << "edge " << i << "-" << (i | bit);
    }
  }
  Vec2 centre;
  ASSERT_TRUE(ProjectToPixel(cam, kWidth, kHeight, BoxPose().translation(), &centre));
  EXPECT_TRUE(SameColor(image.Pixel(static_cast<int>(centre.x()), static_cast<int>(centre.y())),
                        kBackground, 0));
}

// A label changes pixels in its layout box only, and some of them.
TEST(RendererTest, TextLabelChangesPixelsInItsRegion) {
  Headless();
  const Camera cam = KnownCamera();
  Renderer renderer(SmallOptions());
  RenderScene scene = BoxScene();
  const Image plain = renderer.Render(scene, cam);
  TextStyle style;
  style.size_px = 16;
  style.valign = VAlign::kTop;
  scene.AddLabel("grasp 12: stable", Vec2(10, 8), style);
  const Image labelled = renderer.Render(scene, cam);
  const PixelRect box = Font().Bounds("grasp 12: stable", 10, 8, style);
  EXPECT_GT(box.width, 80);
  EXPECT_GT(box.height, 12);
  int inside = 0, outside = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (std::equal(plain.Pixel(x, y), plain.Pixel(x, y) + 4, labelled.Pixel(x, y))) continue;
      const bool in = x >= box.x - 2 && x < box.x + box.width + 2 && y >= box.y - 2 &&
                      y < box.y + box.height + 2;
      (in ? inside : outside)++;
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_EQ(outside, 0);
}

TEST(RendererTest, WorldLabelFollowsItsAnchor) {
  Headless();
  const Camera cam = KnownCamera();
  Renderer renderer(SmallOptions());
  RenderScene scene;
  const Vec3 anchor(-0.8, 0.5, 1.2);
  TextStyle style;
  style.halign = HAlign::kCenter;
  style.valign = VAlign::kMiddle;
  scene.AddWorldLabel("X", anchor, style);
  const Image image = renderer.Render(scene, cam);
  Vec2 px;
  ASSERT_TRUE(ProjectToPixel(cam, kWidth, kHeight, anchor, &px));
  int dark = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (image.Pixel(x, y)[0] < 128) {
        ++dark;
        EXPECT_LT(std::abs(x + 0.5 - px.x()), 10);
        EXPECT_LT(std::abs(y + 0.5 - px.y()), 10);
      }
    }
  }
  EXPECT_GT(dark, 10);
}

TEST(RendererTest, RejectsBadOptionsAndCameras) {
  Headless();
  RenderOptions o = SmallOptions();
  o.supersample = 0;
  EXPECT_THROW(Renderer{o}, std::invalid_argument);
  o = SmallOptions();
  o.width = 10000;
  o.supersample = 2;
  EXPECT_THROW(Renderer{o}, std::invalid_argument);
  Renderer renderer(SmallOptions());
  Camera bad = KnownCamera();
  bad.target = bad.eye;
  EXPECT_THROW(renderer.Render(BoxScene(), bad), std::invalid_argument);
  RenderScene broken;
  Mesh mesh = UnitBox();
  mesh.parts[0].triangles.push_back(Eigen::Vector3i(0, 1, 99));
  broken.AddMesh(mesh, Pose::Identity(), kRed);
  EXPECT_THROW(renderer.Render(broken, KnownCamera()), std::invalid_argument);
  // Still usable afterwards.
  EXPECT_EQ(renderer.Render(BoxScene(), KnownCamera()).width, kWidth);
}

TEST(RendererTest, MovedRendererKeepsWorking) {
  Headless();
  Renderer a(SmallOptions());
  const Image before = a.Render(BoxScene(), KnownCamera());
  Renderer b(std::move(a));
  EXPECT_EQ(b.Render(BoxScene(), KnownCamera()).rgba, before.rgba);
  Renderer c(SmallOptions(1));
  c = std::move(b);
  EXPECT_EQ(c.Render(BoxScene(), KnownCamera()).rgba, before.rgba);
}

TEST(RendererTest, SceneBoundsFrameEverything) {
  Headless();
  RenderScene scene = BoxScene();
  scene.AddArrow(Vec3(0.2, -0.1, 0.8), Vec3(0, 0, 0.6), kApproachColor, 0.03);
  scene.AddSphere(Vec3(1.2, 0, 0), 0.1, kContactColor);
  RenderOptions o = SmallOptions();
  o.background = Color{0, 0, 0, 1};
  FramingOptions framing;
  framing.margin = 0.1;
  const Camera cam = FramePoints(SceneBoundPoints(scene), NamedView("iso"),
                                 static_cast<double>(kWidth) / kHeight, framing);
  Renderer renderer(o);
  const Image image = renderer.Render(scene, cam);
  // Nothing drawn within 3 % of the borders, and something near the margin.
  int xmin = kWidth, xmax = -1, ymin = kHeight, ymax = -1;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (image.Pixel(x, y)[0] + image.Pixel(x, y)[1] + image.Pixel(x, y)[2] > 0) {
        xmin = std::min(xmin, x);
        xmax = std::max(xmax, x);
        ymin = std::min(ymin, y);
        ymax = std::max(ymax, y);
      }
    }
  }
  EXPECT_GT(xmin, 0.03 * kWidth);
  EXPECT_LT(xmax, 0.97 * kWidth);
  EXPECT_GT(ymin, 0.03 * kHeight);
  EXPECT_LT(ymax, 0.97 * kHeight);
  EXPECT_TRUE(xmin < 0.1 * kWidth || ymin < 0.1 * kHeight);
  const std::string dir = render_test::PictureDir();
  if (!dir.empty()) WritePng(image, dir + "/scene_bounds.png");
}

}  // namespace
}  // namespace graspsim
