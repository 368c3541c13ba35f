// `mjrescue run` end to end: outputs, determinism, error messages, clean interruption.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "tests/test_support.h"

namespace mjr {
namespace {

const std::string kScenarios = std::string(MJRESCUE_SOURCE_DIR) + "/scenes/scenarios/";

std::vector<nlohmann::json> Lines(const std::filesystem::path& p) {
  std::vector<nlohmann::json> out;
  std::istringstream in(testing::ReadFile(p));
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(RunCommandTest, CollisionScenarioWritesLogAndSummary) {
  testing::TempDir dir;
  const auto r = testing::RunMjrescue("run " + kScenarios + "car_park_collision.yaml --out " +
                                      (dir / "out").string() + " --no-render --duration 30");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(testing::ReadFile(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["simulated_s"], 30.0);
  ASSERT_EQ(summary["collisions"].size(), 1u);
  EXPECT_EQ(summary["collisions"][0]["robot"], "c1");
  EXPECT_TRUE(summary["robots"][0]["stopped_by_collision"].get<bool>());
  const auto lines = Lines(dir / "out" / "log.jsonl");
  EXPECT_EQ(lines.size(), summary["log_lines"].get<size_t>());
  EXPECT_EQ(lines.front()["type"], "header");
  EXPECT_EQ(lines.back()["type"], "end");
  int poses = 0, odometry = 0, collisions = 0;
  for (const auto& j : lines) {
    poses += j["type"] == "pose";
    odometry += j["type"] == "sensor" && j["kind"] == "odometry";
    collisions += j["type"] == "event" && j["event"] == "collision";
  }
  EXPECT_EQ(poses, 301);  // 10 Hz over 30 s, from t = 0
  EXPECT_EQ(odometry, 301);
  EXPECT_EQ(collisions, 1);
}

TEST(RunCommandTest, SameScenarioAndSeedGiveIdenticalLogBytes) {
  testing::TempDir dir;
  for (const char* name : {"a", "b"}) {
    const auto r =
        testing::RunMjrescue("run " + kScenarios + "outdoor_two_robots.yaml --out " +
                             (dir / name).string() + " --no-render --duration 8 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string a = testing::ReadFile(dir / "a" / "log.jsonl");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, testing::ReadFile(dir / "b" / "log.jsonl"));
}

TEST(RunCommandTest, MalformedRobotsFailWithFileAndLineAndNoOutput) {
  testing::TempDir dir;
  const auto yaml = dir / "bad.yaml";
  {
    std::ofstream f(yaml);
    f << "world: office\nseed: 1\nrobots:\n  - name: r1\n    start: {x: 0, y: 0}\n"
         "    path:\n      waypoints:\n        - {x: 2, y: 0, speed_mps: -1}\n";
  }
  const auto r = testing::RunMjrescue("run " + yaml.string() + " --out " + (dir / "out").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(yaml.string() + ":8:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("speed_mps"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'-1'"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(RunCommandTest, AnUnknownCorruptionFailsWithFileAndLineAndNoOutput) {
  testing::TempDir dir;
  const auto yaml = dir / "dusty.yaml";
  {
    std::ofstream f(yaml);
    f << "world: office\nseed: 1\nrobots:\n  - name: r1\n    start: {x: 0, y: 0}\n"
         "corruptions:\n  - {name: depth_haze, visibility_m: 15}\n  - {name: dust_storm, "
         "severity: 2}\n";
  }
  const auto r = testing::RunMjrescue("run " + yaml.string() + " --out " + (dir / "out").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(yaml.string() + ":8:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dust_storm"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(RunCommandTest, InterruptStopsCleanlyWithAValidLog) {
  testing::TempDir dir;
  const std::string out = (dir / "out").string();
  const auto r = testing::RunShell(std::string("'") + MJRESCUE_BIN + "' run " + kScenarios +
                                   "outdoor_two_robots.yaml --out " + out +
                                   " --no-render --quiet > /dev/null & p=$!; "
                                   "while [ ! -s " +
                                   out +
                                   "/log.jsonl.partial ]; do sleep 0.1; done; sleep 1; "
                                   "kill -INT $p; wait $p; echo rc=$?");
  EXPECT_NE(r.output.find("rc=130"), std::string::npos) << r.output;
  // An interrupted run's log is whole, under its final name.
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "log.jsonl.partial"));
  const auto lines = Lines(dir / "out" / "log.jsonl");  // every line parses
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines.back()["type"], "end");
  EXPECT_TRUE(lines.back()["interrupted"].get<bool>());
  const auto summary = nlohmann::json::parse(testing::ReadFile(dir / "out" / "summary.json"));
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  EXPECT_LT(summary["simulated_s"].get<double>(), 1200);
}

// The office patrol with its `expectations` (the file's last section) replaced, run without
// cameras for 20 s.
std::filesystem::path PatrolWith(const std::filesystem::path& dir, const std::string& expectations) {
  const auto yaml = dir / "patrol.yaml";
  std::string text = testing::ReadFile(kScenarios + "office_patrol.yaml");
  text = text.substr(0, text.find("\nexpectations:") + 1);
  std::ofstream f(yaml);
  f << text << "expectations:\n" << expectations;
  return yaml;
}

testing::CommandResult RunPatrol(const std::filesystem::path& dir, const std::string& expectations) {
  return testing::RunMjrescue("run " + PatrolWith(dir, expectations).string() + " --out " +
                              (dir / "out").string() + " --no-render --duration 20 --quiet --junit " +
                              (dir / "junit.xml").string());
}

TEST(RunCommandTest, ExpectationsThatHoldExitZeroAndWriteJunit) {
  testing::TempDir dir;
  const auto r = RunPatrol(dir.path(), "  victims_found: {victim_sensor: 0}\n  collisions: 0\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("pass victims_found (victim_sensor) >= 0: measured "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("pass collisions <= 0: measured 0, expected at most 0"), std::string::npos);
  EXPECT_NE(r.output.find("all 2 expectations hold"), std::string::npos);
  EXPECT_NE(r.output.find("report: " + (dir / "out" / "report.html").string()), std::string::npos);
  const std::string junit = testing::ReadFile(dir / "junit.xml");
  EXPECT_NE(junit.find("tests=\"2\" failures=\"0\""), std::string::npos) << junit;
  const auto summary = nlohmann::json::parse(testing::ReadFile(dir / "out" / "summary.json"));
  ASSERT_EQ(summary["expectations"].size(), 2u);
  EXPECT_TRUE(summary["expectations"][1]["passed"].get<bool>());
  EXPECT_NE(testing::ReadFile(dir / "out" / "report.html").find("PASS: all 2 expectations hold"),
            std::string::npos);
}

TEST(RunCommandTest, AFailedExpectationExitsThreeWithTheMeasuredValue) {
  testing::TempDir dir;
  // 3 victims in the office: the VictimSensor cannot find 50; vision does not run unrendered.
  const auto r = RunPatrol(dir.path(), "  victims_found: {victim_sensor: 50, vision: 1}\n  collisions: 0\n");
  ASSERT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("FAIL victims_found (victim_sensor) >= 50: measured "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(", expected at least 50"), std::string::npos);
  EXPECT_NE(r.output.find("FAIL victims_found (vision) >= 1: not measured: vision not mounted"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 of 3 expectations fail"), std::string::npos);
  const std::string junit = testing::ReadFile(dir / "junit.xml");
  EXPECT_NE(junit.find("tests=\"3\" failures=\"2\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("<failure type=\"expectation\" message=\"measured "), std::string::npos);
  EXPECT_NE(testing::ReadFile(dir / "out" / "report.md").find("**FAIL: 2 of 3 expectations fail**"),
            std::string::npos);
}

TEST(RunCommandTest, AnUnknownExpectationFailsBeforeTheRun) {
  testing::TempDir dir;
  const auto r = RunPatrol(dir.path(), "  victims_find: 2\n");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string where = (dir / "patrol.yaml").string() + ":";
  EXPECT_NE(r.output.find(where), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("victims_find"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  EXPECT_FALSE(std::filesystem::exists(dir / "junit.xml"));
}

}  // namespace
}  // namespace mjr
