// Fuzz target: a sweep file (run/sweep.h) with its base scenario, expanded into jobs. The
// input is written beside a link to the shipped sweeps' scenarios/ folder, so that the
// seeds' `scenario: scenarios/...` resolve.

#include <unistd.h>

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
  // The scratch folder, removed when the process ends.
  struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("mjrescue_fuzz_sweep_" + std::to_string(::getpid()));
    Scratch() {
      fs::create_directories(dir);
      std::error_code ec;
      fs::create_directory_symlink(
          fs::path(MJRESCUE_SOURCE_DIR) / "scenes" / "sweeps" / "scenarios", dir / "scenarios", ec);
    }
    ~Scratch() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  const fs::path& dir = scratch.dir;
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
