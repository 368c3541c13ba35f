#include "training/cascade/features.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "sensor/cascade_evaluator.h"

namespace mjr::training {
namespace {

// Counts of opencv_traincascade's generateFeatures loops
// (../shared/reference/cascade_format.md, "Number of Haar features").
TEST(FeaturesTest, HaarPoolsHaveTraincascadesSizes) {
  EXPECT_EQ(GenerateHaarFeatures(20, 20, HaarMode::kBasic).size(), 78460u);
  EXPECT_EQ(GenerateHaarFeatures(20, 20, HaarMode::kCore).size(), 101329u);
  EXPECT_EQ(GenerateHaarFeatures(20, 20, HaarMode::kAll).size(), 125199u);
  EXPECT_EQ(GenerateHaarFeatures(24, 24, HaarMode::kBasic).size(), 162336u);
  EXPECT_EQ(GenerateHaarFeatures(24, 24, HaarMode::kCore).size(), 210400u);
  EXPECT_EQ(GenerateHaarFeatures(24, 24, HaarMode::kAll).size(), 261600u);
}

TEST(FeaturesTest, EveryFeatureFitsTheWindowAndIsZeroOnAFlatPatch) {
  for (const auto& [W, H] : {std::pair{20, 20}, std::pair{20, 30}, std::pair{10, 20}}) {
    sensor::CascadeModel m;
    m.width = W;
    m.height = H;
    m.haar = GenerateHaarFeatures(W, H, HaarMode::kAll);
    // One stump per feature would be a huge model; Validate() checks features only once
    // there is a stage, so give it one tree using feature 0.
    m.stages.push_back({0, {{{{0, -1, 0, 0, {}}}, {1, -1}}}});
    EXPECT_NO_THROW(m.Validate("pool"));
    const sensor::CascadeEvaluator ev(m);
    const sensor::IntegralImages flat =
        sensor::IntegralImages::Of(cv::Mat(H, W, CV_8UC1, cv::Scalar(77)), true);
    int tilted = 0;
    for (int f = 0; f < m.feature_count(); ++f) {
      tilted += m.haar[f].tilted;
      ASSERT_EQ(ev.HaarSum(flat, f, 0, 0), 0.0f) << "feature " << f << " of " << W << "x" << H;
    }
    EXPECT_GT(tilted, 0);
  }
}

TEST(FeaturesTest, LbpPoolCoversEveryGridThatFits) {
  // Per (w, h): (W − 3w + 1)(H − 3h + 1) positions; 24x24: sum over w, h = 1..8.
  long expected = 0;
  for (int w = 1; w <= 8; ++w) {
    for (int h = 1; h <= 8; ++h) expected += (24 - 3 * w + 1) * (24 - 3 * h + 1);
  }
  EXPECT_EQ(static_cast<long>(GenerateLbpFeatures(24, 24).size()), expected);
  for (const sensor::LbpFeature& f : GenerateLbpFeatures(20, 30)) {
    ASSERT_LE(f.x + 3 * f.w, 20);
    ASSERT_LE(f.y + 3 * f.h, 30);
  }
  EXPECT_THROW(GenerateLbpFeatures(2, 20), std::invalid_argument);
  EXPECT_THROW(ParseHaarMode("basic"), std::invalid_argument);
  EXPECT_EQ(ParseHaarMode(HaarModeName(HaarMode::kCore)), HaarMode::kCore);
}

// --symmetric keeps the features whose bounding box is centred in the left half of the
// window or on its axis (2 · centre ≤ W), in the pool's order.
TEST(FeaturesTest, SymmetricPoolsKeepTheFeaturesCentredLeftOfTheAxis) {
  const int W = 20, H = 20;
  const std::vector<sensor::HaarFeature> all = GenerateHaarFeatures(W, H, HaarMode::kAll);
  const sensor::CascadeModel sym =
      GenerateFeaturePool(sensor::CascadeFeatureType::kHaar, W, H, HaarMode::kAll, true);
  size_t k = 0;
  for (const sensor::HaarFeature& f : all) {
    int lo = W, hi = 0;
    for (const sensor::HaarRect& r : f.rects) {
      lo = std::min(lo, f.tilted ? r.x - r.h : r.x);
      hi = std::max(hi, r.x + r.w);
    }
    if (lo + hi > W) continue;
    ASSERT_LT(k, sym.haar.size());
    const sensor::HaarFeature& g = sym.haar[k++];
    ASSERT_EQ(g.tilted, f.tilted);
    ASSERT_EQ(g.rects.size(), f.rects.size());
    for (size_t i = 0; i < f.rects.size(); ++i) {
      ASSERT_TRUE(g.rects[i].x == f.rects[i].x && g.rects[i].y == f.rects[i].y &&
                  g.rects[i].w == f.rects[i].w && g.rects[i].h == f.rects[i].h);
    }
  }
  EXPECT_EQ(k, sym.haar.size());
  EXPECT_GT(sym.haar.size(), all.size() / 2);
  EXPECT_LT(sym.haar.size(), all.size());
  EXPECT_EQ(GenerateFeaturePool(sensor::CascadeFeatureType::kHaar, W, H, HaarMode::kAll, false)
                .haar.size(),
            all.size());

  // LBP: a grid of cells w wide spans x .. x + 3w, kept when 2x + 3w ≤ W, so for each
  // (w, h) there are ⌊(W − 3w)/2⌋ + 1 positions across and H − 3h + 1 down.
  long expected = 0;
  for (int w = 1; 3 * w <= 24; ++w) {
    for (int h = 1; 3 * h <= 24; ++h) expected += ((24 - 3 * w) / 2 + 1) * (24 - 3 * h + 1);
  }
  EXPECT_EQ(static_cast<long>(
                GenerateFeaturePool(sensor::CascadeFeatureType::kLbp, 24, 24, HaarMode::kAll, true)
                    .lbp.size()),
            expected);
}

}  // namespace
}  // namespace mjr::training
