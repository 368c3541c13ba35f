#include "training/dataset/training_box.h"

#include <gtest/gtest.h>

#include "common/random.h"

namespace mjr::training {
namespace {

TEST(TrainingBoxTest, SquareGrowsTheShortSideSymmetrically) {
  // 10x20 at (10, 10), 1:1: k = max(10, 20) = 20, extra width 10 split 5/5 -> (5, 10, 20, 20).
  const auto b = FitTrainingBox({10, 10, 10, 20}, 1, 1, 400, 300);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->x, 5);
  EXPECT_EQ(b->y, 10);
  EXPECT_EQ(b->w, 20);
  EXPECT_EQ(b->h, 20);
}

TEST(TrainingBoxTest, OddExtraPutsTheSmallerHalfLeft) {
  // 10x21 at (10, 10): k = 21, extra 11 -> left 5, so x = 5, width 21.
  const auto b = FitTrainingBox({10, 10, 10, 21}, 1, 1, 400, 300);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->x, 5);
  EXPECT_EQ(b->w, 21);
}

TEST(TrainingBoxTest, ChairTwoByThree) {
  // 30x30 at (100, 100), 2:3: k = max(15, 10) = 15 -> 30x45, extra height 15 -> top 7.
  const auto b = FitTrainingBox({100, 100, 30, 30}, 2, 3, 400, 300);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->x, 100);
  EXPECT_EQ(b->y, 93);
  EXPECT_EQ(b->w, 30);
  EXPECT_EQ(b->h, 45);
}

TEST(TrainingBoxTest, ShiftedInsideAtTheEdge) {
  // 10x20 at (0, 0): centred x would be -5; shifted to 0.
  const auto b = FitTrainingBox({0, 0, 10, 20}, 1, 1, 400, 300);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->x, 0);
  EXPECT_EQ(b->y, 0);
  // Right edge: 10x20 at (390, 280): x = 385 fits (385 + 20 = 405 > 400) -> 380.
  const auto c = FitTrainingBox({390, 280, 10, 20}, 1, 1, 400, 300);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->x, 380);
  EXPECT_EQ(c->y, 280);
}

TEST(TrainingBoxTest, PlantsKeepTheirHeight) {
  // A wide plant, 148x137 at (131, 67), 3:4, keeping its height: k = ceil(137 / 4) = 35 ->
  // 105x140. The width changes by 105 - 148 = -43: x = 131 - floor(-43 / 2) = 131 + 22 = 153;
  // the height by 3: y = 67 - floor(3 / 2) = 66. Covering it instead: k = max(50, 35) = 50,
  // 150x200.
  const auto b = FitTrainingBox({131, 67, 148, 137}, 3, 4, 400, 300, BoxFit::kKeepHeight);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->w, 105);
  EXPECT_EQ(b->h, 140);
  EXPECT_EQ(b->x, 153);
  EXPECT_EQ(b->y, 66);
  const auto c = FitTrainingBox({131, 67, 148, 137}, 3, 4, 400, 300);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->w, 150);
  EXPECT_EQ(c->h, 200);
  // A tall one is padded at the sides either way: 59x195 -> k = 49 -> 147x196, x = 232 - 44.
  const auto t = FitTrainingBox({232, 70, 59, 195}, 3, 4, 400, 300, BoxFit::kKeepHeight);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->w, 147);
  EXPECT_EQ(t->h, 196);
  EXPECT_EQ(t->x, 188);
  EXPECT_EQ(t->y, 70);
}

TEST(TrainingBoxTest, DroppedWhenLargerThanTheImage) {
  // 400x250, 2:3: k = 200 -> 400x600 > 300 high.
  EXPECT_FALSE(FitTrainingBox({0, 0, 400, 250}, 2, 3, 400, 300));
  // 100x300, 1:1: k = 300 -> 300x300 fits the 400x300 image exactly.
  EXPECT_TRUE(FitTrainingBox({0, 0, 100, 300}, 1, 1, 400, 300));
}

TEST(TrainingBoxTest, RandomBoxesAreContainedInsideAndExact) {
  Rng rng(7);
  const int aspects[][2] = {{1, 1}, {2, 3}, {1, 2}};
  int fitted = 0;
  for (int i = 0; i < 5000; ++i) {
    PixelBox t;
    t.w = static_cast<int>(rng.UniformInt(1, 300));
    t.h = static_cast<int>(rng.UniformInt(1, 300));
    t.x = static_cast<int>(rng.UniformInt(0, 400 - t.w));
    t.y = static_cast<int>(rng.UniformInt(0, 300 - t.h));
    const auto& a = aspects[i % 3];
    const auto b = FitTrainingBox(t, a[0], a[1], 400, 300);
    if (!b) continue;
    ++fitted;
    EXPECT_EQ(b->w * a[1], b->h * a[0]);
    EXPECT_GE(b->x, 0);
    EXPECT_GE(b->y, 0);
    EXPECT_LE(b->x + b->w, 400);
    EXPECT_LE(b->y + b->h, 300);
    EXPECT_LE(b->x, t.x);
    EXPECT_LE(b->y, t.y);
    EXPECT_GE(b->x + b->w, t.x + t.w);
    EXPECT_GE(b->y + b->h, t.y + t.h);
    // Smallest: one step smaller would not cover the tight box.
    EXPECT_TRUE(b->w - a[0] < t.w || b->h - a[1] < t.h);
  }
  EXPECT_GT(fitted, 1000);
}

}  // namespace
}  // namespace mjr::training
