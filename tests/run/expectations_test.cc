// A scenario's expectations: parsing with file:line errors, resolving sensors, checking
// against a summary written by hand, and the JUnit XML.

#include "run/expectations.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mjr::run {
namespace {

struct Parsed {
  YamlReader reader{"s.yaml", [](const std::string& m) { throw std::invalid_argument(m); }};
  YAML::Node root;
  Expectations e;
  explicit Parsed(const std::string& text, const std::set<std::string>& mounted = {"vision", "victim_sensor"}) {
    root = reader.Parse(text);
    e = Expectations::FromYaml(reader, root["expectations"]);
    e.ResolveSensors(reader, mounted);
  }
};

std::string ErrorOf(const std::string& text, const std::set<std::string>& mounted = {"vision", "victim_sensor"}) {
  try {
    Parsed p(text, mounted);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// A summary as the run writes it: vision found 2 victims at a median range of 5 m with a
// median error of 0.3 m and 1 false plant; the VictimSensor found 3 at 4 m, error 0.1 m.
nlohmann::ordered_json Summary() {
  return nlohmann::ordered_json::parse(R"({
    "real_time_factor": 1.5,
    "collisions": [{"t": 3.0, "robot": "r1"}],
    "objects": {
      "vision": {
        "victims": {"total": 3, "found": 2, "false_reports": 0, "median_range_m": 5.0, "median_error_m": 0.3},
        "plants": {"total": 2, "found": 0, "false_reports": 1, "median_range_m": 0, "median_error_m": 0}
      },
      "victim_sensor": {
        "victims": {"total": 3, "found": 3, "false_reports": 2, "median_range_m": 4.0, "median_error_m": 0.1}
      }
    }})");
}

TEST(ExpectationsTest, ReadsEveryKindOfKey) {
  Parsed p(
      "expectations:\n"
      "  victims_found: {vision: 2, victim_sensor: 3}\n"
      "  median_error_m: {vision: 0.5}\n"
      "  range_ratio: 0.8\n"
      "  collisions: 0\n");
  ASSERT_EQ(p.e.items().size(), 5u);
  EXPECT_EQ(p.e.items()[0].Label(), "victims_found (vision) >= 2");
  EXPECT_EQ(p.e.items()[1].Label(), "victims_found (victim_sensor) >= 3");
  EXPECT_EQ(p.e.items()[2].Label(), "median_error_m (vision) <= 0.5");
  EXPECT_EQ(p.e.items()[3].Label(), "range_ratio >= 0.8");
  EXPECT_EQ(p.e.items()[4].Label(), "collisions <= 0");
  EXPECT_EQ(p.e.items()[2].where, "s.yaml:3:28");
}

TEST(ExpectationsTest, OneNumberMeansEveryVictimSensorMounted) {
  Parsed both("expectations: {victims_found: 1}\n");
  ASSERT_EQ(both.e.items().size(), 2u);
  EXPECT_EQ(both.e.items()[0].sensor, "vision");
  EXPECT_EQ(both.e.items()[1].sensor, "victim_sensor");
  Parsed one("expectations: {victims_found: 1}\n", {"laser", "victim_sensor"});
  ASSERT_EQ(one.e.items().size(), 1u);
  EXPECT_EQ(one.e.items()[0].sensor, "victim_sensor");
}

TEST(ExpectationsTest, BadEntriesFailAtTheirLine) {
  EXPECT_NE(ErrorOf("expectations:\n  victim_found: 2\n").find("s.yaml:2:3"), std::string::npos);
  EXPECT_NE(ErrorOf("expectations:\n  victim_found: 2\n").find("victim_found"), std::string::npos);
  EXPECT_NE(ErrorOf("expectations:\n  victims_found: {camera: 2}\n").find("s.yaml:2:"), std::string::npos);
  EXPECT_NE(ErrorOf("expectations:\n  victims_found: 1.5\n").find("whole number"), std::string::npos);
  EXPECT_NE(ErrorOf("expectations:\n  collisions: -1\n").find("at least 0"), std::string::npos);
  EXPECT_NE(ErrorOf("expectations:\n  range_ratio: lots\n").find("'lots'"), std::string::npos);
  EXPECT_NE(ErrorOf("expectations:\n  range_ratio: {vision: 1}\n").find("must be a number"),
            std::string::npos);
  // A sensor the scenario does not mount.
  const std::string e = ErrorOf("expectations:\n  median_error_m: {vision: 1}\n", {"victim_sensor"});
  EXPECT_NE(e.find("s.yaml:2:28"), std::string::npos) << e;
  EXPECT_NE(e.find("no robot of the scenario mounts the vision sensor"), std::string::npos) << e;
  EXPECT_NE(ErrorOf("expectations: {range_ratio: 1}\n", {"vision"}).find("victim_sensor"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("expectations: {}\n"), "");
}

TEST(ExpectationsTest, ChecksEachBoundAgainstTheSummary) {
  Parsed p(
      "expectations:\n"
      "  victims_found: {vision: 2, victim_sensor: 4}\n"  // 2 >= 2 holds, 3 >= 4 fails
      "  median_error_m: {vision: 0.25}\n"                // 0.3 <= 0.25 fails
      "  false_reports: {vision: 1, victim_sensor: 2}\n"  // 0 + 1 <= 1, 2 <= 2 hold
      "  range_ratio: 1.25\n"                             // 5 / 4 = 1.25 holds
      "  real_time_factor: 2\n"                           // 1.5 >= 2 fails
      "  collisions: 0\n");                               // 1 <= 0 fails
  const auto r = p.e.Check(Summary());
  ASSERT_EQ(r.size(), 8u);
  const bool expected[] = {true, false, false, true, true, true, false, false};
  const double measured[] = {2, 3, 0.3, 1, 2, 1.25, 1.5, 1};
  for (size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ(r[i].passed, expected[i]) << r[i].expectation.Label();
    ASSERT_TRUE(r[i].measured.has_value());
    EXPECT_DOUBLE_EQ(*r[i].measured, measured[i]) << r[i].expectation.Label();
  }
  EXPECT_EQ(r[1].detail, "measured 3, expected at least 4");
  EXPECT_FALSE(AllPassed(r));
}

TEST(ExpectationsTest, WhatCannotBeMeasuredFails) {
  Parsed p("expectations:\n  chairs_found: {vision: 0}\n  median_error_m: {vision: 9}\n");
  nlohmann::ordered_json s = Summary();
  s["objects"]["vision"]["victims"]["found"] = 0;
  auto r = p.e.Check(s);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[0].passed);  // no chairs section: found none, and 0 >= 0
  EXPECT_FALSE(r[1].passed);
  EXPECT_FALSE(r[1].measured.has_value());
  EXPECT_NE(r[1].detail.find("not measured: no victim found"), std::string::npos);
  // A run without vision (rendering off): not measured.
  s["objects"].erase("vision");
  r = p.e.Check(s);
  EXPECT_FALSE(r[0].passed);
  EXPECT_NE(r[0].detail.find("vision not mounted in this run"), std::string::npos);
}

TEST(ExpectationsTest, JunitHasATestcasePerExpectationAndTheFailuresMeasuredValue) {
  Parsed p("expectations:\n  victims_found: {victim_sensor: 4}\n  collisions: 1\n");
  const std::string x = JunitXml("a<b>.yaml", p.e.Check(Summary()), 12.5);
  EXPECT_EQ(x.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0), 0u);
  EXPECT_NE(x.find("<testsuites name=\"mjrescue\" tests=\"2\" failures=\"1\""), std::string::npos) << x;
  EXPECT_NE(x.find("<testsuite name=\"a&lt;b&gt;.yaml\" tests=\"2\" failures=\"1\""), std::string::npos);
  EXPECT_NE(x.find("name=\"victims_found (victim_sensor) &gt;= 4\""), std::string::npos);
  EXPECT_NE(x.find("<failure type=\"expectation\" message=\"measured 3, expected at least 4\">"),
            std::string::npos) << x;
  EXPECT_NE(x.find("name=\"collisions &lt;= 1\" time=\"0\"/>"), std::string::npos) << x;
  size_t cases = 0;
  for (size_t at = x.find("<testcase"); at != std::string::npos; at = x.find("<testcase", at + 1)) ++cases;
  EXPECT_EQ(cases, 2u);
  EXPECT_EQ(XmlEscape("<&>\"'"), "&lt;&amp;&gt;&quot;&apos;");
}

}  // namespace
}  // namespace mjr::run
