// The vision sensor: its scenario section (defaults, shipped classes, files relative to the
// scenario, errors at file:line), and detection on the frames its robot's camera publishes:
// every n-th frame, in the same tick, another robot's frames ignored.

#include "sensor/vision_sensor.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "common/yaml_reader.h"
#include "scenes/face_texture.h"
#include "scenes/scenario.h"
#include "sensor/camera_sensor.h"
#include "sim/egl_context.h"
#include "sim/model.h"
#include "sim/robot.h"
#include "tests/sim/robot_fixture.h"
#include "tests/test_support.h"

namespace mjr::sensor {
namespace {

VisionOptions Parse(const std::string& yaml, const std::string& file = "dir/s.yaml") {
  const YamlReader reader = YamlReader::Throwing<scenes::ScenarioError>(file);
  return VisionOptions::FromYaml(reader, YAML::Load(yaml));
}

std::string ErrorOf(const std::string& yaml, const std::string& file = "dir/s.yaml") {
  try {
    Parse(yaml, file);
  } catch (const scenes::ScenarioError& e) {
    return e.what();
  }
  return "";
}

// A painted face (RGB, 90 x 90) the frontal cascade finds.
cv::Mat PaintedFace() {
  Rng rng = Rng::Derive(3, "face", 0);
  const cv::Mat tex = scenes::PaintFaceTexture(scenes::RandomFaceStyle(rng), 128);
  cv::Mat face;
  cv::resize(tex(cv::Rect(tex.cols / 3, tex.rows / 6, tex.cols / 3, tex.rows * 2 / 3)), face,
             cv::Size(90, 90), 0, 0, cv::INTER_AREA);
  cv::cvtColor(face, face, cv::COLOR_BGR2RGB);
  return face;
}

TEST(VisionSensorTest, DefaultsRunEveryShippedCascadeWithItsOwnParameters) {
  const VisionOptions o = Parse("{}");
  EXPECT_EQ(o.every_n, 3);
  ASSERT_EQ(o.cascades.size(), 7u);
  EXPECT_EQ(o.cascades[0].cls, "face_frontal");
  EXPECT_EQ(o.cascades[6].cls, "plant");
  for (size_t i = 0; i < o.cascades.size(); ++i) {
    EXPECT_TRUE(std::filesystem::exists(o.cascades[i].file)) << o.cascades[i].file;
    // Chairs and plants were scored at scale factor 1.1 and 5 neighbours, the others at
    // detect's defaults (1.2 and 3); every one with 20-pixel windows.
    const bool tuned = o.cascades[i].cls == "chair" || o.cascades[i].cls == "plant";
    const DetectOptions d = o.DetectFor(i);
    EXPECT_EQ(d.scale_factor, tuned ? 1.1 : 1.2) << o.cascades[i].cls;
    EXPECT_EQ(d.min_neighbors, tuned ? 5 : 3) << o.cascades[i].cls;
    EXPECT_EQ(d.min_size, cv::Size(20, 20));
  }
}

TEST(VisionSensorTest, ReadsShippedClassesFilesAndParameters) {
  testing::TempDir dir;
  const std::filesystem::path stock =
      "/usr/share/opencv4/haarcascades/haarcascade_frontalface_alt2.xml";
  std::filesystem::copy_file(stock, dir / "alt2.xml");
  const VisionOptions o = Parse(R"({every_n: 2, scale_factor: 1.3, min_neighbors: 2,
      min_size: 24, edge_pruning: true, canny: [40, 120],
      cascades: [face_frontal, plant, {class: face, file: alt2.xml, min_neighbors: 4},
                 {class: chair, min_neighbors: 1}, {class: hand, edge_pruning: false}]})",
                                (dir / "s.yaml").string());
  EXPECT_EQ(o.every_n, 2);
  ASSERT_EQ(o.cascades.size(), 5u);
  // The section prunes every cascade but the one whose entry says otherwise.
  EXPECT_TRUE(o.DetectFor(0).edges.enabled);
  EXPECT_TRUE(o.DetectFor(3).edges.enabled);
  EXPECT_FALSE(o.DetectFor(4).edges.enabled);
  EXPECT_EQ(o.DetectFor(4).scale_factor, 1.2);  // the hand's shipped parameters kept
  EXPECT_EQ(o.cascades[2].file, dir / "alt2.xml");  // relative to the scenario's folder
  // A shipped class keeps its own parameters; an entry's keys override them; a cascade
  // that sets none takes the section's.
  EXPECT_EQ(o.DetectFor(0).scale_factor, 1.2);
  EXPECT_EQ(o.DetectFor(1).scale_factor, 1.1);
  EXPECT_EQ(o.DetectFor(1).min_neighbors, 5);
  EXPECT_EQ(o.DetectFor(2).scale_factor, 1.3);
  EXPECT_EQ(o.DetectFor(2).min_neighbors, 4);
  EXPECT_EQ(o.DetectFor(3).scale_factor, 1.1);
  EXPECT_EQ(o.DetectFor(3).min_neighbors, 1);
  EXPECT_EQ(o.DetectFor(2).min_size, cv::Size(24, 24));
  EXPECT_TRUE(o.DetectFor(0).edges.enabled);
  EXPECT_EQ(o.DetectFor(0).edges.canny_low, 40);
  EXPECT_EQ(o.DetectFor(0).edges.canny_high, 120);
}

TEST(VisionSensorTest, BadSectionsFailAtTheValueWithFileAndLine) {
  EXPECT_EQ(ErrorOf("{every_n: 0}").rfind("dir/s.yaml:1:11: ", 0), 0u) << ErrorOf("{every_n: 0}");
  EXPECT_NE(ErrorOf("{cascades: [cat]}").find("'cat' is not a shipped cascade"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("{cascades: [cat]}").rfind("dir/s.yaml:1:13: ", 0), 0u);
  EXPECT_NE(ErrorOf("{cascades: []}").find("non-empty list"), std::string::npos);
  EXPECT_NE(ErrorOf("{cascades: [{class: Face, file: a.xml}]}").find("a-z, 0-9"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{cascades: [{file: a.xml}]}").find("needs a class"), std::string::npos);
  EXPECT_NE(ErrorOf("{cascades: [{class: car}]}").find("needs a file"), std::string::npos);
  EXPECT_NE(ErrorOf("{scale_factor: 1.0}").find("scale_factor must be > 1"), std::string::npos);
  EXPECT_NE(ErrorOf("{fps: 3}").find("fps"), std::string::npos);
  EXPECT_NE(ErrorOf("{skin_gate: 1.5}").find("skin_gate"), std::string::npos);
  EXPECT_EQ(ErrorOf("{skin_gate: 1.5}").rfind("dir/s.yaml:1:", 0), 0u) << ErrorOf("{skin_gate: 1.5}");
  EXPECT_NE(ErrorOf("{skin_classes: [Hand]}").find("not a class name"), std::string::npos);
  EXPECT_FALSE(Parse("{}").skin.enabled());
  const VisionOptions skin = Parse("{skin_gate: 0.2, skin_classes: [hand]}");
  EXPECT_EQ(skin.skin.min_share, 0.2);
  EXPECT_EQ(skin.skin.classes, std::vector<std::string>{"hand"});
  EXPECT_EQ(Parse("{resolution: [1024, 768]}").resolution, std::make_pair(1024, 768));
  EXPECT_FALSE(Parse("{}").resolution.has_value());
  EXPECT_NE(ErrorOf("{resolution: [1024]}").find("resolution must be [width, height]"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("{resolution: [8, 8]}").rfind("dir/s.yaml:1:15: ", 0), 0u)
      << "got: " << ErrorOf("{resolution: [8, 8]}");
  // A missing or corrupt cascade file fails at its entry, naming the file.
  testing::TempDir dir;
  const std::string missing = ErrorOf("{cascades: [{class: car, file: none.xml}]}",
                                      (dir / "s.yaml").string());
  EXPECT_NE(missing.find(":1:32: "), std::string::npos) << missing;  // at the file
  EXPECT_NE(missing.find("none.xml"), std::string::npos) << missing;
  {
    std::ofstream(dir / "bad.xml") << "<?xml version=\"1.0\"?><opencv_storage><cascade>";
  }
  const std::string corrupt = ErrorOf("{cascades: [{class: car, file: bad.xml}]}",
                                      (dir / "s.yaml").string());
  EXPECT_NE(corrupt.find("bad.xml"), std::string::npos) << corrupt;
}

// The sensor examines frames 0, 3, 6 of its own robot's camera, in the tick they are
// published, and reports what the detector finds on the frame's grey image. (That it finds
// a rendered victim's face in a run is tests/run/scenario_run_test.cc's.)
TEST(VisionSensorTest, DetectsOnEveryNthFrameOfItsOwnRobotsCameraInTheSameTick) {
  cv::Mat rgb(300, 400, CV_8UC3);
  cv::RNG noise(5);
  noise.fill(rgb, cv::RNG::UNIFORM, 0, 256);
  VisionOptions o;
  o.every_n = 3;
  o.cascades = {{"face_frontal", ShippedCascadeFile("face_frontal"), {}, 0, {}}};  // every window
  SensorBus bus;
  VisionSensor vision(bus, "r1", 0.1, o);
  std::vector<std::pair<SensorStamp, VisionDetections>> seen;
  bus.Subscribe<VisionDetections>([&](const SensorStamp& s, const VisionDetections& d) {
    seen.emplace_back(s, d);
  });
  for (long k = 0; k < 7; ++k) {
    const double t = 0.1 * k;
    CameraFrame f;
    f.index = k;
    f.frame.rgb = rgb;
    CameraFrame other = f;
    other.index = 0;  // another robot's frame 0 in every tick: never examined
    bus.Publish(SensorStamp{t, "r1/camera", "camera", "r1"}, f);
    bus.Publish(SensorStamp{t, "r2/camera", "camera", "r2"}, other);
    SensorOutputs out(bus, {t, vision.name(), vision.kind(), vision.robot()});
    vision.Update(nullptr, nullptr, t, out);
    EXPECT_EQ(out.count(), k % 3 == 0 ? 1 : 0) << k;
  }
  // A frame published in an earlier tick is never examined late.
  SensorOutputs late(bus, {0.75, vision.name(), vision.kind(), vision.robot()});
  vision.Update(nullptr, nullptr, 0.75, late);
  EXPECT_EQ(late.count(), 0);

  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(vision.frames_examined(), 3);
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  const CascadeDetector detector(LoadCascade(ShippedCascadeFile("face_frontal")));
  const std::vector<Detection> expected = detector.DetectScored(grey, o.DetectFor(0));
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].second.frame, static_cast<long>(3 * i));
    EXPECT_DOUBLE_EQ(seen[i].first.t_s, 0.3 * i);  // the frame's own time
    EXPECT_EQ(seen[i].first.robot, "r1");
    EXPECT_EQ(seen[i].second.width, 400);
    ASSERT_EQ(seen[i].second.detections.size(), expected.size());
    for (size_t j = 0; j < expected.size(); ++j) {
      EXPECT_EQ(seen[i].second.detections[j].cls, "face_frontal");
      EXPECT_EQ(seen[i].second.detections[j].box, expected[j].box);
      EXPECT_EQ(seen[i].second.detections[j].score, expected[j].score);
    }
  }
  const auto j = ToJson(seen[1].second);
  EXPECT_EQ(j["frame"], 3);
  EXPECT_EQ(j["detections"].size(), expected.size());
}

// A cascade with `every: 2` scans examined frames 0, 2, 4, ... only; the others carry its
// class in `skipped`, and the cascades that ran find there what they find every frame.
TEST(VisionSensorTest, ACascadeWithEveryKScansEveryKthExaminedFrame) {
  cv::Mat rgb(300, 400, CV_8UC3, cv::Scalar(120, 120, 120));
  const cv::Mat face = PaintedFace();
  face.copyTo(rgb(cv::Rect(40, 100, 90, 90)));
  VisionOptions o;
  o.every_n = 1;
  o.cascades = {{"face_frontal", ShippedCascadeFile("face_frontal"), {}, 0, {}},
                {"again", ShippedCascadeFile("face_frontal"), {}, 0, {}, 2}};
  SensorBus bus;
  VisionSensor vision(bus, "r1", 0.1, o);
  std::vector<VisionDetections> seen;
  bus.Subscribe<VisionDetections>([&](const SensorStamp&, const VisionDetections& d) { seen.push_back(d); });
  for (long k = 0; k < 4; ++k) {
    CameraFrame f;
    f.index = k;
    f.frame.rgb = rgb;
    bus.Publish(SensorStamp{0.1 * k, "r1/camera", "camera", "r1"}, f);
    SensorOutputs out(bus, {0.1 * k, vision.name(), vision.kind(), vision.robot()});
    vision.Update(nullptr, nullptr, 0.1 * k, out);
  }
  ASSERT_EQ(seen.size(), 4u);
  auto count = [](const VisionDetections& d, const std::string& cls) {
    return std::count_if(d.detections.begin(), d.detections.end(),
                         [&](const VisionDetection& v) { return v.cls == cls; });
  };
  const long each = count(seen[0], "face_frontal");
  ASSERT_GT(each, 0);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(count(seen[k], "face_frontal"), each) << k;
    EXPECT_EQ(count(seen[k], "again"), k % 2 == 0 ? each : 0) << k;
    EXPECT_EQ(seen[k].skipped, k % 2 == 0 ? std::vector<std::string>{} : std::vector<std::string>{"again"});
  }
  EXPECT_EQ(ToJson(seen[1])["skipped"], nlohmann::ordered_json::array({"again"}));
  EXPECT_FALSE(ToJson(seen[0]).contains("skipped"));
  // Read from a scenario, and refused out of its range at the value.
  EXPECT_EQ(Parse("{cascades: [{class: chair, every: 3}]}").cascades[0].every, 3);
  EXPECT_EQ(ErrorOf("{cascades: [{class: chair, every: 0}]}").rfind("dir/s.yaml:1:", 0), 0u)
      << ErrorOf("{cascades: [{class: chair, every: 0}]}");
}

// With the skin check on, the sensor publishes exactly the prefiltered detections whose box
// centre is skin-coloured (SkinGate::Passes on the frame) and counts the rest; the grey
// face's windows are never scanned, and on a frame with no chroma at all nothing is found.
TEST(VisionSensorTest, TheSkinCheckDropsDetectionsWhoseBoxIsNotSkinColoured) {
  // Two painted faces on mid grey: the left one in colour, the right one in its own grey
  // levels (a face the cascade sees the same, with no chroma).
  cv::Mat rgb(300, 400, CV_8UC3, cv::Scalar(120, 120, 120));
  const cv::Mat face = PaintedFace();
  face.copyTo(rgb(cv::Rect(40, 100, 90, 90)));
  cv::Mat face_grey;
  cv::cvtColor(face, face_grey, cv::COLOR_RGB2GRAY);
  cv::cvtColor(face_grey, face_grey, cv::COLOR_GRAY2RGB);
  face_grey.copyTo(rgb(cv::Rect(260, 100, 90, 90)));
  VisionOptions o;
  o.every_n = 1;
  o.cascades = {{"face_frontal", ShippedCascadeFile("face_frontal"), {}, 0, {}}};  // every window
  o.skin.min_share = 0.3;
  SensorBus bus;
  VisionSensor vision(bus, "r1", 0.1, o);
  std::vector<VisionDetections> seen;
  bus.Subscribe<VisionDetections>([&](const SensorStamp&, const VisionDetections& d) { seen.push_back(d); });
  cv::Mat grey_rgb;
  cv::cvtColor(rgb, grey_rgb, cv::COLOR_RGB2GRAY);
  cv::cvtColor(grey_rgb, grey_rgb, cv::COLOR_GRAY2RGB);  // the same grey levels, no chroma
  for (long k = 0; k < 2; ++k) {
    CameraFrame f;
    f.index = k;
    f.frame.rgb = k == 0 ? rgb : grey_rgb;
    bus.Publish(SensorStamp{0.1 * k, "r1/camera", "camera", "r1"}, f);
    SensorOutputs out(bus, {0.1 * k, vision.name(), vision.kind(), vision.robot()});
    vision.Update(nullptr, nullptr, 0.1 * k, out);
  }
  ASSERT_EQ(seen.size(), 2u);
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  // The prefilter drops windows with less than half the share of candidates (skin, or too
  // dark or clipped to judge) before the cascade; the check then judges each grouped box.
  const WindowMask mask = o.skin.Prefilter(rgb);
  EXPECT_EQ(mask.min_share, 0.15);
  const std::vector<VisionDetection> all = vision.detector().Detect(grey, &mask);
  auto on_right = [](const std::vector<VisionDetection>& d) {
    return std::count_if(d.begin(), d.end(), [](const VisionDetection& v) { return v.box.x >= 200; });
  };
  // Unmasked, the cascade finds the grey face too; masked, none of its windows is scanned.
  EXPECT_GT(on_right(vision.detector().Detect(grey)), 0);
  EXPECT_EQ(on_right(all), 0);
  ASSERT_GE(all.size(), 1u);
  std::vector<cv::Rect> kept;
  for (const VisionDetection& d : all) {
    if (o.skin.Passes(rgb, d.cls, d.box)) kept.push_back(d.box);
  }
  ASSERT_GT(kept.size(), 0u);  // the coloured face
  ASSERT_EQ(seen[0].detections.size(), kept.size());
  for (size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(seen[0].detections[i].box, kept[i]);
  EXPECT_EQ(seen[0].skin_gated, static_cast<int>(all.size() - kept.size()));
  EXPECT_TRUE(seen[1].detections.empty());
  EXPECT_EQ(seen[1].skin_gated, 0);
  EXPECT_EQ(ToJson(seen[1])["skin_gated"], 0);
}

// With a resolution the sensor renders its own view of the robot's camera at that size in
// the tick of each examined frame and detects on it: the detections' image size is the
// view's, and the view is the camera's (a box straight ahead is in the middle of both).
TEST(VisionSensorTest, DetectsOnItsOwnHighResolutionViewOfTheCamera) {
  auto egl = EglContext::Create();
  auto m = LoadModelFromString(testing::RobotWorldXml(
      R"(<geom type="box" pos="3 0 0.5" size="0.05 0.4 0.4" rgba="1 1 1 1"/>)"));
  auto d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  VisionOptions o;
  o.cascades = {{"face_frontal", ShippedCascadeFile("face_frontal"), {}, 0, {}}};
  o.resolution = std::make_pair(800, 600);
  VisionView view;
  view.model = m.get();
  view.camera = RobotNames::Camera("r1");
  view.width = 800;
  view.height = 600;
  view.fovy_deg = 34.5;
  view.exposure.enabled = false;
  SensorBus bus;
  VisionSensor vision(bus, "r1", 0.1, o, view);
  std::vector<VisionDetections> seen;
  bus.Subscribe<VisionDetections>(
      [&](const SensorStamp&, const VisionDetections& v) { seen.push_back(v); });
  CameraFrame f;
  f.index = 0;
  f.frame.rgb = cv::Mat(300, 400, CV_8UC3, cv::Scalar(0, 0, 0));
  bus.Publish(SensorStamp{0, "r1/camera", "camera", "r1"}, f);
  SensorOutputs out(bus, {0, vision.name(), vision.kind(), vision.robot()});
  vision.Update(m.get(), d.get(), 0, out);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].width, 800);
  EXPECT_EQ(seen[0].height, 600);
  EXPECT_EQ(seen[0].frame, 0);
  // What it found is what the cascade finds on that view rendered here (not on the black
  // camera image it was handed).
  RendererOptions ro;
  ro.width = 800;
  ro.height = 600;
  ro.shadows = false;
  ro.reflections = false;
  Renderer renderer(m.get(), ro);
  CameraSpec spec;
  spec.name = view.camera;
  spec.fovy_deg = view.fovy_deg;
  cv::Mat grey;
  cv::cvtColor(renderer.Render(d.get(), spec, kRenderRgb).rgb, grey, cv::COLOR_RGB2GRAY);
  const std::vector<VisionDetection> expected = vision.detector().Detect(grey);
  ASSERT_EQ(seen[0].detections.size(), expected.size());
  for (size_t j = 0; j < expected.size(); ++j) EXPECT_EQ(seen[0].detections[j].box, expected[j].box);
  cv::Mat black(300, 400, CV_8UC1, cv::Scalar(0));
  EXPECT_TRUE(vision.detector().Detect(black).empty());
}

}  // namespace
}  // namespace mjr::sensor
