// End-to-end tests of `mjrescue generate` and `mjrescue dataset` on a small inline scene.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>

#include "common/random.h"
#include "sim/labels.h"
#include "sim/model.h"
#include "sim/renderer.h"
#include "tests/test_support.h"
#include "tests/training/dataset/training_test_scene.h"
#include "training/dataset/classes.h"
#include "training/dataset/image_record.h"
#include "training/dataset/opencv_writer.h"
#include "training/dataset/rle.h"
#include "training/dataset/sample_filters.h"
#include "training/dataset/vec_file.h"

namespace mjr::training {
namespace {

namespace fs = std::filesystem;
using mjr::testing::ReadFile;
using mjr::testing::RunMjrescue;
using mjr::testing::RunShell;
using ::testing::HasSubstr;

// Every file under `dir` by relative path, with its bytes.
std::map<std::string, std::string> Tree(const fs::path& dir) {
  std::map<std::string, std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) t[fs::relative(e.path(), dir).string()] = ReadFile(e.path());
  }
  return t;
}

// Names of the files that differ between two trees (for failure messages).
std::string Diff(const std::map<std::string, std::string>& a,
                 const std::map<std::string, std::string>& b) {
  std::string s;
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    if (it == b.end())
      s += " only-left:" + k;
    else if (it->second != v)
      s += " differs:" + k;
  }
  for (const auto& [k, v] : b)
    if (!a.count(k)) s += " only-right:" + k;
  return s;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string l;
  while (std::getline(ss, l)) out.push_back(l);
  return out;
}

class GenerateTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new mjr::testing::TempDir();
    fs::create_directories(*tmp_ / "negs");
    cv::Mat a(40, 50, CV_8UC3, cv::Scalar(10, 200, 30)), b(30, 30, CV_8UC3, cv::Scalar(90, 9, 9));
    cv::imwrite((*tmp_ / "negs" / "b_photo.png").string(), b);
    cv::imwrite((*tmp_ / "negs" / "a_photo.png").string(), a);
    std::ofstream(*tmp_ / "negs" / "notes.txt") << "not an image\n";
    config_ = mjr::testing::WriteTrainingTestFiles(tmp_->path(), "negatives_dir: negs\n");
    const auto r = RunMjrescue(Gen("base"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    base_ = Tree(*tmp_ / "base");
    coco_ = nlohmann::json::parse(base_.at("coco.json"));
  }
  static void TearDownTestSuite() {
    delete tmp_;
    tmp_ = nullptr;
  }
  static std::string Gen(const std::string& out, const std::string& extra = "") {
    return "generate '" + config_.string() + "' --out '" + (*tmp_ / out).string() +
           "' --seed 5 --quiet " + extra;
  }
  static fs::path Dir(const std::string& name) { return *tmp_ / name; }

  static mjr::testing::TempDir* tmp_;
  static fs::path config_;
  static std::map<std::string, std::string> base_;
  static nlohmann::json coco_;
};
mjr::testing::TempDir* GenerateTest::tmp_ = nullptr;
fs::path GenerateTest::config_;
std::map<std::string, std::string> GenerateTest::base_;
nlohmann::json GenerateTest::coco_;

TEST_F(GenerateTest, WritesEveryFormatWithTheConfiguredCounts) {
  // 2+1 face_frontal, 1 face_left, 1 face_lying, 1 hand, 1+1 chair, 1 plant, 1 victim = 10.
  EXPECT_EQ(coco_["images"].size(), 10u);
  const auto manifest = nlohmann::json::parse(base_.at("manifest.json"));
  EXPECT_EQ(manifest["images"], 10);
  EXPECT_EQ(manifest["seed"], 5);
  EXPECT_THAT(manifest["software"].get<std::string>(), HasSubstr("mjrescue 0.1.0"));
  EXPECT_EQ(manifest["counts"]["face_frontal"]["positives"], 2);
  EXPECT_EQ(manifest["counts"]["face_frontal"]["negatives_rendered"], 1);
  EXPECT_EQ(manifest["counts"]["face_frontal"]["negatives_external"], 2);
  // info.dat: one line per positive, "path 1 x y w h"; bg.txt: rendered then external.
  const auto info = Lines(base_.at("opencv/face_frontal/info.dat"));
  ASSERT_EQ(info.size(), 2u);
  EXPECT_THAT(info[0],
              ::testing::MatchesRegex(
                  "\\.\\./\\.\\./images/0000[0-9][0-9]\\.png 1 [0-9]+ [0-9]+ [0-9]+ [0-9]+"));
  const auto bg = Lines(base_.at("opencv/face_frontal/bg.txt"));
  ASSERT_EQ(bg.size(), 3u);
  EXPECT_EQ(bg[0], "../../images/000002.png");  // jobs 0, 1 positives, 2 the negative
  EXPECT_EQ(bg[1], "../../negatives/ext_00000.png");
  EXPECT_EQ(base_.at("negatives/ext_00000.png"), ReadFile(Dir("negs") / "a_photo.png"));
  EXPECT_EQ(Lines(base_.at("opencv/chair/bg.txt")).size(), 3u);
  EXPECT_EQ(Lines(base_.at("opencv/plant/bg.txt")).size(), 2u);
  // YOLO: one image and one label file per image, and data.yaml.
  int yolo_images = 0, yolo_labels = 0;
  for (const auto& [k, v] : base_) {
    yolo_images += k.rfind("yolo/images/", 0) == 0;
    yolo_labels += k.rfind("yolo/labels/", 0) == 0;
  }
  EXPECT_EQ(yolo_images, 10);
  EXPECT_EQ(yolo_labels, 10);
  EXPECT_THAT(base_.at("yolo/data.yaml"), HasSubstr("nc: 8\n"));
  EXPECT_THAT(base_.at("yolo/data.yaml"), HasSubstr("  5: chair\n"));
}

TEST_F(GenerateTest, CocoHasTheFieldsCocoToolsRead) {
  std::set<int> image_ids;
  for (const auto& im : coco_["images"]) {
    for (const char* k : {"id", "file_name", "width", "height"}) ASSERT_TRUE(im.contains(k)) << k;
    EXPECT_TRUE(image_ids.insert(im["id"].get<int>()).second);
    EXPECT_TRUE(base_.count(im["file_name"].get<std::string>())) << im["file_name"];
  }
  ASSERT_EQ(coco_["categories"].size(), ClassTable().size());
  std::set<int> ann_ids;
  ASSERT_GT(coco_["annotations"].size(), 8u);
  for (const auto& a : coco_["annotations"]) {
    for (const char* k :
         {"id", "image_id", "category_id", "bbox", "area", "segmentation", "iscrowd"}) {
      ASSERT_TRUE(a.contains(k)) << k;
    }
    EXPECT_TRUE(ann_ids.insert(a["id"].get<int>()).second);
    EXPECT_TRUE(image_ids.count(a["image_id"].get<int>()));
    EXPECT_GE(a["category_id"].get<int>(), 1);
    EXPECT_LE(a["category_id"].get<int>(), 8);
    EXPECT_EQ(a["bbox"].size(), 4u);
    // 0 for samples, 1 for ignore boxes (the rest of a class's family in view).
    EXPECT_TRUE(a["iscrowd"] == 0 || a["iscrowd"] == 1) << a["iscrowd"];
    EXPECT_EQ(a["segmentation"]["size"], nlohmann::json({150, 200}));  // [height, width]
    EXPECT_TRUE(a["segmentation"]["counts"].is_string());
    for (const char* k :
         {"visible_fraction", "distance_m", "face_yaw_deg", "world", "scene_seed"}) {
      EXPECT_TRUE(a["attributes"].contains(k)) << k;
    }
  }
}

TEST_F(GenerateTest, BoxesContainTheirMasksAndObeyTheFilters) {
  int ignored = 0;
  std::map<int, std::string> cat;
  for (const auto& c : coco_["categories"]) cat[c["id"]] = c["name"];
  for (const auto& a : coco_["annotations"]) {
    const std::string cls = cat[a["category_id"]];
    const ClassSpec& spec = ClassTable()[ClassIndex(cls)];
    const cv::Mat mask = DecodeRle(RleFromString(a["segmentation"]["counts"]), 150, 200);
    const int x = a["bbox"][0], y = a["bbox"][1], w = a["bbox"][2], h = a["bbox"][3];
    SCOPED_TRACE(cls + " in image " + std::to_string(a["image_id"].get<int>()));
    // Inside the image; the mask inside the box and touching all four sides (tight).
    ASSERT_TRUE(x >= 0 && y >= 0 && x + w <= 200 && y + h <= 150);
    EXPECT_EQ(cv::countNonZero(mask), a["area"].get<int>());
    EXPECT_EQ(cv::countNonZero(mask(cv::Rect(x, y, w, h))), a["area"].get<int>());
    EXPECT_GT(cv::countNonZero(mask.col(x)), 0);
    EXPECT_GT(cv::countNonZero(mask.col(x + w - 1)), 0);
    EXPECT_GT(cv::countNonZero(mask.row(y)), 0);
    EXPECT_GT(cv::countNonZero(mask.row(y + h - 1)), 0);
    // Ignore boxes keep their tight box as training box and need not pass the filters.
    if (a["iscrowd"] == 1) {
      const auto& t = a["attributes"]["training_bbox"];
      EXPECT_EQ(t, a["bbox"]);
      ++ignored;
      continue;
    }
    // Training box: exact aspect, contains the tight box, inside the image.
    const auto& t = a["attributes"]["training_bbox"];
    const int tx = t[0], ty = t[1], tw = t[2], th = t[3];
    EXPECT_EQ(tw * spec.aspect_h, th * spec.aspect_w);
    EXPECT_TRUE(tx <= x && ty <= y && tx + tw >= x + w && ty + th >= y + h);
    EXPECT_TRUE(tx >= 0 && ty >= 0 && tx + tw <= 200 && ty + th <= 150);
    // Filters of the test config: 16 px, 0.9 visible, no truncation, yaw bins.
    EXPECT_GE(std::min(w, h), 16);
    EXPECT_GE(a["attributes"]["visible_fraction"].get<double>(), 0.9);
    EXPECT_LE(a["attributes"]["truncation"].get<double>(), 0.0);
    if (spec.source == ClassSource::kHeadUpright) {
      const double yaw = a["attributes"]["face_yaw_deg"];
      EXPECT_GE(yaw, spec.yaw_min_deg);
      EXPECT_LE(yaw, spec.yaw_max_deg);
    }
  }
  // The test scene's victims show heads outside the face classes' bins: not vacuous.
  EXPECT_GT(ignored, 0);
}

TEST_F(GenerateTest, VecFileHoldsTheNormalisedTrainingCrops) {
  const auto info = Lines(base_.at("opencv/chair/info.dat"));
  const auto vec = ReadVecFile(Dir("base") / "opencv" / "chair" / "chair.vec", 20, 30);
  ASSERT_EQ(vec.size(), info.size());
  for (size_t i = 0; i < info.size(); ++i) {
    std::stringstream ss(info[i]);
    std::string path;
    int n;
    PixelBox b;
    ss >> path >> n >> b.x >> b.y >> b.w >> b.h;
    const cv::Mat img =
        cv::imread((Dir("base") / "opencv" / "chair" / path).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << path;
    const cv::Mat s = NormalisedSample(img, b, ClassTable()[ClassIndex("chair")]);
    EXPECT_EQ(cv::countNonZero(s != vec[i]), 0);
    const cv::Mat crop =
        cv::imread((Dir("base") / "samples" / "chair" / fs::path(path).filename()).string(),
                   cv::IMREAD_GRAYSCALE);
    EXPECT_EQ(cv::countNonZero(crop != vec[i]), 0);
  }
}

TEST_F(GenerateTest, NegativeImagesContainNoInstanceOfTheirClass) {
  // Re-render each negative's camera independently and look at every labelled object.
  auto& gl = mjr::testing::Gl();
  (void)gl;
  auto m = LoadModelFromFile(Dir("room.xml"));
  auto d = MakeData(m.get());
  Renderer r(m.get(), mjr::testing::NoShadows(200, 150));
  Labeller lab(m.get(), {});
  int negatives = 0;
  for (const auto& e : fs::directory_iterator(Dir("base") / "records")) {
    const ImageRecord rec = ReadImageRecord(e.path());
    if (rec.kind != "negative") continue;
    ++negatives;
    CameraSpec c;
    c.p_WC = rec.p_WC;
    c.yaw_deg = rec.yaw_deg;
    c.pitch_deg = rec.pitch_deg;
    c.fovy_deg = rec.fovy_deg;
    const Frame f = r.Render(d.get(), c, kRenderAll);
    const FrameLabels L = lab.Label(d.get(), f, r);
    EXPECT_FALSE(ContainsMaterialOf(L, ClassTable()[ClassIndex(rec.cls)]))
        << rec.image << " " << rec.cls;
    for (const auto& s : rec.samples) {
      if (rec.cls == "face_frontal") {
        EXPECT_NE(s.part.value_or(""), "head");
      }
      EXPECT_NE(s.cls, rec.cls);
    }
  }
  EXPECT_EQ(negatives, 2);
}

TEST_F(GenerateTest, SameSeedGivesTheSameBytes) {
  const auto r = RunMjrescue(Gen("again"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto again = Tree(Dir("again"));
  EXPECT_TRUE(again == base_) << Diff(base_, again);
}

TEST_F(GenerateTest, ShardsMergeIntoTheUnshardedBytes) {
  for (const char* s : {"1/2", "2/2"}) {
    const auto r = RunMjrescue(Gen(std::string("part") + s[0], std::string("--shard ") + s));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("part written"));
  }
  const auto p1 = Tree(Dir("part1")), p2 = Tree(Dir("part2"));
  EXPECT_FALSE(p1.count("coco.json"));
  for (const auto& [k, v] : p1) {
    if (k.rfind("images/", 0) == 0) {
      EXPECT_FALSE(p2.count(k)) << k << " in both shards";
    }
  }
  // The output as a merge killed while staging its job.json left it: only that temporary.
  fs::create_directories(Dir("merged"));
  std::ofstream(Dir("merged") / ".job.json.tmp.999999999") << "{";
  const auto m = RunMjrescue("dataset merge '" + Dir("part1").string() + "' '" +
                             Dir("part2").string() + "' --out '" + Dir("merged").string() + "'");
  ASSERT_EQ(m.exit_code, 0) << m.output;
  const auto merged = Tree(Dir("merged"));
  EXPECT_TRUE(merged == base_) << Diff(base_, merged);
  // A missing shard is an error naming the missing image, and leaves no output.
  const auto bad = RunMjrescue("dataset merge '" + Dir("part1").string() + "' --out '" +
                               Dir("half").string() + "'");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.output, HasSubstr("a shard is missing or incomplete"));
}

TEST_F(GenerateTest, KilledRunsResumeToTheSameBytes) {
  // How long a whole run takes here, to kill the others part way.
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(RunMjrescue(Gen("timed")).exit_code, 0);
  const double whole_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Kill -9 at random points (seeded) within that time, resume each time, until done.
  Rng rng(11);
  int kills = 0;
  for (int round = 0; round < 8 && !fs::exists(Dir("killed") / "manifest.json"); ++round) {
    const double t = rng.Uniform(0.3, 0.95) * whole_s;
    char cmd[64];
    // --foreground: timeout kills mjrescue alone and waits until it is gone. Without it,
    // timeout also kills its own process group, itself included, and so returns while
    // mjrescue may still be finishing an fsync (a SIGKILL waits for the call to return);
    // the resume below then ran beside it, and the temporary it left stayed.
    std::snprintf(cmd, sizeof cmd, "timeout --foreground -s KILL %.2f ", t);
    const auto r =
        RunShell(std::string(cmd) + "'" + MJRESCUE_BIN + "' " + Gen("killed", "--resume"));
    if (r.exit_code != 0) ++kills;
  }
  EXPECT_GE(kills, 1);
  const auto r = RunMjrescue(Gen("killed", "--resume"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto resumed = Tree(Dir("killed"));
  EXPECT_TRUE(resumed == base_) << Diff(base_, resumed);
}

// A run killed while its first file, job.json, was staged left only that temporary (a dead
// process's: no pid is 999999999); --resume starts it again (found by faults/generate).
TEST_F(GenerateTest, AFolderWithOnlyADeadRunsTemporaryResumesFromTheStart) {
  fs::create_directories(Dir("staged"));
  std::ofstream(Dir("staged") / ".job.json.tmp.999999999") << "{";
  const auto r = RunMjrescue(Gen("staged", "--resume"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto resumed = Tree(Dir("staged"));
  EXPECT_TRUE(resumed == base_) << Diff(base_, resumed);
}

TEST_F(GenerateTest, CorruptionsChangeThePixelsAndNoLabel) {
  // Every image hazed at 4 m visibility (severity 5), from the same seed as the base set.
  std::ofstream(Dir("haze.yaml")) << mjr::testing::TrainingTestConfig(
      "negatives_dir: negs\n"
      "corruptions: {share: 1, one_of: [depth_haze], severities: 5}\n");
  auto gen = [&](const std::string& out) {
    return "generate '" + Dir("haze.yaml").string() + "' --out '" + Dir(out).string() +
           "' --seed 5 --quiet";
  };
  const auto r = RunMjrescue(gen("hazed"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto hazed = Tree(Dir("hazed"));
  int records = 0;
  for (const auto& [k, v] : base_) {
    if (k.rfind("records/", 0) != 0) continue;
    ++records;
    const ImageRecord a = ImageRecord::FromJson(nlohmann::json::parse(v), k);
    const ImageRecord b = ImageRecord::FromJson(nlohmann::json::parse(hazed.at(k)), k);
    // The same view of the same scene, with the same samples, boxes and masks.
    EXPECT_EQ(a.image_seed, b.image_seed) << k;
    EXPECT_EQ(a.p_WC, b.p_WC) << k;
    ASSERT_EQ(a.samples.size(), b.samples.size()) << k;
    for (size_t i = 0; i < a.samples.size(); ++i) {
      EXPECT_EQ(a.samples[i].object, b.samples[i].object);
      EXPECT_EQ(a.samples[i].bbox.x, b.samples[i].bbox.x);
      EXPECT_EQ(a.samples[i].bbox.w, b.samples[i].bbox.w);
      EXPECT_EQ(a.samples[i].training_bbox.y, b.samples[i].training_bbox.y);
      EXPECT_EQ(a.samples[i].rle, b.samples[i].rle);
    }
    EXPECT_TRUE(a.corruptions.empty());
    ASSERT_EQ(b.corruptions.size(), 1u) << k;
    EXPECT_EQ(b.corruptions[0].name, "depth_haze");
    EXPECT_EQ(b.corruptions[0].severity, 5);
    // Haze pulls every rendered image towards the airlight (BGR 150, 170, 185).
    const cv::Mat ia = cv::imread((Dir("base") / "images" / a.image).string());
    const cv::Mat ib = cv::imread((Dir("hazed") / "images" / b.image).string());
    const cv::Mat air(ia.size(), CV_8UC3, cv::Scalar(150, 170, 185));
    EXPECT_LT(cv::norm(ib, air, cv::NORM_L1), 0.8 * cv::norm(ia, air, cv::NORM_L1)) << k;
  }
  EXPECT_EQ(records, 10);
  // Same annotations in every format that carries boxes.
  EXPECT_EQ(hazed.at("opencv/face_frontal/info.dat"), base_.at("opencv/face_frontal/info.dat"));
  // (COCO's annotations also carry the window's grey-level spread, which haze lowers.)
  auto boxes_of = [](nlohmann::json annotations) {
    for (auto& a : annotations) a["attributes"].erase("window_sigma");
    return annotations;
  };
  EXPECT_TRUE(boxes_of(nlohmann::json::parse(hazed.at("coco.json"))["annotations"]) ==
              boxes_of(coco_["annotations"]));
  EXPECT_EQ(hazed.at("yolo/labels/000000.txt"), base_.at("yolo/labels/000000.txt"));
  // Same seed, same bytes.
  ASSERT_EQ(RunMjrescue(gen("hazed_again")).exit_code, 0);
  const auto again = Tree(Dir("hazed_again"));
  EXPECT_TRUE(again == hazed) << Diff(hazed, again);
}

TEST_F(GenerateTest, RefusesToMixRuns) {
  const auto r = RunMjrescue(Gen("base"));  // not empty, no --resume
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("not empty (use --resume"));
  const auto s = RunMjrescue(Gen("base", "--resume --count 1"));  // other counts
  EXPECT_NE(s.exit_code, 0);
  EXPECT_THAT(s.output, HasSubstr("another configuration or seed"));
}

TEST_F(GenerateTest, BadConfigFailsWithFileAndLineAndWritesNothing) {
  std::ofstream(Dir("bad.yaml")) << "worlds: [room.xml]\nclasses:\n  chair: {positives: many}\n";
  const auto r = RunMjrescue("generate '" + Dir("bad.yaml").string() + "' --out '" +
                             Dir("bad_out").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(
      r.output,
      HasSubstr("bad.yaml:3:22: classes.chair.positives: expected an integer (value 'many')"));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(Dir("bad_out")));
}

TEST_F(GenerateTest, StatsPrintCountsHistogramsAndDrawASheet) {
  const auto r = RunMjrescue("dataset stats '" + Dir("base").string() + "' --sheet '" +
                             Dir("sheet.png").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("10 images"));
  EXPECT_THAT(r.output, HasSubstr("annotations per class (distinct objects; ignore boxes):"));
  // One victim's head is both face_frontal samples (two images of one scene).
  EXPECT_THAT(r.output, HasSubstr("  face_frontal: 2 (1 distinct;"));
  EXPECT_THAT(r.output, HasSubstr("windows with sigma <= 10 grey levels"));
  EXPECT_THAT(r.output, HasSubstr("room.xml: 10 images;"));
  EXPECT_THAT(r.output, HasSubstr("box size, larger side, px"));
  EXPECT_THAT(r.output, HasSubstr("face yaw, deg"));
  EXPECT_THAT(r.output, HasSubstr("visible fraction"));
  const cv::Mat sheet = cv::imread(Dir("sheet.png").string());
  EXPECT_EQ(sheet.cols, 4 * 100);  // 4 columns of half-size 200x150 images
  EXPECT_EQ(sheet.rows, 3 * 75);   // 10 images -> 3 rows
}

}  // namespace
}  // namespace mjr::training
