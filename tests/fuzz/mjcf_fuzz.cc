// Fuzz target: MJCF through our loader (sim/model.h: MuJoCo's parser and compiler, its
// errors turned into ModelLoadError).

#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mjr;
  static const bool installed = (InstallMujocoErrorHandlers(), true);
  (void)installed;
  try {
    (void)LoadModelFromString(fuzz::Text(data, size), "fuzz.xml");
  } catch (const ModelLoadError& e) {
    fuzz::RequireNamed(e, "fuzz.xml");
  } catch (const MujocoError& e) {
    // MuJoCo's own error handler: its message is MuJoCo's.
  }
  return 0;
}
