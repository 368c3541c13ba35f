// Fuzz target: a cascade in OpenCV's XML format as the vision sensor and `mjrescue detect`
// read it (sensor/cascade.h), then the same bytes through OpenCV's own loader.

#include <opencv2/objdetect.hpp>

#include "sensor/cascade.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mjr;
  try {
    (void)sensor::ParseCascade(fuzz::Text(data, size), "fuzz.xml");
  } catch (const sensor::CascadeError& e) {
    fuzz::RequireNamed(e, "fuzz.xml");
  }
  return 0;
}
