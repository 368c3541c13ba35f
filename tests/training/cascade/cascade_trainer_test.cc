#include "training/cascade/cascade_trainer.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/random.h"
#include "tests/training/cascade/synthetic_windows.h"
#include "training/cascade/features.h"

namespace mjr::training {
namespace {

constexpr int kW = 12, kH = 12;

cv::Mat Noise(Rng& rng, int w, int h) { return synthetic::NoiseWindow(rng, w, h); }
cv::Mat Pattern(Rng& rng) { return synthetic::BarWindow(rng, kW, kH, 15); }

CascadeTrainOptions Options() {
  CascadeTrainOptions o;
  o.width = kW;
  o.height = kH;
  o.num_pos = 150;
  o.num_neg = 150;
  o.num_stages = 10;
  o.stage.threads = 2;
  return o;
}

TEST(CascadeTrainerTest, TrainsStagesOnMinedNegativesAndOpenCvLoadsTheResult) {
  Rng rng(4);
  std::vector<cv::Mat> pool, backgrounds;
  for (int i = 0; i < 400; ++i) pool.push_back(Pattern(rng));
  for (int i = 0; i < 40; ++i) backgrounds.push_back(Noise(rng, 64, 64));
  NegativeSource neg(backgrounds, kW, kH);
  int calls = 0;
  const CascadeTrainResult r =
      TrainCascade(pool, neg, Options(), [&](const CascadeTrainResult& so_far) {
        ++calls;
        EXPECT_EQ(so_far.model.stages.size(), so_far.stages.size());
      });
  std::printf("%zu stages (%s)\n", r.stages.size(), r.stop_reason.c_str());
  ASSERT_GE(r.stages.size(), 1u);
  EXPECT_EQ(calls, static_cast<int>(r.stages.size()));
  for (const StageReport& s : r.stages) {
    std::printf(
        "  stage %d: %zu stumps, hit %.3f, fa %.3f, acceptance %.2e of %ld windows, %d positives "
        "used\n",
        s.index, s.result.stage.trees.size(), s.result.hit_rate, s.result.false_alarm,
        s.acceptance_ratio, s.windows_scanned, s.positives_consumed);
    EXPECT_GT(s.windows_scanned, 0);
    EXPECT_GE(s.result.hit_rate, 0.995);
  }
  // Later stages mine harder: the acceptance ratio falls.
  ASSERT_GE(r.stages.size(), 2u);
  EXPECT_LT(r.stages.back().acceptance_ratio, r.stages.front().acceptance_ratio);
  cv::FileStorage fs(sensor::CascadeToXml(r.model),
                     cv::FileStorage::READ | cv::FileStorage::MEMORY);
  cv::CascadeClassifier c;
  EXPECT_TRUE(c.read(fs.getFirstTopLevelNode()));
}

TEST(CascadeTrainerTest, TooFewPositivesAndExhaustedNegativesStopWithTheirCause) {
  Rng rng(5);
  std::vector<cv::Mat> pool;
  for (int i = 0; i < 100; ++i) pool.push_back(Pattern(rng));
  NegativeSource plenty({Noise(rng, 48, 40)}, kW, kH);
  const CascadeTrainResult few = TrainCascade(pool, plenty, Options());
  EXPECT_TRUE(few.stages.empty());
  EXPECT_EQ(few.stop, CascadeTrainResult::Stop::kTooFewPositives);
  EXPECT_FALSE(few.complete());
  EXPECT_NE(few.stop_reason.find("too few positives: stage 0 needs 150"), std::string::npos)
      << few.stop_reason;

  for (int i = 0; i < 300; ++i) pool.push_back(Pattern(rng));
  NegativeSource tiny({Noise(rng, kW, kH)}, kW, kH);  // one window per pass, 36 passes
  const CascadeTrainResult exhausted = TrainCascade(pool, tiny, Options());
  EXPECT_TRUE(exhausted.stages.empty());
  EXPECT_EQ(exhausted.stop, CascadeTrainResult::Stop::kNegativesExhausted);
  EXPECT_NE(exhausted.stop_reason.find("negatives exhausted before stage 0"), std::string::npos)
      << exhausted.stop_reason;
  EXPECT_TRUE(tiny.exhausted());

  // Backgrounds that are the positives themselves: no stump can lower the false alarms.
  std::vector<cv::Mat> noise_pool;
  for (int i = 0; i < 300; ++i) noise_pool.push_back(Noise(rng, kW, kH));
  NegativeSource bg(noise_pool, kW, kH);
  CascadeTrainOptions o = Options();
  o.stage.stall_rounds = 8;
  const CascadeTrainResult stalled = TrainCascade(noise_pool, bg, o);
  EXPECT_TRUE(stalled.stages.empty());
  EXPECT_EQ(stalled.stop, CascadeTrainResult::Stop::kStalled);
  EXPECT_NE(stalled.stop_reason.find("stalled at stage 0"), std::string::npos)
      << stalled.stop_reason;
}

// A cascade of one stump on a random feature that accepts about half of the noise windows.
sensor::CascadeModel HalfCascade() {
  sensor::CascadeModel m;
  m.width = kW;
  m.height = kH;
  m.haar = GenerateHaarFeatures(kW, kH, HaarMode::kBasic);
  m.stages.push_back({0, {{{{0, -1, 17, 0.0, {}}}, {-1, 1}}}});
  return m;
}

TEST(CascadeTrainerTest, MiningTakesTheFirstAcceptedWindowsOfTheSweepWhateverTheThreads) {
  Rng rng(8);
  std::vector<cv::Mat> backgrounds;
  for (int i = 0; i < 7; ++i) backgrounds.push_back(Noise(rng, 40 + 3 * i, 30 + 2 * i));
  const sensor::CascadeEvaluator half(HalfCascade());
  auto mine = [&](int threads, long start, int n, long* end) {
    NegativeSource src(backgrounds, kW, kH);
    src.Seek(start);
    std::vector<cv::Mat> out;
    src.Mine(half, n, threads, std::numeric_limits<long>::max(), &out);
    *end = src.position();
    return out;
  };
  long end1 = 0, end2 = 0;
  const std::vector<cv::Mat> a = mine(1, 0, 500, &end1), b = mine(2, 0, 500, &end2);
  ASSERT_EQ(a.size(), 500u);
  ASSERT_EQ(b.size(), a.size());
  EXPECT_EQ(end1, end2);
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(cv::norm(a[i], b[i], cv::NORM_INF), 0) << i;
  // Resuming at the position continues the sweep: the same as mining from the start and
  // skipping the units already used.
  long end3 = 0, end4 = 0;
  const std::vector<cv::Mat> c = mine(2, end1, 300, &end3);
  NegativeSource whole(backgrounds, kW, kH);
  std::vector<cv::Mat> all;
  whole.Mine(half, 100000, 2, std::numeric_limits<long>::max(), &all);
  EXPECT_TRUE(whole.exhausted());
  const std::vector<cv::Mat> d = mine(2, end1, 300, &end4);
  ASSERT_EQ(c.size(), 300u);
  for (size_t i = 0; i < c.size(); ++i) ASSERT_EQ(cv::norm(c[i], d[i], cv::NORM_INF), 0) << i;
  // Every window of the sweep is distinct in position, so the sweep holds passes × windows.
  EXPECT_GT(all.size(), a.size() + c.size());

  // max_windows stops at a unit boundary once that many windows were scanned.
  NegativeSource capped(backgrounds, kW, kH);
  std::vector<cv::Mat> few;
  const long scanned = capped.Mine(half, 100000, 2, 1000, &few);
  EXPECT_GE(scanned, 1000);
  EXPECT_LT(scanned, 1000 + 2000);  // one unit holds fewer than 2000 windows here
  EXPECT_FALSE(capped.exhausted());
}

// The sweep as NegativeSource's header describes it, written out window by window with
// the plain evaluator: `img` at the scales first · phase · √2^k (and at full resolution when
// `full`), windows from (ox, oy) in steps of (sx, sy), in (scale, y, x) order.
// accepted_at (when given) gets *scanned as it stood at each accepted window.
// Windows overlapping one of `exclude` (image pixels: a window of a level scaled by s covers
// its rectangle divided by s) are skipped.
void ReferenceSweep(const sensor::CascadeEvaluator& ev, const cv::Mat& img, double phase, bool full,
                    int ox, int oy, int sx, int sy, std::vector<cv::Mat>* accepted, long* scanned,
                    std::vector<long>* accepted_at = nullptr,
                    const std::vector<NegativeSource::Excluded>& exclude = {}) {
  const double first =
      std::max(static_cast<double>(kW) / img.cols, static_cast<double>(kH) / img.rows);
  for (double scale = first * phase;; scale *= std::sqrt(2.0)) {
    if (scale >= 1.0 && !full) break;
    cv::Mat level = img, scaled;
    if (scale < 1.0) {
      cv::resize(img, scaled,
                 cv::Size(std::max(kW, static_cast<int>(std::lround(img.cols * scale))),
                          std::max(kH, static_cast<int>(std::lround(img.rows * scale)))),
                 0, 0, cv::INTER_LINEAR_EXACT);
      level = scaled;
    }
    const sensor::IntegralImages ii = sensor::IntegralImages::Of(level, ev.needs_tilted());
    const double kx = static_cast<double>(level.cols) / img.cols;
    const double ky = static_cast<double>(level.rows) / img.rows;
    for (int y = oy; y + kH <= level.rows; y += sy) {
      for (int x = ox; x + kW <= level.cols; x += sx) {
        const cv::Rect2d in_image(x / kx, y / ky, kW / kx, kH / ky);
        bool skip = false;
        for (const NegativeSource::Excluded& e : exclude) {
          // IoU is the same in the image as on the level (both axes scale every area alike).
          const double inter = (in_image & cv::Rect2d(e.box)).area();
          const double uni = in_image.area() + e.box.area() - inter;
          skip |= inter > 0 && (e.min_iou <= 0 || inter >= e.min_iou * uni);
        }
        if (skip) continue;
        ++*scanned;
        if (!ev.Accepts(ii, x, y)) continue;
        accepted->push_back(level(cv::Rect(x, y, kW, kH)).clone());
        if (accepted_at) accepted_at->push_back(*scanned);
      }
    }
    if (scale >= 1.0) break;
  }
}

void ExpectSameWindows(const std::vector<cv::Mat>& a, const std::vector<cv::Mat>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(cv::norm(a[i], b[i], cv::NORM_INF), 0) << i;
}

TEST(CascadeTrainerTest, TheSweepIsEveryPassOfEveryImageThenEveryViewOfEachFrame) {
  Rng rng(12);
  const std::vector<cv::Mat> backgrounds = {Noise(rng, 47, 31), Noise(rng, 30, 52)};
  const sensor::CascadeEvaluator half(HalfCascade());
  std::vector<cv::Mat> expected;
  std::vector<long> expected_at;
  long expected_scanned = 0;
  const int passes = (kW / 2) * (kH / 2);
  for (long u = 0; u < passes * 2L; ++u) {
    const int p = static_cast<int>(u / 2);
    ReferenceSweep(half, backgrounds[u % 2], 1.0, true, p % (kW / 2), p / (kW / 2), kW / 2, kH / 2,
                   &expected, &expected_scanned, &expected_at);
  }
  NegativeSource src(backgrounds, kW, kH);
  std::vector<cv::Mat> got;
  EXPECT_EQ(src.Mine(half, 1 << 30, 2, std::numeric_limits<long>::max(), &got), expected_scanned);
  EXPECT_TRUE(src.exhausted());
  ExpectSameWindows(got, expected);
  // Mining 500: the windows counted are those up to the 500th accepted one, as
  // traincascade's acceptance ratio counts them.
  NegativeSource first(backgrounds, kW, kH);
  std::vector<cv::Mat> five_hundred;
  ASSERT_GT(expected.size(), 500u);
  EXPECT_EQ(first.Mine(half, 500, 2, std::numeric_limits<long>::max(), &five_hundred),
            expected_at[499]);

  // Frame 0: the frame and its mirror on the √2 chain, then both on the chains started
  // 2^(1/8), 2^(2/8) and 2^(3/8) higher (without full resolution), every offset.
  const cv::Mat frame = Noise(rng, 61, 45);
  cv::Mat mirrored;
  cv::flip(frame, mirrored, 1);
  std::vector<cv::Mat> frame_windows;
  std::vector<long> frame_at;
  long frame_scanned = 0;
  for (int chain = 0; chain < 4; ++chain) {
    for (const cv::Mat& img : {frame, mirrored}) {
      ReferenceSweep(half, img, std::pow(2.0, chain / 8.0), chain == 0, 0, 0, 1, 1, &frame_windows,
                     &frame_scanned, &frame_at);
    }
  }
  NegativeSource rendered(backgrounds, kW, kH);
  rendered.SetRenderer([&](long k) { return k == 0 ? frame : Noise(rng, 61, 45); });
  rendered.Seek(rendered.background_units());
  std::vector<cv::Mat> from_frame;
  EXPECT_EQ(rendered.Mine(half, static_cast<int>(frame_windows.size()), 1,
                          std::numeric_limits<long>::max(), &from_frame),
            frame_at.back());
  EXPECT_EQ(rendered.frames_used(), 1);
  ExpectSameWindows(from_frame, frame_windows);
  // The views hold more than six times the plain frame's windows.
  long plain = 0;
  std::vector<cv::Mat> unused;
  ReferenceSweep(half, frame, 1.0, true, 0, 0, 1, 1, &unused, &plain);
  EXPECT_GT(frame_scanned, 6 * plain);
}

TEST(CascadeTrainerTest, WindowsOverlappingAnExcludedBoxAreNeitherMinedNorCounted) {
  // Image 0 is flat (σ 0: OpenCV's gate rejects every window) but for a noise patch, which
  // is excluded; image 1 is noise with one corner excluded.
  Rng rng(21);
  cv::Mat patched(40, 50, CV_8UC1, cv::Scalar(128));
  const cv::Rect patch(14, 9, 20, 18);
  Noise(rng, patch.width, patch.height).copyTo(patched(patch));
  const cv::Mat noise = Noise(rng, 37, 29);
  const std::vector<cv::Mat> backgrounds = {patched, noise};
  const std::vector<std::vector<NegativeSource::Excluded>> boxes = {{{patch, 0}},
                                                                    {{cv::Rect(0, 0, 15, 11), 0}}};
  const sensor::CascadeEvaluator half(HalfCascade());
  std::vector<cv::Mat> expected;
  long expected_scanned = 0;
  const int passes = (kW / 2) * (kH / 2);
  for (long u = 0; u < passes * 2L; ++u) {
    const int p = static_cast<int>(u / 2);
    ReferenceSweep(half, backgrounds[u % 2], 1.0, true, p % (kW / 2), p / (kW / 2), kW / 2, kH / 2,
                   &expected, &expected_scanned, nullptr, boxes[u % 2]);
  }
  NegativeSource src(backgrounds, kW, kH);
  src.SetExclusions(boxes);
  std::vector<cv::Mat> got;
  EXPECT_EQ(src.Mine(half, 1 << 30, 2, std::numeric_limits<long>::max(), &got), expected_scanned);
  ExpectSameWindows(got, expected);
  // The patch is the only texture of image 0, so it gives nothing once excluded: every
  // window mined is image 1's (none is flat).
  for (const cv::Mat& w : got) {
    cv::Scalar mean, sd;
    cv::meanStdDev(w, mean, sd);
    EXPECT_GT(sd[0], 10);
  }
  NegativeSource open(backgrounds, kW, kH);
  std::vector<cv::Mat> all;
  const long all_scanned = open.Mine(half, 1 << 30, 2, std::numeric_limits<long>::max(), &all);
  EXPECT_GT(all_scanned, expected_scanned);
  EXPECT_GT(all.size(), got.size());
  EXPECT_THROW(src.SetExclusions({{{patch, 0}}}), std::invalid_argument);
}

TEST(CascadeTrainerTest, ABoxWithAMinimumIoUSkipsOnlyTheWindowsThatOverlapItThatMuch) {
  // Noise with a 20x20 box excluded at IoU 0.3: a 12x12 window at the box's corner on the
  // full-resolution level (inside it) has an IoU of 144 / 400 = 0.36 and is skipped; one at
  // (22, 20), overlapping it by 8x8, has 64 / (144 + 400 - 64) = 0.13 and is mined. The sweep matches
  // the reference window by window, and scans more than excluding every overlapping
  // window and fewer than excluding none.
  Rng rng(23);
  const std::vector<cv::Mat> backgrounds = {Noise(rng, 50, 40)};
  const cv::Rect box(10, 8, 20, 20);
  const sensor::CascadeEvaluator half(HalfCascade());
  auto sweep = [&](const std::vector<NegativeSource::Excluded>& ex, long* scanned) {
    std::vector<cv::Mat> expected;
    const int passes = (kW / 2) * (kH / 2);
    for (int p = 0; p < passes; ++p) {
      ReferenceSweep(half, backgrounds[0], 1.0, true, p % (kW / 2), p / (kW / 2), kW / 2, kH / 2,
                     &expected, scanned, nullptr, ex);
    }
    NegativeSource src(backgrounds, kW, kH);
    src.SetExclusions({ex});
    std::vector<cv::Mat> got;
    EXPECT_EQ(src.Mine(half, 1 << 30, 2, std::numeric_limits<long>::max(), &got), *scanned);
    ExpectSameWindows(got, expected);
    return got;
  };
  long part = 0, any = 0, none = 0;
  const std::vector<cv::Mat> mined = sweep({{box, 0.3}}, &part);
  sweep({{box, 0}}, &any);
  sweep({}, &none);
  EXPECT_GT(part, any);
  EXPECT_LT(part, none);
  auto has = [&](const cv::Rect& r) {
    const cv::Mat w = backgrounds[0](r);
    return std::any_of(mined.begin(), mined.end(),
                       [&](const cv::Mat& m) { return cv::norm(m, w, cv::NORM_INF) == 0; });
  };
  // HalfCascade accepts every window of noise (σ > 10), so mined means scanned.
  EXPECT_FALSE(has(cv::Rect(10, 8, kW, kH)));
  EXPECT_TRUE(has(cv::Rect(22, 20, kW, kH)));
  NegativeSource bad(backgrounds, kW, kH);
  EXPECT_THROW(bad.SetExclusions({{{box, 1.5}}}), std::invalid_argument);
}

TEST(CascadeTrainerTest, RenderedFramesContinueTheSweepWhenTheBackgroundsAreUsedUp) {
  Rng rng(9);
  const std::vector<cv::Mat> backgrounds = {Noise(rng, kW + 4, kH + 4)};
  const sensor::CascadeEvaluator half(HalfCascade());
  std::vector<long> asked;
  auto render = [&](long k) {
    asked.push_back(k);
    Rng frame_rng(1000 + static_cast<uint64_t>(k));
    return Noise(frame_rng, 60, 50);
  };
  NegativeSource src(backgrounds, kW, kH);
  src.SetRenderer(render);
  std::vector<cv::Mat> out;
  src.Mine(half, 2000, 2, std::numeric_limits<long>::max(), &out);
  ASSERT_EQ(out.size(), 2000u);
  EXPECT_FALSE(src.exhausted());
  EXPECT_GT(src.frames_used(), 0);
  EXPECT_EQ(src.position(), src.background_units() + src.frames_used());
  // The next stage's mining continues where this one stopped, and the frames rendered but
  // not consumed are not rendered again.
  std::vector<cv::Mat> next_stage;
  src.Mine(half, 2000, 2, std::numeric_limits<long>::max(), &next_stage);
  ASSERT_EQ(next_stage.size(), 2000u);
  std::vector<long> sorted = asked;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end())
      << "a frame was rendered twice";
  // Frames are asked for by number, so a resumed sweep renders the same ones again.
  NegativeSource again(backgrounds, kW, kH);
  again.SetRenderer(render);
  again.Seek(src.background_units() + 1);
  std::vector<cv::Mat> more;
  const size_t before = asked.size();
  again.Mine(half, 10, 1, std::numeric_limits<long>::max(), &more);
  ASSERT_GT(asked.size(), before);
  EXPECT_EQ(asked[before], 1);
  ASSERT_EQ(more.size(), 10u);
}

}  // namespace
}  // namespace mjr::training
