// Every file shipped under scenes/ (world templates and scenarios) loads and builds into a
// model MuJoCo accepts; the `mjrescue scenes` commands export, compile and preview them.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

#include "scenes/false_alarm.h"
#include "scenes/placement.h"
#include "scenes/scenario.h"
#include "scenes/world.h"
#include "sim/model.h"
#include "tests/test_support.h"

namespace mjr::scenes {
namespace {

namespace fs = std::filesystem;
using mjr::testing::RunMjrescue;
using mjr::testing::RunShell;
using mjr::testing::TempDir;
using ::testing::HasSubstr;

std::vector<fs::path> FilesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedFilesTest, EveryWorldTemplateBuildsAndLoads) {
  const auto files = FilesIn(fs::path(MJRESCUE_SOURCE_DIR) / "scenes" / "worlds");
  ASSERT_GE(files.size(), 8u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const BuiltScene s = BuildWorld(f.stem().string(), 100);
    TempDir dir;
    s.doc.Write(dir.path());
    EXPECT_TRUE(LoadModelFromFile(dir.path() / "scene.xml"));
  }
}

TEST(ShippedFilesTest, EveryScenarioLoadsAndBuilds) {
  const auto files = FilesIn(fs::path(MJRESCUE_SOURCE_DIR) / "scenes" / "scenarios");
  ASSERT_GE(files.size(), 1u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const Scenario sc = LoadScenario(f);
    const BuiltScene s = BuildScenario(sc);
    // False-alarm volumes are neither labelled nor physical (scenes/false_alarm.h): they
    // may overlap anything.
    for (const auto& fixed : sc.world_options.fixed) {
      if (fixed.kind == "false_alarm") continue;
      EXPECT_EQ(std::count(s.labelled_bodies.begin(), s.labelled_bodies.end(),
                           fixed.kind + ":" + fixed.id),
                1);
    }
    // Random objects kept clear of the hand-placed ones (and of each other and the walls).
    std::vector<Aabb> boxes;
    for (const Body& b : s.doc.worldbody.children) {
      if (!IsFalseAlarmBody(b.name)) boxes.push_back(b.Bounds(&s.doc));
    }
    EXPECT_TRUE(FindIntersections(boxes).empty());
    for (const Aabb& b : boxes) {
      for (const Aabb& w : s.walls_W) EXPECT_FALSE(b.Intersects(w));
    }
    TempDir dir;
    s.doc.Write(dir.path());
    EXPECT_TRUE(LoadModelFromFile(dir.path() / "scene.xml"));
  }
}

TEST(ScenesCommandTest, ListShowsEveryWorldWithItsSplit) {
  const auto r = RunMjrescue("scenes list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& w : ListWorlds()) {
    EXPECT_THAT(r.output, HasSubstr(w.name)) << r.output;
  }
  EXPECT_THAT(r.output, HasSubstr(" test "));
  EXPECT_THAT(r.output, HasSubstr(" train "));
}

TEST(ScenesCommandTest, ExportLoadsInMujocosOwnTools) {
  TempDir dir;
  const auto r = RunMjrescue("scenes export street --seed 2 --out " + (dir / "street").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "street" / "scene.xml"));
  const auto c =
      RunShell("cd '" + (dir / "street").string() + "' && mujoco-compile scene.xml scene.mjb");
  EXPECT_EQ(c.exit_code, 0) << c.output;
  EXPECT_GT(fs::file_size(dir / "street" / "scene.mjb"), 1000u);
  const auto t = RunShell("cd '" + (dir / "street").string() + "' && mujoco-testxml scene.xml");
  EXPECT_EQ(t.exit_code, 0) << t.output;
  // The same command twice gives the same bytes.
  const auto r2 = RunMjrescue("scenes export street --seed 2 --out " + (dir / "again").string());
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(mjr::testing::ReadFile(dir / "street" / "scene.xml"),
            mjr::testing::ReadFile(dir / "again" / "scene.xml"));
  EXPECT_EQ(mjr::testing::CountFiles(dir / "street"),
            mjr::testing::CountFiles(dir / "again") + 1);  // + scene.mjb
}

TEST(ScenesCommandTest, ExportsAScenarioFile) {
  TempDir dir;
  const fs::path file =
      fs::path(MJRESCUE_SOURCE_DIR) / "scenes" / "scenarios" / "office_search.yaml";
  const auto r = RunMjrescue("scenes export '" + file.string() + "' --out " + (dir / "s").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string xml = mjr::testing::ReadFile(dir / "s" / "scene.xml");
  EXPECT_THAT(xml, HasSubstr("name=\"victim:extra1\""));
  EXPECT_THAT(xml, HasSubstr("name=\"plant:entrance\""));
}

TEST(ScenesCommandTest, BadInputFailsWithOneLineAndNoOutput) {
  TempDir dir;
  const auto r = RunMjrescue("scenes export atlantis --out " + (dir / "x").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("unknown world 'atlantis'"));
  EXPECT_FALSE(fs::exists(dir / "x"));
  // A malformed scenario: the message names file:line:column.
  const fs::path bad = dir / "bad.yaml";
  {
    std::ofstream os(bad);
    os << "world: office\nseed: 1\nduration: 5\n";
  }
  const auto p =
      RunMjrescue("scenes preview '" + bad.string() + "' --out " + (dir / "sheet.png").string());
  EXPECT_NE(p.exit_code, 0);
  EXPECT_THAT(p.output, HasSubstr(bad.string() + ":3:1: scenario: unknown key 'duration'"));
  EXPECT_EQ(std::count(p.output.begin(), p.output.end(), '\n'), 1) << p.output;
  EXPECT_FALSE(fs::exists(dir / "sheet.png"));
}

TEST(ScenesCommandTest, PreviewWritesAContactSheet) {
  TempDir dir;
  const auto r = RunMjrescue(
      "scenes preview house --seed 3 --views 2 --tile-width 160 --tile-height 120 --no-shadows "
      "--out " +
      (dir / "sheet.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat sheet = cv::imread((dir / "sheet.png").string());
  ASSERT_FALSE(sheet.empty());
  // Two robot-height views and one from above, three columns of 160 x 120.
  EXPECT_EQ(sheet.cols, 480);
  EXPECT_EQ(sheet.rows, 120);
  // Not blank: the views differ from the dark background.
  cv::Scalar mean = cv::mean(sheet);
  EXPECT_GT(mean[0] + mean[1] + mean[2], 30.0);
}

}  // namespace
}  // namespace mjr::scenes
