#include "training/cascade/stage_trainer.h"

#include <gtest/gtest.h>
#include <opencv2/objdetect.hpp>

#include <cstdio>

#include "common/option_error.h"
#include "common/random.h"
#include "sensor/cascade_evaluator.h"
#include "tests/training/cascade/synthetic_windows.h"
#include "training/cascade/features.h"

namespace mjr::training {
namespace {

constexpr int kW = 12, kH = 12;

cv::Mat Noise(Rng& rng) { return synthetic::NoiseWindow(rng, kW, kH); }

// The pattern: a noisy window whose left half is 60 grey levels brighter than its right.
cv::Mat Pattern(Rng& rng) {
  cv::Mat m = Noise(rng);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW / 2; ++x)
      m.at<uchar>(y, x) = cv::saturate_cast<uchar>(m.at<uchar>(y, x) + 60);
  }
  return m;
}

sensor::CascadeModel Model(const std::vector<sensor::HaarFeature>& pool,
                           std::vector<sensor::CascadeStage> stages) {
  sensor::CascadeModel m;
  m.width = kW;
  m.height = kH;
  m.haar = pool;
  m.stages = std::move(stages);
  return m;
}

TEST(StageTrainerTest, OneStageMeetsItsRatesAndOpenCvAgreesWithTheTrainer) {
  Rng rng(1);
  std::vector<cv::Mat> pos, neg;
  for (int i = 0; i < 300; ++i) pos.push_back(Pattern(rng));
  for (int i = 0; i < 600; ++i) neg.push_back(Noise(rng));
  const auto pool = GenerateHaarFeatures(kW, kH, HaarMode::kBasic);
  StageOptions o;
  o.threads = 2;
  const StageResult r = TrainHaarStage(pool, kW, kH, pos, neg, o);
  EXPECT_GE(r.hit_rate, 0.995);
  EXPECT_LE(r.false_alarm, 0.5);
  EXPECT_GE(r.stage.trees.size(), 1u);
  EXPECT_LE(r.stage.trees.size(), 10u);  // an easy pattern needs few stumps
  EXPECT_EQ(r.feature_evaluations, static_cast<long>(pool.size()) * 900);

  // The stage written out: our evaluator and OpenCV accept exactly what the trainer counted.
  const sensor::CascadeModel m = Model(pool, {r.stage});
  const sensor::CascadeEvaluator ev(m);
  cv::FileStorage fs(sensor::CascadeToXml(m), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  cv::CascadeClassifier cv_cascade;
  ASSERT_TRUE(cv_cascade.read(fs.getFirstTopLevelNode()));
  int hits = 0, alarms = 0, cv_hits = 0, cv_alarms = 0;
  for (int i = 0; i < 900; ++i) {
    const cv::Mat& w = i < 300 ? pos[i] : neg[i - 300];
    const bool ours = ev.Accepts(sensor::IntegralImages::Of(w, false), 0, 0);
    std::vector<cv::Rect> found;
    cv_cascade.detectMultiScale(w, found, 1.1, 0, 0, cv::Size(kW, kH), cv::Size(kW, kH));
    (i < 300 ? hits : alarms) += ours;
    (i < 300 ? cv_hits : cv_alarms) += found.size() == 1;
  }
  EXPECT_EQ(hits, static_cast<int>(std::lround(r.hit_rate * 300)));
  EXPECT_EQ(alarms, static_cast<int>(std::lround(r.false_alarm * 600)));
  EXPECT_EQ(cv_hits, hits);
  EXPECT_EQ(cv_alarms, alarms);
}

TEST(StageTrainerTest, AFewStagesWithMinedNegativesSeparateThePatternFromNoise) {
  Rng rng(2);
  const auto pool = GenerateHaarFeatures(kW, kH, HaarMode::kBasic);
  std::vector<cv::Mat> pos;
  for (int i = 0; i < 300; ++i) pos.push_back(Pattern(rng));
  std::vector<sensor::CascadeStage> stages;
  StageOptions o;
  o.threads = 2;
  int trained = 0;
  for (int s = 0; s < 4; ++s) {
    // Negatives the cascade so far still accepts (hard-negative mining), from at most
    // 100,000 fresh noise windows: an easy pattern can leave too few to train on.
    std::vector<cv::Mat> neg;
    const std::vector<sensor::CascadeStage> accept_all = {{-1e9, {{{{0, -1, 0, 0, {}}}, {0, 0}}}}};
    const sensor::CascadeEvaluator ev(Model(pool, stages.empty() ? accept_all : stages));
    for (int draw = 0; draw < 100000 && neg.size() < 400; ++draw) {
      cv::Mat n = Noise(rng);
      if (ev.Accepts(sensor::IntegralImages::Of(n, false), 0, 0)) neg.push_back(n);
    }
    if (neg.size() < 20) break;
    stages.push_back(TrainHaarStage(pool, kW, kH, pos, neg, o).stage);
    ++trained;
  }
  EXPECT_GE(trained, 1);
  // Fresh windows: the pattern still found, noise mostly rejected.
  const sensor::CascadeEvaluator ev(Model(pool, stages));
  int hits = 0, alarms = 0;
  for (int i = 0; i < 1000; ++i) {
    hits += ev.Accepts(sensor::IntegralImages::Of(Pattern(rng), false), 0, 0);
    alarms += ev.Accepts(sensor::IntegralImages::Of(Noise(rng), false), 0, 0);
  }
  std::printf("%d stages: %d/1000 patterns and %d/1000 noise windows accepted\n", trained, hits,
              alarms);
  EXPECT_GT(hits, 950);
  EXPECT_LT(alarms, 100);
}

TEST(StageTrainerTest, BadInputIsRefusedWithTheValueNamed) {
  StageOptions o;
  o.max_false_alarm = 1.5;
  EXPECT_THROW(o.Validate(), OptionError);
  const auto pool = GenerateHaarFeatures(kW, kH, HaarMode::kBasic);
  Rng rng(3);
  EXPECT_THROW(TrainHaarStage(pool, kW, kH, {}, {Noise(rng)}, StageOptions{}),
               std::invalid_argument);
  EXPECT_THROW(TrainHaarStage(pool, kW, kH, {cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))}, {Noise(rng)},
                              StageOptions{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace mjr::training
