// The range sweep: its config (errors at file:line:column, every shipped file loads), a tiny
// sweep whose detections follow from the head's size in pixels and the VictimSensor's
// range, and the same CSV bytes whatever the number of workers.

#include "run/range_sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "common/file_io.h"
#include "common/option_error.h"
#include "common/yaml_reader.h"
#include "tests/test_support.h"

namespace mjr::run {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The message of the YamlError that parsing `text` (as "sweep.yaml") throws.
std::string ParseError(const std::string& text) {
  try {
    ParseRangeSweepConfig(text, "sweep.yaml");
  } catch (const YamlError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RangeSweepConfigTest, DefaultsAreValid) {
  const RangeSweepConfig c = ParseRangeSweepConfig("{}", "sweep.yaml");
  EXPECT_NO_THROW(c.Validate());
  // 15 m to 1 m in 0.25 m steps: 56 steps, 57 stops, both ends included.
  const std::vector<double> d = c.distances.Values();
  ASSERT_EQ(d.size(), 57u);
  EXPECT_DOUBLE_EQ(d.front(), 15);
  EXPECT_DOUBLE_EQ(d.back(), 1);
  // The shipped face cascades only, with their shipped detect parameters.
  ASSERT_EQ(c.vision.cascades.size(), 4u);
  for (const auto& cascade : c.vision.cascades) EXPECT_EQ(cascade.cls.rfind("face_", 0), 0u);
  EXPECT_EQ(c.vision.DetectFor(0).min_size.width, 20);
  EXPECT_EQ(c.JobCount(), 3u);
}

TEST(RangeSweepConfigTest, UnknownKeyFailsAtItsLine) {
  const std::string e = ParseError("worlds: [rubble]\nbogus: 1\n");
  EXPECT_THAT(e, HasSubstr("sweep.yaml:2:1:")) << e;
  EXPECT_THAT(e, HasSubstr("bogus")) << e;
}

TEST(RangeSweepConfigTest, BadStepFailsAtItsValue) {
  const std::string e = ParseError("seed: 3\ndistances: {from_m: 15, to_m: 1, step_m: 0}\n");
  EXPECT_THAT(e, HasSubstr("sweep.yaml:2:")) << e;
  EXPECT_THAT(e, HasSubstr("step_m")) << e;
  EXPECT_THAT(e, HasSubstr("(value '0')")) << e;
}

TEST(RangeSweepConfigTest, FromBelowToFails) {
  const std::string e = ParseError("distances:\n  from_m: 1\n  to_m: 15\n");
  EXPECT_THAT(e, HasSubstr("sweep.yaml:2:11:")) << e;
  EXPECT_THAT(e, HasSubstr("from_m: must be above to_m")) << e;
}

TEST(RangeSweepConfigTest, BadNamesAndValuesFail) {
  EXPECT_THAT(ParseError("worlds: [rubble, atlantis]\n"),
              HasSubstr("sweep.yaml:1:18: worlds: unknown name"));
  EXPECT_THAT(ParseError("postures: [standing, standing]\n"), HasSubstr("postures: repeated"));
  EXPECT_THAT(ParseError("lightings: [dusk]\n"), HasSubstr("lightings: unknown name"));
  EXPECT_THAT(ParseError("approach_deg: [0, 270]\n"), HasSubstr("sweep.yaml:1:19:"));
  EXPECT_THAT(ParseError("resolutions: [[400, 300], [8, 6]]\n"), HasSubstr("sweep.yaml:1:28:"));
  EXPECT_THAT(ParseError("vision: {every_n: 3}\n"), HasSubstr("every_n does not apply"));
  EXPECT_THAT(ParseError("victim_sensor: {range_m: -1}\n"), HasSubstr("range_m"));
  EXPECT_THAT(ParseError("camera: {height_m: 0.5, zoom: 2}\n"), HasSubstr("zoom"));
}

TEST(RangeSweepConfigTest, ValidateNamesTheBadValueInCode) {
  RangeSweepConfig c;
  c.distances.to_m = 20;
  EXPECT_THROW(c.Validate(), OptionError);
  c = RangeSweepConfig();
  c.worlds = {"atlantis"};
  EXPECT_THROW(c.Validate(), OptionError);
  EXPECT_THROW(RunRangeSweep(RangeSweepConfig(), 0), std::invalid_argument);
}

TEST(RangeSweepConfigTest, EveryShippedConfigLoads) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MJRESCUE_SOURCE_DIR) / "scenes" /
                                              "range_sweeps")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(LoadRangeSweepConfig(e.path()));
    ++files;
  }
  EXPECT_GE(files, 1);
}

// A standing victim in the rubble field, seen face on and from behind, from 15 m and 2 m at
// 400 × 300 only.
RangeSweepConfig TinySweep() {
  RangeSweepConfig c;
  c.seed = 1;
  c.worlds = {"rubble"};
  c.postures = {"standing"};
  c.approach_deg = {0, 180};
  c.distances = {15, 2, 13};
  c.resolutions = {{400, 300}};
  return c;
}

TEST(RangeSweepTest, TinySweepDetectsNearAndNotFar) {
  const RangeSweepResult r = RunRangeSweep(TinySweep(), 2);
  ASSERT_EQ(r.jobs.size(), 2u);
  ASSERT_EQ(r.rows.size(), 4u);  // job-major, farthest stop first
  for (const SweepRow& row : r.rows) {
    SCOPED_TRACE("job " + std::to_string(row.job) + " at " + std::to_string(row.distance_m));
    ASSERT_TRUE(row.in_view);
    ASSERT_EQ(row.vision.size(), 1u);
  }
  // Job 0 sees the face, job 1 the back of the head (which the cascades may or may not take
  // for a face: the sweep counts any face detection on the head).
  const SweepRow& far = r.rows[0];
  const SweepRow& near = r.rows[1];
  const SweepRow& behind_near = r.rows[3];
  EXPECT_DOUBLE_EQ(far.distance_m, 15);
  EXPECT_DOUBLE_EQ(near.distance_m, 2);
  // The head is 2 × 0.045 × 1.75 = 0.16 m wide (scenes/victim.cc: radii per metre of height).
  // At 400 pixels and 45° horizontally f = 200 / tan(22.5°) = 483 px, so at 15 m (15.05 m
  // from the camera at 0.5 m to the head at 1.67 m) it spans 0.16 × 483 / 15.05 ≈ 5 px, one
  // more where the box rounds outwards: far below the 20-pixel smallest window, and no
  // cascade finds it. At 2 m (2.3 m) it spans ≈ 33 px and the frontal cascade does.
  EXPECT_NEAR(far.vision[0].head_w_px, 5.5, 1.5);
  EXPECT_NEAR(near.vision[0].head_w_px, 33, 3);
  EXPECT_FALSE(far.vision[0].detected);
  EXPECT_TRUE(near.vision[0].detected);
  // The VictimSensor's rays reach 6 m: the victim at 2 m (face on or not), not at 15 m.
  EXPECT_TRUE(near.victim_sensor_detected);
  EXPECT_TRUE(behind_near.victim_sensor_detected);
  EXPECT_FALSE(far.victim_sensor_detected);
  EXPECT_FALSE(r.rows[2].victim_sensor_detected);
  // The approach line leaves the victim at the job's angle from its facing.
  EXPECT_NEAR(r.placements[0].approach_heading_deg, r.placements[0].facing_deg, 1e-6);
  EXPECT_NEAR(std::abs(std::remainder(
                  r.placements[1].approach_heading_deg - r.placements[1].facing_deg, 360.0)),
              180, 1e-6);

  const std::vector<DetectionCurve> curves = DetectionCurves(r);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].sensor, "vision_400x300");
  EXPECT_EQ(curves[1].sensor, "victim_sensor");
  ASSERT_TRUE(curves[1].max_range_m.has_value());
  EXPECT_DOUBLE_EQ(*curves[1].max_range_m, 2);  // both jobs detected at 2 m
  ASSERT_TRUE(curves[0].p[0].has_value());
  EXPECT_DOUBLE_EQ(*curves[0].p[0], 0);  // at 15 m in both jobs

  // The outputs, all four, and a chart of the promised size.
  testing::TempDir dir;
  WriteRangeSweep(dir.path() / "out", r);
  for (const char* f : {"range_sweep.csv", "range_sweep.json", "range_sweep.md"})
    EXPECT_TRUE(fs::is_regular_file(dir.path() / "out" / f)) << f;
  const cv::Mat png = cv::imread((dir.path() / "out" / "range_sweep.png").string());
  EXPECT_EQ(png.cols, 1400);
  EXPECT_EQ(png.rows, 600);

  // The same rows, to the byte, with one worker.
  const RangeSweepResult one = RunRangeSweep(TinySweep(), 1);
  EXPECT_EQ(RangeSweepCsv(one), RangeSweepCsv(r));
  EXPECT_EQ(RangeSweepCsv(one), ReadFileBytes(dir.path() / "out" / "range_sweep.csv"));
}

}  // namespace
}  // namespace mjr::run
