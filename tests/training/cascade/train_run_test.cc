// `mjrescue train` end to end on synthetic inputs: the run folder, resuming (after losing
// stages, and after kill -9) to the bytes of an uninterrupted run, refused options and bad
// inputs named, and OpenCV's own tools reading the cascade.

#include "training/cascade/train_run.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <fstream>

#include "common/file_io.h"
#include "common/random.h"
#include "tests/test_support.h"
#include "tests/training/cascade/synthetic_windows.h"
#include "tests/training/dataset/training_test_scene.h"
#include "training/dataset/dataset_config.h"
#include "training/dataset/dataset_generator.h"
#include "training/dataset/image_record.h"
#include "training/dataset/vec_file.h"

namespace mjr::training {
namespace {

constexpr int kW = 12, kH = 12;

using synthetic::NoiseWindow;

// pos.vec (a dark bar across noise) and bg.txt with 40 noise images, in `dir`.
void WriteInputs(const std::filesystem::path& dir) {
  Rng rng(7);
  std::vector<cv::Mat> pos;
  for (int i = 0; i < 400; ++i) {
    pos.push_back(synthetic::BarWindow(rng, kW, kH, 15));
  }
  WriteFileAtomic(dir / "pos.vec", EncodeVec(pos, kW, kH));
  std::string bg;
  for (int i = 0; i < 40; ++i) {
    const std::string name = "bg" + std::to_string(i) + ".png";
    cv::imwrite((dir / name).string(), NoiseWindow(rng, 64, 64));
    bg += name + "\n";
  }
  WriteFileAtomic(dir / "bg.txt", bg);
}

std::string Args(const testing::TempDir& in, const std::filesystem::path& out, int num_pos = 150,
                 int num_neg = 150, int num_stages = 8) {
  return "train --vec " + (in / "pos.vec").string() + " --bg " + (in / "bg.txt").string() +
         " --out " + out.string() + " --width 12 --height 12 --num-pos " + std::to_string(num_pos) +
         " --num-neg " + std::to_string(num_neg) + " --num-stages " + std::to_string(num_stages) +
         " --threads 2";
}

TEST(TrainRunTest, ResumedRunsGiveTheBytesOfAnUninterruptedOne) {
  testing::TempDir in;
  WriteInputs(in.path());
  const auto whole = testing::RunMjrescue(Args(in, in / "whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_NE(whole.output.find("stage  0:"), std::string::npos) << whole.output;
  // Said before training: 8 stages of 150 at the default minimum hit rate 0.995 may need
  // 150 · (1 + 7 · 0.005) = 155.25 positives.
  EXPECT_NE(whole.output.find("positives: 400 in the pool; 8 stages of 150 may need up to 155"),
            std::string::npos)
      << whole.output;
  const std::string full = testing::ReadFile(in / "whole" / "cascade.xml");
  ASSERT_FALSE(full.empty());
  int stages = 0;
  while (std::filesystem::exists(in / "whole" / ("stage" + std::to_string(stages) + ".json")))
    ++stages;
  ASSERT_GE(stages, 3);

  // Losing the last stages: the rerun trains them again, identically.
  std::filesystem::copy(in / "whole", in / "cut");
  for (int s = 1; s < stages; ++s)
    std::filesystem::remove(in / "cut" / ("stage" + std::to_string(s) + ".json"));
  std::filesystem::remove(in / "cut" / "cascade.xml");
  const auto resumed = testing::RunMjrescue(Args(in, in / "cut"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming after 1 finished stages"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(testing::ReadFile(in / "cut" / "cascade.xml"), full);

  // kill -9 in the middle of the run (as soon as its second stage is saved, whatever the
  // machine's load: the run is niced so that the watching shell gets the CPU first), then
  // the same command again.
  const std::filesystem::path killed_dir = in / "killed";
  std::string script = "nice -n 19 '";
  script += MJRESCUE_BIN;
  script += "' " + Args(in, killed_dir) + " >/dev/null & pid=$!; while [ ! -e '";
  script += (killed_dir / "stage1.json").string();
  script += "' ]; do sleep 0.005; done; kill -9 $pid; wait $pid";
  const auto killed = testing::RunShell(script);
  EXPECT_NE(killed.exit_code, 0) << "the run finished before the kill";
  const auto after = testing::RunMjrescue(Args(in, in / "killed"));
  ASSERT_EQ(after.exit_code, 0) << after.output;
  EXPECT_EQ(testing::ReadFile(in / "killed" / "cascade.xml"), full);
  for (const auto& e : std::filesystem::directory_iterator(in / "killed")) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }

  // A finished 2-stage run extended to 8 stages in its folder: its two stages are kept and
  // the result is the 8-stage run's cascade.
  const auto short_run = testing::RunMjrescue(Args(in, in / "extend", 150, 150, 2));
  ASSERT_EQ(short_run.exit_code, 0) << short_run.output;
  const std::string stage1 = testing::ReadFile(in / "extend" / "stage1.json");
  EXPECT_FALSE(std::filesystem::exists(in / "extend" / "stage2.json"));
  const auto extended = testing::RunMjrescue(Args(in, in / "extend"));
  ASSERT_EQ(extended.exit_code, 0) << extended.output;
  EXPECT_NE(extended.output.find("number of stages changed to 8"), std::string::npos)
      << extended.output;
  EXPECT_NE(extended.output.find("resuming after 2 finished stages"), std::string::npos)
      << extended.output;
  EXPECT_EQ(testing::ReadFile(in / "extend" / "stage1.json"), stage1);
  EXPECT_EQ(testing::ReadFile(in / "extend" / "cascade.xml"), full);

  // Other options in the same folder are refused, naming the difference.
  const auto other = testing::RunMjrescue(Args(in, in / "whole", 150, 100));
  EXPECT_NE(other.exit_code, 0);
  EXPECT_NE(
      other.output.find(
          "params.json: this run folder was started with other options (num_neg 150, now 100)"),
      std::string::npos)
      << other.output;

  // OpenCV's opencv_visualisation reads the cascade and draws its stages.
  std::filesystem::create_directories(in / "vis");
  const auto vis =
      testing::RunShell("cd '" + in.path().string() +
                        "' && QT_QPA_PLATFORM=offscreen opencv_visualisation --image=bg0.png "
                        "--model=whole/cascade.xml --data=vis/");
  EXPECT_EQ(vis.exit_code, 0) << vis.output;
  EXPECT_TRUE(std::filesystem::exists(in / "vis" / "stage_0.png")) << vis.output;
}

TEST(TrainRunTest, LbpRealBoostedTreesAreRecordedLoadedAndResumed) {
  testing::TempDir in;
  WriteInputs(in.path());
  const std::string extra = " --feature-type LBP --boost RAB --max-depth 2";
  const auto whole = testing::RunMjrescue(Args(in, in / "lbp", 150, 150, 3) + extra);
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const std::string params = testing::ReadFile(in / "lbp" / "params.json");
  EXPECT_NE(params.find("\"feature_type\": \"LBP\""), std::string::npos) << params;
  EXPECT_NE(params.find("\"boost\": \"RAB\""), std::string::npos) << params;
  EXPECT_NE(params.find("\"max_depth\": 2"), std::string::npos) << params;
  const std::string xml = testing::ReadFile(in / "lbp" / "cascade.xml");
  EXPECT_NE(xml.find("<featureType>LBP</featureType>"), std::string::npos);
  EXPECT_NE(xml.find("<boostType>RAB</boostType>"), std::string::npos);
  EXPECT_NE(xml.find("<maxDepth>2</maxDepth>"), std::string::npos);
  cv::CascadeClassifier cv_cascade;
  EXPECT_TRUE(cv_cascade.load((in / "lbp" / "cascade.xml").string()));

  // A run folder of LBP trees resumes to the same bytes.
  std::filesystem::copy(in / "lbp", in / "cut");
  std::filesystem::remove(in / "cut" / "stage2.json");
  std::filesystem::remove(in / "cut" / "cascade.xml");
  const auto resumed = testing::RunMjrescue(Args(in, in / "cut", 150, 150, 3) + extra);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(testing::ReadFile(in / "cut" / "cascade.xml"), xml);

  // Haar features (not LBP) in the same folder are refused.
  const auto other = testing::RunMjrescue(Args(in, in / "lbp", 150, 150, 3));
  EXPECT_NE(other.exit_code, 0);
  EXPECT_NE(other.output.find("feature_type"), std::string::npos) << other.output;
}

TEST(TrainRunTest, BadInputsAreNamedAndLeaveNoRunFolder) {
  testing::TempDir in;
  WriteInputs(in.path());
  std::ofstream(in / "bg.txt", std::ios::app) << "missing.png\n";
  const auto r = testing::RunMjrescue(Args(in, in / "run"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bg.txt:41: cannot read image (value 'missing.png')"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(in / "run"));

  // Negatives from positive images need a dataset's records, which a .vec has not.
  testing::TempDir in3;
  WriteInputs(in3.path());
  const auto no_data = testing::RunMjrescue(Args(in3, in3 / "run") + " --negatives-from-positives");
  EXPECT_NE(no_data.exit_code, 0);
  EXPECT_NE(no_data.output.find("need a dataset (--data)"), std::string::npos) << no_data.output;
  EXPECT_FALSE(std::filesystem::exists(in3 / "run"));
  // Part negatives are windows of the positive images, so they need those; the IoU stays at
  // or under the scorer's 0.5.
  const auto no_body = testing::RunMjrescue(Args(in3, in3 / "run") + " --part-negatives 0.3");
  EXPECT_NE(no_body.exit_code, 0);
  EXPECT_NE(no_body.output.find("part negatives need negatives from the positive images"),
            std::string::npos)
      << no_body.output;
  const auto too_high = testing::RunMjrescue(Args(in3, in3 / "run") +
                                             " --negatives-from-positives --part-negatives 0.7");
  EXPECT_NE(too_high.exit_code, 0);
  EXPECT_NE(too_high.output.find("IoU 0.700000 outside [0, 0.5]"), std::string::npos)
      << too_high.output;
  EXPECT_FALSE(std::filesystem::exists(in3 / "run"));

  // Too few positives: the run stops with the cause and keeps what it finished.
  testing::TempDir in2;
  WriteInputs(in2.path());
  const auto few = testing::RunMjrescue(Args(in2, in2 / "few", 1000));
  EXPECT_EQ(few.exit_code, 3) << few.output;
  EXPECT_NE(few.output.find("too few positives: stage 0 needs 1000"), std::string::npos)
      << few.output;
}

// bg.txt's lines: relative to the list or absolute, blank lines, trailing spaces and CRs
// skipped, mirrored on request; each bad line named by its number.
TEST(TrainRunTest, TheBackgroundListIsReadLineByLine) {
  testing::TempDir in;
  cv::Mat wide(16, 20, CV_8UC1, cv::Scalar(0));
  wide.col(0).setTo(200);  // a bright left edge, to see the mirroring
  cv::imwrite((in / "a.png").string(), wide);
  cv::imwrite((in / "small.png").string(), cv::Mat(8, 30, CV_8UC1, cv::Scalar(9)));
  WriteFileAtomic(in / "bg.txt", "a.png \r\n\n" + (in / "a.png").string() + "\n");
  const std::vector<cv::Mat> two = ReadBackgroundList(in / "bg.txt", 12, 12);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].size(), cv::Size(20, 16));
  EXPECT_EQ(two[0].at<uint8_t>(3, 0), 200);
  const std::vector<cv::Mat> mirrored = ReadBackgroundList(in / "bg.txt", 12, 12, true);
  EXPECT_EQ(mirrored[0].at<uint8_t>(3, 19), 200);
  EXPECT_EQ(mirrored[0].at<uint8_t>(3, 0), 0);

  const auto message = [&](const std::string& text) {
    WriteFileAtomic(in / "bad.txt", text);
    try {
      ReadBackgroundList(in / "bad.txt", 12, 12);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string list = (in / "bad.txt").string();
  EXPECT_EQ(message("a.png\nsmall.png\n"),
            list + ":2: image 30x8 is smaller than the 12x12 window (value 'small.png')");
  EXPECT_EQ(message("\n\nnone.png"), list + ":3: cannot read image (value 'none.png')");
  EXPECT_EQ(message(std::string("a.png\0x", 7)), list + ":1: a NUL byte in an image path");
  EXPECT_EQ(message(" \r\n"), list + ": no background images listed");
  EXPECT_NE(message("").find(": no background images listed"), std::string::npos);
  std::filesystem::create_directory(in / "folder.txt");
  try {
    ReadBackgroundList(in / "folder.txt", 12, 12);
    ADD_FAILURE() << "a folder was read as a list";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("folder"), std::string::npos) << e.what();
  }
}

// Two face_frontal positives and one negative rendered in the test room, in `tmp`/data.
void GenerateTwoFaces(const testing::TempDir& tmp) {
  std::ofstream(tmp / "room.xml") << testing::kTrainingSceneXml;
  std::ofstream(tmp / "config.yaml")
      << "name: two_faces\nimage: {width: 160, height: 120, fovy_deg: 50}\n"
         "worlds: [room.xml]\nclasses:\n  face_frontal: {positives: 2, negatives: 1}\n"
         "viewpoint: {images_per_scene: 3, max_attempts: 200}\n"
         "filters: {min_box_px: 16, min_visible_fraction: 0.9, max_truncation: 0.0}\n";
  testing::GenerateQuietly(tmp / "config.yaml", tmp / "data", 5);
}

TEST(TrainRunTest, JitteredPositivesAndPositiveImageNegativesComeFromTheDataset) {
  // Two face positives rendered in the test room: the pool holds each one's .vec sample and
  // up to `copies` jittered crops, each with its mirror; it is seeded, and shuffled. The
  // two positive images also serve as negatives outside every labelled head.
  testing::TempDir tmp;
  GenerateTwoFaces(tmp);
  const std::vector<cv::Mat> vec =
      ReadVecFile(tmp / "data" / "opencv" / "face_frontal" / "face_frontal.vec", 20, 20);
  ASSERT_EQ(vec.size(), 2u);

  PositiveAugment a;
  a.jitter_copies = 3;
  a.mirror = true;
  const std::vector<cv::Mat> pool = AugmentedPositives(tmp / "data", "face_frontal", a, 20, 20);
  EXPECT_GE(pool.size(), 4u);   // at least each sample and its mirror
  EXPECT_LE(pool.size(), 16u);  // 2 images x (1 + 3 copies) x 2
  EXPECT_EQ(pool.size() % 2, 0u);
  auto same = [](const cv::Mat& x, const cv::Mat& y) { return cv::norm(x, y, cv::NORM_INF) == 0; };
  auto count = [&](const cv::Mat& m) {
    return std::count_if(pool.begin(), pool.end(), [&](const cv::Mat& p) { return same(p, m); });
  };
  for (const cv::Mat& v : vec) {
    cv::Mat flipped;
    cv::flip(v, flipped, 1);
    EXPECT_GE(count(v), 1);
    EXPECT_GE(count(flipped), 1);
  }
  const std::vector<cv::Mat> again = AugmentedPositives(tmp / "data", "face_frontal", a, 20, 20);
  ASSERT_EQ(again.size(), pool.size());
  for (size_t i = 0; i < pool.size(); ++i) EXPECT_TRUE(same(again[i], pool[i])) << i;
  a.seed = 6;
  const std::vector<cv::Mat> other = AugmentedPositives(tmp / "data", "face_frontal", a, 20, 20);
  bool differs = other.size() != pool.size();
  for (size_t i = 0; !differs && i < pool.size(); ++i) differs = !same(other[i], pool[i]);
  EXPECT_TRUE(differs);
  // Turned copies: the .vec samples stay (each image's first crop is never turned), the
  // copies change, and more than 90 degrees is refused.
  PositiveAugment turned = a;
  turned.rotate_deg = 30;
  const std::vector<cv::Mat> rot = AugmentedPositives(tmp / "data", "face_frontal", turned, 20, 20);
  for (const cv::Mat& v : vec) {
    EXPECT_GE(std::count_if(rot.begin(), rot.end(), [&](const cv::Mat& p) { return same(p, v); }),
              1);
  }
  size_t shared = 0;
  for (const cv::Mat& p : rot) shared += count(p) > 0;
  EXPECT_LT(shared, rot.size());
  // Cut as the detector sees them: as many crops, all the detector's view of their box, so
  // the .vec samples (box-averaged) are not among them unless the box is the window's size.
  PositiveAugment seen = a;
  seen.detector_view = true;
  const std::vector<cv::Mat> view = AugmentedPositives(tmp / "data", "face_frontal", seen, 20, 20);
  EXPECT_EQ(view.size(), pool.size());
  size_t averaged = 0;
  for (const cv::Mat& p : view) averaged += count(p) > 0;
  EXPECT_LT(averaged, view.size());
  turned.rotate_deg = 91;
  EXPECT_THROW(AugmentedPositives(tmp / "data", "face_frontal", turned, 20, 20),
               std::invalid_argument);
  EXPECT_THROW(AugmentedPositives(tmp / "data", "chair", a, 20, 30), std::runtime_error);
  EXPECT_THROW(AugmentedPositives(tmp / "data", "face_frontal", a, 24, 24), std::runtime_error);

  std::vector<cv::Mat> shown;
  std::vector<std::vector<NegativeSource::Excluded>> skip;
  PositiveImageNegatives(tmp / "data", "face_frontal", &shown, &skip);
  std::vector<cv::Mat> shown_parts;
  std::vector<std::vector<NegativeSource::Excluded>> parts;
  PositiveImageNegatives(tmp / "data", "face_frontal", &shown_parts, &parts, 0.3);
  ASSERT_EQ(parts.size(), 2u);
  ASSERT_EQ(shown.size(), 2u);
  ASSERT_EQ(skip.size(), 2u);
  std::vector<ImageRecord> positives;
  for (const auto& e : std::filesystem::directory_iterator(tmp / "data" / "records")) {
    const ImageRecord r = ReadImageRecord(e.path());
    if (r.kind == "positive") positives.push_back(r);
  }
  std::sort(positives.begin(), positives.end(),
            [](const ImageRecord& x, const ImageRecord& y) { return x.index < y.index; });
  ASSERT_EQ(positives.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const ImageRecord& r = positives[i];
    EXPECT_EQ(shown[i].type(), CV_8UC1);
    EXPECT_EQ(shown[i].size(), cv::Size(r.width, r.height));
    // Tight and training box of every sample, the target's among them, each excluding any
    // overlapping window.
    ASSERT_EQ(skip[i].size(), 2 * r.samples.size());
    const PixelBox& t = r.samples[r.target].training_bbox;
    const cv::Rect target(t.x, t.y, t.w, t.h);
    auto at = [&](const std::vector<NegativeSource::Excluded>& list, double iou) {
      return std::count_if(list.begin(), list.end(), [&](const NegativeSource::Excluded& e) {
        return e.box == target && e.min_iou == iou;
      });
    };
    EXPECT_GE(at(skip[i], 0), 1);
    for (const NegativeSource::Excluded& e : skip[i]) EXPECT_EQ(e.min_iou, 0);
    // With part negatives a counted face keeps only its training box, at IoU 0.3; ignored
    // heads still exclude both of their boxes outright.
    size_t counted = 0;
    for (const SampleRecord& s : r.samples) counted += !s.ignore && s.cls == "face_frontal";
    EXPECT_EQ(parts[i].size(), 2 * r.samples.size() - counted);
    EXPECT_EQ(at(parts[i], 0.3), 1);
    EXPECT_TRUE(cv::norm(shown_parts[i], shown[i], cv::NORM_INF) == 0);
  }
  EXPECT_THROW(PositiveImageNegatives(tmp / "data", "chair", &shown, &skip), std::runtime_error);
}

TEST(TrainRunTest, AMirroredDatasetJoinsFlippedLeftToRight) {
  // The two-face dataset of the test above, joined by itself mirrored: its positive images
  // come back flipped with every box at W - x - w, and its positives join the pool flipped,
  // the first dataset's crops unchanged.
  testing::TempDir tmp;
  GenerateTwoFaces(tmp);
  const MirroredDataset self{tmp / "data", "face_frontal"};

  std::vector<cv::Mat> shown, flipped;
  std::vector<std::vector<NegativeSource::Excluded>> skip, flipped_skip;
  PositiveImageNegatives(tmp / "data", "face_frontal", &shown, &skip, 0.4);
  PositiveImageNegatives(tmp / "data", "face_frontal", &flipped, &flipped_skip, 0.4, true);
  ASSERT_EQ(flipped.size(), shown.size());
  ASSERT_EQ(flipped_skip.size(), skip.size());
  for (size_t i = 0; i < shown.size(); ++i) {
    cv::Mat back;
    cv::flip(flipped[i], back, 1);
    EXPECT_EQ(cv::norm(back, shown[i], cv::NORM_INF), 0) << i;
    ASSERT_EQ(flipped_skip[i].size(), skip[i].size());
    for (size_t b = 0; b < skip[i].size(); ++b) {
      const cv::Rect& o = skip[i][b].box;
      EXPECT_EQ(flipped_skip[i][b].box,
                cv::Rect(shown[i].cols - o.x - o.width, o.y, o.width, o.height));
      EXPECT_EQ(flipped_skip[i][b].min_iou, skip[i][b].min_iou);
    }
  }

  // Box-averaged samples without jitter: the .vec's two, then their mirror images (up to
  // one grey level of rounding in the area average).
  PositiveAugment plain;
  const std::vector<cv::Mat> vec =
      ReadVecFile(tmp / "data" / "opencv" / "face_frontal" / "face_frontal.vec", 20, 20);
  ASSERT_EQ(vec.size(), 2u);
  const std::vector<cv::Mat> both =
      AugmentedPositives(tmp / "data", "face_frontal", plain, 20, 20, self);
  ASSERT_EQ(both.size(), 4u);
  for (const cv::Mat& v : vec) {
    cv::Mat m;
    cv::flip(v, m, 1);
    size_t exact = 0, mirror = 0;
    for (const cv::Mat& p : both) {
      exact += cv::norm(p, v, cv::NORM_INF) == 0;
      mirror += cv::norm(p, m, cv::NORM_INF) <= 1;
    }
    EXPECT_GE(exact, 1u);
    EXPECT_GE(mirror, 1u);
  }
  // With jitter the first dataset's crops are those it gives alone.
  PositiveAugment a;
  a.jitter_copies = 3;
  const std::vector<cv::Mat> alone = AugmentedPositives(tmp / "data", "face_frontal", a, 20, 20);
  const std::vector<cv::Mat> joined =
      AugmentedPositives(tmp / "data", "face_frontal", a, 20, 20, self);
  EXPECT_GT(joined.size(), alone.size());
  for (const cv::Mat& x : alone) {
    EXPECT_TRUE(std::any_of(joined.begin(), joined.end(),
                            [&](const cv::Mat& y) { return cv::norm(x, y, cv::NORM_INF) == 0; }));
  }
  // A mirrored class of another sample size, or one the dataset lacks, is refused.
  EXPECT_THROW(AugmentedPositives(tmp / "data", "face_frontal", a, 20, 20, {tmp / "data", "chair"}),
               std::runtime_error);
  TrainRequest rq;
  UseDataset(tmp / "data", "face_frontal", &rq);
  rq.out = tmp / "run";
  rq.options.width = rq.options.height = 20;
  rq.mirrored = {tmp / "data", "face_left"};
  try {
    RunTraining(rq, nullptr);
    ADD_FAILURE() << "a mirrored class the dataset lacks was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("opencv/face_left/bg.txt: missing"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(tmp / "run"));
  const auto no_data =
      testing::RunMjrescue("train --vec x.vec --bg bg.txt --out " + (tmp / "run").string() +
                           " --mirrored-data " + (tmp / "data").string());
  EXPECT_NE(no_data.exit_code, 0);
  EXPECT_NE(no_data.output.find("--mirrored-data needs --data"), std::string::npos)
      << no_data.output;
  EXPECT_FALSE(std::filesystem::exists(tmp / "run"));
}

TEST(TrainRunTest, DetectorViewSamplesAsThePyramidDoes) {
  // A 90x60 frame, white on every pixel whose x and y are 1 modulo 3, black elsewhere. A
  // 60x60 box seen by a 20x20 window: the frame is scaled by 1/3 to 30x20, and bilinear
  // scaling by exactly 3 takes source pixel 3i + 1 for output pixel i (centres: (i + 0.5)
  // * 3 - 0.5), so every pixel of the window is white; the box averaged (INTER_AREA) is
  // 255 / 9 = 28 everywhere.
  cv::Mat frame(60, 90, CV_8UC1, cv::Scalar(0));
  for (int y = 1; y < 60; y += 3)
    for (int x = 1; x < 90; x += 3) frame.at<uint8_t>(y, x) = 255;
  const cv::Mat seen = DetectorViewSample(frame, {30, 0, 60, 60}, 20, 20);
  ASSERT_EQ(seen.size(), cv::Size(20, 20));
  EXPECT_EQ(cv::countNonZero(seen == 255), 400);
  cv::Mat averaged;
  cv::resize(frame(cv::Rect(30, 0, 60, 60)), averaged, {20, 20}, 0, 0, cv::INTER_AREA);
  EXPECT_EQ(cv::countNonZero(averaged == 28), 400);
  // A box of the window's size is the crop itself.
  cv::Mat ramp(30, 40, CV_8UC1);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) ramp.at<uint8_t>(y, x) = static_cast<uint8_t>(5 * x + y);
  EXPECT_EQ(cv::norm(DetectorViewSample(ramp, {7, 4, 20, 20}, 20, 20), ramp(cv::Rect(7, 4, 20, 20)),
                     cv::NORM_INF),
            0);
  // A box reaching past the frame is cut inside the scaled frame.
  EXPECT_EQ(cv::norm(DetectorViewSample(ramp, {25, 15, 20, 20}, 20, 20),
                     ramp(cv::Rect(20, 10, 20, 20)), cv::NORM_INF),
            0);
  EXPECT_THROW(DetectorViewSample(ramp, {0, 0, 0, 20}, 20, 20), std::invalid_argument);
}

}  // namespace
}  // namespace mjr::training
