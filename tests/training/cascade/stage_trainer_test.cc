#include "training/cascade/stage_trainer.h"

#include <gtest/gtest.h>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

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

sensor::CascadeModel LbpModel(std::vector<sensor::CascadeStage> stages) {
  sensor::CascadeModel m;
  m.type = sensor::CascadeFeatureType::kLbp;
  m.width = kW;
  m.height = kH;
  m.lbp = GenerateLbpFeatures(kW, kH);
  m.stages = std::move(stages);
  return m;
}

struct TrainingSet {
  std::vector<cv::Mat> pos, neg;
};

// 300 pattern windows and 600 noise windows.
TrainingSet PatternAndNoise(uint64_t seed) {
  Rng rng(seed);
  TrainingSet s;
  for (int i = 0; i < 300; ++i) s.pos.push_back(Pattern(rng));
  for (int i = 0; i < 600; ++i) s.neg.push_back(Noise(rng));
  return s;
}

// 300 windows with a faint bar and 600 noise windows: several rounds to separate, so trees
// use their depth.
TrainingSet BarAndNoise(uint64_t seed) {
  Rng rng(seed);
  TrainingSet s;
  for (int i = 0; i < 300; ++i) s.pos.push_back(synthetic::BarWindow(rng, kW, kH, 15));
  for (int i = 0; i < 600; ++i) s.neg.push_back(Noise(rng));
  return s;
}

// The stage sum of the window `ii` as OpenCV computes it from the encoding: each tree walked
// from node 0 while the child is > 0, then leaf −child; float leaves summed in double.
double EvaluatorSum(const sensor::CascadeEvaluator& ev, const sensor::CascadeStage& stage,
                    const sensor::IntegralImages& ii) {
  const bool haar = ev.model().type == sensor::CascadeFeatureType::kHaar;
  const double inverse_norm = haar ? ev.InverseNorm(ii, 0, 0) : 0;
  double sum = 0;
  for (const sensor::CascadeTree& t : stage.trees) {
    int idx = 0;
    do {
      const sensor::CascadeNode& n = t.nodes[idx];
      if (haar) {
        const double v = ev.HaarValue(ii, n.feature, 0, 0, inverse_norm);
        idx = v < static_cast<float>(n.threshold) ? n.left : n.right;
      } else {
        const int c = ev.LbpCode(ii, n.feature, 0, 0);
        idx = (n.subset[c >> 5] >> (c & 31)) & 1 ? n.left : n.right;
      }
    } while (idx > 0);
    sum += static_cast<float>(t.leaves[-idx]);
  }
  return sum;
}

// CascadeEvaluator and OpenCV's detector, given the trained stage, compute the stage sums
// the trainer computed and accept exactly the samples it counted as passing.
void ExpectEvaluatorsAgreeWithTheTrainer(sensor::CascadeModel model, const StageResult& r,
                                         const TrainingSet& set) {
  model.stages = {r.stage};
  const sensor::CascadeEvaluator ev(model);
  cv::FileStorage fs(sensor::CascadeToXml(model), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  cv::CascadeClassifier cv_cascade;
  ASSERT_TRUE(cv_cascade.read(fs.getFirstTopLevelNode()));
  const int P = static_cast<int>(set.pos.size()), N = P + static_cast<int>(set.neg.size());
  ASSERT_EQ(r.sums.size(), static_cast<size_t>(N));
  int hits = 0, alarms = 0, mismatches = 0, cv_mismatches = 0;
  for (int i = 0; i < N; ++i) {
    const cv::Mat& w = i < P ? set.pos[i] : set.neg[i - P];
    const sensor::IntegralImages ii = sensor::IntegralImages::Of(w, true);
    mismatches += EvaluatorSum(ev, r.stage, ii) != r.sums[i];
    const bool trained = r.sums[i] >= static_cast<float>(r.stage.threshold) - 1e-5f;
    const bool ours = ev.StagesPassed(ii, 0, 0) == 1;
    EXPECT_EQ(ours, trained) << "sample " << i;
    std::vector<cv::Rect> found;
    cv_cascade.detectMultiScale(w, found, 1.1, 0, 0, cv::Size(kW, kH), cv::Size(kW, kH));
    cv_mismatches += (found.size() == 1) != ours;
    (i < P ? hits : alarms) += ours;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(cv_mismatches, 0);
  EXPECT_EQ(hits, static_cast<int>(std::lround(r.hit_rate * P)));
  EXPECT_EQ(alarms, static_cast<int>(std::lround(r.false_alarm * (N - P))));
}

void ExpectSameStage(const sensor::CascadeStage& a, const sensor::CascadeStage& b) {
  EXPECT_EQ(a.threshold, b.threshold);
  ASSERT_EQ(a.trees.size(), b.trees.size());
  for (size_t t = 0; t < a.trees.size(); ++t) {
    EXPECT_EQ(a.trees[t].leaves, b.trees[t].leaves) << "tree " << t;
    ASSERT_EQ(a.trees[t].nodes.size(), b.trees[t].nodes.size()) << "tree " << t;
    for (size_t n = 0; n < a.trees[t].nodes.size(); ++n) {
      const sensor::CascadeNode &x = a.trees[t].nodes[n], &y = b.trees[t].nodes[n];
      EXPECT_TRUE(x.left == y.left && x.right == y.right && x.feature == y.feature &&
                  x.threshold == y.threshold && x.subset == y.subset)
          << "tree " << t << " node " << n;
    }
  }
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

TEST(StageTrainerTest, FastFeatureValuesEqualTheEvaluatorsForEveryFeature) {
  constexpr int W = 9, H = 8;
  Rng rng(4);
  std::vector<cv::Mat> windows;
  for (int i = 0; i < 40; ++i) {
    cv::Mat m(H, W, CV_8UC1);
    for (int k = 0; k < W * H; ++k) m.data[k] = static_cast<uchar>(rng.NextU64() & 255);
    windows.push_back(m);
    windows.push_back(synthetic::NoiseWindow(rng, W, H));
  }
  windows.push_back(cv::Mat(H, W, CV_8UC1, cv::Scalar(77)));  // σ = 0: every value 0
  sensor::CascadeModel haar;
  haar.width = W;
  haar.height = H;
  haar.haar = GenerateHaarFeatures(W, H, HaarMode::kAll);
  haar.stages = {{0, {{{{0, -1, 0, 0, {}}}, {1, -1}}}}};
  sensor::CascadeModel lbp = haar;
  lbp.type = sensor::CascadeFeatureType::kLbp;
  lbp.lbp = GenerateLbpFeatures(W, H);
  const sensor::CascadeEvaluator haar_ev(haar), lbp_ev(lbp);
  const internal::WindowFeatures haar_values(haar, windows), lbp_values(lbp, windows);
  const int n = static_cast<int>(windows.size());
  std::vector<sensor::IntegralImages> ii;
  for (const cv::Mat& w : windows) ii.push_back(sensor::IntegralImages::Of(w, true));

  std::vector<float> v(n), scratch(n);
  std::vector<uint8_t> bins(n), codes(n);
  int tilted = 0, mismatches = 0;
  for (int f = 0; f < haar_values.feature_count(); ++f) {
    tilted += haar.haar[f].tilted;
    haar_values.HaarValues(f, v.data());
    haar_values.Quantise(f, scratch.data(), bins.data());
    for (int i = 0; i < n; ++i) {
      const double expected = haar_ev.HaarValue(ii[i], f, 0, 0, haar_ev.InverseNorm(ii[i], 0, 0));
      mismatches += static_cast<double>(v[i]) != expected;
      // Bins follow the values: the lowest value in bin 0, a higher value never lower.
      for (int j = 0; j < i; ++j) {
        if (v[j] < v[i]) mismatches += bins[j] > bins[i];
        if (v[j] > v[i]) mismatches += bins[j] < bins[i];
      }
    }
    mismatches += *std::min_element(bins.begin(), bins.end()) != 0;
  }
  for (int f = 0; f < lbp_values.feature_count(); ++f) {
    lbp_values.LbpCodes(f, codes.data());
    lbp_values.Quantise(f, scratch.data(), bins.data());
    for (int i = 0; i < n; ++i)
      mismatches += codes[i] != lbp_ev.LbpCode(ii[i], f, 0, 0) || bins[i] != codes[i];
  }
  EXPECT_GT(tilted, 100);
  EXPECT_EQ(mismatches, 0);
}

// Trains one stage on two threads and checks that it meets its rates.
StageResult TrainMeetingRates(const sensor::CascadeModel& features, const TrainingSet& set,
                              StageOptions o) {
  o.threads = 2;
  const StageResult r = TrainStage(features, set.pos, set.neg, o);
  EXPECT_GE(r.hit_rate, o.min_hit_rate);
  EXPECT_LE(r.false_alarm, o.max_false_alarm);
  return r;
}

TEST(StageTrainerTest, EveryBoostTypeSeparatesThePatternFromNoise) {
  const TrainingSet set = PatternAndNoise(5);
  const sensor::CascadeModel features = Model(GenerateHaarFeatures(kW, kH, HaarMode::kBasic), {});
  for (BoostType type :
       {BoostType::kDiscrete, BoostType::kReal, BoostType::kLogit, BoostType::kGentle}) {
    SCOPED_TRACE(BoostTypeName(type));
    StageOptions o;
    o.boost = type;
    const StageResult r = TrainMeetingRates(features, set, o);
    EXPECT_FALSE(r.stalled);
    ExpectEvaluatorsAgreeWithTheTrainer(features, r, set);
  }
}

TEST(StageTrainerTest, DepthTwoTreesAreEvaluatedAsTrained) {
  const TrainingSet set = BarAndNoise(6);
  const sensor::CascadeModel features = Model(GenerateHaarFeatures(kW, kH, HaarMode::kCore), {});
  for (BoostType type : {BoostType::kGentle, BoostType::kDiscrete, BoostType::kReal}) {
    SCOPED_TRACE(BoostTypeName(type));
    StageOptions o;
    o.boost = type;
    o.max_depth = 2;
    const StageResult r = TrainMeetingRates(features, set, o);
    size_t deep = 0;
    for (const sensor::CascadeTree& t : r.stage.trees) {
      ASSERT_LE(t.nodes.size(), 3u);
      ASSERT_EQ(t.leaves.size(), t.nodes.size() + 1);
      deep += t.nodes.size() > 1;
    }
    EXPECT_GT(deep, 0u);
    ExpectEvaluatorsAgreeWithTheTrainer(features, r, set);
  }
}

TEST(StageTrainerTest, LbpStagesSeparateThePatternAndTheEvaluatorsAgree) {
  const TrainingSet set = PatternAndNoise(7);
  const sensor::CascadeModel features = LbpModel({});
  for (int depth : {1, 2}) {
    SCOPED_TRACE(depth);
    StageOptions o;
    o.max_depth = depth;
    const StageResult r = TrainMeetingRates(features, set, o);
    for (const sensor::CascadeTree& t : r.stage.trees) {
      for (const sensor::CascadeNode& n : t.nodes)
        EXPECT_NE(n.subset, (std::array<int, 8>{})) << "a split sends some codes left";
    }
    ExpectEvaluatorsAgreeWithTheTrainer(features, r, set);
  }
}

TEST(StageTrainerTest, FeaturesQuantisedOnTheFlyGiveTheSameStageAsCachedOnes) {
  const TrainingSet set = BarAndNoise(8);
  const sensor::CascadeModel features = Model(GenerateHaarFeatures(kW, kH, HaarMode::kBasic), {});
  StageOptions o;
  o.max_depth = 2;
  o.threads = 2;
  const StageResult cached = TrainStage(features, set.pos, set.neg, o);
  o.precalc_mb = 1;  // 1 MB holds 1165 of the features for 900 samples
  const StageResult on_the_fly = TrainStage(features, set.pos, set.neg, o);
  EXPECT_EQ(cached.precalculated_features, features.feature_count());
  EXPECT_EQ(on_the_fly.precalculated_features, (1 << 20) / 900);
  EXPECT_GT(on_the_fly.feature_evaluations, cached.feature_evaluations);
  EXPECT_GT(cached.stage.trees.size(), 1u);
  ExpectSameStage(cached.stage, on_the_fly.stage);
  EXPECT_EQ(cached.sums, on_the_fly.sums);
}

TEST(StageTrainerTest, TheStageDoesNotDependOnTheThreadCount) {
  const TrainingSet set = BarAndNoise(9);
  const sensor::CascadeModel haar = Model(GenerateHaarFeatures(kW, kH, HaarMode::kAll), {});
  // LogitBoost with the default trimming; Gentle AdaBoost trimming to half the weight, which
  // leaves rounds with few samples in (the histograms then follow a list of samples).
  struct Case {
    BoostType boost;
    double trim;
  };
  for (const sensor::CascadeModel& features : {haar, LbpModel({})}) {
    for (const Case& c : {Case{BoostType::kLogit, 0.95}, Case{BoostType::kGentle, 0.5}}) {
      SCOPED_TRACE(BoostTypeName(c.boost));
      StageOptions o;
      o.boost = c.boost;
      o.weight_trim_rate = c.trim;
      o.max_depth = 2;
      o.threads = 1;
      const StageResult one = TrainStage(features, set.pos, set.neg, o);
      o.threads = 2;
      const StageResult two = TrainStage(features, set.pos, set.neg, o);
      EXPECT_GT(one.stage.trees.size(), 1u);
      ExpectSameStage(one.stage, two.stage);
      EXPECT_EQ(one.sums, two.sums);
      ExpectEvaluatorsAgreeWithTheTrainer(features, two, set);
    }
  }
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

TEST(StageTrainerTest, BadStageOptionsAreRefusedWithTheOptionNamed) {
  EXPECT_EQ(ParseBoostType("DAB"), BoostType::kDiscrete);
  EXPECT_EQ(ParseBoostType("RAB"), BoostType::kReal);
  EXPECT_EQ(ParseBoostType("LB"), BoostType::kLogit);
  EXPECT_EQ(ParseBoostType("GAB"), BoostType::kGentle);
  try {
    ParseBoostType("gab");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("boost type"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'gab'"), std::string::npos) << e.what();
  }
  auto field_of = [](const StageOptions& o) {
    try {
      o.Validate();
    } catch (const OptionError& e) {
      return e.field();
    }
    return std::string("none");
  };
  StageOptions o;
  EXPECT_EQ(field_of(o), "none");
  o.max_depth = 0;
  EXPECT_EQ(field_of(o), "max_depth");
  o.max_depth = 9;
  EXPECT_EQ(field_of(o), "max_depth");
  o = StageOptions{};
  o.precalc_mb = 0;
  EXPECT_EQ(field_of(o), "precalc_mb");
  o = StageOptions{};
  o.boost = static_cast<BoostType>(7);
  EXPECT_EQ(field_of(o), "boost");
  Rng rng(10);
  o = StageOptions{};
  o.max_depth = 0;
  EXPECT_THROW(TrainStage(Model(GenerateHaarFeatures(kW, kH, HaarMode::kBasic), {}), {Pattern(rng)},
                          {Noise(rng)}, o),
               OptionError);
}

}  // namespace
}  // namespace mjr::training
