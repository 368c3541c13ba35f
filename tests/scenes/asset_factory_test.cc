// Every asset kind and variant: builds for 3 seeds, loads from disk in MuJoCo, renders and
// is labelled with its class; frame conventions; determinism; bad input.

#include "scenes/asset_factory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "scenes/victim.h"
#include "tests/scenes/asset_test_util.h"

namespace mjr::scenes {
namespace {

using testing::FindLabel;

// Item j of the row stands at y = kSpacing * j, facing -x (towards its camera).
constexpr double kSpacing = 12.0;

struct Item {
  std::string kind, variant, name;
  Aabb local;  // Bounds() before placement
};

TEST(AssetFactoryTest, KindsAreTheContractsList) {
  const std::vector<std::string> expected = {
      "victim", "chair", "plant", "car", "tyre",   "ball",   "round_sign", "picture", "poster",
      "table",  "desk",  "shelf", "box", "barrel", "debris", "rubble",     "door",    "window"};
  std::vector<std::string> kinds = AssetKinds();
  std::sort(kinds.begin(), kinds.end());
  std::vector<std::string> sorted = expected;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(kinds, sorted);
  EXPECT_GE(AssetVariants("chair").size(), 5u);
  EXPECT_GE(AssetVariants("plant").size(), 4u);
  EXPECT_EQ(AssetVariants("victim"), VictimPostures());
}

TEST(AssetFactoryTest, EveryKindAndVariantLoadsRendersAndIsLabelled) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    MjcfDocument doc = testing::Stage();
    std::vector<Item> items;
    for (const std::string& kind : AssetKinds()) {
      for (const std::string& variant : AssetVariants(kind)) {
        Rng rng = Rng::Derive(seed, kind + "/" + variant);
        AssetOptions o;
        o.variant = variant == "default" ? "" : variant;
        const std::string id = std::to_string(items.size() + 1);
        Body b = MakeAsset(doc, kind, id, rng, o);
        Item it{kind, variant, b.name, b.Bounds(&doc)};
        // Origin on the floor at the centre of the footprint.
        EXPECT_NEAR(it.local.lo.z(), 0.0, 1e-9) << b.name;
        EXPECT_NEAR(it.local.centre().x(), 0.0, 1e-9) << b.name;
        EXPECT_NEAR(it.local.centre().y(), 0.0, 1e-9) << b.name;
        EXPECT_EQ(b.name, kind + ":" + id);
        b.Place(Eigen::Vector3d(0, kSpacing * static_cast<double>(items.size()), 0), M_PI);
        doc.worldbody.children.push_back(b);
        items.push_back(it);
      }
    }
    mjr::testing::TempDir dir;
    testing::Loaded s = testing::WriteAndLoad(doc, dir.path());
    const LabelIndex index = LabelIndex::Build(s.m.get(), false);

    for (size_t j = 0; j < items.size(); ++j) {
      const Item& it = items[j];
      SCOPED_TRACE(it.name + " (" + it.kind + " " + it.variant + ")");
      // Every geom MuJoCo placed lies inside the placed Bounds() (2 mm tolerance), so
      // assets placed by non-overlapping bounds cannot interpenetrate.
      Aabb placed;
      const Eigen::Vector3d p(0, kSpacing * static_cast<double>(j), 0);
      for (int c = 0; c < 8; ++c) {
        // Yaw pi maps (x, y) to (-x, -y).
        const Eigen::Vector3d corner((c & 1) ? it.local.hi.x() : it.local.lo.x(),
                                     (c & 2) ? it.local.hi.y() : it.local.lo.y(),
                                     (c & 4) ? it.local.hi.z() : it.local.lo.z());
        placed.Extend(p + Eigen::Vector3d(-corner.x(), -corner.y(), corner.z()));
      }
      int inst = -1;
      for (size_t i = 0; i < index.instances().size(); ++i) {
        if (index.instances()[i].name == it.name) inst = static_cast<int>(i);
      }
      ASSERT_GE(inst, 0);
      for (int g : index.instances()[inst].geoms) {
        Eigen::Matrix3d R;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) R(r, c) = s.d->geom_xmat[9 * g + 3 * r + c];
        const Eigen::Vector3d x(s.d->geom_xpos[3 * g], s.d->geom_xpos[3 * g + 1],
                                s.d->geom_xpos[3 * g + 2]);
        for (const auto& q : index.geom_points(g)) {
          const Eigen::Vector3d w = x + R * q;
          ASSERT_TRUE((w.array() >= placed.lo.array() - 0.002).all() &&
                      (w.array() <= placed.hi.array() + 0.002).all())
              << "geom " << g << " point " << w.transpose() << " outside " << placed.lo.transpose()
              << " .. " << placed.hi.transpose();
        }
      }
      // Seen from in front it is labelled with its class.
      const double size = it.local.size().maxCoeff();
      const Eigen::Vector3d target = p + Eigen::Vector3d(0, 0, it.local.size().z() / 2);
      const FrameLabels L = testing::RenderAndLabel(
          s, testing::LookAlongX(target, 1.0 + 1.4 * size, target.z() + 0.3));
      const ObjectLabel* o = FindLabel(L, it.name);
      ASSERT_NE(o, nullptr);
      EXPECT_EQ(o->cls, it.kind);
      EXPECT_GT(o->visible_pixels, 150);
    }
  }
}

TEST(AssetFactoryTest, SameSeedSameBytesDifferentSeedsDiffer) {
  auto build = [](uint64_t seed) {
    MjcfDocument doc;
    int i = 0;
    for (const std::string& kind : AssetKinds()) {
      Rng rng = Rng::Derive(seed, kind);
      doc.worldbody.children.push_back(MakeAsset(doc, kind, std::to_string(++i), rng));
    }
    return doc;
  };
  const MjcfDocument a = build(7), b = build(7), c = build(8);
  EXPECT_EQ(a.ToXml(), b.ToXml());
  EXPECT_EQ(a.files(), b.files());
  EXPECT_NE(a.ToXml(), c.ToXml());
  EXPECT_NE(a.files(), c.files());
}

TEST(AssetFactoryTest, GeomCountsStayModerate) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    for (const std::string& kind : AssetKinds()) {
      for (const std::string& variant : AssetVariants(kind)) {
        MjcfDocument doc;
        Rng rng = Rng::Derive(seed, kind);
        AssetOptions o;
        o.variant = variant == "default" ? "" : variant;
        const Body b = MakeAsset(doc, kind, "1", rng, o);
        std::function<size_t(const Body&)> count = [&](const Body& x) {
          size_t n = x.geoms.size();
          for (const Body& c : x.children) n += count(c);
          return n;
        };
        EXPECT_LE(count(b), 60u) << kind << " " << variant;
        EXPECT_GE(count(b), 1u) << kind << " " << variant;
      }
    }
  }
}

TEST(AssetFactoryTest, RandomVariantsCoverTheDesigns) {
  std::set<int> sizes;
  std::map<std::string, std::set<double>> heights;
  for (const std::string& kind : {std::string("chair"), std::string("plant")}) {
    for (uint64_t seed = 1; seed <= 40; ++seed) {
      MjcfDocument doc;
      Rng rng = Rng::Derive(seed, kind);
      heights[kind].insert(MakeAsset(doc, kind, "1", rng).Bounds(&doc).size().z());
    }
  }
  // Plants range from table plants to small trees; chairs from stools to armchairs.
  EXPECT_LT(*heights["plant"].begin(), 0.6);
  EXPECT_GT(*heights["plant"].rbegin(), 1.6);
  EXPECT_LT(*heights["chair"].begin(), 0.75);
  EXPECT_GT(*heights["chair"].rbegin(), 0.85);
}

TEST(AssetFactoryTest, BadKindVariantOrIdThrowsNamingIt) {
  MjcfDocument doc;
  Rng rng(1);
  EXPECT_THAT([&] { MakeAsset(doc, "spaceship", "1", rng); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'spaceship'")));
  AssetOptions o;
  o.variant = "throne";
  EXPECT_THAT([&] { MakeAsset(doc, "chair", "1", rng, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'throne'")));
  o.variant = "flying";
  EXPECT_THAT([&] { MakeAsset(doc, "victim", "1", rng, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'flying'")));
  EXPECT_THAT([&] { MakeAsset(doc, "box", "a:b", rng); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'a:b'")));
}

}  // namespace
}  // namespace mjr::scenes
