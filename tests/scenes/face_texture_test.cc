// Face textures: deterministic, varied between seeds, skin tones across the human range.

#include "scenes/face_texture.h"

#include "common/png.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace mjr::scenes {
namespace {

// Mean absolute difference (grey levels, 0-255) over the front of the head: azimuth
// -60..60 and elevation -60..50 degrees of the equirectangular map.
double FrontDifference(const cv::Mat& a, const cv::Mat& b) {
  const int w = a.cols, h = a.rows;
  const cv::Rect front(w * 120 / 360, h * 40 / 180, w * 120 / 360, h * 110 / 180);
  cv::Mat d;
  cv::absdiff(a(front), b(front), d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3;
}

TEST(FaceTextureTest, SizeAndDeterminism) {
  Rng r1(5), r2(5);
  const FaceStyle s1 = RandomFaceStyle(r1), s2 = RandomFaceStyle(r2);
  const cv::Mat a = PaintFaceTexture(s1, 128), b = PaintFaceTexture(s2, 128);
  EXPECT_EQ(a.cols, 256);
  EXPECT_EQ(a.rows, 128);
  EXPECT_EQ(a.type(), CV_8UC3);
  EXPECT_EQ(FrontDifference(a, b), 0.0);
  EXPECT_EQ(mjr::EncodePng(a), mjr::EncodePng(b));
  EXPECT_THROW(PaintFaceTexture(s1, 32), std::invalid_argument);
}

TEST(FaceTextureTest, DifferentSeedsDifferMeasurably) {
  // Threshold: painting the same style twice gives exactly 0 (above). Neighbouring skin
  // tones of the palette (Fitzpatrick I and II) differ by about 23 grey levels on average
  // over R, G, B, so faces drawn from different seeds, which differ in tone, features,
  // hair and dirt, must differ by clearly more than a quarter of that step: 6 levels.
  double smallest = 1e9;
  for (int i = 0; i < 20; ++i) {
    Rng ra = Rng::Derive(2, "face", i), rb = Rng::Derive(3, "face", i);
    const double d = FrontDifference(PaintFaceTexture(RandomFaceStyle(ra), 128),
                                     PaintFaceTexture(RandomFaceStyle(rb), 128));
    smallest = std::min(smallest, d);
    EXPECT_GT(d, 6.0) << i;
  }
  RecordProperty("smallest_difference", std::to_string(smallest));
}

TEST(FaceTextureTest, StylesSpanTheHumanRange) {
  double darkest = 1, lightest = 0;
  int glasses = 0, beards = 0, headwear = 0, bald = 0, dirty = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    Rng r = Rng::Derive(4, "style", i);
    const FaceStyle s = RandomFaceStyle(r);
    const double lum = 0.3 * s.skin[0] + 0.59 * s.skin[1] + 0.11 * s.skin[2];
    darkest = std::min(darkest, lum);
    lightest = std::max(lightest, lum);
    glasses += s.glasses;
    beards += s.beard != 0;
    headwear += s.headwear != 0;
    bald += s.hair_style == 0;
    dirty += s.dust > 0 || s.soot > 0 || s.blood > 0;
  }
  // Fitzpatrick VI skin is about 0.2 luminance, type I about 0.85.
  EXPECT_LT(darkest, 0.3);
  EXPECT_GT(lightest, 0.75);
  for (int count : {glasses, beards, headwear, bald, dirty}) {
    EXPECT_GT(count, n / 50);
    EXPECT_LT(count, n);
  }
}

TEST(FaceTextureTest, SmoothNoiseIsBoundedAndSeeded) {
  Rng a(1), b(1), c(2);
  const cv::Mat na = SmoothNoise(a, 64, 32, 8), nb = SmoothNoise(b, 64, 32, 8),
                nc = SmoothNoise(c, 64, 32, 8);
  double lo, hi;
  cv::minMaxLoc(na, &lo, &hi);
  EXPECT_GE(lo, -1.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_EQ(cv::norm(na, nb, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(na, nc, cv::NORM_L1) / (64 * 32), 0.05);
}

}  // namespace
}  // namespace mjr::scenes
