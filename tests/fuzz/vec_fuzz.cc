// Fuzz target: a .vec file of positive samples (training/dataset/vec_file.h) at the two
// window sizes the shipped cascades use.

#include <stdexcept>

#include "tests/fuzz/fuzz_support.h"
#include "training/dataset/vec_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mjr;
  const std::string bytes = fuzz::Text(data, size);
  for (const int side : {24, 20}) {
    try {
      const auto samples = training::DecodeVec(bytes, side, side, "fuzz.vec");
      for (const cv::Mat& m : samples) {
        if (m.rows != side || m.cols != side) std::abort();
      }
    } catch (const std::runtime_error& e) {
      fuzz::RequireNamed(e, "fuzz.vec");
    }
  }
  return 0;
}
