#include "run/object_mapping.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "common/random.h"
#include "scenes/scenario.h"
#include "sensor/camera_sensor.h"
#include "sensor/laser.h"
#include "sensor/odometry.h"
#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "tests/sim/robot_fixture.h"

namespace mjr::run {
namespace {

using ::testing::HasSubstr;

// A wall whose inner face is the plane x = 3.05, in front of r1 at the origin facing +x.
const char* kWall = R"(<geom name="east" type="box" pos="3.15 0 0.5" size="0.1 3 0.5"/>)";

// Geometry shared by the cases below (400 x 300 camera, 45 degrees across):
//   f = 200 / tan(22.5 deg) = 482.843 px. The camera centre is 0.2 m ahead of the base
//   (PanHead: pan axis 0.15 m, camera 0.05 m beyond it), at (0.2, 0) with pan 0.
//   A face_frontal box 38 px wide (physical width 0.221 m) gives the pinhole range
//   482.843 * 0.221 / 38 = 2.808 m; centred on column 200 and row 150 its ray is the
//   optical axis, so ground range = range and the point is (0.2 + range, 0).
//   The laser site is 0.25 m ahead of the base: its beam at 0 degrees reads 3.05 - 0.25 =
//   2.8 m, the point (3.05, 0), 2.85 m from the camera. A depth image of 2.85 m says the same.
constexpr double kFocalPx = 482.842712474619;
constexpr double kWidthRange = kFocalPx * 0.221 / 38;

struct Fixture {
  MjModelPtr m;
  MjDataPtr d;
  std::vector<Robot> robots;
  std::vector<scenes::RobotConfig> configs;
  SensorBus bus;
  std::unique_ptr<ObjectMapping> mapping;

  explicit Fixture(const MappingOptions& options) {
    InstallMujocoErrorHandlers();
    m = LoadModelFromString(testing::RobotWorldXml(kWall));
    d = MakeData(m.get());
    robots.emplace_back(m.get(), "r1", PathSpec{}, PanTiltSchedule{}, PlanarPose{});
    robots[0].WriteTo(d.get(), false);
    mj_forward(m.get(), d.get());
    configs.resize(1);
    configs[0].name = "r1";
    configs[0].camera.width = 400;
    configs[0].camera.height = 300;
    configs[0].camera.hfov_deg = 45;
    mapping = std::make_unique<ObjectMapping>(bus, m.get(), d.get(), configs, robots, true, true,
                                              options);
  }

  SensorStamp Stamp(double t_s, const std::string& kind) const {
    return {t_s, "r1/" + kind, kind, "r1"};
  }

  // A noiseless 1-degree laser scan from the robot's site, published.
  void Laser(double t_s) {
    sensor::LaserOptions o;
    o.noise_sigma_m = 0;
    sensor::LaserScanner laser(m.get(), robots[0].model().laser_site, robots[0].model().is_own,
                               "r1", o, Rng(1));
    bus.Publish(Stamp(t_s, "laser"), laser.Scan(m.get(), d.get()));
  }

  // Camera frame `index` with a uniform depth image, then one face_frontal detection on it,
  // 38 px wide (x 181..218, centre 200), centred on the optical axis.
  // The frame's camera is the robot's, at (0.2, 0, 0) looking along +x (OpenCV axes: x
  // right = world -y, y down = world -z). An empty `cls` publishes no detection.
  void Detect(double t_s, long index, float depth_m, const std::string& cls = "face_frontal",
              int top_px = 131) {
    sensor::CameraFrame f;
    f.index = index;
    f.frame.rgb = cv::Mat(300, 400, CV_8UC3, cv::Scalar(90, 120, 150));
    f.frame.depth_m = cv::Mat(300, 400, CV_32FC1, cv::Scalar(depth_m));
    f.frame.intrinsics.fx = f.frame.intrinsics.fy = kFocalPx;
    f.frame.intrinsics.cx = 200;
    f.frame.intrinsics.cy = 150;
    Eigen::Matrix3d R;
    R << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // columns: the camera's x, y, z in the world
    f.frame.X_WC.linear() = R;
    f.frame.X_WC.translation() = Eigen::Vector3d(0.2, 0, 0);
    bus.Publish(Stamp(t_s, "camera"), f);
    sensor::VisionDetections v;
    v.frame = index;
    v.width = 400;
    v.height = 300;
    if (!cls.empty()) v.detections.push_back({cls, cv::Rect(181, top_px, 38, 38), 1.0, 5});
    bus.Publish(Stamp(t_s, "vision"), v);
  }

  nlohmann::ordered_json Result() const {
    return mapping->Result({{"victim:1", "face_frontal", {3.0, 0.0}, {}}});
  }
};

TEST(ObjectMappingTest, EachRangeSourcePlacesTheFaceWhereItSays) {
  for (RangeSource source : {RangeSource::kWidth, RangeSource::kDepth, RangeSource::kLaser}) {
    SCOPED_TRACE(ToString(source));
    MappingOptions o;
    o.range = source;
    Fixture f(o);
    f.Laser(0);
    for (int k = 0; k < 3; ++k) f.Detect(0.1 * k, k, 2.85f);
    const auto& tracks = f.mapping->vision_tracker().tracks();
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_TRUE(tracks[0].confirmed);
    const double expected_x = source == RangeSource::kWidth ? 0.2 + kWidthRange : 3.05;
    EXPECT_NEAR(tracks[0].p_W.x(), expected_x, 1e-6);
    EXPECT_NEAR(tracks[0].p_W.y(), 0.0, 1e-6);

    // Every source is compared on every sighting, against the true range 3.0 - 0.2 = 2.8 m.
    const nlohmann::ordered_json r = f.Result();
    EXPECT_EQ(r["range_source"], ToString(source));
    const auto& rs = r["vision"]["range_sources"]["face_frontal"];
    EXPECT_EQ(rs["width"]["sightings"], 3);
    EXPECT_NEAR(rs["width"]["median_error_m"].get<double>(), kWidthRange - 2.8, 1e-3);
    EXPECT_NEAR(rs["depth"]["median_error_m"].get<double>(), 0.05, 1e-3);
    EXPECT_NEAR(rs["laser"]["median_error_m"].get<double>(), 0.05, 1e-3);
    // The best detection's crop, named in the track.
    const auto crops = f.mapping->CropPngs();
    ASSERT_EQ(crops.count("vision_1.png"), 1u);
    EXPECT_EQ(r["vision"]["tracks"][0]["crop"], "crops/vision_1.png");
  }
}

TEST(ObjectMappingTest, TheSizeGateDropsAFaceTheDepthImageDisowns) {
  MappingOptions o;
  o.size_gate = 0.3;
  {
    // Width says 2.808 m, depth 6 m: |2.808 - 6| / 6 = 0.53 > 0.3, all three dropped.
    Fixture f(o);
    for (int k = 0; k < 3; ++k) f.Detect(0.1 * k, k, 6.0f);
    EXPECT_TRUE(f.mapping->vision_tracker().tracks().empty());
    EXPECT_EQ(f.Result()["vision"]["size_gated"], 3);
  }
  {
    // Depth 2.85 m: |2.808 - 2.85| / 2.85 = 0.015, all kept.
    Fixture f(o);
    for (int k = 0; k < 3; ++k) f.Detect(0.1 * k, k, 2.85f);
    EXPECT_EQ(f.mapping->vision_tracker().tracks().size(), 1u);
    EXPECT_EQ(f.Result()["vision"]["size_gated"], 0);
  }
  {
    // Plants are not checked by default (their widths vary by a factor of 1.7): kept.
    Fixture f(o);
    for (int k = 0; k < 3; ++k) f.Detect(0.1 * k, k, 6.0f, "plant");
    EXPECT_EQ(f.mapping->vision_tracker().tracks().size(), 1u);
    EXPECT_EQ(f.Result()["vision"]["size_gated"], 0);
  }
}

TEST(ObjectMappingTest, TheHeightGateDropsAFaceAtAHeightNoHeadIsAt) {
  // The frames' camera pose X_WC is the identity: the camera centre at height 0, tilt 0. A
  // box centred on row 50 (top 31) lies 100 px above the optical axis: its ray rises 100 / f
  // per unit of depth, so at the depth image's 2.85 m the point is 2.85 * 100 / 482.843 =
  // 0.590 m up; centred on row 150, 0 m.
  MappingOptions o;
  o.height_gate["face_frontal"] = {0.5, 2.2};
  {
    Fixture f(o);
    for (int k = 0; k < 3; ++k) f.Detect(0.1 * k, k, 2.85f, "face_frontal", 31);  // 0.590 m
    for (int k = 3; k < 6; ++k) f.Detect(0.1 * k, k, 2.85f);                        // 0 m
    for (int k = 6; k < 9; ++k) f.Detect(0.1 * k, k, 2.85f, "hand");                // not gated
    EXPECT_EQ(f.Result()["vision"]["height_gated"], 3);
    EXPECT_EQ(f.mapping->vision_tracker().tracks().size(), 2u);  // the face up high, the hand
  }
  o.height_gate["face_frontal"] = {0.6, 2.2};
  {
    Fixture f(o);
    for (int k = 0; k < 3; ++k) f.Detect(0.1 * k, k, 2.85f, "face_frontal", 31);
    EXPECT_EQ(f.Result()["vision"]["height_gated"], 3);
    EXPECT_TRUE(f.mapping->vision_tracker().tracks().empty());
  }
}

TEST(ObjectMappingTest, TheHitRatioCountsFramesThatShowedThePlaceAndWithdrawsAMiss) {
  // The face's track lies at (3.008, 0), height 0: 2.808 m ahead on the optical axis, its
  // box 482.843 * 0.221 / 2.808 = 38 px wide (>= 18), centred in the image. 3 hits
  // confirm it; frames whose depth image says 1 m (< 2.808 - 0.5: something in front) do
  // not show it; frames whose depth says 2.85 m do. At a ratio of 0.25 the 3 hits hold
  // up to 12 views, so the tenth visible miss (13 views) withdraws it.
  MappingOptions o;
  o.hit_ratio = 0.25;
  Fixture f(o);
  long frame = 0;
  double t = 0;
  for (int k = 0; k < 3; ++k) f.Detect(t += 0.3, frame++, 2.85f);
  const mapping::Track& track = f.mapping->vision_tracker().tracks().at(0);
  EXPECT_EQ(track.views, 3);
  EXPECT_EQ(track.hits, 3);
  EXPECT_TRUE(track.confirmed);
  for (int k = 0; k < 20; ++k) f.Detect(t += 0.3, frame++, 1.0f, "");  // hidden
  EXPECT_EQ(track.views, 3);
  EXPECT_TRUE(track.confirmed);
  for (int k = 0; k < 9; ++k) f.Detect(t += 0.3, frame++, 2.85f, "");
  EXPECT_EQ(track.views, 12);
  EXPECT_TRUE(track.confirmed);
  f.Detect(t += 0.3, frame++, 2.85f, "");
  EXPECT_FALSE(track.confirmed);
  nlohmann::ordered_json r = f.Result();
  EXPECT_FALSE(r["vision"]["objects"][0]["found"].get<bool>());
  EXPECT_EQ(r["vision"]["rejected"], 1);
  EXPECT_EQ(r["vision"]["tracks"][0]["views"], 13);
  EXPECT_EQ(r["vision"]["tracks"][0]["hits"], 3);
  EXPECT_EQ(f.mapping->CropPngs().count("vision_1.png"), 0u);  // no crop for a non-object
  // Seen again: 4 of 14 holds; its first confirmation time is kept (0.9 s).
  f.Detect(t += 0.3, frame++, 2.85f);
  r = f.Result();
  EXPECT_TRUE(r["vision"]["objects"][0]["found"].get<bool>());
  EXPECT_NEAR(r["vision"]["objects"][0]["confirmed_t"].get<double>(), 0.9, 1e-9);
}

TEST(ObjectMappingTest, OdometryPosesMoveDetectionsAndVictimSensorPartsByItsError) {
  MappingOptions o;
  o.pose = PoseSource::kOdometry;
  Fixture f(o);
  // Odometry believes the robot is 1 m to the left of where it is, turned by 90 degrees.
  sensor::OdometryReading odo;
  odo.pose = {0, 1, M_PI / 2};
  f.bus.Publish(f.Stamp(0, "odometry"), odo);
  for (int k = 0; k < 3; ++k) f.Detect(0.1 * k, k, 2.85f);
  // The face, 0.2 + 2.808 m ahead, is placed that far along +y from (0, 1).
  const auto& tracks = f.mapping->vision_tracker().tracks();
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_NEAR(tracks[0].p_W.x(), 0.0, 1e-6);
  EXPECT_NEAR(tracks[0].p_W.y(), 1.0 + 0.2 + kWidthRange, 1e-6);

  // A VictimSensor part 2 m ahead of a sensor frame at the true base: S x forward.
  sensor::VictimReport report;
  sensor::VictimPart part;
  part.name = "Head";
  part.p_S = Eigen::Vector3d(2, 0, 0);
  part.X_WS.translation() = Eigen::Vector3d(0.2, 0, 0.5);
  report.parts.push_back(part);
  f.bus.Publish(f.Stamp(0.2, "victim_sensor"), report);
  const auto& vs = f.mapping->victim_sensor_tracker().tracks();
  ASSERT_EQ(vs.size(), 1u);
  EXPECT_NEAR(vs[0].p_W.x(), 0.0, 1e-6);
  EXPECT_NEAR(vs[0].p_W.y(), 1.0 + 2.2, 1e-6);
  EXPECT_EQ(f.Result()["pose_source"], "odometry");
}

TEST(ObjectMappingTest, OptionsFailAtTheirValue) {
  auto parse = [](const std::string& yaml) {
    const YamlReader r = YamlReader::Throwing<scenes::ScenarioError>("s.yaml");
    return MappingOptions::FromYaml(r, r.Parse(yaml));
  };
  const MappingOptions o =
      parse("{pose: odometry, range: depth, width_model: stadiometry, size_gate: 0.4, crops: false,"
            " size_gate_classes: [plant], height_gate: {face_left: [0.5, 2.2]}}");
  ASSERT_EQ(o.height_gate.count("face_left"), 1u);
  EXPECT_EQ(o.height_gate.at("face_left"), std::make_pair(0.5, 2.2));
  EXPECT_EQ(o.pose, PoseSource::kOdometry);
  EXPECT_EQ(o.range, RangeSource::kDepth);
  EXPECT_EQ(o.width_model, mapping::RangeModel::kStadiometry);
  EXPECT_DOUBLE_EQ(o.size_gate, 0.4);
  EXPECT_FALSE(o.crops);
  EXPECT_EQ(o.size_gate_classes, std::vector<std::string>{"plant"});
  auto fails = [&](const std::string& yaml, const std::string& message) {
    try {
      parse(yaml);
      ADD_FAILURE() << "no error for " << yaml;
    } catch (const scenes::ScenarioError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message)) << yaml;
    }
  };
  fails("{pose: gps}", "s.yaml:1:8: pose: must be true or odometry (value 'gps')");
  fails("{range: sonar}", "range: must be width, depth or laser (value 'sonar')");
  fails("{width_model: guess}", "width_model: must be pinhole, arc or stadiometry");
  fails("{size_gate: -1}", "s.yaml:1:13: size_gate: must be");
  fails("{cell_m: 5}", "cell_m: must be");
  fails("{height_gate: {face_frontal: [2, 1]}}", "height_gate");
  fails("{height_gate: [1, 2]}", "height_gate must map classes");
  fails("{confirm_after: 0}", "confirm_after");
  fails("{hit_ratio: 2}", "s.yaml:1:13: hit_ratio: must be");
  EXPECT_DOUBLE_EQ(parse("{hit_ratio: 0.2}").hit_ratio, 0.2);
  fails("{grid: 1}", "grid");
}

}  // namespace
}  // namespace mjr::run
