// Evaluate end to end on a hand-made dataset: records and images written here (no
// rendering), a one-stump cascade that fires on bright squares, and the numbers the
// matching must give; the one-line failures of a bad class, folder, dataset or cascade.

#include "training/eval/evaluate.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "sensor/cascade.h"
#include "training/dataset/image_record.h"

namespace mjr::training {
namespace {

namespace fs = std::filesystem;

// A 20x20 cascade of two one-stump stages on f = 4 · centre 10x10 − whole window, OpenCV-
// normalised: f > 0 (stage 1) and f > 1.6 (stage 2). A 10x10 white square centred in the
// window gives f = 76500 / sqrt(324 · 6502500 − 25500²) = 2.0, and shifted by 2 pixels (the
// scan step) 1.47: so scanning the one scale of 20-pixel windows with min_neighbors 0, each
// square is found exactly once, by the 20x20 window around it.
sensor::CascadeModel SquareCascade() {
  sensor::CascadeModel m;
  m.type = sensor::CascadeFeatureType::kHaar;
  m.width = 20;
  m.height = 20;
  // Value = 4 · centre − whole window; normalised by OpenCV's 1/(area · σ).
  m.haar.push_back({{{0, 0, 20, 20, -1.f}, {5, 5, 10, 10, 4.f}}, false});
  for (double threshold : {0.0, 1.6}) {
    sensor::CascadeNode node;
    node.left = 0;
    node.right = -1;
    node.feature = 0;
    node.threshold = threshold;
    m.stages.push_back({0.0, {{{node}, {-1.0, 1.0}}}});
  }
  return m;
}

SampleRecord Sample(const std::string& cls, cv::Rect box, bool ignore, double distance) {
  SampleRecord s;
  s.cls = cls;
  s.object = "victim:0";
  s.part = "head";
  s.bbox = {box.x, box.y, box.width, box.height};
  s.training_bbox = s.bbox;
  s.ignore = ignore;
  s.distance_m = distance;
  return s;
}

class EvaluateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mjrescue_evaluate_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "records");
    fs::create_directories(dir_ / "images");
    const std::string xml = sensor::CascadeToXml(SquareCascade());
    std::ofstream(dir_ / "square.xml") << xml;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // An image of 160x120 black with 10x10 white squares centred in the given 20x20 boxes.
  void AddImage(int index, const std::vector<cv::Rect>& squares, std::vector<SampleRecord> samples,
                const std::string& cls = "face_frontal") {
    cv::Mat img(120, 160, CV_8UC3, cv::Scalar(0, 0, 0));
    for (const cv::Rect& r : squares)
      cv::rectangle(img, cv::Rect(r.x + 5, r.y + 5, 10, 10), cv::Scalar(255, 255, 255), cv::FILLED);
    ImageRecord rec;
    rec.index = index;
    rec.image = "00000" + std::to_string(index) + ".png";
    rec.world = index == 0 ? "house" : "rubble";
    rec.lighting = "lamps";
    rec.kind = samples.empty() ? "negative" : "positive";
    rec.cls = cls;
    rec.width = 160;
    rec.height = 120;
    rec.samples = std::move(samples);
    cv::imwrite((dir_ / "images" / rec.image).string(), img);
    std::ofstream(dir_ / "records" / ("00000" + std::to_string(index) + ".json"))
        << rec.ToJson().dump();
  }

  fs::path dir_;
};

TEST_F(EvaluateTest, IgnoreBoxesTakeTheClassTrainingBoxWhereItFits) {
  // Faces: 1:1. A 10x16 ignored head at (50, 50) becomes 16x16 at (47, 50); a 150x20 one
  // would need 150x150 in the 160x120 image: it stays tight. A counted one keeps the
  // training box its record carries.
  SampleRecord counted = Sample("face_left", {100, 20, 10, 16}, false, 1.0);
  counted.training_bbox = {97, 20, 16, 16};
  AddImage(0, {},
           {Sample("face_left", {50, 50, 10, 16}, true, 1.0), counted,
            Sample("face_left", {5, 90, 150, 20}, true, 1.0)},
           "face_left");
  // Plants: 3:4, keeping the height. A 30x20 ignore box at (60, 40): k = ceil(20 / 4) = 5 ->
  // 15x20, x = 60 - floor((15 - 30) / 2) = 68. A 150x100 one at (5, 10): k = 25 -> 75x100,
  // x = 5 - floor(-75 / 2) = 43 (covering it would need 150x200: it would stay tight).
  AddImage(1, {},
           {Sample("plant", {60, 40, 30, 20}, true, 1.0), Sample("plant", {5, 10, 150, 100}, true, 1.0)},
           "plant");
  std::vector<std::string> files;
  const auto faces = LoadTruth(dir_, "face_left", &files);
  ASSERT_EQ(faces.size(), 1u);
  ASSERT_EQ(faces[0].truth.size(), 3u);
  EXPECT_EQ(faces[0].truth[0].box, cv::Rect(47, 50, 16, 16));
  EXPECT_EQ(faces[0].truth[0].kind, TruthBox::kIgnore);
  EXPECT_EQ(faces[0].truth[1].box, cv::Rect(97, 20, 16, 16));
  EXPECT_EQ(faces[0].truth[1].kind, TruthBox::kCounted);
  EXPECT_EQ(faces[0].truth[2].box, cv::Rect(5, 90, 150, 20));
  const auto plants = LoadTruth(dir_, "plant", &files);
  ASSERT_EQ(plants.size(), 1u);
  ASSERT_EQ(plants[0].truth.size(), 2u);
  EXPECT_EQ(plants[0].truth[0].box, cv::Rect(68, 40, 15, 20));
  EXPECT_EQ(plants[0].truth[1].box, cv::Rect(43, 10, 75, 100));
}

TEST_F(EvaluateTest, CountsTrueFalseAndIgnoredDetectionsByHand) {
  // Image 0: a counted square and an ignored one. Image 1: a square nobody labelled (a
  // false detection) and a counted box with nothing in it (a miss). Image 2: a negative,
  // empty. Each square is found once (one cluster) and nothing else is.
  AddImage(0, {{20, 20, 20, 20}, {100, 60, 20, 20}},
           {Sample("face_frontal", {20, 20, 20, 20}, false, 1.5),
            Sample("face_frontal", {100, 60, 20, 20}, true, 2.5)});
  AddImage(1, {{60, 40, 20, 20}}, {Sample("face_frontal", {120, 10, 20, 20}, false, 3.5)});
  AddImage(2, {}, {});
  EvalRequest rq;
  rq.data = dir_;
  rq.cls = "face_frontal";
  rq.cascades = {EvalCascade::Parse((dir_ / "square.xml").string())};
  rq.detect.scale_factor = 1.2;
  rq.detect.min_neighbors = 0;
  rq.detect.max_size = {20, 20};
  const std::vector<EvalResult> results = Evaluate(rq);
  ASSERT_EQ(results.size(), 1u);
  const Summary& s = results[0].report.summary;
  // The report carries the parameters it was scored with.
  EXPECT_EQ(results[0].report.detect.min_neighbors, 0);
  EXPECT_EQ(results[0].report.detect.max_size, cv::Size(20, 20));
  EXPECT_EQ(s.images, 3);
  EXPECT_EQ(s.positives, 2);        // the two counted boxes
  EXPECT_EQ(s.true_positives, 1);   // the square in image 0
  EXPECT_EQ(s.false_positives, 1);  // the unlabelled square
  EXPECT_EQ(s.ignored, 1);          // the square in the ignore box
  EXPECT_DOUBLE_EQ(s.recall, 0.5);
  EXPECT_DOUBLE_EQ(s.false_share, 0.5);
  EXPECT_DOUBLE_EQ(s.fppi, 1.0 / 3);
  // Recall by distance: the found box is at 1.5 m, the missed one at 3.5 m.
  const auto& d = results[0].report.by_distance;
  ASSERT_GE(d.size(), 4u);
  EXPECT_EQ(d[1].positives, 1);
  EXPECT_EQ(d[1].found, 1);
  EXPECT_EQ(d[3].positives, 1);
  EXPECT_EQ(d[3].found, 0);
  // The ROC: one point per stage, recall and false detections never rising with stages.
  const auto& roc = results[0].report.roc;
  ASSERT_EQ(roc.size(), 2u);
  EXPECT_TRUE(RocIsMonotone(roc));
  EXPECT_DOUBLE_EQ(roc.back().recall, s.recall);
  EXPECT_FALSE(results[0].contact_sheet.empty());  // one miss and one false detection
}

TEST(RobustnessTest, MpcIsTheMeanAp50AndRpcItsShareOfTheClean) {
  std::vector<RobustnessCell> cells(4);
  const double ap[] = {0.8, 0.6, 0.4, 0.2};
  for (int i = 0; i < 4; ++i) cells[i].summary.ap50 = ap[i];
  const auto [mpc, rpc] = PerformanceUnderCorruption(cells, 0.8);
  EXPECT_DOUBLE_EQ(mpc, 0.5);    // (0.8 + 0.6 + 0.4 + 0.2) / 4
  EXPECT_DOUBLE_EQ(rpc, 0.625);  // 0.5 / 0.8
  EXPECT_EQ(PerformanceUnderCorruption(cells, 0).second, 0);
  EXPECT_EQ(PerformanceUnderCorruption({}, 0.8).first, 0);
}

TEST_F(EvaluateTest, CorruptionsAreScoredPerSeverityAndLowContrastHidesTheSquares) {
  // Two counted squares in two images. The cascade's feature is normalised by the window's
  // sigma, so contrast scaling leaves it as it was, but OpenCV's gate rejects windows of
  // sigma <= 10 grey levels. Contrast factor 0.4 (severity 1) maps white to 103 and black
  // to 1 (the image mean is 100 / 19200 of white): the square's window has sigma
  // 102 * sqrt(0.25 * 0.75) = 44, found; factor 0.05 (severity 5) gives 14 and 1, sigma
  // 5.6, rejected: recall 1, then 0.
  AddImage(0, {{20, 20, 20, 20}}, {Sample("face_frontal", {20, 20, 20, 20}, false, 1.5)});
  AddImage(1, {{60, 40, 20, 20}}, {Sample("face_frontal", {60, 40, 20, 20}, false, 2.5)});
  RobustnessRequest rq;
  rq.eval.data = dir_;
  rq.eval.cls = "face_frontal";
  rq.eval.cascades = {EvalCascade::Parse((dir_ / "square.xml").string())};
  rq.eval.detect.scale_factor = 1.2;
  rq.eval.detect.min_neighbors = 0;
  rq.eval.detect.max_size = {20, 20};
  rq.corruptions = {"contrast"};
  rq.severities = {1, 5};
  const std::vector<RobustnessReport> r = EvaluateRobustness(rq);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_DOUBLE_EQ(r[0].clean.recall, 1.0);
  ASSERT_EQ(r[0].cells.size(), 2u);
  EXPECT_EQ(r[0].cells[0].corruption, "contrast");
  EXPECT_EQ(r[0].cells[0].severity, 1);
  EXPECT_DOUBLE_EQ(r[0].cells[0].summary.recall, 1.0);
  EXPECT_EQ(r[0].cells[1].severity, 5);
  EXPECT_DOUBLE_EQ(r[0].cells[1].summary.recall, 0.0);
  EXPECT_DOUBLE_EQ(r[0].mpc, (r[0].cells[0].summary.ap50 + r[0].cells[1].summary.ap50) / 2);
  EXPECT_DOUBLE_EQ(r[0].rpc, r[0].mpc / r[0].clean.ap50);
  // The report files: one CSV row per cell after the clean one.
  const auto files = RobustnessFiles(r);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[1].first, "robustness.csv");
  EXPECT_EQ(std::count(files[1].second.begin(), files[1].second.end(), '\n'), 4);  // header + 3
  // Corruptions a dataset cannot take, unknown names and bad severities fail clearly.
  rq.corruptions = {"depth_haze"};
  EXPECT_THROW(EvaluateRobustness(rq), std::invalid_argument);
  rq.corruptions = {"dust_storm"};
  EXPECT_THROW(EvaluateRobustness(rq), std::invalid_argument);
  rq.corruptions = {"jpeg"};
  rq.severities = {6};
  EXPECT_THROW(EvaluateRobustness(rq), std::invalid_argument);
}

TEST_F(EvaluateTest, CountedObjectsAreMatchedByTheirFixedAspectTrainingBox) {
  // A square found by its 20x20 window; the object's tight box is 44x20 around it (IoU
  // 400 / 880 = 0.45, no match), its training box the 20x20 window (IoU 1). Matching by
  // the training box finds it.
  SampleRecord wide = Sample("face_frontal", {8, 20, 44, 20}, false, 1.5);
  wide.training_bbox = {20, 20, 20, 20};
  AddImage(0, {{20, 20, 20, 20}}, {wide});
  EvalRequest rq;
  rq.data = dir_;
  rq.cls = "face_frontal";
  rq.cascades = {EvalCascade::Parse((dir_ / "square.xml").string())};
  rq.detect.min_neighbors = 0;
  rq.detect.max_size = {20, 20};
  const Summary s = Evaluate(rq).at(0).report.summary;  // a copy: the result is a temporary
  EXPECT_EQ(s.true_positives, 1);
  EXPECT_EQ(s.false_positives, 0);
}

TEST_F(EvaluateTest, MirroredCascadeBoxesComeBackToTheImage) {
  // A square off centre: found at the same place whether the image is mirrored or not.
  AddImage(0, {{10, 30, 20, 20}}, {Sample("face_left", {10, 30, 20, 20}, false, 1)}, "face_left");
  EvalRequest rq;
  rq.data = dir_;
  rq.cls = "face_left";
  rq.cascades = {EvalCascade::Parse((dir_ / "square.xml").string() + ":mirror")};
  rq.detect.min_neighbors = 0;
  rq.detect.max_size = {20, 20};
  rq.roc = false;
  const std::vector<EvalResult> results = Evaluate(rq);
  EXPECT_EQ(results[0].report.name, "square_mirror");
  EXPECT_EQ(results[0].report.summary.true_positives, 1);
  EXPECT_EQ(results[0].report.summary.false_positives, 0);
}

std::string Failure(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST_F(EvaluateTest, ASubsetIsEvenlySpacedOverTheClassImages) {
  // Seven face images (records 0-6) and a chair image (7). Three of the seven: floor(k * 7 / 3)
  // for k = 0, 1, 2 gives the class's images 0, 2 and 4; asking for more than there are
  // keeps them all, and the chair image is never among them.
  for (int i = 0; i < 7; ++i) AddImage(i, {}, {});
  AddImage(7, {}, {}, "chair");
  std::vector<std::string> files;
  EXPECT_EQ(LoadTruth(dir_, "face_frontal", &files, 3).size(), 3u);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(fs::path(files[0]).filename(), "000000.png");
  EXPECT_EQ(fs::path(files[1]).filename(), "000002.png");
  EXPECT_EQ(fs::path(files[2]).filename(), "000004.png");
  EXPECT_EQ(LoadTruth(dir_, "face_frontal", &files, 10).size(), 7u);
  EXPECT_EQ(files.size(), 7u);
  EXPECT_EQ(Failure([&] { LoadTruth(dir_, "face_frontal", &files, -1); }),
            "--images -1 must be >= 0");
}

TEST_F(EvaluateTest, BadInputFailsWithOneClearLine) {
  std::vector<std::string> files;
  EXPECT_EQ(Failure([&] { LoadTruth(dir_, "face_frontal", &files); }),
            dir_.string() + ": no image made for class 'face_frontal' (the dataset is empty)");
  AddImage(0, {}, {}, "chair");
  EXPECT_EQ(Failure([&] { LoadTruth(dir_, "face_frontal", &files); }),
            dir_.string() + ": no image made for class 'face_frontal' (it has chair)");
  EXPECT_EQ(Failure([&] { LoadTruth(dir_, "faces", &files); }).rfind("unknown class 'faces' (known: ", 0), 0u);
  EXPECT_EQ(Failure([&] { LoadTruth(dir_ / "images", "chair", &files); }),
            (dir_ / "images").string() +
                ": not a dataset (no records/ folder; make one with mjrescue generate)");
  EXPECT_EQ(Failure([&] { EvalCascade::Parse((dir_ / "nope.xml").string()); }),
            "--cascade " + (dir_ / "nope.xml").string() + ": no such file '" +
                (dir_ / "nope.xml").string() + "'");
  // A corrupt cascade: named by file and element.
  std::ofstream(dir_ / "bad.xml") << "<?xml version=\"1.0\"?><opencv_storage><cascade>"
                                     "<stageType>BOOST</stageType></cascade></opencv_storage>";
  EvalRequest rq;
  rq.data = dir_;
  rq.cls = "chair";
  rq.cascades = {EvalCascade::Parse((dir_ / "bad.xml").string())};
  const std::string bad = Failure([&] { Evaluate(rq); });
  EXPECT_EQ(bad.rfind((dir_ / "bad.xml").string() + ": ", 0), 0u) << bad;
  EXPECT_EQ(bad.find('\n'), std::string::npos) << bad;
}

}  // namespace
}  // namespace mjr::training
