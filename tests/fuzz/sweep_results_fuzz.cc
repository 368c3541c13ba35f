// Fuzz target: what `mjrescue sweep collect` reads from a shared folder (run::CollectSweep):
// the sweep's sweep.json and job 0000's result.json. The input is both files' text, the
// second after the first line that reads "--- result.json"; the folder's tables and charts
// are then written from them.

#include <filesystem>
#include <fstream>

#include "common/file_io.h"
#include "run/sweep.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

namespace fs = std::filesystem;

void Write(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace mjr;
  static const fuzz::ScratchDir scratch("sweep_results");
  static const bool made = fs::create_directories(scratch.dir / "jobs" / "0000");
  (void)made;
  const std::string text = fuzz::Text(data, size);
  const std::string mark = "\n--- result.json\n";
  const size_t at = text.find(mark);
  Write(scratch.dir / "sweep.json", text.substr(0, at));
  const fs::path result = scratch.dir / "jobs" / "0000" / "result.json";
  std::error_code ec;
  fs::remove(result, ec);
  if (at != std::string::npos) Write(result, text.substr(at + mark.size()));
  fuzz::ExpectOnly<run::SweepError, OutputError>(scratch.dir.string(), [&] {
    (void)run::CollectSweep(scratch.dir);
  });
  return 0;
}
