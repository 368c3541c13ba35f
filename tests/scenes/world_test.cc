// Every shipped world: builds for several seeds, loads in MuJoCo, is deterministic, has
// victims, chairs and plants that are labelled in renders, and nothing interpenetrates.

#include "scenes/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include "common/random.h"
#include "scenes/placement.h"
#include "sim/labels.h"
#include "sim/model.h"
#include "sim/renderer.h"
#include "tests/test_support.h"

namespace mjr::scenes {
namespace {

using mjr::testing::TempDir;

// Writes the scene and loads it the way MuJoCo's own tools do (from the file).
MjModelPtr Load(const BuiltScene& s, const TempDir& dir) {
  s.doc.Write(dir.path());
  return LoadModelFromFile(dir.path() / "scene.xml");
}

int CountKind(const BuiltScene& s, const std::string& kind) {
  return static_cast<int>(std::count_if(s.objects.begin(), s.objects.end(),
                                        [&](const PlacedObject& o) { return o.kind == kind; }));
}

TEST(WorldListTest, ShipsEightWorldsWithTrainAndTestSplits) {
  const auto worlds = ListWorlds();
  ASSERT_GE(worlds.size(), 8u);
  int test = 0, train = 0;
  std::set<std::string> names;
  for (const auto& w : worlds) {
    EXPECT_TRUE(w.split == "train" || w.split == "test") << w.name;
    test += w.split == "test";
    train += w.split == "train";
    EXPECT_FALSE(w.description.empty()) << w.name;
    EXPECT_TRUE(names.insert(w.name).second) << w.name;
  }
  EXPECT_GE(test, 3);
  EXPECT_GE(train, 3);
  for (const char* n :
       {"office", "house", "street", "rubble", "reactor_hall", "warehouse", "car_park", "park"}) {
    EXPECT_TRUE(names.count(n)) << n;
  }
}

TEST(WorldTest, UnknownWorldAndBadOptionsThrow) {
  EXPECT_THROW(BuildWorld("atlantis", 1), WorldError);
  EXPECT_THROW(BuildWorld("../office", 1), WorldError);
  WorldOptions o;
  o.victims = -1;
  EXPECT_THROW(BuildWorld("office", 1, o), WorldError);
  WorldOptions l;
  l.lighting = "disco";
  EXPECT_THROW(BuildWorld("office", 1, l), WorldError);
  WorldOptions v;
  v.layout = "igloo";
  try {
    BuildWorld("office", 1, v);
    FAIL() << "no throw";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("igloo"), std::string::npos) << e.what();
  }
}

class EveryWorldTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryWorldTest, BuildsLoadsAndNothingInterpenetrates) {
  const std::string name = GetParam();
  for (uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(name + " seed " + std::to_string(seed));
    const BuiltScene s = BuildWorld(name, seed);
    EXPECT_EQ(s.world, name);
    EXPECT_EQ(s.seed, seed);
    TempDir dir;
    MjModelPtr m = Load(s, dir);
    ASSERT_TRUE(m);
    // Modest size: hundreds of geoms, at most 4 lights, near plane about 5 cm.
    EXPECT_LT(m->ngeom, 3000);
    EXPECT_LE(m->nlight, 4);
    EXPECT_GE(m->nlight, 1);
    EXPECT_NEAR(m->vis.map.znear * m->stat.extent, 0.05, 0.005);
    EXPECT_GT(m->vis.map.zfar * m->stat.extent,
              1.5 * std::max(s.site_W.size().x(), s.site_W.size().y()));
    // Victims, chairs and plants are present and follow the naming convention.
    EXPECT_GE(CountKind(s, "victim"), 1);
    EXPECT_GE(CountKind(s, "chair"), 1);
    EXPECT_GE(CountKind(s, "plant"), 1);
    for (const auto& b : s.labelled_bodies) {
      EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, b.c_str()), 0) << b;
    }
    // Recompute every top-level body's bounds from the document: no two bodies overlap,
    // none overlaps a wall, all lie inside the site.
    std::vector<Aabb> bodies;
    for (const Body& b : s.doc.worldbody.children) bodies.push_back(b.Bounds(&s.doc));
    ASSERT_EQ(bodies.size(), s.objects.size());
    const auto pairs = FindIntersections(bodies);
    for (const auto& [i, j] : pairs) {
      ADD_FAILURE() << s.objects[i].body << " intersects " << s.objects[j].body;
    }
    for (size_t i = 0; i < bodies.size(); ++i) {
      for (const Aabb& w : s.walls_W) {
        EXPECT_FALSE(bodies[i].Intersects(w)) << s.objects[i].body << " intersects a wall";
      }
      EXPECT_GE(bodies[i].lo.x(), s.site_W.lo.x() - 1e-9) << s.objects[i].body;
      EXPECT_LE(bodies[i].hi.y(), s.site_W.hi.y() + 1e-9) << s.objects[i].body;
      EXPECT_GE(bodies[i].lo.z(), -1e-6) << s.objects[i].body;
    }
    // The floor plan marks walls and objects and leaves room to move.
    EXPECT_GT(s.floor.FreeFraction(), 0.3);
    EXPECT_LT(s.floor.FreeFraction(), 0.98);
    for (const auto& o : s.objects) {
      if (o.bounds_W.hi.z() < 0.05 || o.bounds_W.lo.z() > 1.0) continue;
      const Eigen::Vector3d c = o.bounds_W.centre();
      EXPECT_FALSE(s.floor.IsFree(c.x(), c.y(), 0.0)) << o.body;
    }
  }
}

TEST_P(EveryWorldTest, SameSeedSameBytesOtherSeedDiffers) {
  const std::string name = GetParam();
  const BuiltScene a = BuildWorld(name, 11), b = BuildWorld(name, 11), c = BuildWorld(name, 12);
  EXPECT_EQ(a.doc.ToXml(), b.doc.ToXml());
  EXPECT_EQ(a.doc.files(), b.doc.files());
  EXPECT_NE(a.doc.ToXml(), c.doc.ToXml());
}

// Renders from robot height towards objects of each class until one is labelled.
TEST_P(EveryWorldTest, VictimsChairsAndPlantsAreLabelledInRenders) {
  const std::string name = GetParam();
  const BuiltScene s = BuildWorld(name, 5);
  TempDir dir;
  MjModelPtr m = Load(s, dir);
  MjDataPtr d = MakeData(m.get());
  mjr::testing::Gl();
  Renderer r(m.get(), mjr::testing::NoShadows(200, 150));
  Labeller lab(m.get(), {});
  Rng rng(42);
  for (const char* cls : {"victim", "chair", "plant"}) {
    bool seen = false;
    int renders = 0;
    for (const auto& o : s.objects) {
      if (o.kind != cls || seen || renders >= 12) continue;
      // Up to three free viewpoints 1.5-3.5 m from this object, looking at its centre.
      const Eigen::Vector3d t = o.bounds_W.centre();
      int views = 0;
      for (int k = 0; k < 200 && !seen && views < 3; ++k) {
        const double ang = rng.Uniform(0, 2 * M_PI), dist = rng.Uniform(1.5, 3.5);
        const double x = t.x() + dist * std::cos(ang), y = t.y() + dist * std::sin(ang);
        if (!s.floor.IsFree(x, y, 0.3)) continue;
        ++views;
        ++renders;
        CameraSpec cam;
        cam.p_WC = Eigen::Vector3d(x, y, 0.5);
        cam.yaw_deg = std::atan2(t.y() - y, t.x() - x) * 180 / M_PI;
        cam.pitch_deg = std::atan2(t.z() - 0.5, dist) * 180 / M_PI;
        const Frame f = r.Render(d.get(), cam, kRenderAll);
        const FrameLabels labels = lab.Label(d.get(), f, r);
        for (const auto& l : labels.objects) {
          if (l.cls == cls && l.visible_pixels > 20) seen = true;
        }
      }
    }
    EXPECT_TRUE(seen) << cls << " never labelled in " << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryWorldTest,
                         ::testing::Values("office", "house", "street", "rubble", "reactor_hall",
                                           "warehouse", "car_park", "park"));

TEST(FloorPlanTest, WallsAreNotFree) {
  WorldOptions o;
  o.layout = "cellular";
  const BuiltScene s = BuildWorld("office", 4, o);
  int checked = 0;
  for (const Aabb& w : s.walls_W) {
    const Eigen::Vector3d c = w.centre();
    if (!s.site_W.Intersects(w) || w.lo.z() > 0.5) continue;
    if (c.x() < s.site_W.lo.x() || c.x() > s.site_W.hi.x() || c.y() < s.site_W.lo.y() ||
        c.y() > s.site_W.hi.y())
      continue;
    EXPECT_FALSE(s.floor.IsFree(c.x(), c.y(), 0.0));
    ++checked;
  }
  EXPECT_GT(checked, 3);
  // Outside the site nothing is free.
  EXPECT_FALSE(s.floor.IsFree(s.site_W.hi.x() + 1, 0, 0.1));
}

TEST(WorldTemplateTest, BadTemplateNamesFileLineAndValue) {
  TempDir dir;
  const std::string good = mjr::testing::ReadFile(WorldsDir() / "house.yaml");
  {
    std::ofstream os(dir / "house.yaml");
    // Replace the floor list with an unknown surface kind on the same line.
    std::string bad = good;
    const size_t at = bad.find("floor: [");
    ASSERT_NE(at, std::string::npos);
    bad.replace(at, bad.find(']', at) - at + 1, "floor: [lava]");
    os << bad;
  }
  setenv("MJRESCUE_WORLDS_DIR", dir.path().c_str(), 1);
  try {
    BuildWorld("house", 1);
    ADD_FAILURE() << "no throw";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("house.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown surface kind (value 'lava')"), std::string::npos)
        << e.what();
  }
  unsetenv("MJRESCUE_WORLDS_DIR");
}

}  // namespace
}  // namespace mjr::scenes
