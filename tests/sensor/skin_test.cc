// The skin check (sensor/skin.h) on patches whose chroma is worked out by hand with
// BT.601: Y = 0.299 R + 0.587 G + 0.114 B, Cr = 128 + 0.713 (R - Y), Cb = 128 + 0.564 (B - Y).
#include "sensor/skin.h"

#include <gtest/gtest.h>

namespace mjr::sensor {
namespace {

cv::Mat Patch(cv::Vec3b rgb, int w = 40, int h = 40) { return cv::Mat(h, w, CV_8UC3, rgb); }

TEST(SkinTest, SkinOfPaleAndDeepTonesPassesGreyGreenAndRedDoNot) {
  const cv::Rect all(0, 0, 40, 40);
  // Pale (224, 172, 140): Y = 183.9, Cr = 156.6, Cb = 103.2: inside the box.
  EXPECT_EQ(SkinShare(Patch({224, 172, 140}), all), 1.0);
  // Deep brown in shade (70, 45, 35): Y = 51.3, Cr = 141.3, Cb = 118.8: inside.
  EXPECT_EQ(SkinShare(Patch({70, 45, 35}), all), 1.0);
  // Grey (a ball, a tyre, concrete): Cr = Cb = 128, below Cr's 133.
  EXPECT_EQ(SkinShare(Patch({128, 128, 128}), all), 0.0);
  // Leaf green (60, 120, 40): Y = 92.9, Cr = 104.5.
  EXPECT_EQ(SkinShare(Patch({60, 120, 40}), all), 0.0);
  // Saturated red (200, 30, 30): Y = 80.8, Cr = 213.0, above 173.
  EXPECT_EQ(SkinShare(Patch({200, 30, 30}), all), 0.0);
}

TEST(SkinTest, DarkAndClippedPixelsAreNotJudged) {
  const cv::Rect all(0, 0, 40, 40);
  // Y = 20 < 32 and a channel at 250: nothing to judge, the share is unknown.
  EXPECT_FALSE(SkinShare(Patch({20, 20, 20}), all).has_value());
  EXPECT_FALSE(SkinShare(Patch({255, 240, 230}), all).has_value());
  // A pale-skin patch with its left 70 % dark: 30 % of the pixels judged (>= 25 %), all
  // of them skin.
  cv::Mat img = Patch({224, 172, 140}, 100, 10);
  img(cv::Rect(0, 0, 70, 10)).setTo(cv::Scalar(10, 10, 10));
  EXPECT_EQ(SkinShare(img, cv::Rect(0, 0, 100, 10), 1.0), 1.0);
  // Dark over 80 %: 20 % judged, below a quarter: unknown.
  img(cv::Rect(0, 0, 80, 10)).setTo(cv::Scalar(10, 10, 10));
  EXPECT_FALSE(SkinShare(img, cv::Rect(0, 0, 100, 10), 1.0).has_value());
}

TEST(SkinTest, OnlyTheCentreOfTheBoxCountsAndTheBoxIsClipped) {
  // A grey 40 x 40 image with a skin square of 24 x 24 in its middle (8 .. 31).
  cv::Mat img = Patch({128, 128, 128});
  img(cv::Rect(8, 8, 24, 24)).setTo(cv::Scalar(224, 172, 140));
  const cv::Rect all(0, 0, 40, 40);
  // Centre 0.6: the middle 24 x 24 (8 .. 31) is all skin.
  EXPECT_EQ(SkinShare(img, all, 0.6), 1.0);
  // The whole box: 576 of 1600 pixels.
  EXPECT_DOUBLE_EQ(*SkinShare(img, all, 1.0), 576.0 / 1600.0);
  // A box hanging off the right edge: x 20 .. 59, centre 1.0, clipped to x 20 .. 39 of the
  // image: skin in x 20 .. 31, y 8 .. 31 (12 x 24 = 288) of 20 x 40 = 800.
  EXPECT_DOUBLE_EQ(*SkinShare(img, cv::Rect(20, 0, 40, 40), 1.0), 288.0 / 800.0);
  EXPECT_FALSE(SkinShare(img, cv::Rect(100, 100, 10, 10)).has_value());  // outside
  EXPECT_THROW(SkinShare(cv::Mat(4, 4, CV_8UC1), all), std::invalid_argument);
  EXPECT_THROW(SkinShare(img, all, 0.0), std::invalid_argument);
}

TEST(SkinTest, TheGateChecksItsClassesOnlyAndIsOffAtZero) {
  const cv::Mat grey = Patch({128, 128, 128});
  const cv::Rect all(0, 0, 40, 40);
  SkinGate gate;
  EXPECT_FALSE(gate.enabled());
  EXPECT_TRUE(gate.Passes(grey, "face_frontal", all));  // off
  gate.min_share = 0.3;
  EXPECT_FALSE(gate.Passes(grey, "face_frontal", all));
  EXPECT_FALSE(gate.Passes(grey, "hand", all));
  EXPECT_TRUE(gate.Passes(grey, "chair", all));  // not a skin class
  EXPECT_TRUE(gate.Passes(Patch({224, 172, 140}), "face_lying", all));
  EXPECT_TRUE(gate.Passes(Patch({10, 10, 10}), "face_lying", all));  // cannot tell: kept
  gate.min_share = 1.5;
  EXPECT_THROW(gate.Validate(), std::invalid_argument);
  gate.min_share = 0.3;
  gate.centre = 0;
  EXPECT_THROW(gate.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace mjr::sensor
