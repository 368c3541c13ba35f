// Localisation: focal length, the three range models, bearing and elevation, the camera's
// place on the pan head, and world positions, against values computed by hand.

#include "mapping/localisation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mjr::mapping {
namespace {

// 400 x 300 pixels, 90 degrees across: f = 200 / tan(45 deg) = 200 pixels.
CameraGeometry Wide() {
  CameraGeometry c;
  c.width_px = 400;
  c.height_px = 300;
  c.hfov_rad = M_PI / 2;
  return c;
}

TEST(LocalisationTest, FocalLengthAndRangeModels) {
  const CameraGeometry c = Wide();
  EXPECT_NEAR(c.FocalPx(), 200.0, 1e-12);
  // A 0.2 m object 40 pixels wide. Pinhole: 200 * 0.2 / 40 = 1 m of depth. The
  // dissertation's angle: alpha = 40 / 400 * pi / 2 = pi / 20; (6.1) d = 0.2 / alpha =
  // 1.273240 m; (6.2) d = 0.2 / (2 tan(pi / 40)) = 1.270620 m.
  EXPECT_NEAR(RangeFromWidth(40, 0.2, c), 1.0, 1e-12);
  EXPECT_NEAR(RangeFromWidth(40, 0.2, c, RangeModel::kArc), 4 / M_PI, 1e-12);
  EXPECT_NEAR(RangeFromWidth(40, 0.2, c, RangeModel::kStadiometry), 1.270620, 1e-6);
  EXPECT_EQ(KindOf(RangeModel::kPinhole), RangeKind::kDepth);
  EXPECT_EQ(KindOf(RangeModel::kArc), RangeKind::kLineOfSight);
  EXPECT_EQ(ParseRangeModel("stadiometry"), RangeModel::kStadiometry);
  EXPECT_THROW(ParseRangeModel("sonar"), std::invalid_argument);
  EXPECT_THROW(RangeFromWidth(0, 0.2, c), std::invalid_argument);
  EXPECT_THROW(RangeFromWidth(40, -1, c), std::invalid_argument);
  CameraGeometry bad = c;
  bad.hfov_rad = M_PI;
  EXPECT_THROW(RangeFromWidth(40, 0.2, bad), std::invalid_argument);
}

TEST(LocalisationTest, BearingAndElevationOfPixels) {
  const CameraGeometry c = Wide();
  // The left edge is 200 pixels left of the centre at f = 200: 45 degrees to the left.
  EXPECT_NEAR(BearingOfColumn(0, c), M_PI / 4, 1e-12);
  EXPECT_NEAR(BearingOfColumn(200, c), 0, 1e-12);
  EXPECT_NEAR(BearingOfColumn(300, c), -std::atan(0.5), 1e-12);
  // (6.3): hfov / W * (W / 2 - x) = (pi / 2) / 400 * (-100) = -pi / 8.
  EXPECT_NEAR(BearingOfColumnLinear(300, c), -M_PI / 8, 1e-12);
  EXPECT_NEAR(BearingOfColumnLinear(0, c), M_PI / 4, 1e-12);  // the same at the edges
  EXPECT_NEAR(ElevationOfRow(50, c), std::atan(0.5), 1e-12);
  EXPECT_NEAR(ElevationOfRow(150, c), 0, 1e-12);
}

TEST(LocalisationTest, CameraCentreTurnsWithThePanHead) {
  // Robot at (1, 2) facing +y, pan 90 degrees left: the pan axis is 0.15 m ahead (+y), the
  // camera 0.05 m further along the pan direction (-x): (0.95, 2.15), looking along -x.
  const CameraPose2d p = CameraPoseOf(1, 2, M_PI / 2, M_PI / 2, 0.1);
  EXPECT_NEAR(p.p_W.x(), 0.95, 1e-12);
  EXPECT_NEAR(p.p_W.y(), 2.15, 1e-12);
  EXPECT_NEAR(p.yaw_rad, M_PI, 1e-12);
  EXPECT_EQ(p.tilt_rad, 0.1);
  // At pan 0 the camera is 0.2 m ahead (the robot asset's kCameraForward).
  EXPECT_NEAR(CameraPoseOf(0, 0, 0, 0, 0).p_W.x(), 0.2, 1e-12);
}

TEST(LocalisationTest, LocatesDetectionsInTheWorldPlane) {
  const CameraGeometry c = Wide();
  CameraPose2d at_origin;
  // The image centre at 3 m: 3 m straight ahead.
  Location l = LocateDetection(200, 150, 3, RangeKind::kLineOfSight, c, at_origin);
  EXPECT_NEAR(l.p_W.x(), 3, 1e-12);
  EXPECT_NEAR(l.p_W.y(), 0, 1e-12);
  // The left edge (45 degrees left) at 2 m of depth: (2, 2), 2 sqrt 2 m along the ray.
  l = LocateDetection(0, 150, 2, RangeKind::kDepth, c, at_origin);
  EXPECT_NEAR(l.p_W.x(), 2, 1e-12);
  EXPECT_NEAR(l.p_W.y(), 2, 1e-12);
  EXPECT_NEAR(l.range_m, 2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(l.bearing_W_rad, M_PI / 4, 1e-12);
  // Tilted 30 degrees up, the centre at 2 m: 2 cos 30 = 1.732 m away on the ground,
  // from a camera at (1, 1) looking along +y.
  CameraPose2d up;
  up.p_W = {1, 1};
  up.yaw_rad = M_PI / 2;
  up.tilt_rad = M_PI / 6;
  l = LocateDetection(200, 150, 2, RangeKind::kLineOfSight, c, up);
  EXPECT_NEAR(l.ground_range_m, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(l.p_W.x(), 1, 1e-12);
  EXPECT_NEAR(l.p_W.y(), 1 + std::sqrt(3.0), 1e-12);
}

// Project known points into a tilted, turned camera and locate them again from their pixel
// and depth: the same points (in the plane), whatever the pose.
TEST(LocalisationTest, LocatingAProjectedPointRecoversIt) {
  const CameraGeometry c = Wide();
  const double f = c.FocalPx();
  for (double yaw : {0.0, 1.0, -2.5}) {
    for (double tilt : {0.0, 0.2, -0.3}) {
      CameraPose2d pose;
      pose.p_W = {0.5, -1.0};
      pose.yaw_rad = yaw;
      pose.tilt_rad = tilt;
      for (const Eigen::Vector3d& q : {Eigen::Vector3d(3, 0.5, 0.2), Eigen::Vector3d(2, -1, -0.4),
                                       Eigen::Vector3d(6, 2, 1.0)}) {
        // q is in the camera frame (x forward, y left, z up); its pixel and depth.
        const double cx = 0.5 * c.width_px - f * q.y() / q.x();
        const double cy = 0.5 * c.height_px - f * q.z() / q.x();
        // Into the world: tilt about y, then yaw about z.
        const double ct = std::cos(tilt), st = std::sin(tilt);
        const Eigen::Vector3d t(ct * q.x() - st * q.z(), q.y(), st * q.x() + ct * q.z());
        const Eigen::Vector2d expect =
            pose.p_W + Eigen::Vector2d(std::cos(yaw) * t.x() - std::sin(yaw) * t.y(),
                                       std::sin(yaw) * t.x() + std::cos(yaw) * t.y());
        const Location l = LocateDetection(cx, cy, q.x(), RangeKind::kDepth, c, pose);
        EXPECT_NEAR((l.p_W - expect).norm(), 0, 1e-9) << yaw << " " << tilt;
        EXPECT_NEAR(l.range_m, q.norm(), 1e-9);
      }
    }
  }
}

TEST(LocalisationTest, EveryVisionClassHasAPhysicalWidth) {
  for (const std::string& cls : ClassesWithWidths()) {
    EXPECT_GT(ClassWidthM(cls), 0.05) << cls;
    EXPECT_LT(ClassWidthM(cls), 1.5) << cls;
  }
  EXPECT_EQ(ClassesWithWidths().size(), 7u);
  EXPECT_THROW(ClassWidthM("car"), std::invalid_argument);
}

}  // namespace
}  // namespace mjr::mapping
