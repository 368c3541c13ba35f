// Fuzz target: a sweep file (run/sweep.h) with its base scenario, expanded into jobs. The
// input is written beside a link to the shipped sweeps' scenarios/ folder, so that the
// seeds' `scenario: scenarios/...` resolve.

#include <filesystem>
#include <fstream>

#include "common/option_error.h"
#include "common/yaml_reader.h"
#include "run/sweep.h"
#include "scenes/scenario.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mjr;
  namespace fs = std::filesystem;
  static const fuzz::ScratchDir scratch("sweep");
  const fs::path& dir = scratch.dir;
  static const bool linked = [&] {
    std::error_code ec;
    fs::create_directory_symlink(fs::path(MJRESCUE_SOURCE_DIR) / "scenes" / "sweeps" / "scenarios",
                                 dir / "scenarios", ec);
    return true;
  }();
  (void)linked;
  const fs::path file = dir / "fuzz.yaml";
  {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fuzz::ExpectOnly<run::SweepError, scenes::ScenarioError, YamlError, OptionError>(".yaml", [&] {
    const run::Sweep s = run::LoadSweep(file);
    (void)run::ExpandSweep(s);
  });
  return 0;
}
