// Camera matrices, projection to pixels and automatic framing.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"

namespace graspsim {
namespace {

TEST(CameraTest, TargetProjectsToTheImageCentre) {
  Camera cam;
  cam.eye = Vec3(1.0, 2.0, 3.0);
  cam.target = Vec3(0.5, -0.2, 0.1);
  Vec2 px;
  ASSERT_TRUE(ProjectToPixel(cam, 640, 480, cam.target, &px));
  EXPECT_NEAR(px.x(), 320.0, 1e-9);
  EXPECT_NEAR(px.y(), 240.0, 1e-9);
}

TEST(CameraTest, ProjectionMatchesPinholeModelByHand) {
  // Eye on +z looking down at the origin, up = +y: world x goes right, world y goes up.
  Camera cam;
  cam.eye = Vec3(0, 0, 2);
  cam.target = Vec3::Zero();
  cam.up = Vec3::UnitY();
  cam.fov_y_deg = 90.0;  // tan(45 deg) = 1: the image half-height spans 2 m at distance 2 m
  Vec2 px;
  ASSERT_TRUE(ProjectToPixel(cam, 200, 100, Vec3(0, 1, 0), &px));  // half of the half-height
  EXPECT_NEAR(px.x(), 100.0, 1e-9);
  EXPECT_NEAR(px.y(), 25.0, 1e-9);  // above the centre: smaller row
  ASSERT_TRUE(ProjectToPixel(cam, 200, 100, Vec3(1, 0, 0), &px));
  EXPECT_NEAR(px.x(), 125.0, 1e-9);  // half-width spans 2 * aspect = 4 m
  EXPECT_NEAR(px.y(), 50.0, 1e-9);
  EXPECT_FALSE(ProjectToPixel(cam, 200, 100, Vec3(0, 0, 3), &px));  // behind the eye
}

TEST(CameraTest, ViewMatrixIsRigidAndMapsEyeToOrigin) {
  Camera cam;
  cam.eye = Vec3(0.3, -1.2, 0.7);
  cam.target = Vec3(0.0, 0.1, 0.05);
  const Mat4 v = ViewMatrix(cam);
  const Mat3 r = v.block<3, 3>(0, 0);
  EXPECT_TRUE((r * r.transpose()).isApprox(Mat3::Identity(), 1e-12));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((v * cam.eye.homogeneous()).head<3>().isZero(1e-12));
  // The target lies straight ahead, down the eye frame's -z.
  const Vec3 t = (v * cam.target.homogeneous()).head<3>();
  EXPECT_NEAR(t.x(), 0.0, 1e-12);
  EXPECT_NEAR(t.y(), 0.0, 1e-12);
  EXPECT_LT(t.z(), 0.0);
}

TEST(CameraTest, ValidityChecks) {
  std::string error;
  Camera cam;
  EXPECT_TRUE(cam.IsValid(&error));
  cam.target = cam.eye;
  EXPECT_FALSE(cam.IsValid(&error));
  cam = Camera();
  cam.eye = Vec3(0, 0, 1);
  cam.target = Vec3::Zero();
  cam.up = Vec3::UnitZ();
  EXPECT_FALSE(cam.IsValid(&error));
  EXPECT_NE(error.find("parallel"), std::string::npos);
  cam = Camera();
  cam.near_clip = 0.0;
  EXPECT_FALSE(cam.IsValid(&error));
}

TEST(CameraTest, NamedViews) {
  for (const std::string& name : NamedViewNames()) EXPECT_NO_THROW(NamedView(name)) << name;
  EXPECT_THROW(NamedView("diagonal"), std::invalid_argument);
  // "front" looks along +y: world +x appears to the right, +z up.
  BoundingBox box;
  box.min = Vec3(-0.1, -0.1, -0.1);
  box.max = Vec3(0.1, 0.1, 0.1);
  const Camera cam = FrameBox(box, NamedView("front"), 1.0);
  Vec2 right, up, centre;
  ASSERT_TRUE(ProjectToPixel(cam, 100, 100, Vec3(0.05, 0, 0), &right));
  ASSERT_TRUE(ProjectToPixel(cam, 100, 100, Vec3(0, 0, 0.05), &up));
  ASSERT_TRUE(ProjectToPixel(cam, 100, 100, Vec3::Zero(), &centre));
  EXPECT_GT(right.x(), centre.x() + 1);
  EXPECT_LT(up.y(), centre.y() - 1);
  EXPECT_LT(cam.eye.y(), -0.1);
}

// Every corner of the framed box lands inside the image, within the margin, and the picture
// touches the margin on at least one side (it is as large as it can be).
TEST(CameraTest, FrameBoxFitsEveryViewWithTheMargin) {
  BoundingBox box;
  box.min = Vec3(-0.07, -0.05, 0.0);
  box.max = Vec3(0.06, 0.05, 0.21);
  const int w = 800, h = 600;
  FramingOptions options;
  options.margin = 0.1;
  std::vector<ViewDirection> views;
  for (const std::string& name : NamedViewNames()) views.push_back(NamedView(name));
  views.push_back({33.0, -12.0});
  for (const ViewDirection& view : views) {
    const Camera cam = FrameBox(box, view, static_cast<double>(w) / h, options);
    std::string error;
    ASSERT_TRUE(cam.IsValid(&error)) << error;
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    for (const Vec3& c : BoxCorners(box)) {
      Vec2 px;
      ASSERT_TRUE(ProjectToPixel(cam, w, h, c, &px));
      xmin = std::min(xmin, px.x());
      xmax = std::max(xmax, px.x());
      ymin = std::min(ymin, px.y());
      ymax = std::max(ymax, px.y());
      // Between the near and far planes.
      const double depth = -(ViewMatrix(cam) * c.homogeneous()).z();
      EXPECT_GT(depth, cam.near_clip);
      EXPECT_LT(depth, cam.far_clip);
    }
    const double mx = 0.5 * options.margin * w, my = 0.5 * options.margin * h;
    EXPECT_GE(xmin, mx - 1e-6);
    EXPECT_LE(xmax, w - mx + 1e-6);
    EXPECT_GE(ymin, my - 1e-6);
    EXPECT_LE(ymax, h - my + 1e-6);
    const bool touches_x = std::abs(xmin - mx) < 1.0 || std::abs(w - mx - xmax) < 1.0;
    const bool touches_y = std::abs(ymin - my) < 1.0 || std::abs(h - my - ymax) < 1.0;
    EXPECT_TRUE(touches_x || touches_y) << view.azimuth_deg << " " << view.elevation_deg;
    // Centred: the margins left and right (top and bottom) are about equal.
    EXPECT_NEAR(xmin, w - xmax, 2.0);
    EXPECT_NEAR(ymin, h - ymax, 2.0);
  }
}

TEST(CameraTest, FramePointsRejectsBadInput) {
  EXPECT_THROW(FramePoints({}, NamedView("iso"), 1.0), std::invalid_argument);
  EXPECT_THROW(FramePoints({Vec3::Zero()}, NamedView("iso"), 0.0), std::invalid_argument);
  // A single point still gives a valid camera.
  const Camera cam = FramePoints({Vec3(1, 2, 3)}, NamedView("iso"), 1.5);
  std::string error;
  EXPECT_TRUE(cam.IsValid(&error)) << error;
}

TEST(CameraTest, BoxCornersArePosed) {
  BoundingBox box;
  box.min = Vec3(0, 0, 0);
  box.max = Vec3(1, 2, 3);
  const Pose pose(Eigen::Translation3d(10, 0, 0));
  const auto corners = BoxCorners(box, pose);
  ASSERT_EQ(corners.size(), 8u);
  EXPECT_TRUE(corners[0].isApprox(Vec3(10, 0, 0)));
  EXPECT_TRUE(corners[7].isApprox(Vec3(11, 2, 3)));
}

}  // namespace
}  // namespace graspsim
