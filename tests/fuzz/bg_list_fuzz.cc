// Fuzz target: a bg.txt list of negative images (training::ReadBackgroundList), as
// `mjrescue train --bg` reads it. The input is the list's text; the list's folder holds a
// readable image (a.png, 32x32), one smaller than the 24x24 window (small.png) and a file
// that is not an image (bad.png), so that every branch can be reached. Lines naming other
// files are read as paths, as they would be.

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "common/file_io.h"
#include "tests/fuzz/fuzz_support.h"
#include "training/cascade/train_run.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mjr;
  namespace fs = std::filesystem;
  static const fuzz::ScratchDir scratch("bg_list");
  static const bool made = [] {
    cv::imwrite((scratch.dir / "a.png").string(), cv::Mat(32, 32, CV_8UC1, cv::Scalar(90)));
    cv::imwrite((scratch.dir / "small.png").string(), cv::Mat(8, 40, CV_8UC1, cv::Scalar(9)));
    WriteFileAtomic(scratch.dir / "bad.png", "not a PNG");
    return true;
  }();
  (void)made;
  const fs::path list = scratch.dir / "bg.txt";
  WriteFileAtomic(list, fuzz::Text(data, size));
  for (const bool mirror : {false, true}) {
    try {
      for (const cv::Mat& m : training::ReadBackgroundList(list, 24, 24, mirror)) {
        if (m.type() != CV_8UC1 || m.cols < 24 || m.rows < 24) std::abort();
      }
    } catch (const std::system_error& e) {
      // A file system error escaping unexplained (a path too long, say) is a finding.
      std::fprintf(stderr, "fuzz: a system error escaped: %s\n", e.what());
      std::abort();
    } catch (const std::runtime_error& e) {
      fuzz::RequireNamed(e, list.string());
    }
  }
  return 0;
}
