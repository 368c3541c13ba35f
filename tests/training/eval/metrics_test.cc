// Scoring maths on hand-made boxes: greedy matching by score (true, false, ignored,
// duplicates, ties, competing truths, painted faces), the summary of a three-image set,
// 101-point AP against hand computations, recall bins and the ROC monotonicity check.
// Boxes are 10 × 10 pixels unless said otherwise; IoU of two such boxes shifted by one
// pixel is 90 / 110 = 0.818.

#include "training/eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/check.h"

namespace mjr::training {
namespace {

constexpr double kTol = 1e-12;

TruthBox Counted(int x, int y, double distance_m = 0) {
  return {cv::Rect(x, y, 10, 10), TruthBox::kCounted, distance_m};
}
TruthBox Ignore(cv::Rect r) { return {r, TruthBox::kIgnore, 0}; }
TruthBox Painted(int x, int y) { return {cv::Rect(x, y, 10, 10), TruthBox::kPainted, 0}; }
ScoredBox Det(int x, int y, double score) { return {cv::Rect(x, y, 10, 10), score}; }

// An image with its matching made.
ImageResult Image(std::vector<TruthBox> truth, std::vector<ScoredBox> dets,
                  std::string world = "office") {
  ImageResult r;
  r.truth = std::move(truth);
  r.dets = std::move(dets);
  r.match = MatchImage(r.truth, r.dets);
  r.world = std::move(world);
  return r;
}

TEST(MetricsTest, IoUOfShiftedAndEmptyBoxes) {
  // Half overlap: 50 / (100 + 100 - 50) = 1/3.
  EXPECT_NEAR(IoU({0, 0, 10, 10}, {5, 0, 10, 10}), 1.0 / 3, kTol);
  EXPECT_NEAR(IoU({0, 0, 10, 10}, {1, 0, 10, 10}), 90.0 / 110, kTol);
  EXPECT_EQ(IoU({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0);
  EXPECT_EQ(IoU({0, 0, 10, 10}, {20, 0, 10, 10}), 0.0);
  EXPECT_EQ(IoU({0, 0, 0, 0}, {0, 0, 0, 0}), 0.0);
}

TEST(MetricsTest, OneTrueOneFalseOneIgnored) {
  // d0 sits on the counted box (IoU 1): true. d1 touches nothing: false. d2 is one pixel off
  // the ignore box (IoU 0.818): ignored, and the ignore box (truth 1) is recorded.
  const std::vector<TruthBox> truth = {Counted(0, 0), Ignore({100, 0, 10, 10})};
  const ImageMatch m = MatchImage(truth, {Det(0, 0, 0.9), Det(50, 50, 0.8), Det(101, 0, 0.7)});
  EXPECT_EQ(m.outcome, (std::vector<Outcome>{Outcome::kTrue, Outcome::kFalse, Outcome::kIgnored}));
  EXPECT_EQ(m.truth_of, (std::vector<int>{0, -1, 1}));
  EXPECT_EQ(m.matched_by, (std::vector<int>{0, -1}));  // ignore boxes are never "matched"
  EXPECT_EQ(m.on_painted, (std::vector<char>{0, 0, 0}));
}

TEST(MetricsTest, DuplicateOnAMatchedBoxIsFalse) {
  // Both overlap the one counted box (IoU 1 and 0.818); the higher score takes it and the
  // other is a duplicate: false.
  const ImageMatch m = MatchImage({Counted(0, 0)}, {Det(1, 0, 0.8), Det(0, 0, 0.9)});
  EXPECT_EQ(m.outcome, (std::vector<Outcome>{Outcome::kFalse, Outcome::kTrue}));
  EXPECT_EQ(m.truth_of, (std::vector<int>{-1, 0}));
  EXPECT_EQ(m.matched_by, (std::vector<int>{1}));
}

TEST(MetricsTest, DuplicateInsideAnIgnoreBoxIsIgnored) {
  // The counted box lies inside a 12 × 10 ignore box. d0 matches it; d1 and d2 are
  // duplicates, but their IoU with the ignore box is 100 / 120 = 0.833 and 100 / 120:
  // both absorbed (an ignore box takes any number).
  const std::vector<TruthBox> truth = {Counted(0, 0), Ignore({0, 0, 12, 10})};
  const ImageMatch m = MatchImage(truth, {Det(0, 0, 0.9), Det(1, 0, 0.8), Det(2, 0, 0.7)});
  EXPECT_EQ(m.outcome,
            (std::vector<Outcome>{Outcome::kTrue, Outcome::kIgnored, Outcome::kIgnored}));
  EXPECT_EQ(m.truth_of, (std::vector<int>{0, 1, 1}));
}

TEST(MetricsTest, ScoreTieIsResolvedByDetectionIndex) {
  // Equal scores: d0 (IoU 0.818) is visited before d1 (IoU 1) and takes the box.
  const ImageMatch m = MatchImage({Counted(0, 0)}, {Det(1, 0, 0.5), Det(0, 0, 0.5)});
  EXPECT_EQ(m.outcome, (std::vector<Outcome>{Outcome::kTrue, Outcome::kFalse}));
  EXPECT_EQ(m.matched_by, (std::vector<int>{0}));
}

TEST(MetricsTest, TwoTruthsCompetingForOneDetection) {
  // t0 at x 0 and t1 at x 2. A detection at x 1 has IoU 0.818 with both: the tie goes to
  // the lowest truth index.
  {
    const ImageMatch m = MatchImage({Counted(0, 0), Counted(2, 0)}, {Det(1, 0, 0.9)});
    EXPECT_EQ(m.truth_of, (std::vector<int>{0}));
    EXPECT_EQ(m.matched_by, (std::vector<int>{0, -1}));
  }
  // A detection at x 2 has IoU 80 / 120 = 0.667 with t0 and 1 with t1: it takes t1, and the
  // next one (at x 0, IoU 1 with t0) takes t0.
  {
    const ImageMatch m =
        MatchImage({Counted(0, 0), Counted(2, 0)}, {Det(0, 0, 0.5), Det(2, 0, 0.9)});
    EXPECT_EQ(m.outcome, (std::vector<Outcome>{Outcome::kTrue, Outcome::kTrue}));
    EXPECT_EQ(m.truth_of, (std::vector<int>{0, 1}));
    EXPECT_EQ(m.matched_by, (std::vector<int>{0, 1}));
  }
}

TEST(MetricsTest, PaintedFaceDetectionIsFalseAndFlagged) {
  // d0 on the poster (IoU 1): false, flagged. d1 at x 4: IoU 60 / 140 = 0.43 < 0.5: false,
  // not flagged. d2 far away: false, not flagged.
  const ImageMatch m =
      MatchImage({Painted(0, 0)}, {Det(0, 0, 0.9), Det(4, 0, 0.8), Det(50, 0, 0.7)});
  EXPECT_EQ(m.outcome, (std::vector<Outcome>(3, Outcome::kFalse)));
  EXPECT_EQ(m.on_painted, (std::vector<char>{1, 0, 0}));
  EXPECT_EQ(m.truth_of, (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(m.matched_by, (std::vector<int>{-1}));
}

TEST(MetricsTest, MinIouIsHonouredAndBadInputsAreRejected) {
  // IoU 0.818: true at 0.8, false at 0.9.
  EXPECT_EQ(MatchImage({Counted(0, 0)}, {Det(1, 0, 1)}, 0.8).outcome[0], Outcome::kTrue);
  EXPECT_EQ(MatchImage({Counted(0, 0)}, {Det(1, 0, 1)}, 0.9).outcome[0], Outcome::kFalse);
  EXPECT_THROW(MatchImage({}, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(MatchImage({}, {}, 1.5), std::invalid_argument);
  try {
    MatchImage({}, {Det(0, 0, 1), Det(0, 0, std::numeric_limits<double>::quiet_NaN())});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("detection 1"), std::string::npos) << e.what();
  }
}

// Three images:
//   A: counted c0, c1 and an ignore box; detections: true on c0 (0.9), ignored (0.8),
//      false (0.6).
//   B: counted c0 and a painted face; detections: false on the painting (0.95), true on c0
//      (0.7), false (0.5).
//   C: counted c0, no detection.
std::vector<ImageResult> ThreeImages() {
  return {
      Image({Counted(0, 0, 1.5), Counted(40, 0, 3.0), Ignore({100, 0, 10, 10})},
            {Det(0, 0, 0.9), Det(100, 0, 0.8), Det(200, 200, 0.6)}, "office"),
      Image({Counted(0, 0, 2.5), Painted(60, 0)},
            {Det(60, 0, 0.95), Det(0, 0, 0.7), Det(300, 300, 0.5)}, "house"),
      Image({Counted(0, 0, 0.5)}, {}, "office"),
  };
}

TEST(MetricsTest, SummaryOfThreeImages) {
  const Summary s = Summarise(ThreeImages());
  // positives 2 + 1 + 1 = 4; true 2; false 1 + 2 = 3 (one on the painting); ignored 1.
  EXPECT_EQ(s.images, 3);
  EXPECT_EQ(s.positives, 4);
  EXPECT_EQ(s.true_positives, 2);
  EXPECT_EQ(s.false_positives, 3);
  EXPECT_EQ(s.ignored, 1);
  EXPECT_EQ(s.painted_false, 1);
  EXPECT_NEAR(s.recall, 2.0 / 4, kTol);       // 0.5
  EXPECT_NEAR(s.false_share, 3.0 / 5, kTol);  // 0.6
  EXPECT_NEAR(s.fppi, 3.0 / 3, kTol);         // 1
  EXPECT_NEAR(s.precision, 2.0 / 5, kTol);    // 0.4
  // AP: pooled by score 0.95 F, 0.9 T, 0.7 T, 0.6 F, 0.5 F: precision 0, 1/2, 2/3, 2/4,
  // 2/5 at recall 0, 1/4, 2/4, 2/4, 2/4; the envelope is 2/3 up to recall 0.5. Samples
  // r = 0 … 0.50 (51 of them) give 2/3, the rest 0: (51 · 2/3) / 101 = 34 / 101.
  EXPECT_NEAR(s.ap50, 34.0 / 101, kTol);
}

TEST(MetricsTest, SummaryWithoutDetectionsOrImages) {
  const Summary none = Summarise({});
  EXPECT_EQ(none.images, 0);
  EXPECT_EQ(none.recall, 0.0);
  EXPECT_EQ(none.fppi, 0.0);
  EXPECT_EQ(none.false_share, 0.0);
  EXPECT_EQ(none.precision, 1.0);
  EXPECT_EQ(none.ap50, 0.0);
  const Summary missed = Summarise({Image({Counted(0, 0)}, {})});
  EXPECT_EQ(missed.positives, 1);
  EXPECT_EQ(missed.recall, 0.0);
  EXPECT_EQ(missed.precision, 1.0);
}

TEST(MetricsTest, SummaryRejectsAMatchNotMadeForItsImage) {
  ImageResult r = Image({Counted(0, 0)}, {Det(0, 0, 1)});
  r.dets.push_back(Det(5, 5, 0.5));  // the match has one detection, the image two
  EXPECT_THROW(Summarise({r}), InvariantError);
}

TEST(MetricsTest, AveragePrecisionByHand) {
  // 0.9 T, 0.8 F, 0.7 T against 3 positives: precision 1, 1/2, 2/3 at recall 1/3, 1/3, 2/3;
  // envelope 1, 2/3, 2/3. r = 0 … 0.33 (34 samples) give 1, r = 0.34 … 0.66 (33) give 2/3,
  // r = 0.67 … 1 (34) give 0: (34 + 22) / 101 = 56 / 101.
  EXPECT_NEAR(AveragePrecision101({{0.9, true}, {0.8, false}, {0.7, true}}, 3), 56.0 / 101, kTol);
  // The order given does not matter, only the scores.
  EXPECT_NEAR(AveragePrecision101({{0.7, true}, {0.9, true}, {0.8, false}}, 3), 56.0 / 101, kTol);
  // Every positive found before any false detection: 1.
  EXPECT_NEAR(AveragePrecision101({{0.9, true}, {0.8, true}, {0.1, false}}, 2), 1.0, kTol);
  EXPECT_EQ(AveragePrecision101({}, 5), 0.0);
  EXPECT_EQ(AveragePrecision101({{0.9, false}}, 0), 0.0);
  // Equal scores keep the given order: F then T gives precision 1/2 at recall 1 (AP 0.5);
  // T then F gives 1 at recall 1 (AP 1).
  EXPECT_NEAR(AveragePrecision101({{0.5, false}, {0.5, true}}, 1), 0.5, kTol);
  EXPECT_NEAR(AveragePrecision101({{0.5, true}, {0.5, false}}, 1), 1.0, kTol);
}

TEST(MetricsTest, RecallByValueBinEdges) {
  // Edges 0, 1, 2, 4 m. Counted boxes at 0 (found), 0.99 (missed), 1.0 (found: the lower
  // edge belongs to the bin), 3.99 (found), 4.0 and -0.1 (outside every bin); an ignore
  // box at 1.5 m is not counted. Bins: [0, 1) 1 of 2, [1, 2) 1 of 1, [2, 4) 1 of 1.
  std::vector<TruthBox> truth = {Counted(0, 0, 0.0),   Counted(20, 0, 0.99), Counted(40, 0, 1.0),
                                 Counted(60, 0, 3.99), Counted(80, 0, 4.0),  Counted(100, 0, -0.1)};
  TruthBox ignore = Ignore({120, 0, 10, 10});
  ignore.distance_m = 1.5;
  truth.push_back(ignore);
  const std::vector<ImageResult> results = {
      Image(truth, {Det(0, 0, 1), Det(40, 0, 1), Det(60, 0, 1), Det(80, 0, 1), Det(120, 0, 1)})};
  const std::vector<Bin> bins = RecallByValue(
      results, {0, 1, 2, 4}, [](const TruthBox& t) { return t.distance_m; }, "m");
  ASSERT_EQ(bins.size(), 3u);
  EXPECT_EQ(bins[0].label, "0.0-1.0 m");
  EXPECT_EQ(bins[1].label, "1.0-2.0 m");
  EXPECT_EQ(bins[2].label, "2.0-4.0 m");
  EXPECT_EQ(bins[2].lo, 2.0);
  EXPECT_EQ(bins[2].hi, 4.0);
  EXPECT_EQ(bins[0].positives, 2);
  EXPECT_EQ(bins[0].found, 1);
  EXPECT_NEAR(bins[0].recall, 0.5, kTol);
  EXPECT_EQ(bins[1].positives, 1);
  EXPECT_EQ(bins[1].found, 1);
  EXPECT_EQ(bins[2].positives, 1);
  EXPECT_EQ(bins[2].found, 1);
  EXPECT_NEAR(bins[2].recall, 1.0, kTol);

  // Labels take the decimals they need; no unit, no space. An empty bin has recall 0.
  const std::vector<Bin> fine = RecallByValue(
      results, {0.25, 0.5, 24}, [](const TruthBox&) { return 100.0; }, "");
  EXPECT_EQ(fine[0].label, "0.25-0.5");
  EXPECT_EQ(fine[1].label, "0.5-24.0");
  EXPECT_EQ(fine[0].positives, 0);
  EXPECT_EQ(fine[0].recall, 0.0);

  const auto v = [](const TruthBox& t) { return t.distance_m; };
  EXPECT_THROW(RecallByValue(results, {1}, v, "m"), std::invalid_argument);
  EXPECT_THROW(RecallByValue(results, {0, 2, 2}, v, "m"), std::invalid_argument);
  EXPECT_THROW(RecallByValue(results, {0, std::nan("")}, v, "m"), std::invalid_argument);
}

TEST(MetricsTest, RecallByTagSortsTags) {
  // office: A (1 of 2) and C (0 of 1) -> 1 of 3; house: B (1 of 1).
  const std::vector<Bin> bins =
      RecallByTag(ThreeImages(), [](const ImageResult& r) { return r.world; });
  ASSERT_EQ(bins.size(), 2u);
  EXPECT_EQ(bins[0].label, "house");
  EXPECT_EQ(bins[0].positives, 1);
  EXPECT_EQ(bins[0].found, 1);
  EXPECT_EQ(bins[1].label, "office");
  EXPECT_EQ(bins[1].positives, 3);
  EXPECT_EQ(bins[1].found, 1);
  EXPECT_NEAR(bins[1].recall, 1.0 / 3, kTol);
}

TEST(MetricsTest, RocMonotonicity) {
  EXPECT_TRUE(RocIsMonotone({}));
  EXPECT_TRUE(RocIsMonotone({{1, 0.9, 3.0, 0.5}}));
  // Equal neighbours are fine; the order given does not matter, stages do.
  EXPECT_TRUE(RocIsMonotone({{1, 0.9, 3.0, 0.5}, {2, 0.8, 1.0, 0.3}, {3, 0.8, 1.0, 0.3}}));
  EXPECT_TRUE(RocIsMonotone({{3, 0.8, 1.0, 0.3}, {1, 0.9, 3.0, 0.5}, {2, 0.8, 1.0, 0.3}}));
  // Recall rising from stage 2 to 3; fppi rising from stage 1 to 2.
  EXPECT_FALSE(RocIsMonotone({{1, 0.9, 3.0, 0.5}, {2, 0.7, 1.0, 0.3}, {3, 0.8, 0.5, 0.2}}));
  EXPECT_FALSE(RocIsMonotone({{1, 0.9, 1.0, 0.5}, {2, 0.9, 1.5, 0.6}}));
}

}  // namespace
}  // namespace mjr::training
