#include "run/visibility_sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "tests/test_support.h"

namespace mjr::run {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(VisibilitySweepTest, ParsesVisibilitiesAndNamesThem) {
  const std::vector<double> v = ParseVisibilities("inf,30,7.5");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_TRUE(std::isinf(v[0]));
  EXPECT_EQ(v[1], 30);
  EXPECT_EQ(VisibilityName(v[0]), "inf");
  EXPECT_EQ(VisibilityName(v[2]), "7.5");
  for (const char* bad : {"", "inf,0", "15,-4", "fog", "15,,8", "8,8", "nan"}) {
    EXPECT_THROW(ParseVisibilities(bad), std::invalid_argument) << bad;
  }
  try {
    ParseVisibilities("inf,30,thick");
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'thick' is not inf or a visibility above 0 m"));
  }
}

// A run folder with the two files the sweep reads.
void FakeRun(const fs::path& dir, int vision_found, double vision_range, int vs_found) {
  fs::create_directories(dir);
  nlohmann::json vision = {{"total", 4}, {"found", vision_found}, {"false_reports", 1}};
  if (vision_found > 0) {
    vision["median_range_m"] = vision_range;
    vision["median_error_m"] = 0.25;
  }
  const nlohmann::json cmp = {
      {"totals",
       {{"vision", {{"victims", vision}}},
        {"victim_sensor",
         {{"victims",
           {{"total", 4}, {"found", vs_found}, {"false_reports", 0}, {"median_range_m", 4.5},
            {"median_error_m", 0.05}}}}}}}};
  std::ofstream(dir / "comparison.json") << cmp.dump();
  std::ofstream(dir / "summary.json") << R"({"real_time_factor": 1.25})";
}

TEST(VisibilitySweepTest, TablesHoldWhatTheRunsFound) {
  testing::TempDir tmp;
  FakeRun(tmp / "vis_inf", 3, 6.5, 4);
  FakeRun(tmp / "vis_8", 0, 0, 4);
  const std::vector<VisibilityPoint> points = {
      ReadVisibilityPoint(tmp / "vis_inf", kClearVisibility), ReadVisibilityPoint(tmp / "vis_8", 8)};
  EXPECT_EQ(points[0].vision.found, 3);
  EXPECT_EQ(points[0].vision.median_range_m, 6.5);
  EXPECT_FALSE(points[1].vision.median_range_m);  // nothing found: no range
  EXPECT_EQ(points[1].victim_sensor.found, 4);
  EXPECT_EQ(points[1].real_time_factor, 1.25);
  WriteVisibilitySweep(tmp / "out", "s.yaml", points);
  EXPECT_EQ(testing::ReadFile(tmp / "out" / "visibility.csv"),
            "visibility_m,sensor,found,total,false_reports,median_range_m,median_error_m\n"
            "inf,vision,3,4,1,6.500,0.250\n"
            "inf,victim_sensor,4,4,0,4.500,0.050\n"
            "8,vision,0,4,1,,\n"
            "8,victim_sensor,4,4,0,4.500,0.050\n");
  const std::string md = testing::ReadFile(tmp / "out" / "visibility.md");
  EXPECT_THAT(md, HasSubstr("| clear | 3 of 4 | 6.500 | 0.250 | 1 | 4 of 4 | 4.500 | 0.050 | 0 | 1.25× |"));
  EXPECT_THAT(md, HasSubstr("| 8 m | 0 of 4 | — | — | 1 |"));
  const auto j = nlohmann::json::parse(testing::ReadFile(tmp / "out" / "visibility.json"));
  EXPECT_EQ(j["points"][0]["visibility_m"], "inf");
  EXPECT_EQ(j["points"][1]["visibility_m"], 8);
  EXPECT_TRUE(j["points"][1]["vision"]["median_range_m"].is_null());
  EXPECT_GT(fs::file_size(tmp / "out" / "visibility.png"), 1000u);
  // A run folder without its comparison is named.
  try {
    ReadVisibilityPoint(tmp / "vis_4", 4);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("vis_4/comparison.json: cannot read: no such file"));
  }
}

TEST(VisibilitySweepTest, HazeBlindsTheCamerasOnlyAndFinishedRunsAreKept) {
  testing::TempDir tmp;
  // The office patrol for 3 s with the frontal-face cascade: clear air, and haze of 0.5 m
  // visibility, through which no face farther than a metre keeps 0.04 % of its contrast.
  // Its vision sensor looks for frontal faces only; its expectations, set for 180 s, stay
  // (a run they fail still counts).
  YAML::Node patrol =
      YAML::LoadFile((fs::path(MJRESCUE_SOURCE_DIR) / "scenes" / "scenarios" / "office_patrol.yaml").string());
  patrol["sensors"]["vision"] = YAML::Load("{cascades: [face_frontal]}");
  YAML::Emitter yaml;
  yaml << patrol;
  std::ofstream(tmp / "patrol.yaml") << yaml.c_str() << "\n";
  const std::string cmd = "visibility-sweep '" + (tmp / "patrol.yaml").string() + "' --out '" +
                          (tmp / "sweep").string() +
                          "' --visibilities inf,0.5 --duration 3 --workers 2 --quiet";
  const auto r = testing::RunMjrescue(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("2 visibilities: inf vision"));
  // Each run's log says what its cameras saw through; the clear one has no corruption.
  std::ifstream clear_log(tmp / "sweep" / "vis_inf" / "log.jsonl"), hazy_log(tmp / "sweep" / "vis_0.5" / "log.jsonl");
  std::string clear_header, hazy_header;
  std::getline(clear_log, clear_header);
  std::getline(hazy_log, hazy_header);
  EXPECT_EQ(clear_header.find("corruptions"), std::string::npos);
  EXPECT_THAT(hazy_header, HasSubstr(R"("corruptions":[{"name":"depth_haze","visibility_m":0.5)"));
  // The VictimSensor's reports do not depend on the haze: same poses, same rays.
  auto reports = [&](const fs::path& log) {
    std::ifstream f(log);
    std::string line, out;
    while (std::getline(f, line)) {
      if (line.find(R"("kind":"victim_sensor")") != std::string::npos) out += line + "\n";
    }
    return out;
  };
  EXPECT_EQ(reports(tmp / "sweep" / "vis_inf" / "log.jsonl"),
            reports(tmp / "sweep" / "vis_0.5" / "log.jsonl"));
  const std::string csv = testing::ReadFile(tmp / "sweep" / "visibility.csv");
  EXPECT_THAT(csv, HasSubstr("\n0.5,vision,0,"));
  // Run again: both runs are kept (not rerun), and the tables come out the same.
  const auto log_time = fs::last_write_time(tmp / "sweep" / "vis_inf" / "log.jsonl");
  const auto again = testing::RunMjrescue(cmd);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(fs::last_write_time(tmp / "sweep" / "vis_inf" / "log.jsonl"), log_time);
  EXPECT_EQ(testing::ReadFile(tmp / "sweep" / "visibility.csv"), csv);
  // A bad visibility fails before anything runs.
  const auto bad = testing::RunMjrescue("visibility-sweep '" + (tmp / "patrol.yaml").string() +
                                        "' --out '" + (tmp / "bad").string() +
                                        "' --visibilities 15,-1");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.output, HasSubstr("'-1' is not inf or a visibility above 0 m"));
  EXPECT_FALSE(fs::exists(tmp / "bad"));
}

}  // namespace
}  // namespace mjr::run
