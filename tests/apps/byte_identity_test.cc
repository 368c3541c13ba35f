// Output bytes pinned against a recorded digest list: `mjrescue render` of the built-in
// scene, `mjrescue run` of every shipped scenario (without rendering, full length; with
// rendering, a short segment with saved frames), and `mjrescue generate` of every shipped
// config. A restructuring of the code must leave every one of these files unchanged.
//
// tests/apps/byte_identity.golden holds "<case> <file> <sha256>" lines. To record a new
// list after a deliberate change of output, run this test with
// MJRESCUE_WRITE_GOLDEN=<path of the golden file>; it then writes instead of comparing.
//
// The digests are of this machine's Mesa llvmpipe rendering; RGB bytes may differ on
// another rasteriser (a GPU), so the test is meant for the CPU machines CI runs on.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/test_support.h"

namespace mjr {
namespace {

const std::string kSource = MJRESCUE_SOURCE_DIR;
const std::string kGolden = kSource + "/tests/apps/byte_identity.golden";

struct Case {
  std::string name;
  std::string args;  ///< mjrescue arguments; OUT stands for the output folder
};

std::vector<Case> Cases() {
  // Inputs are named relative to the source folder (the run log's header records the
  // scenario path), so the bytes do not depend on where the checkout lives.
  std::vector<Case> cases;
  cases.push_back({"render_default", "render scenes/builtin/default.xml --camera robot --out OUT"});
  // Every shipped scenario with robots (office_search has none: it only places objects);
  // the 20-minute outdoor run is cut to 5 simulated minutes. The rubble field at 1024 x 768
  // differs from the rubble field only in its vision sensor, which runs when rendering.
  for (const char* s : {"car_park_collision", "office_patrol", "outdoor_two_robots",
                        "rubble_ci", "rubble_two_robots", "rubble_two_robots_1024"}) {
    const std::string file = std::string("scenes/scenarios/") + s + ".yaml";
    const std::string length = std::string(s) == "outdoor_two_robots" ? " --duration 300" : "";
    if (std::string(s) != "rubble_two_robots_1024") {
      cases.push_back(
          {std::string("run_") + s, "run " + file + " --out OUT --no-render --quiet" + length});
    }
    cases.push_back({std::string("run_render_") + s,
                     "run " + file + " --out OUT --duration 1.5 --save-frames 7 --quiet"});
  }
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/training/configs")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string stem = e.path().stem().string();
    cases.push_back({"generate_" + stem,
                     "generate training/configs/" + stem + ".yaml --out OUT --count 2 --seed 11"});
  }
  std::sort(cases.begin(), cases.end(),
            [](const Case& a, const Case& b) { return a.name < b.name; });
  return cases;
}

// "file sha256" of every file under dir but those with wall-clock figures (summary.json and
// the report's page and timing plot), sorted.
std::map<std::string, std::string> Digests(const std::filesystem::path& dir) {
  const auto r = testing::RunShell("cd '" + dir.string() +
                                   "' && find . -type f ! -name summary.json ! -name report.html ! -name report.md "
                                   "! -name report_timing.png | LC_ALL=C sort | "
                                   "xargs -r sha256sum");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::map<std::string, std::string> out;
  std::istringstream in(r.output);
  std::string digest, file;
  while (in >> digest >> file) out[file] = digest;
  return out;
}

std::map<std::string, std::map<std::string, std::string>> ReadGolden() {
  std::map<std::string, std::map<std::string, std::string>> out;
  std::istringstream in(testing::ReadFile(kGolden));
  std::string name, file, digest;
  while (in >> name >> file >> digest) out[name][file] = digest;
  return out;
}

std::string Replace(std::string s, const std::string& what, const std::string& with) {
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + with.size())) {
    s.replace(p, what.size(), with);
  }
  return s;
}

TEST(ByteIdentityTest, EveryShippedOutputKeepsItsBytes) {
  const char* write_to = std::getenv("MJRESCUE_WRITE_GOLDEN");
  const auto golden = ReadGolden();
  if (!write_to) {
    ASSERT_FALSE(golden.empty()) << kGolden << " is missing or empty";
  }
  std::ostringstream recorded;
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    testing::TempDir dir;
    const auto out = dir / "out";
    const auto r = testing::RunShell("cd '" + kSource + "' && '" + MJRESCUE_BIN + "' " +
                                     Replace(c.args, "OUT", out.string()));
    // 3: the run finished and some expectation failed (runs cut short, or without cameras
    // and so without vision, fail theirs); its outputs are whole.
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output;
    const auto digests = Digests(out);
    ASSERT_FALSE(digests.empty());
    for (const auto& [file, digest] : digests)
      recorded << c.name << ' ' << file << ' ' << digest << '\n';
    if (write_to) continue;
    const auto it = golden.find(c.name);
    ASSERT_NE(it, golden.end()) << "no recorded digests for case " << c.name;
    EXPECT_EQ(digests, it->second) << "mjrescue " << c.args;
  }
  if (write_to) {
    std::ofstream(write_to, std::ios::binary) << recorded.str();
  } else {
    EXPECT_EQ(golden.size(), Cases().size()) << "cases recorded that no longer run";
  }
}

}  // namespace
}  // namespace mjr
