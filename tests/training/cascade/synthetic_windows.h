#pragma once
// Synthetic training windows for the trainer's tests: seeded noise, and a pattern on it.

#include <opencv2/core.hpp>

#include "common/random.h"

namespace mjr::training::synthetic {

/// A w × h window of Gaussian noise (σ = 25 grey levels) around a random mean in [60, 190].
inline cv::Mat NoiseWindow(Rng& rng, int w, int h) {
  cv::Mat m(h, w, CV_8UC1);
  const double mean = rng.Uniform(60, 190);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      m.at<uchar>(y, x) = cv::saturate_cast<uchar>(mean + rng.Normal(0, 25));
  }
  return m;
}

/// A noise window with rows [5, 8) darkened by `darken` grey levels: a faint bar.
inline cv::Mat BarWindow(Rng& rng, int w, int h, int darken) {
  cv::Mat m = NoiseWindow(rng, w, h);
  for (int y = 5; y < 8 && y < h; ++y) {
    for (int x = 0; x < w; ++x)
      m.at<uchar>(y, x) = cv::saturate_cast<uchar>(m.at<uchar>(y, x) - darken);
  }
  return m;
}

}  // namespace mjr::training::synthetic
