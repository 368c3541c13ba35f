#include "training/dataset/rle.h"

#include <gtest/gtest.h>

#include "common/random.h"

namespace mjr::training {
namespace {

TEST(RleTest, ColumnMajorCountsStartWithZeros) {
  // 2x2 with only (row 0, col 1) set: column-major order is (0,0) (1,0) (0,1) (1,1)
  // = 0 0 1 0 -> runs [2, 1, 1].
  cv::Mat m = cv::Mat::zeros(2, 2, CV_8UC1);
  m.at<uint8_t>(0, 1) = 1;
  EXPECT_EQ(EncodeRle(m), (std::vector<uint32_t>{2, 1, 1}));
  // Starting with a 1: the first run of zeros is empty.
  cv::Mat n = cv::Mat::ones(2, 2, CV_8UC1);
  EXPECT_EQ(EncodeRle(n), (std::vector<uint32_t>{0, 4}));
}

TEST(RleTest, CompressedStringMatchesPycocotools) {
  // Worked by hand from rleToString: 4 -> '4'; 0 -> '0'; 100 = 3*32 + 4 -> (4|0x20)+48 = 'T',
  // then 3+48 = '3'; the 4th count is stored as a delta: 1 - 2 = -1 -> 31+48 = 'O'.
  EXPECT_EQ(RleToString({4}), "4");
  EXPECT_EQ(RleToString({0, 4}), "04");
  EXPECT_EQ(RleToString({100}), "T3");
  EXPECT_EQ(RleToString({5, 2, 3, 1}), "523O");
  EXPECT_EQ(RleFromString("523O"), (std::vector<uint32_t>{5, 2, 3, 1}));
}

TEST(RleTest, RandomMasksRoundTrip) {
  Rng rng(3);
  for (int i = 0; i < 50; ++i) {
    const int h = static_cast<int>(rng.UniformInt(1, 60)),
              w = static_cast<int>(rng.UniformInt(1, 80));
    cv::Mat m = cv::Mat::zeros(h, w, CV_8UC1);
    const int blobs = static_cast<int>(rng.UniformInt(0, 5));
    for (int b = 0; b < blobs; ++b) {
      const int x0 = static_cast<int>(rng.UniformInt(0, w - 1)),
                y0 = static_cast<int>(rng.UniformInt(0, h - 1));
      m(cv::Rect(x0, y0, static_cast<int>(rng.UniformInt(1, w - x0)),
                 static_cast<int>(rng.UniformInt(1, h - y0)))) = 1;
    }
    const auto counts = EncodeRle(m);
    EXPECT_EQ(RleFromString(RleToString(counts)), counts);
    EXPECT_EQ(RleArea(counts), cv::countNonZero(m));
    EXPECT_EQ(cv::countNonZero(DecodeRle(counts, h, w) != m), 0);
  }
}

TEST(RleTest, BadInputThrows) {
  EXPECT_THROW(DecodeRle({3, 2}, 2, 2), std::invalid_argument);  // sums to 5, not 4
  EXPECT_THROW(RleFromString("T"), std::invalid_argument);       // ends inside a count
  EXPECT_THROW(RleFromString("~"), std::invalid_argument);       // outside 48..111
}

}  // namespace
}  // namespace mjr::training
