// detect_bench: detection time per frame of every cascade given, at 400x300 and 1024x768,
// with and without edge pruning, beside OpenCV's own cv::CascadeClassifier running the
// same file (the reference figures of the issue: stock alt2 6.9 ms and 35 ms here).
// Frames are the images of a dataset folder (resized to each size); each figure is the
// median over the frames of the best of 3 runs. Prints a table; asserts nothing.
//
//   detect_bench IMAGES_DIR [--frames 40] [--threads N] CASCADE.xml...
//
// With no cascade: training/models/*.xml and haarcascade_frontalface_alt2.xml.

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "sensor/cascade.h"
#include "sensor/cascade_detector.h"

namespace fs = std::filesystem;

namespace {

template <typename F>
double BestOf3Ms(F&& f) {
  double best = 1e30;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best,
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                        .count());
  }
  return best;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int Run(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]).rfind("--", 0) == 0) {
    std::fprintf(stderr, "usage: detect_bench IMAGES_DIR [--frames N] [--threads N] CASCADE...\n");
    return 2;
  }
  const fs::path dir = argv[1];
  int frames = 40, threads = -1;
  std::vector<std::string> cascades;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) {
      frames = std::stoi(argv[++i]);
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::stoi(argv[++i]);
    } else {
      cascades.push_back(a);
    }
  }
  if (cascades.empty()) {
    const fs::path models = fs::path(MJRESCUE_SOURCE_DIR) / "training" / "models";
    if (fs::is_directory(models)) {
      for (const auto& e : fs::directory_iterator(models)) {
        if (e.path().extension() == ".xml") cascades.push_back(e.path().string());
      }
    }
    std::sort(cascades.begin(), cascades.end());
    cascades.push_back("/usr/share/opencv4/haarcascades/haarcascade_frontalface_alt2.xml");
  }
  if (threads > 0) cv::setNumThreads(threads);
  if (!fs::is_directory(dir)) {
    std::fprintf(stderr, "detect_bench: %s: not a folder of images\n", dir.c_str());
    return 1;
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".png" || e.path().extension() == ".jpg") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.size() > static_cast<size_t>(frames)) files.resize(frames);
  if (files.empty()) {
    std::fprintf(stderr, "detect_bench: no images in %s\n", dir.c_str());
    return 1;
  }
  const std::vector<cv::Size> sizes = {{400, 300}, {1024, 768}};
  std::vector<std::vector<cv::Mat>> frames_at(sizes.size());
  for (const fs::path& f : files) {
    const cv::Mat grey = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
    for (size_t s = 0; s < sizes.size(); ++s) {
      cv::Mat r;
      cv::resize(grey, r, sizes[s], 0, 0, cv::INTER_LINEAR);
      frames_at[s].push_back(r);
    }
  }
  std::printf("detect_bench: %zu frames from %s, %d threads, scale 1.2, 3 neighbours, min 20 px\n",
              files.size(), dir.c_str(), cv::getNumThreads());
  std::printf("%-44s %10s %10s %10s %10s %10s %10s\n", "cascade (ms per frame, median)",
              "ours 400", "prune 400", "opencv 400", "ours 1024", "prune 1024", "opencv 1024");
  for (const std::string& file : cascades) {
    const mjr::sensor::CascadeDetector ours(mjr::sensor::LoadCascade(file));
    cv::CascadeClassifier opencv(file);
    mjr::sensor::DetectOptions o;
    o.scale_factor = 1.2;
    o.min_neighbors = 3;
    o.min_size = {20, 20};
    mjr::sensor::DetectOptions pruned = o;
    pruned.edges.enabled = true;
    double cols[6];
    for (size_t s = 0; s < sizes.size(); ++s) {
      std::vector<double> a, b, c;
      for (const cv::Mat& g : frames_at[s]) {
        a.push_back(BestOf3Ms([&] { ours.DetectScored(g, o); }));
        b.push_back(BestOf3Ms([&] { ours.DetectScored(g, pruned); }));
        c.push_back(BestOf3Ms([&] {
          std::vector<cv::Rect> r;
          opencv.detectMultiScale(g, r, 1.2, 3, 0, {20, 20});
        }));
      }
      cols[s * 3] = Median(a);
      cols[s * 3 + 1] = Median(b);
      cols[s * 3 + 2] = Median(c);
    }
    std::printf("%-44s %10.1f %10.1f %10.1f %10.1f %10.1f %10.1f\n",
                fs::path(file).filename().c_str(), cols[0], cols[1], cols[2], cols[3], cols[4],
                cols[5]);
  }
  return 0;
}

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "detect_bench: %s\n", e.what());
    return 1;
  }
}
