// `mjrescue render`: outputs, determinism across processes, and bad input.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>

#include "tests/test_support.h"

namespace mjr {
namespace {

using testing::CountFiles;
using testing::ReadFile;
using testing::RunMjrescue;
using testing::TempDir;

const std::string kDefault = std::string(MJRESCUE_SOURCE_DIR) + "/scenes/builtin/default.xml";
const std::string kHumanoid = "/usr/share/mujoco/model/humanoid/humanoid.xml";

TEST(RenderCommandTest, WritesImagesAndLabels) {
  TempDir tmp;
  const auto out = tmp / "out";
  const auto r =
      RunMjrescue("render " + kDefault + " --camera robot --no-shadows --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat rgb = cv::imread((out / "rgb.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat depth = cv::imread((out / "depth.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat inst = cv::imread((out / "instances.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(rgb.type(), CV_8UC3);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(inst.type(), CV_16UC1);
  EXPECT_EQ(rgb.cols, 400);
  EXPECT_EQ(rgb.rows, 300);
  const auto j = nlohmann::json::parse(ReadFile(out / "labels.json"));
  EXPECT_EQ(j["width"], 400);
  EXPECT_EQ(j["height"], 300);
  for (const char* k : {"fx", "fy", "cx", "cy"}) EXPECT_TRUE(j["camera"].contains(k)) << k;
  std::set<std::string> classes;
  for (const auto& o : j["objects"]) {
    for (const char* k :
         {"class", "instance_id", "name", "part", "bbox_visible", "bbox_full", "visible_fraction",
          "truncation", "distance_m", "pose_camera", "pose_world", "face_yaw_deg"}) {
      ASSERT_TRUE(o.contains(k)) << k;
    }
    classes.insert(o["class"].get<std::string>());
    // Every visible instance's pixels are in instances.png, inside its visible box.
    if (o["part"].is_null()) {
      const auto b = o["bbox_visible"];
      const cv::Mat mask = inst == o["instance_id"].get<int>();
      EXPECT_EQ(cv::countNonZero(mask), o["visible_pixels"].get<int>());
      const cv::Rect box(b[0], b[1], b[2], b[3]);
      EXPECT_EQ(cv::countNonZero(mask(box)), o["visible_pixels"].get<int>());
    }
  }
  EXPECT_EQ(classes, (std::set<std::string>{"victim", "chair", "plant", "box"}));
}

TEST(RenderCommandTest, TwoProcessesGiveIdenticalBytes) {
  TempDir tmp;
  const std::string args = "render " + kDefault + " --camera robot --out ";
  ASSERT_EQ(RunMjrescue(args + (tmp / "a").string()).exit_code, 0);
  ASSERT_EQ(RunMjrescue(args + (tmp / "b").string()).exit_code, 0);
  for (const char* f : {"rgb.png", "depth.png", "instances.png", "labels.json"}) {
    EXPECT_EQ(ReadFile(tmp / "a" / f), ReadFile(tmp / "b" / f)) << f;
  }
}

TEST(RenderCommandTest, RendersForeignModelAndLabelsTopLevelBodies) {
  TempDir tmp;
  auto r = RunMjrescue("render " + kHumanoid + " --pose 3,0,1.2,180,-5 --no-shadows --out " +
                       (tmp / "plain").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(nlohmann::json::parse(ReadFile(tmp / "plain" / "labels.json"))["objects"].empty());
  r = RunMjrescue("render " + kHumanoid +
                  " --pose 3,0,1.2,180,-5 --label-bodies --no-shadows --out " +
                  (tmp / "labelled").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ReadFile(tmp / "labelled" / "labels.json"));
  ASSERT_FALSE(j["objects"].empty());
  EXPECT_EQ(j["objects"][0]["class"], "body");
  EXPECT_EQ(j["objects"][0]["name"], "torso");
  EXPECT_GT(j["objects"][0]["visible_pixels"].get<int>(), 2000);
}

// Each bad input: non-zero exit, exactly one line naming the problem, no files written.
void ExpectCleanFailure(const std::string& args, const std::string& out_dir,
                        const std::string& must_mention) {
  const auto r = RunMjrescue(args);
  EXPECT_NE(r.exit_code, 0) << args;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(must_mention), std::string::npos) << r.output;
  EXPECT_EQ(CountFiles(out_dir), 0) << args;
  EXPECT_FALSE(std::filesystem::exists(out_dir)) << args;
}

TEST(RenderCommandTest, BadInputFailsCleanly) {
  TempDir tmp;
  const std::string out = (tmp / "out").string();
  ExpectCleanFailure("render /no/such/model.xml --out " + out, out,
                     "/no/such/model.xml: no such file");

  const auto bad = tmp / "bad.xml";
  std::ofstream(bad) << "<mujoco>\n<worldbody>\n<geom size=\"1\">\n</worldbody>\n</mujoco>\n";
  ExpectCleanFailure("render " + bad.string() + " --out " + out, out, bad.string());

  ExpectCleanFailure("render " + kDefault + " --camera nosuch --out " + out, out,
                     "unknown camera 'nosuch'");
  ExpectCleanFailure("render " + kDefault + " --width 0 --out " + out, out, "0x300");
  ExpectCleanFailure("render " + kDefault + " --height -5 --out " + out, out, "400x-5");
  ExpectCleanFailure("render " + kDefault + " --pose 1,2,x,0,0 --out " + out, out, "'x'");

  // An output folder that cannot be created: its parent is a regular file.
  const auto file = tmp / "file";
  std::ofstream(file) << "x";
  const std::string under_file = (file / "out").string();
  const auto r = RunMjrescue("render " + kDefault + " --out " + under_file);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(under_file), std::string::npos) << r.output;
  EXPECT_EQ(CountFiles(tmp.path()), 2);  // only bad.xml and file
}

TEST(RenderCommandTest, ExistingOutputFolderKeepsOtherFiles) {
  TempDir tmp;
  const auto out = tmp / "out";
  std::filesystem::create_directories(out);
  std::ofstream(out / "keep.txt") << "mine";
  const auto r = RunMjrescue("render " + kDefault + " --camera nosuch --out " + out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(CountFiles(out), 1);
}

}  // namespace
}  // namespace mjr
