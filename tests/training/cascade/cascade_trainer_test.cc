#include "training/cascade/cascade_trainer.h"

#include <gtest/gtest.h>
#include <opencv2/objdetect.hpp>

#include <cstdio>

#include "common/random.h"
#include "tests/training/cascade/synthetic_windows.h"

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

}  // namespace
}  // namespace mjr::training
