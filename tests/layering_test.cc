// The house drawn from the code: every `#include "module/..."` of every source file is an
// arrow from the including module to the included one. The arrows must all point down the
// layers of ../shared/ARCHITECTURE.md (no upward arrow), and so form no circle. The test
// prints the house it found, top layer first; docs/architecture.md shows the same drawing.

#include <gtest/gtest.h>

#include <algorithm>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace mjr {
namespace {

namespace fs = std::filesystem;

// Modules from the top of the house to the bottom. A module may include itself and the
// modules listed in its `may_include`; nothing else.
struct Layer {
  std::string module;
  std::set<std::string> may_include;
};

const std::vector<Layer>& House() {
  static const std::vector<Layer> kHouse = {
      {"apps",
       {"run", "training/eval", "training/cascade", "training/dataset", "mapping", "sensor",
        "scenes", "sim", "common"}},
      {"bench",
       {"run", "training/eval", "training/cascade", "training/dataset", "mapping", "sensor",
        "scenes", "sim", "common"}},
      {"run",
       {"training/eval", "training/cascade", "training/dataset", "mapping", "sensor", "scenes",
        "sim", "common"}},
      {"training/eval", {"training/dataset", "sensor", "scenes", "sim", "common"}},
      {"training/cascade", {"training/dataset", "sensor", "scenes", "sim", "common"}},
      {"training/dataset", {"sensor", "scenes", "sim", "common"}},
      {"mapping", {"sensor", "scenes", "sim", "common"}},
      {"sensor", {"scenes", "sim", "common"}},
      {"scenes", {"sim", "common"}},
      {"sim", {"common"}},
      {"common", {}},
  };
  return kHouse;
}

// The module a path (relative to the source root) belongs to, or "" for none.
std::string ModuleOf(const std::string& rel) {
  for (const Layer& l : House()) {
    if (rel.rfind(l.module + "/", 0) == 0) return l.module;
  }
  return "";
}

// Arrows from module to module, with one example include line for each.
using Graph = std::map<std::string, std::map<std::string, std::string>>;

Graph ScanIncludes(const fs::path& root) {
  Graph g;
  const std::regex include_re(R"re(^\s*#\s*include\s*"([^"]+)")re");
  for (const Layer& l : House()) {
    if (!fs::exists(root / l.module)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / l.module)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
      const std::string rel = fs::relative(e.path(), root).string();
      if (ModuleOf(rel) != l.module) continue;  // training/dataset inside training/...
      std::ifstream in(e.path());
      std::string line;
      int n = 0;
      while (std::getline(in, line)) {
        ++n;
        std::smatch m;
        if (!std::regex_search(line, m, include_re)) continue;
        const std::string to = ModuleOf(m[1].str());
        if (to.empty() || to == l.module) continue;
        g[l.module].emplace(to, rel + ":" + std::to_string(n) + ": " + line);
      }
    }
  }
  return g;
}

std::string Draw(const Graph& g) {
  std::ostringstream os;
  for (const Layer& l : House()) {
    os << "  " << l.module;
    const auto it = g.find(l.module);
    if (it != g.end()) {
      os << " ->";
      for (const auto& [to, example] : it->second) os << ' ' << to;
    }
    os << '\n';
  }
  return os.str();
}

// True if the graph has a cycle reachable from `node` (colour: 0 new, 1 on stack, 2 done).
bool HasCycle(const Graph& g, const std::string& node, std::map<std::string, int>& colour) {
  colour[node] = 1;
  const auto it = g.find(node);
  if (it != g.end()) {
    for (const auto& [to, example] : it->second) {
      if (colour[to] == 1) return true;
      if (colour[to] == 0 && HasCycle(g, to, colour)) return true;
    }
  }
  colour[node] = 2;
  return false;
}

TEST(LayeringTest, EveryIncludePointsDownTheHouse) {
  const Graph g = ScanIncludes(MJRESCUE_SOURCE_DIR);
  std::printf("The house drawn from the code (module -> modules it includes):\n%s",
              Draw(g).c_str());
  int arrows = 0;
  for (const Layer& l : House()) {
    const auto it = g.find(l.module);
    if (it == g.end()) continue;
    for (const auto& [to, example] : it->second) {
      ++arrows;
      EXPECT_TRUE(l.may_include.count(to)) << "upward or sideways include: " << example;
    }
  }
  // The base is at the bottom and everything stands on it.
  EXPECT_EQ(g.count("common"), 0u);
  for (const char* m : {"sim", "scenes", "sensor", "training/dataset", "run", "apps"}) {
    EXPECT_TRUE(g.count(m) && g.at(m).count("common")) << m << " does not use common/";
  }
  EXPECT_GE(arrows, 15);
  std::map<std::string, int> colour;
  for (const Layer& l : House()) {
    if (colour[l.module] == 0) {
      EXPECT_FALSE(HasCycle(g, l.module, colour)) << "a circle through " << l.module;
    }
  }
}

TEST(LayeringTest, AnUpwardArrowIsFound) {
  // The scanner itself: a module including one above it is reported.
  const fs::path root =
      fs::temp_directory_path() / ("mjrescue_layering_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "sim");
  fs::create_directories(root / "common");
  std::ofstream(root / "sim" / "a.cc")
      << "#include \"common/check.h\"\n  #include \"scenes/world.h\"\n";
  std::ofstream(root / "common" / "b.h") << "#include <vector>\n";
  const Graph g = ScanIncludes(root);
  fs::remove_all(root);
  ASSERT_EQ(g.count("sim"), 1u);
  EXPECT_EQ(g.at("sim").size(), 2u);
  EXPECT_EQ(g.at("sim").at("scenes"), "sim/a.cc:2:   #include \"scenes/world.h\"");
  const auto sim = std::find_if(House().begin(), House().end(),
                                [](const Layer& l) { return l.module == "sim"; });
  ASSERT_NE(sim, House().end());
  EXPECT_FALSE(sim->may_include.count("scenes"));
}

}  // namespace
}  // namespace mjr
