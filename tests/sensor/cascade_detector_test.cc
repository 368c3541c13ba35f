// Our multi-scale detector against cv::CascadeClassifier::detectMultiScale: the same
// rectangles and neighbour counts for the stock cascades on rendered scenes with painted
// faces, and for synthetic cascades that accept half the windows on random images of many
// sizes (which pins the scan pattern down window by window); the scale list's corner cases;
// our grouping against cv::groupRectangles; independence from the thread count; and the
// options' validation; scores equal to detectMultiScale3's level weights, the k-stage
// detections of one scan equal to those of cut cascades, and edge pruning.

#include "sensor/cascade_detector.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "common/random.h"
#include "scenes/face_texture.h"
#include "sensor/cascade.h"

namespace mjr::sensor {
namespace {

const std::string kOpenCvData = "/usr/share/opencv4/";
const char* const kAlt2 = "haarcascades/haarcascade_frontalface_alt2.xml";
const char* const kFullBody = "haarcascades/haarcascade_fullbody.xml";
const char* const kLbpFace = "lbpcascades/lbpcascade_frontalface_improved.xml";

// A detection as a comparable tuple: (x, y, width, height, neighbours).
using Found = std::tuple<int, int, int, int, int>;

std::vector<Found> Sorted(const std::vector<cv::Rect>& rects, const std::vector<int>& n) {
  EXPECT_EQ(rects.size(), n.size());
  std::vector<Found> out;
  for (size_t i = 0; i < rects.size() && i < n.size(); ++i)
    out.emplace_back(rects[i].x, rects[i].y, rects[i].width, rects[i].height, n[i]);
  std::sort(out.begin(), out.end());
  return out;
}

std::string Text(const std::vector<Found>& found) {
  std::ostringstream s;
  for (size_t i = 0; i < found.size() && i < 40; ++i) {
    const auto& [x, y, w, h, n] = found[i];
    s << "(" << x << "," << y << " " << w << "x" << h << " n" << n << ") ";
  }
  if (found.size() > 40) s << "... " << found.size() << " in all";
  return s.str();
}

std::string Text(const DetectOptions& o) {
  std::ostringstream s;
  s << "scale_factor " << o.scale_factor << ", min_neighbors " << o.min_neighbors << ", min_size "
    << o.min_size << ", max_size " << o.max_size;
  return s.str();
}

DetectOptions Options(double scale_factor, int min_neighbors, cv::Size min_size = {},
                      cv::Size max_size = {}) {
  DetectOptions o;
  o.scale_factor = scale_factor;
  o.min_neighbors = min_neighbors;
  o.min_size = min_size;
  o.max_size = max_size;
  return o;
}

// The front of a painted head (azimuth -60..60, elevation -60..60 degrees), grey.
cv::Mat FaceCrop(uint64_t seed) {
  Rng rng = Rng::Derive(seed, "face", 0);
  const cv::Mat tex = scenes::PaintFaceTexture(scenes::RandomFaceStyle(rng), 128);
  const cv::Rect front(tex.cols / 3, tex.rows / 6, tex.cols / 3, tex.rows * 2 / 3);
  cv::Mat grey;
  cv::cvtColor(tex(front), grey, cv::COLOR_BGR2GRAY);
  return grey;
}

// A painted face pasted into a scene: which face, its side and top-left corner, pixels.
struct Paste {
  uint64_t seed;
  int side, x, y;
};

// A rendered world (a contact sheet of docs/worlds/) as background, resized to `size`, with
// painted faces pasted in. The stock face cascades, trained on photographs, find some of
// them: the LBP one only from about 100 pixels (the face proper fills about 60% of a crop).
cv::Mat FaceScene(const char* world, cv::Size size, const std::vector<Paste>& faces) {
  const cv::Mat sheet = cv::imread(
      std::string(MJRESCUE_SOURCE_DIR) + "/docs/worlds/" + world + ".png", cv::IMREAD_GRAYSCALE);
  EXPECT_FALSE(sheet.empty()) << world;
  cv::Mat scene;
  cv::resize(sheet, scene, size, 0, 0, cv::INTER_AREA);
  for (const Paste& p : faces) {
    cv::Mat face;
    cv::resize(FaceCrop(p.seed), face, cv::Size(p.side, p.side), 0, 0, cv::INTER_AREA);
    face.copyTo(scene(cv::Rect(p.x, p.y, p.side, p.side)));
  }
  return scene;
}

// Random structure: filled rectangles and ellipses of random grey over pixel noise.
cv::Mat RandomScene(Rng& rng, cv::Size size) {
  cv::Mat m(size, CV_8UC1);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x)
      m.at<uchar>(y, x) = static_cast<uchar>(rng.UniformInt(0, 255));
  }
  for (int i = 0; i < 12; ++i) {
    const cv::Point c(static_cast<int>(rng.UniformInt(0, size.width - 1)),
                      static_cast<int>(rng.UniformInt(0, size.height - 1)));
    const cv::Size half(static_cast<int>(rng.UniformInt(2, size.width / 3 + 2)),
                        static_cast<int>(rng.UniformInt(2, size.height / 3 + 2)));
    const cv::Scalar grey(static_cast<double>(rng.UniformInt(0, 255)));
    if (i % 2) {
      cv::ellipse(m, c, half, 0, 0, 360, grey, cv::FILLED);
    } else {
      cv::rectangle(m, cv::Rect(c - cv::Point(half), half), grey, cv::FILLED);
    }
  }
  return m;
}

cv::CascadeClassifier OpenCvCascade(const CascadeModel& model) {
  cv::FileStorage fs(CascadeToXml(model), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  cv::CascadeClassifier c;
  EXPECT_TRUE(c.read(fs.getFirstTopLevelNode()));
  return c;
}

// A W×H cascade of two stumps (one per stage) whose tests go either way about equally:
// LBP stumps with random halves of the 256 codes, or Haar sign tests (the second on 45°
// rectangles), so that a stage-0 rejection and an acceptance are both common.
CascadeModel HalfCascade(CascadeFeatureType type, int W, int H, uint64_t seed) {
  Rng rng = Rng::Derive(seed, "half_cascade", 0);
  CascadeModel m;
  m.type = type;
  m.width = W;
  m.height = H;
  for (int s = 0; s < 2; ++s) {
    CascadeNode node{0, -1, s, 0, {}};
    for (int& bits : node.subset) bits = static_cast<int>(rng.NextU64() & 0xffffffffu);
    CascadeTree tree{{node}, {1.0, -1.0}};
    m.stages.push_back({0.0, {tree}});
  }
  if (type == CascadeFeatureType::kLbp) {
    m.lbp = {{1, 2, W / 4, H / 5}, {W / 3, H / 3, W / 5, H / 6}};
  } else {
    // Left half against right half; then a 45° rectangle against its own corner.
    m.haar.push_back({{{0, 0, W, H, -1.f}, {W / 2, 0, W / 2, H, 2.f}}, false});
    const int side = W / 3;
    m.haar.push_back({{{side, 1, side, side, -1.f}, {side, 1, side / 2, side / 2, 4.f}}, true});
  }
  return m;
}

struct Tally {
  int cases = 0;      // comparisons made
  int non_empty = 0;  // of which OpenCV found something
  int grouped = 0;    // of which with min_neighbors > 0 and something found
};

// Compares our Detect with OpenCV's detectMultiScale (its overload with neighbour counts)
// on every image and option set.
void ExpectSameAsOpenCv(const CascadeModel& model, cv::CascadeClassifier& opencv,
                        const std::vector<cv::Mat>& images,
                        const std::vector<DetectOptions>& options, Tally* tally,
                        const std::string& name) {
  const CascadeDetector ours(model);
  for (size_t im = 0; im < images.size(); ++im) {
    for (const DetectOptions& o : options) {
      std::vector<cv::Rect> cv_rects;
      std::vector<int> cv_n;
      opencv.detectMultiScale(images[im], cv_rects, cv_n, o.scale_factor, o.min_neighbors, 0,
                              o.min_size, o.max_size);
      std::vector<int> our_n;
      const std::vector<cv::Rect> our_rects = ours.Detect(images[im], o, &our_n);
      const std::vector<Found> want = Sorted(cv_rects, cv_n), got = Sorted(our_rects, our_n);
      EXPECT_EQ(got.size(), want.size());
      EXPECT_TRUE(got == want) << name << ", image " << im << " (" << images[im].size() << "), "
                               << Text(o) << "\n ours:   " << Text(got)
                               << "\n opencv: " << Text(want);
      ++tally->cases;
      tally->non_empty += !want.empty();
      tally->grouped += !want.empty() && o.min_neighbors > 0;
    }
  }
}

// Scale factors × min_neighbors × size limits relative to the model's window: none; a
// minimum; a maximum; both; min == max between two scales of every factor (OpenCV then
// scans the nearest scale); a maximum below the window (OpenCV then scans scale 1).
std::vector<DetectOptions> OptionGrid(cv::Size window) {
  auto times = [&](double k) {
    return cv::Size(static_cast<int>(window.width * k), static_cast<int>(window.height * k));
  };
  const std::vector<std::pair<cv::Size, cv::Size>> limits = {
      {{}, {}},
      {times(1.6), {}},
      {{}, times(3.5)},
      {times(1.3), times(4.0)},
      {times(2.25), times(2.25)},
      {{}, window - cv::Size(1, 1)},
  };
  std::vector<DetectOptions> grid;
  for (double sf : {1.1, 1.2, 1.3}) {
    for (int mn : {0, 3}) {
      for (const auto& [lo, hi] : limits) grid.push_back(Options(sf, mn, lo, hi));
    }
  }
  return grid;
}

TEST(CascadeDetectorTest, StockCascadesFindWhatOpenCvFinds) {
  // Rendered worlds with painted faces; an odd size, where rounding and the last row of
  // windows differ from an even one.
  const std::vector<cv::Mat> images = {
      FaceScene("office", {320, 240},
                {{1, 100, 5, 10}, {10, 110, 115, 30}, {14, 60, 240, 20}, {22, 50, 250, 170}}),
      FaceScene("street", {257, 193}, {{13, 100, 5, 5}, {25, 105, 130, 70}, {6, 55, 30, 125}})};
  for (const char* file : {kAlt2, kFullBody, kLbpFace}) {
    SCOPED_TRACE(file);
    const CascadeModel model = LoadCascade(kOpenCvData + file);
    cv::CascadeClassifier opencv(kOpenCvData + file);
    ASSERT_FALSE(opencv.empty());
    Tally t;
    ExpectSameAsOpenCv(model, opencv, images, OptionGrid({model.width, model.height}), &t, file);
    EXPECT_EQ(t.cases, 72);
    // Not vacuous: windows were found (17 to 60 of the 72 cases), and for the face
    // cascades clusters of more than 3 (27 cases for alt2, 4 for LBP). The full-body
    // cascade fires only on single windows here.
    EXPECT_GE(t.non_empty, 8) << file;
    if (std::string(file) != kFullBody) {
      EXPECT_GE(t.grouped, 2) << file;
    }
  }
}

TEST(CascadeDetectorTest, HalfAcceptingCascadesMatchOpenCvWindowByWindow) {
  // Cascades that accept about a quarter of all windows: with min_neighbors 0 every scanned
  // position shows up or not, so the scale list, steps, the skip after a stage-0 rejection,
  // the stripes' last row and the mapping back to the image must all agree. Random image
  // sizes from just above the window up; square and tall windows; Haar with a tilted
  // feature and LBP. (Leaving out the stripes' rule, the float rounding of the mapping or
  // the clipping each fails here, and none fails the stock cascades' test above.)
  Rng rng(31);
  int cases = 0, windows = 0;
  for (const auto& [type, W, H] :
       {std::tuple{CascadeFeatureType::kLbp, 24, 24}, std::tuple{CascadeFeatureType::kLbp, 12, 20},
        std::tuple{CascadeFeatureType::kHaar, 20, 20},
        std::tuple{CascadeFeatureType::kHaar, 14, 28}}) {
    const CascadeModel model = HalfCascade(type, W, H, static_cast<uint64_t>(W * 100 + H));
    cv::CascadeClassifier opencv = OpenCvCascade(model);
    ASSERT_FALSE(opencv.empty());
    for (int k = 0; k < 8; ++k) {
      const cv::Size size(static_cast<int>(rng.UniformInt(W, 150)),
                          static_cast<int>(rng.UniformInt(H, 120)));
      const std::vector<cv::Mat> images = {RandomScene(rng, size)};
      std::vector<DetectOptions> options;
      for (double sf : {1.1, 1.2, 1.3}) {
        options.push_back(Options(sf, 0));
        options.push_back(Options(sf, 3));
        options.push_back(Options(sf, 0, {W + 5, H + 5}, {3 * W, 3 * H}));
      }
      Tally t;
      ExpectSameAsOpenCv(model, opencv, images, options, &t, "half cascade");
      cases += t.cases;
      windows += static_cast<int>(CascadeDetector(model).Detect(images[0], options[0]).size());
    }
  }
  EXPECT_EQ(cases, 4 * 8 * 9);
  EXPECT_GT(windows, 1000);  // not vacuous
}

TEST(CascadeDetectorTest, ScalesFollowOpenCvsRules) {
  using internal::DetectionScales;
  const cv::Size window(20, 20), image(320, 240);
  // Factors 1.1^k while round(20 · 1.1^k) <= 240: k = 0..26 (20 · 1.1^26 = 238.4).
  EXPECT_EQ(DetectionScales(image, window, Options(1.1, 3)).size(), 27u);
  // min 44×44: windows round(20 · 1.1^k) are 43 for k = 8 and 47 for k = 9, so 9..26.
  const std::vector<float> from44 = DetectionScales(image, window, Options(1.1, 3, {44, 44}));
  ASSERT_EQ(from44.size(), 18u);
  EXPECT_EQ(std::lround(20 * from44[0]), 47);
  // min == max == 45 lies between 43 and 47, both 2 away: the first of the nearest, 43.
  const std::vector<float> at45 =
      DetectionScales(image, window, Options(1.1, 3, {45, 45}, {45, 45}));
  ASSERT_EQ(at45.size(), 1u);
  EXPECT_EQ(std::lround(20 * at45[0]), 43);
  // A maximum below the window: nearest to min_size 0×0 is scale 1.
  EXPECT_EQ(DetectionScales(image, window, Options(1.1, 3, {}, {10, 10})), std::vector<float>{1.f});
  // A zero component of max_size means the image size.
  EXPECT_EQ(DetectionScales(image, window, Options(1.1, 3, {}, {0, 100})).size(), 27u);
  // A window that does not fit: nothing at all.
  EXPECT_TRUE(DetectionScales({19, 240}, window, Options(1.1, 3)).empty());

  // And OpenCV agrees on the corner cases (with min_neighbors 0 every scale shows).
  const CascadeModel model = HalfCascade(CascadeFeatureType::kLbp, 20, 20, 5);
  cv::CascadeClassifier opencv = OpenCvCascade(model);
  Rng rng(6);
  Tally t;
  ExpectSameAsOpenCv(model, opencv, {RandomScene(rng, {120, 90}), RandomScene(rng, {19, 90})},
                     {Options(1.1, 0, {45, 45}, {45, 45}), Options(1.1, 0, {}, {10, 10}),
                      Options(1.1, 0, {}, {0, 30}), Options(1.2, 0, {200, 200})},
                     &t, "corner cases");
  EXPECT_EQ(t.non_empty, 4);  // the first image, each scanned at one scale or more
}

TEST(CascadeDetectorTest, GroupingEqualsCvGroupRectangles) {
  // Clusters of jittered copies (1..8 each, some nested in others), in random order.
  Rng rng(41);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<cv::Rect> rects;
    const int clusters = static_cast<int>(rng.UniformInt(1, 12));
    for (int c = 0; c < clusters; ++c) {
      const int side = static_cast<int>(rng.UniformInt(10, 80));
      const cv::Point at(static_cast<int>(rng.UniformInt(0, 200)),
                         static_cast<int>(rng.UniformInt(0, 200)));
      const int copies = static_cast<int>(rng.UniformInt(1, 8));
      for (int i = 0; i < copies; ++i) {
        const int j = side / 8 + 1;
        rects.emplace_back(at.x + static_cast<int>(rng.UniformInt(-j, j)),
                           at.y + static_cast<int>(rng.UniformInt(-j, j)),
                           side + static_cast<int>(rng.UniformInt(-j, j)),
                           side + static_cast<int>(rng.UniformInt(-j, j)));
      }
    }
    for (size_t i = rects.size(); i > 1; --i)
      std::swap(rects[i - 1], rects[static_cast<size_t>(rng.UniformInt(0, i - 1))]);
    for (int threshold : {0, 1, 2, 3, 5}) {
      std::vector<cv::Rect> want = rects;
      std::vector<int> want_n;
      cv::groupRectangles(want, want_n, threshold, 0.2);
      std::vector<int> got_n;
      const std::vector<cv::Rect> got = internal::GroupRectangles(rects, threshold, 0.2, &got_n);
      ASSERT_EQ(got, want) << "trial " << trial << ", threshold " << threshold;
      ASSERT_EQ(got_n, want_n) << "trial " << trial << ", threshold " << threshold;
    }
  }
}

TEST(CascadeDetectorTest, ResultDoesNotDependOnTheThreadCount) {
  const CascadeDetector detector(LoadCascade(kOpenCvData + kLbpFace));
  const cv::Mat image = FaceScene("house", {200, 150}, {{7, 100, 40, 20}});
  // The scan's scales and rows are TBB tasks: one worker, then two.
  std::vector<int> n1, n2;
  std::vector<cv::Rect> one, two;
  {
    const tbb::global_control only(tbb::global_control::max_allowed_parallelism, 1);
    one = detector.Detect(image, Options(1.1, 0), &n1);
  }
  {
    const tbb::global_control both(tbb::global_control::max_allowed_parallelism, 2);
    two = detector.Detect(image, Options(1.1, 0), &n2);
  }
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, two);
  EXPECT_EQ(n1, n2);
  EXPECT_TRUE(std::is_sorted(one.begin(), one.end(), [](const cv::Rect& a, const cv::Rect& b) {
    return std::tie(a.x, a.y, a.width, a.height) < std::tie(b.x, b.y, b.width, b.height);
  }));
}

TEST(CascadeDetectorTest, ASharedPyramidGivesTheSameDetections) {
  // Three cascades scan one image through one pyramid: alt2 (upright Haar) and the full
  // body (tilted Haar) at scale factor 1.1 share their levels, the LBP face at 1.2 adds its
  // own; each finds what it finds with its own pyramid.
  const CascadeDetector alt2(LoadCascade(kOpenCvData + kAlt2));
  const CascadeDetector body(LoadCascade(kOpenCvData + kFullBody));
  const CascadeDetector lbp(LoadCascade(kOpenCvData + kLbpFace));
  ASSERT_FALSE(alt2.evaluator().needs_tilted());
  ASSERT_TRUE(body.evaluator().needs_tilted());
  const cv::Mat image = FaceScene("house", {200, 150}, {{7, 100, 40, 20}});
  const DetectOptions at11 = Options(1.1, 0), at12 = Options(1.2, 0);
  const ImagePyramid pyramid =
      ImagePyramid::Of(image, {{&alt2, &at11}, {&body, &at11}, {&lbp, &at12}});
  // The levels: one per size over the three scale lists (the 1.1 and 1.2 lists meet at 1).
  std::set<std::pair<int, int>> sizes;
  for (const auto& [d, o] : {std::pair{&alt2, &at11}, std::pair{&body, &at11}, std::pair{&lbp, &at12}}) {
    const CascadeModel& m = d->evaluator().model();
    for (float f : internal::DetectionScales(image.size(), {m.width, m.height}, *o)) {
      const cv::Size z = internal::LevelSize(image.size(), f);
      sizes.insert({z.width, z.height});
    }
  }
  EXPECT_EQ(pyramid.levels(), sizes.size());
  ASSERT_NE(pyramid.Level({200, 150}), nullptr);
  EXPECT_FALSE(pyramid.Level({200, 150})->tilted.empty());  // the body scans it
  EXPECT_EQ(pyramid.Level({199, 150}), nullptr);
  for (const auto& [d, o] : {std::pair{&alt2, &at11}, std::pair{&body, &at11}, std::pair{&lbp, &at12}}) {
    DetectStats own, shared;
    const std::vector<Detection> a = d->DetectScored(image, *o, &own);
    const std::vector<Detection> b = d->DetectScored(image, *o, &shared, nullptr, nullptr, &pyramid);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].box, b[i].box);
      EXPECT_EQ(a[i].neighbors, b[i].neighbors);
      EXPECT_EQ(a[i].score, b[i].score);
    }
    EXPECT_EQ(own.windows, shared.windows);
  }
  EXPECT_FALSE(lbp.DetectScored(image, at12, nullptr, nullptr, nullptr, &pyramid).empty());
  // A pyramid of another image is refused.
  const cv::Mat other(100, 120, CV_8UC1, cv::Scalar(128));
  EXPECT_THROW(alt2.DetectScored(other, at11, nullptr, nullptr, nullptr, &pyramid), std::invalid_argument);
}

TEST(CascadeDetectorTest, ScoresAreOpenCvsLevelWeights) {
  // detectMultiScale3 with outputRejectLevels: the rectangles are the plain ones and each
  // weight is the largest last-stage sum of its cluster.
  const cv::Mat image = FaceScene(
      "office", {320, 240}, {{1, 100, 5, 10}, {10, 110, 115, 30}, {22, 50, 250, 170}});
  for (const char* file : {kAlt2, kLbpFace}) {
    SCOPED_TRACE(file);
    const CascadeDetector ours(LoadCascade(kOpenCvData + file));
    cv::CascadeClassifier opencv(kOpenCvData + file);
    int compared = 0;
    for (int mn : {0, 3}) {
      std::vector<cv::Rect> rects;
      std::vector<int> levels;
      std::vector<double> weights;
      opencv.detectMultiScale(image, rects, levels, weights, 1.1, mn, 0, {}, {}, true);
      std::vector<std::tuple<int, int, int, int, double>> want, got;
      for (size_t i = 0; i < rects.size(); ++i)
        want.emplace_back(rects[i].x, rects[i].y, rects[i].width, rects[i].height, weights[i]);
      for (const Detection& d : ours.DetectScored(image, Options(1.1, mn)))
        got.emplace_back(d.box.x, d.box.y, d.box.width, d.box.height, d.score);
      std::sort(want.begin(), want.end());
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got.size(), want.size()) << "min_neighbors " << mn;
      for (size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(std::get<0>(got[i]), std::get<0>(want[i]));
        EXPECT_EQ(std::get<1>(got[i]), std::get<1>(want[i]));
        EXPECT_NEAR(std::get<4>(got[i]), std::get<4>(want[i]), 1e-9) << "detection " << i;
        ++compared;
      }
    }
    EXPECT_GE(compared, 3);  // not vacuous: the painted faces are found
  }
}

TEST(CascadeDetectorTest, DetectionsByStagesEqualCutCascades) {
  const CascadeModel full = LoadCascade(kOpenCvData + kAlt2);
  const cv::Mat image = FaceScene("street", {257, 193}, {{13, 100, 5, 5}, {25, 105, 130, 70}});
  const DetectOptions o = Options(1.2, 3);
  const std::vector<std::vector<Detection>> by_k = CascadeDetector(full).DetectByStages(image, o);
  ASSERT_EQ(by_k.size(), full.stages.size());
  for (int k : {1, 2, 7, static_cast<int>(full.stages.size())}) {
    CascadeModel cut = full;
    cut.stages.resize(k);
    const std::vector<Detection> want = CascadeDetector(cut).DetectScored(image, o);
    const std::vector<Detection>& got = by_k[k - 1];
    ASSERT_EQ(got.size(), want.size()) << "k " << k;
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].box, want[i].box) << "k " << k;
      EXPECT_EQ(got[i].neighbors, want[i].neighbors) << "k " << k;
      EXPECT_EQ(got[i].score, want[i].score) << "k " << k;
    }
  }
  // Fewer stages accept more: one stage finds far more than the whole cascade.
  EXPECT_GT(by_k.front().size(), by_k.back().size());
}

// The boxes of `d` that lie wholly between columns x0 and x1.
std::vector<cv::Rect> BoxesWithin(const std::vector<Detection>& d, int x0, int x1) {
  std::vector<cv::Rect> out;
  for (const Detection& e : d) {
    if (e.box.x >= x0 && e.box.x + e.box.width <= x1) out.push_back(e.box);
  }
  return out;
}

TEST(CascadeDetectorTest, EdgePruningDropsFlatWindowsAndKeepsTexturedOnes) {
  // Left half: pixel noise (edges everywhere). Right half: smooth waves (gradients of
  // at most 2.4 grey levels per pixel, far below the Canny thresholds: no edges). An LBP
  // cascade that accepts about a quarter of all windows, with no variance gate, fires on
  // both halves; with pruning, nothing on the waves and exactly the same windows inside the
  // textured half (rows are scanned left to right, so the textured half is visited at the
  // same positions either way).
  const int W = 240, H = 120, half = W / 2;
  cv::Mat image(H, W, CV_8UC1);
  Rng rng(5);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < half; ++x) image.at<uchar>(y, x) = static_cast<uchar>(rng.UniformInt(0, 255));
    for (int x = half; x < W; ++x) {
      image.at<uchar>(y, x) =
          cv::saturate_cast<uchar>(120 + 30 * std::sin(x * 2 * CV_PI / 80) * std::cos(y * 0.05));
    }
  }
  const CascadeDetector detector(HalfCascade(CascadeFeatureType::kLbp, 24, 24, 2424));
  DetectOptions plain = Options(1.2, 0);
  DetectOptions pruned = plain;
  pruned.edges.enabled = true;
  DetectStats plain_stats, pruned_stats;
  const std::vector<Detection> all = detector.DetectScored(image, plain, &plain_stats);
  const std::vector<Detection> kept = detector.DetectScored(image, pruned, &pruned_stats);
  EXPECT_GT(BoxesWithin(all, half, W).size(), 10u);  // the cascade does fire on the waves
  EXPECT_TRUE(BoxesWithin(kept, half, W).empty());
  EXPECT_GT(BoxesWithin(all, 0, half).size(), 10u);
  EXPECT_EQ(BoxesWithin(kept, 0, half), BoxesWithin(all, 0, half));
  EXPECT_EQ(plain_stats.pruned, 0);
  // About the waves' share of the visited positions is pruned.
  EXPECT_GT(pruned_stats.pruned, pruned_stats.windows / 4);
  EXPECT_LT(pruned_stats.pruned, pruned_stats.windows * 3 / 4);

  // The edge map made once by the caller gives the same scan.
  const cv::Mat edges = CascadeDetector::EdgeIntegral(image, pruned.edges);
  DetectStats shared_stats;
  const std::vector<Detection> shared =
      detector.DetectScored(image, pruned, &shared_stats, nullptr, &edges);
  ASSERT_EQ(shared.size(), kept.size());
  for (size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(shared[i].box, kept[i].box);
  EXPECT_EQ(shared_stats.pruned, pruned_stats.pruned);
  const cv::Mat small = CascadeDetector::EdgeIntegral(image(cv::Rect(0, 0, 100, 100)), pruned.edges);
  EXPECT_THROW(detector.DetectScored(image, pruned, nullptr, nullptr, &small), std::invalid_argument);

  DetectOptions bad = pruned;
  bad.edges.min_density = 1.5;
  EXPECT_THROW(detector.DetectScored(image, bad), std::invalid_argument);
  bad = pruned;
  bad.edges.canny_low = 200;
  EXPECT_THROW(detector.DetectScored(image, bad), std::invalid_argument);
}

// A window mask drops the windows whose centre holds too few candidates before the cascade:
// with every pixel a candidate nothing changes; with the left half's pixels only, the right
// half's windows are all dropped and the left half's kept exactly (rows run left to right,
// so the left half is visited at the same positions either way).
TEST(CascadeDetectorTest, AWindowMaskDropsWindowsWithTooFewCandidates) {
  const int W = 240, H = 120, half = W / 2;
  cv::Mat image(H, W, CV_8UC1);
  Rng rng(9);
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) image.at<uchar>(y, x) = static_cast<uchar>(rng.UniformInt(0, 255));
  }
  const CascadeDetector detector(HalfCascade(CascadeFeatureType::kLbp, 24, 24, 2424));
  const DetectOptions o = Options(1.2, 0);
  DetectStats plain, everything, left_only;
  const std::vector<Detection> all = detector.DetectScored(image, o, &plain);
  cv::Mat candidates(H, W, CV_8UC1, cv::Scalar(1));
  WindowMask mask = WindowMask::Of(candidates, 0.6, 0.5);
  const std::vector<Detection> same = detector.DetectScored(image, o, &everything, &mask);
  ASSERT_EQ(same.size(), all.size());
  for (size_t i = 0; i < all.size(); ++i) EXPECT_EQ(same[i].box, all[i].box);
  EXPECT_EQ(everything.masked, 0);
  candidates(cv::Rect(half, 0, W - half, H)).setTo(0);
  mask = WindowMask::Of(candidates, 0.6, 0.5);
  const std::vector<Detection> left = detector.DetectScored(image, o, &left_only, &mask);
  EXPECT_GT(BoxesWithin(all, half, W).size(), 10u);  // the cascade does fire on the right
  EXPECT_TRUE(BoxesWithin(left, half, W).empty());
  EXPECT_GT(BoxesWithin(all, 0, half).size(), 10u);
  EXPECT_EQ(BoxesWithin(left, 0, half), BoxesWithin(all, 0, half));
  EXPECT_GT(left_only.masked, left_only.windows / 4);

  mask.min_share = 1.5;
  EXPECT_THROW(detector.DetectScored(image, o, nullptr, &mask), std::invalid_argument);
  mask.min_share = 0.5;
  mask = WindowMask::Of(cv::Mat(10, 10, CV_8UC1, cv::Scalar(1)), 0.6, 0.5);
  EXPECT_THROW(detector.DetectScored(image, o, nullptr, &mask), std::invalid_argument);
}

TEST(CascadeDetectorTest, MirroredCascadeSeesTheMirrorImage) {
  // Every window of an image and its mirror: the mirrored cascade on the mirrored image
  // passes exactly as many stages as the original on the original (Haar upright and 45°
  // features, LBP codes, stock and synthetic cascades).
  Rng rng(77);
  // HalfCascade's 45° feature touches the window's left edge (no mirror): moved right by 1.
  auto movable = [](CascadeModel m) {
    for (HaarRect& r : m.haar[1].rects) r.x += 1;
    return m;
  };
  std::vector<std::pair<std::string, CascadeModel>> models = {
      {"half haar", movable(HalfCascade(CascadeFeatureType::kHaar, 20, 20, 11))},
      {"half haar tall", movable(HalfCascade(CascadeFeatureType::kHaar, 14, 28, 12))},
      {"half lbp", HalfCascade(CascadeFeatureType::kLbp, 24, 24, 13)},
      {"alt2", LoadCascade(kOpenCvData + kAlt2)},
      {"lbp face", LoadCascade(kOpenCvData + kLbpFace)}};
  for (const auto& [name, model] : models) {
    SCOPED_TRACE(name);
    const CascadeModel mirrored = MirrorCascade(model);
    const CascadeEvaluator a(model), b(mirrored);
    const cv::Mat image = RandomScene(rng, {97, 61});
    cv::Mat flipped;
    cv::flip(image, flipped, 1);
    const IntegralImages ia = IntegralImages::Of(image, true), ib = IntegralImages::Of(flipped, true);
    int windows = 0, accepted = 0;
    for (int y = 0; y + model.height < image.rows; ++y) {
      for (int x = 0; x + model.width < image.cols; ++x) {
        const int xm = image.cols - x - model.width;
        const int want = a.StagesPassed(ia, x, y);
        ASSERT_EQ(b.StagesPassed(ib, xm, y), want) << "window " << x << "," << y;
        ++windows;
        accepted += want == a.stage_count();
      }
    }
    EXPECT_GT(windows, 500);
    if (name.rfind("half", 0) == 0) {
      EXPECT_GT(accepted, windows / 20);  // both outcomes seen
    }
  }
  // A 45° feature at the window's left edge has no mirror inside the window.
  CascadeModel edge = HalfCascade(CascadeFeatureType::kHaar, 20, 20, 11);
  edge.haar[1].rects = {{3, 1, 3, 3, -1.f}, {3, 1, 1, 1, 9.f}};
  EXPECT_THROW(MirrorCascade(edge), CascadeError);
}

TEST(CascadeDetectorTest, OptionsAsJsonNameEveryField) {
  DetectOptions o = Options(1.25, 4, {24, 36}, {200, 300});
  o.edges.enabled = true;
  o.edges.canny_low = 30;
  o.edges.canny_high = 90;
  o.edges.min_density = 0.1;
  EXPECT_EQ(o.ToJson().dump(),
            R"({"scale_factor":1.25,"min_neighbors":4,"min_size":[24,36],"max_size":[200,300],)"
            R"("edge_pruning":true,"canny_low":30.0,"canny_high":90.0,"min_edge_density":0.1})");
}

TEST(CascadeDetectorTest, BadOptionsAndImagesAreRejectedByName) {
  auto message = [](const DetectOptions& o) {
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(Options(1.1, 3)), "no error");
  EXPECT_EQ(message(Options(1.1, 0, {30, 30}, {30, 30})), "no error");
  EXPECT_EQ(message(Options(1.1, 0, {30, 30}, {0, 20})), "no error");  // max unset
  EXPECT_EQ(message(Options(1.0, 3)), "DetectOptions: scale_factor (1) must be finite and > 1");
  EXPECT_EQ(message(Options(0.5, 3)), "DetectOptions: scale_factor (0.5) must be finite and > 1");
  EXPECT_EQ(message(Options(std::nan(""), 3)),
            "DetectOptions: scale_factor (nan) must be finite and > 1");
  EXPECT_EQ(message(Options(1.1, -1)), "DetectOptions: min_neighbors (-1) must be >= 0");
  EXPECT_EQ(message(Options(1.1, 3, {-1, 5})),
            "DetectOptions: min_size (-1x5) must not be negative");
  EXPECT_EQ(message(Options(1.1, 3, {}, {5, -2})),
            "DetectOptions: max_size (5x-2) must not be negative");
  EXPECT_EQ(message(Options(1.1, 3, {40, 40}, {30, 50})),
            "DetectOptions: min_size (40x40) must not exceed max_size (30x50)");

  const CascadeDetector detector(LoadCascade(kOpenCvData + kAlt2));
  const cv::Mat grey(60, 60, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(detector.Detect(grey, Options(1.0, 3)), std::invalid_argument);
  EXPECT_THROW(detector.Detect(cv::Mat(60, 60, CV_8UC3), Options(1.1, 3)), std::invalid_argument);
  std::vector<int> n = {7};
  EXPECT_TRUE(detector.Detect(cv::Mat(), Options(1.1, 3), &n).empty());
  EXPECT_TRUE(n.empty());
  EXPECT_TRUE(detector.Detect(cv::Mat(19, 60, CV_8UC1), Options(1.1, 0)).empty());
}

}  // namespace
}  // namespace mjr::sensor
