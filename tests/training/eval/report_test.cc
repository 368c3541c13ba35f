// The eval report: the files of one report and of a comparison, metrics.json's keys and
// values, plots that decode to 800 × 600 and show every curve, identical bytes for the same
// input, the contact sheet's layout, and errors that name the path.

#include "training/eval/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tests/test_support.h"

namespace mjr::training {
namespace {

namespace fs = std::filesystem;
using mjr::testing::CountFiles;
using mjr::testing::ReadFile;
using mjr::testing::TempDir;
using ::testing::HasSubstr;

constexpr double kTol = 1e-12;

// The numbers of metrics_test's three-image set, typed in: 4 positives, 2 true, 3 false
// (1 on a painting), 1 ignored; a three-stage ROC; two distance bins.
CascadeReport Report(const std::string& name, double recall_scale = 1.0) {
  CascadeReport r;
  r.name = name;
  r.path = "runs/" + name + "/cascade.xml";
  r.cls = "face_frontal";
  r.detect.scale_factor = 1.1;
  r.detect.min_neighbors = 5;
  r.detect.min_size = {20, 20};
  r.summary.images = 3;
  r.summary.positives = 4;
  r.summary.true_positives = 2;
  r.summary.false_positives = 3;
  r.summary.ignored = 1;
  r.summary.painted_false = 1;
  r.summary.recall = 0.5 * recall_scale;
  r.summary.false_share = 0.6;
  r.summary.fppi = 1.0;
  r.summary.precision = 0.4;
  r.summary.ap50 = 34.0 / 101;
  r.ms_per_image = 12.5;
  r.roc = {{1, 0.9 * recall_scale, 4.0, 0.8},
           {2, 0.75 * recall_scale, 2.0, 0.7},
           {3, 0.5 * recall_scale, 1.0, 0.6}};
  r.by_distance = {{"0.0-2.0 m", 0, 2, 2, 2, 1.0}, {"2.0-4.0 m", 2, 4, 2, 0, 0.0}};
  r.by_size = {{"24.0-48.0 px", 24, 48, 4, 2, 0.5}};
  r.by_world = {{"house", 0, 0, 1, 1, 1.0}, {"office", 0, 0, 3, 1, 1.0 / 3}};
  r.by_lighting = {{"day", 0, 0, 4, 2, 0.5}};
  return r;
}

cv::Mat Solid(int w, int h, cv::Scalar bgr) { return cv::Mat(h, w, CV_8UC3, bgr); }

// Every regular file under `dir`, relative, with its bytes.
std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = ReadFile(e.path());
  }
  return out;
}

cv::Mat Decode(const std::string& bytes) {
  return cv::imdecode(std::vector<uchar>(bytes.begin(), bytes.end()), cv::IMREAD_UNCHANGED);
}

// Whether any pixel has exactly this BGR colour.
bool HasColour(const cv::Mat& bgr, cv::Vec3b c) {
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      if (bgr.at<cv::Vec3b>(y, x) == c) return true;
    }
  }
  return false;
}

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(ReportTest, OneReportWritesItsFiles) {
  TempDir tmp;
  const fs::path dir = tmp / "eval";  // missing: created
  WriteReport(dir, {Report("alt")}, {Solid(40, 20, {0, 0, 255})});
  const std::map<std::string, std::string> files = Files(dir);
  std::set<std::string> names;
  for (const auto& [name, bytes] : files) names.insert(name);
  EXPECT_EQ(names, (std::set<std::string>{"metrics.json", "metrics.md", "metrics.csv", "roc.csv",
                                          "roc.png", "recall_by_distance.png",
                                          "contact_sheet.png"}));  // no temporaries left

  // metrics.json: the keys in order, and the numbers.
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(files.at("metrics.json"));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys,
            (std::vector<std::string>{"class", "cascade", "detect", "images", "positives", "true_positives",
                                      "false_positives", "ignored", "painted_false", "recall",
                                      "false_share", "fppi", "precision", "ap50", "ms_per_image",
                                      "roc", "by_distance", "by_size", "by_world", "by_lighting"}));
  EXPECT_EQ(j["class"], "face_frontal");
  EXPECT_EQ(j["cascade"], "runs/alt/cascade.xml");
  EXPECT_EQ(j["detect"].dump(),
            R"({"scale_factor":1.1,"min_neighbors":5,"min_size":[20,20],"max_size":[0,0],)"
            R"("edge_pruning":false,"canny_low":50.0,"canny_high":150.0,"min_edge_density":0.05})");
  EXPECT_EQ(j["images"], 3);
  EXPECT_EQ(j["positives"], 4);
  EXPECT_EQ(j["true_positives"], 2);
  EXPECT_EQ(j["false_positives"], 3);
  EXPECT_EQ(j["ignored"], 1);
  EXPECT_EQ(j["painted_false"], 1);
  EXPECT_NEAR(j["recall"].get<double>(), 0.5, kTol);
  EXPECT_NEAR(j["false_share"].get<double>(), 0.6, kTol);
  EXPECT_NEAR(j["fppi"].get<double>(), 1.0, kTol);
  EXPECT_NEAR(j["precision"].get<double>(), 0.4, kTol);
  EXPECT_NEAR(j["ap50"].get<double>(), 34.0 / 101, kTol);
  EXPECT_NEAR(j["ms_per_image"].get<double>(), 12.5, kTol);
  ASSERT_EQ(j["roc"].size(), 3u);
  EXPECT_EQ(j["roc"][1].dump(), R"({"stages":2,"recall":0.75,"fppi":2.0,"false_share":0.7})");
  ASSERT_EQ(j["by_distance"].size(), 2u);
  EXPECT_EQ(j["by_distance"][1].dump(),
            R"({"label":"2.0-4.0 m","lo":2.0,"hi":4.0,"positives":2,"found":0,"recall":0.0})");
  EXPECT_EQ(j["by_world"][1]["label"], "office");
  EXPECT_EQ(j["by_size"].size(), 1u);
  EXPECT_EQ(j["by_lighting"][0]["found"], 2);

  // CSVs: a header and one row; a header and one line per ROC point.
  const std::string& csv = files.at("metrics.csv");
  EXPECT_EQ(Lines(csv), 2);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "cascade,class,images,positives,true_positives,false_positives,ignored,"
            "painted_false,recall,false_share,fppi,precision,ap50,ms_per_image");
  EXPECT_THAT(csv, HasSubstr("\nalt,face_frontal,3,4,2,3,1,1,0.5,0.6,1,0.4,0.336634,12.5\n"));
  EXPECT_EQ(files.at("roc.csv"),
            "stages,recall,fppi,false_share\n1,0.9,4,0.8\n2,0.75,2,0.7\n3,0.5,1,0.6\n");

  // metrics.md: recall 50.0 %, share false 60.0 %, FPPI 1.000, precision 0.400, AP50 0.337.
  const std::string& md = files.at("metrics.md");
  EXPECT_THAT(md,
              HasSubstr("| alt | face_frontal | 3 | 4 | 50.0 | 60.0 | 1.000 | 0.400 | 0.337 |"));
  EXPECT_THAT(md, HasSubstr("positives; detection: scale factor 1.1, 5 neighbours, windows "
                            "from 20 × 20 pixels to the image, no edge pruning.\n"));
  EXPECT_THAT(md, HasSubstr("## Recall by distance"));
  EXPECT_THAT(md, HasSubstr("| 2.0-4.0 m | 2 | 0 | 0.0 |"));
  EXPECT_THAT(md, HasSubstr("| office | 3 | 1 | 33.3 |"));

  // Plots: 800 × 600 colour images showing the curve (the first series colour, BGR).
  for (const char* png : {"roc.png", "recall_by_distance.png"}) {
    const cv::Mat img = Decode(files.at(png));
    ASSERT_FALSE(img.empty()) << png;
    EXPECT_EQ(img.cols, 800) << png;
    EXPECT_EQ(img.rows, 600) << png;
    EXPECT_EQ(img.type(), CV_8UC3) << png;
    EXPECT_TRUE(HasColour(img, {180, 119, 31})) << png;
  }
  const cv::Mat sheet = Decode(files.at("contact_sheet.png"));
  EXPECT_EQ(sheet.size(), cv::Size(40, 20));
}

TEST(ReportTest, SameInputGivesTheSameBytes) {
  TempDir tmp;
  const std::vector<CascadeReport> one = {Report("alt")};
  const std::vector<CascadeReport> two = {Report("alt"), Report("lbp", 0.8)};
  WriteReport(tmp / "a1", one, {});
  WriteReport(tmp / "a2", one, {});
  WriteReport(tmp / "b1", two, {});
  WriteReport(tmp / "b2", two, {});
  EXPECT_EQ(Files(tmp / "a1"), Files(tmp / "a2"));
  EXPECT_EQ(Files(tmp / "b1"), Files(tmp / "b2"));
  // Writing over an existing report replaces it with the same bytes.
  WriteReport(tmp / "a1", one, {});
  EXPECT_EQ(Files(tmp / "a1"), Files(tmp / "a2"));
}

TEST(ReportTest, SeveralReportsWriteAComparison) {
  TempDir tmp;
  const fs::path dir = tmp / "cmp";
  WriteReport(dir, {Report("alt"), Report("lbp", 0.8)}, {Solid(10, 10, {0, 255, 0}), cv::Mat()});
  // 4 comparison files; alt/ has 6 + its sheet, lbp/ 6.
  EXPECT_EQ(CountFiles(dir), 4 + 7 + 6);
  for (const char* f :
       {"comparison.md", "comparison.csv", "roc.png", "recall_by_distance.png", "alt/metrics.json",
        "alt/contact_sheet.png", "lbp/metrics.md", "lbp/roc.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "lbp" / "contact_sheet.png"));

  const std::string csv = ReadFile(dir / "comparison.csv");
  EXPECT_EQ(Lines(csv), 3);  // header, alt, lbp
  EXPECT_THAT(csv, HasSubstr("\nalt,face_frontal,3,4,2,3,1,1,0.5,"));
  EXPECT_THAT(csv, HasSubstr("\nlbp,face_frontal,3,4,2,3,1,1,0.4,"));  // 0.5 × 0.8
  const std::string md = ReadFile(dir / "comparison.md");
  EXPECT_THAT(md, HasSubstr("| [alt](alt/metrics.md) | face_frontal |"));
  EXPECT_THAT(md, HasSubstr("| [lbp](lbp/metrics.md) | face_frontal | 3 | 4 | 40.0 |"));
  EXPECT_THAT(md, HasSubstr("| 0.0-2.0 m | 100.0 (2/2) | 100.0 (2/2) |"));
  EXPECT_THAT(md, HasSubstr("\nDetection: scale factor 1.1, 5 neighbours, windows from 20 × 20 "
                            "pixels to the image, no edge pruning.\n"));

  const nlohmann::json lbp = nlohmann::json::parse(ReadFile(dir / "lbp" / "metrics.json"));
  EXPECT_NEAR(lbp["recall"].get<double>(), 0.4, kTol);

  // The overlays show both curves (series colours 1 and 2, BGR).
  for (const char* png : {"roc.png", "recall_by_distance.png"}) {
    const cv::Mat img = Decode(ReadFile(dir / png));
    ASSERT_EQ(img.size(), cv::Size(800, 600)) << png;
    EXPECT_TRUE(HasColour(img, {180, 119, 31})) << png;
    EXPECT_TRUE(HasColour(img, {40, 39, 214})) << png;
  }
}

TEST(ReportTest, BadRequestsAreRejected) {
  TempDir tmp;
  EXPECT_THROW(WriteReport(tmp / "x", {}, {}), std::invalid_argument);
  EXPECT_THROW(WriteReport(tmp / "x", {Report("a"), Report("b")}, {cv::Mat()}),
               std::invalid_argument);
  try {
    WriteReport(tmp / "x", {Report("a"), Report("a")}, {});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("\"a\""));
  }
  EXPECT_THROW(WriteReport(tmp / "x", {Report("a"), Report("../b")}, {}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(tmp / "x"));
}

TEST(ReportTest, UnwritableFolderThrowsNamingIt) {
  TempDir tmp;
  std::ofstream(tmp / "plain_file") << "not a folder\n";
  for (const fs::path& dir : {tmp / "plain_file" / "eval", tmp / "plain_file"}) {
    try {
      WriteReport(dir, {Report("alt")}, {});
      FAIL() << "no throw for " << dir;
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), HasSubstr(dir.string()));
    }
  }
  EXPECT_EQ(CountFiles(tmp.path()), 1);  // nothing left behind
  // Several reports: the sub-folders cannot be made either.
  try {
    WriteReport(tmp / "plain_file" / "cmp", {Report("a"), Report("b")}, {});
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr((tmp / "plain_file" / "cmp").string()));
  }
}

TEST(ReportTest, ContactSheetLayout) {
  // Three tiles in two columns of 32-pixel tiles, 4-pixel gaps, 18-pixel captions:
  // 4 + 2 · 36 = 76 wide, 4 + 2 · (32 + 18 + 4) = 112 high. A 64 × 32 red tile is fitted to
  // 32 × 16, letterboxed 8 pixels above and below; a 10 × 10 grey one is scaled up to fill.
  const std::vector<Tile> tiles = {{Solid(64, 32, {0, 0, 255}), "wide red"},
                                   {cv::Mat(10, 10, CV_8UC1, cv::Scalar(128)), "grey"},
                                   {Solid(20, 40, {255, 0, 0}), "a caption far too long to fit"}};
  const cv::Mat sheet = ContactSheet(tiles, 2, 32);
  ASSERT_EQ(sheet.size(), cv::Size(76, 112));
  ASSERT_EQ(sheet.type(), CV_8UC3);
  const auto at = [&](int x, int y) { return sheet.at<cv::Vec3b>(y, x); };
  EXPECT_EQ(at(4 + 16, 4 + 16), cv::Vec3b(0, 0, 255));        // red tile's centre
  EXPECT_EQ(at(4 + 16, 4 + 2), cv::Vec3b(255, 255, 255));     // its letterbox
  EXPECT_EQ(at(40 + 1, 4 + 1), cv::Vec3b(128, 128, 128));     // grey fills its square
  EXPECT_EQ(at(4 + 16, 58 + 16), cv::Vec3b(255, 0, 0));       // blue tile, second row
  EXPECT_EQ(at(4 + 2, 58 + 16), cv::Vec3b(255, 255, 255));    // pillarboxed (16 × 32)
  EXPECT_EQ(at(40 + 16, 58 + 16), cv::Vec3b(255, 255, 255));  // no fourth tile
  // Captions are drawn (dark pixels in the caption band) and deterministic.
  cv::Mat band = sheet(cv::Rect(4, 4 + 32, 32, 18)), grey;
  cv::cvtColor(band, grey, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey < 128), 0);
  EXPECT_EQ(cv::norm(sheet, ContactSheet(tiles, 2, 32), cv::NORM_INF), 0.0);

  EXPECT_TRUE(ContactSheet({}, 3, 32).empty());
  EXPECT_THROW(ContactSheet(tiles, 0, 32), std::invalid_argument);
  EXPECT_THROW(ContactSheet({{cv::Mat(4, 4, CV_32FC1), ""}}, 1, 8), std::invalid_argument);
}

}  // namespace
}  // namespace mjr::training
