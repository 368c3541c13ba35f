#include "training/dataset/vec_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "common/random.h"
#include "tests/test_support.h"

namespace mjr::training {
namespace {

TEST(VecFileTest, HeaderAndLayoutByHand) {
  // Two 3x2 samples: header 12 bytes, each sample 1 + 2*6 bytes -> 38 bytes.
  cv::Mat a(2, 3, CV_8UC1), b(2, 3, CV_8UC1);
  for (int i = 0; i < 6; ++i) {
    a.at<uint8_t>(i / 3, i % 3) = static_cast<uint8_t>(i);
    b.at<uint8_t>(i / 3, i % 3) = static_cast<uint8_t>(250 + i % 6);
  }
  const std::string s = EncodeVec({a, b}, 3, 2);
  ASSERT_EQ(s.size(), 38u);
  EXPECT_EQ(s[0], 2);  // count, little-endian
  EXPECT_EQ(s[4], 6);  // vecsize = w*h
  EXPECT_EQ(s[8], 0);
  EXPECT_EQ(s[10], 0);
  EXPECT_EQ(s[12], 0);          // the per-sample zero byte
  EXPECT_EQ(s[13 + 2 * 5], 5);  // a(1, 2) = 5, low byte
  EXPECT_EQ(s[13 + 2 * 5 + 1], 0);
  EXPECT_EQ(static_cast<unsigned char>(s[25 + 1]), 250u);  // b(0, 0), after b's zero byte
}

TEST(VecFileTest, RoundTripsThroughAFile) {
  Rng rng(5);
  std::vector<cv::Mat> in;
  for (int i = 0; i < 17; ++i) {
    cv::Mat m(30, 20, CV_8UC1);
    for (int p = 0; p < 600; ++p)
      m.at<uint8_t>(p / 20, p % 20) = static_cast<uint8_t>(rng.UniformInt(0, 255));
    in.push_back(m);
  }
  mjr::testing::TempDir tmp;
  { std::ofstream(tmp / "s.vec", std::ios::binary) << EncodeVec(in, 20, 30); }
  const auto out = ReadVecFile(tmp / "s.vec", 20, 30);
  ASSERT_EQ(out.size(), in.size());
  for (size_t i = 0; i < in.size(); ++i) EXPECT_EQ(cv::countNonZero(in[i] != out[i]), 0);
}

TEST(VecFileTest, WrongSizeOrTruncatedFileNamesTheProblem) {
  cv::Mat a = cv::Mat::zeros(20, 20, CV_8UC1);
  const std::string s = EncodeVec({a}, 20, 20);
  try {
    DecodeVec(s, 10, 20, "x.vec");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.vec: vecsize 400"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DecodeVec(s.substr(0, s.size() - 1), 20, 20, "x.vec"), std::runtime_error);
  EXPECT_THROW(EncodeVec({a}, 10, 10), std::invalid_argument);
}

}  // namespace
}  // namespace mjr::training
