// The run report: self-contained HTML (every image inline, nothing fetched), the Markdown
// twin, the verdict from the expectations, a thumbnail per confirmed track.

#include "run/report.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/png.h"

namespace mjr::run {
namespace {

size_t Count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

std::string SmallPng(int shade) { return EncodePng(cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(shade))); }

ReportInputs Inputs() {
  ReportInputs in;
  in.description = "Two victims & a chair";
  in.summary = nlohmann::ordered_json::parse(R"({
    "scenario": "s.yaml", "world": "office", "seed": 7, "render": true, "duration_s": 20,
    "simulated_s": 20, "interrupted": false, "wall_s": 10, "real_time_factor": 2,
    "collisions": [], "robots": [{"name": "r1", "distance_m": 4.5, "waypoints_reached": 2}],
    "sensors": {"r1/camera": {"updates": 200, "outputs": 200, "wall_s": 6, "share_of_wall": 0.6}},
    "objects": {"vision": {"victims": {"total": 2, "in_view": 2, "found": 1, "found_in_view": 1,
                                       "false_reports": 1, "median_range_m": 4, "median_error_m": 0.2}},
                "victim_sensor": {"victims": {"total": 2, "in_view": 2, "found": 2, "found_in_view": 2,
                                              "false_reports": 0, "median_range_m": 3, "median_error_m": 0.1}}},
    "expectations": [
      {"name": "victims_found", "sensor": "vision", "bound": "at_least", "value": 2, "measured": 1,
       "passed": false, "detail": "measured 1, expected at least 2"},
      {"name": "collisions", "bound": "at_most", "value": 0, "measured": 0, "passed": true,
       "detail": "measured 0, expected at most 0"}]})");
  in.objects = nlohmann::ordered_json::parse(R"({
    "vision": {"objects": [{"name": "victim:a", "found": true, "track": 1},
                           {"name": "victim:b", "found": false}],
               "false_tracks": [2], "duplicate_tracks": [],
               "tracks": [{"id": 1, "confirmed": true, "confirmed_t": 3.5, "best": {"class": "face_frontal"},
                           "crop": "crops/vision_1.png"},
                          {"id": 2, "confirmed": true, "confirmed_t": 9, "best": {"class": "plant"},
                           "crop": "crops/vision_2.png"},
                          {"id": 3, "confirmed": false, "crop": "crops/vision_3.png"}]},
    "victim_sensor": {"objects": [], "false_tracks": [], "duplicate_tracks": [],
                      "tracks": [{"id": 1, "confirmed": true, "confirmed_t": 2, "crop": "crops/victim_sensor_1.png"}]},
    "comparison": [
      {"victim": "victim:a", "in_view_frames": 10, "vision": {"found": true, "range_m": 4, "error_m": 0.2},
       "victim_sensor": {"found": true, "range_m": 3, "error_m": 0.1}},
      {"victim": "victim:b", "in_view_frames": 5, "vision": {"found": false},
       "victim_sensor": {"found": true, "range_m": 3, "error_m": 0.1}}]})");
  in.map_png = SmallPng(100);
  in.crops = {{"vision_1.png", SmallPng(10)}, {"vision_2.png", SmallPng(20)},
              {"vision_3.png", SmallPng(30)}, {"victim_sensor_1.png", SmallPng(40)}};
  in.wall_by_sim = {{0, 0}, {10, 4}, {20, 10}};
  return in;
}

TEST(ReportTest, Base64MatchesRfc4648) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(ReportTest, HtmlIsSelfContained) {
  const ReportFiles r = MakeReport(Inputs());
  const std::string& h = r.html;
  EXPECT_EQ(h.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(Count(h, "http:"), 0u);
  EXPECT_EQ(Count(h, "https:"), 0u);
  EXPECT_EQ(Count(h, "<script"), 0u);
  EXPECT_EQ(Count(h, "<link"), 0u);
  // Map, range plot, timing plot and three confirmed crops (track 3 was never confirmed).
  EXPECT_EQ(Count(h, "<img"), 6u);
  EXPECT_EQ(Count(h, "src=\"data:image/png;base64,"), 6u);
  EXPECT_NE(h.find(Base64(Inputs().map_png)), std::string::npos);
  EXPECT_EQ(h.find(Base64(SmallPng(30))), std::string::npos);
  EXPECT_NE(h.find("Two victims &amp; a chair"), std::string::npos);
}

TEST(ReportTest, VerdictAndTablesFollowTheSummary) {
  ReportInputs in = Inputs();
  ReportFiles r = MakeReport(in);
  EXPECT_NE(r.html.find("<p class=\"fail\">FAIL: 1 of 2 expectations fail</p>"), std::string::npos);
  EXPECT_NE(r.markdown.find("**FAIL: 1 of 2 expectations fail**"), std::string::npos);
  EXPECT_NE(r.markdown.find("| victims_found | vision | ≥ 2 | 1 | FAIL |"), std::string::npos) << r.markdown;
  EXPECT_NE(r.markdown.find("| victim:b | 5 | — | — | 3.0 m | 0.10 m |"), std::string::npos) << r.markdown;
  EXPECT_NE(r.markdown.find("| vision | victims | 1 of 2 | 1 of 2 | 1 | 4.0 m | 0.20 m |"),
            std::string::npos);
  // Thumbnails: what each confirmed track is.
  EXPECT_NE(r.markdown.find("| ![track 1](crops/vision_1.png) | 1 | face_frontal | 3.5 s | victim:a |"),
            std::string::npos) << r.markdown;
  EXPECT_NE(r.markdown.find("| ![track 2](crops/vision_2.png) | 2 | plant | 9.0 s | false report |"),
            std::string::npos);
  EXPECT_NE(r.markdown.find("### vision: 2 confirmed"), std::string::npos);
  EXPECT_NE(r.markdown.find("### VictimSensor: 1 confirmed"), std::string::npos);
  EXPECT_NE(r.markdown.find("![map](map.png)"), std::string::npos);
  EXPECT_NE(r.markdown.find("![range plot](report_range.png)"), std::string::npos);

  in.summary["expectations"][0]["passed"] = true;
  r = MakeReport(in);
  EXPECT_NE(r.html.find("<p class=\"pass\">PASS: all 2 expectations hold</p>"), std::string::npos);
  in.summary["interrupted"] = true;
  EXPECT_NE(MakeReport(in).markdown.find("INTERRUPTED"), std::string::npos);
}

TEST(ReportTest, PlotsAreImagesOfTheirSize) {
  const ReportFiles r = MakeReport(Inputs());
  const cv::Mat range = cv::imdecode(cv::Mat(1, static_cast<int>(r.range_png.size()), CV_8U,
                                             const_cast<char*>(r.range_png.data())), cv::IMREAD_COLOR);
  const cv::Mat timing = cv::imdecode(cv::Mat(1, static_cast<int>(r.timing_png.size()), CV_8U,
                                              const_cast<char*>(r.timing_png.data())), cv::IMREAD_COLOR);
  EXPECT_EQ(range.size(), cv::Size(900, 420));
  EXPECT_EQ(timing.size(), cv::Size(1100, 420));
  // Not blank: the plots drew something on the white page.
  cv::Mat grey;
  cv::cvtColor(range, grey, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey < 200), 500);
  // Without a victim sensor there is no range plot and no comparison.
  ReportInputs none = Inputs();
  none.objects = nullptr;
  const ReportFiles n = MakeReport(none);
  EXPECT_TRUE(n.range_png.empty());
  EXPECT_EQ(n.markdown.find("Vision against"), std::string::npos);
}

}  // namespace
}  // namespace mjr::run
