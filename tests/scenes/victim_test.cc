// Victims: parts, heights, postures, head yaw, buried victims, bad options.

#include "scenes/victim.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "tests/scenes/asset_test_util.h"

namespace mjr::scenes {
namespace {

using testing::FindLabel;

// One victim standing at (3, 0, 0), turned to face the camera at the origin (yaw pi).
struct OneVictim {
  MjcfDocument doc = testing::Stage();
  Body body;
};

OneVictim Make(uint64_t seed, const AssetOptions& o) {
  OneVictim v;
  Rng rng = Rng::Derive(seed, "victim_test");
  v.body = MakeVictim(v.doc, "1", rng, o);
  return v;
}

TEST(VictimTest, PartsAreNamedGeomsInTheSubtree) {
  for (const std::string& posture : VictimPostures()) {
    AssetOptions o;
    o.variant = posture;
    const OneVictim v = Make(1, o);
    std::set<std::string> parts;
    std::function<void(const Body&)> walk = [&](const Body& b) {
      if (b.name.find(':') != std::string::npos && b.name != "victim:1") return;  // nested labelled
      EXPECT_TRUE(b.name == "victim:1" || b.name.find(':') == std::string::npos) << b.name;
      for (const Geom& g : b.geoms) {
        if (g.name.empty()) continue;
        EXPECT_EQ(g.name.rfind("victim:1/", 0), 0u) << g.name;
        parts.insert(g.name.substr(g.name.rfind('/') + 1));
      }
      for (const Body& c : b.children) walk(c);
    };
    walk(v.body);
    std::set<std::string> expected(VictimPartNames().begin(), VictimPartNames().end());
    EXPECT_EQ(parts, expected) << posture;
  }
}

TEST(VictimTest, HeadIsATexturedMeshInItsOwnBody) {
  const OneVictim v = Make(2, {});
  ASSERT_FALSE(v.body.children.empty());
  const Body& head = v.body.children.front();
  EXPECT_EQ(head.name, "victim_1_head_frame");
  ASSERT_FALSE(head.geoms.empty());
  EXPECT_EQ(head.geoms[0].name, "victim:1/head");
  EXPECT_EQ(head.geoms[0].type, "mesh");
  const Mesh* mesh = v.doc.FindMesh(head.geoms[0].mesh);
  ASSERT_NE(mesh, nullptr);
  const std::string& obj = v.doc.files().at(mesh->file);
  EXPECT_NE(obj.find("\nvt "), std::string::npos);
  const size_t f = obj.find("\nf ");
  ASSERT_NE(f, std::string::npos);
  EXPECT_LT(obj.find('/', f), obj.find('\n', f + 1));  // faces index texture coordinates
  // The material's texture is a PNG file in the document.
  std::string tex;
  for (const auto& m : v.doc.materials)
    if (m.name == head.geoms[0].material) tex = m.texture;
  bool png = false;
  for (const auto& t : v.doc.textures)
    if (t.name == tex) png = v.doc.files().at(t.file).substr(1, 3) == "PNG";
  EXPECT_TRUE(png);
}

TEST(VictimTest, HeightsFollowTheParameterAndThePosture) {
  for (double h : {1.5, 1.75, 1.95}) {
    AssetOptions o;
    o.variant = "standing";
    o.params["height_m"] = h;
    const OneVictim v = Make(3, o);
    const double z = v.body.Bounds(&v.doc).size().z();
    // Head top to soles is 0.985 H by construction; a helmet adds up to 0.03 m.
    EXPECT_GT(z, 0.97 * h) << h;
    EXPECT_LT(z, h + 0.04) << h;
  }
  std::map<std::string, double> tallest;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    for (const std::string& posture : VictimPostures()) {
      AssetOptions o;
      o.variant = posture;
      o.params["height_m"] = 1.75;
      const OneVictim v = Make(seed, o);
      tallest[posture] = std::max(tallest[posture], v.body.Bounds(&v.doc).size().z());
    }
  }
  // Hand-derived bounds for a 1.75 m person: kneeling is about 0.75 H = 1.31 m, sitting
  // on the floor about 0.52 H = 0.91 m (head top above the pelvis) and lying figures are
  // no higher than a bent knee or a raised head (< 0.6 m).
  EXPECT_GT(tallest["standing"], 1.68);
  EXPECT_GT(tallest["kneeling"], 1.1);
  EXPECT_LT(tallest["kneeling"], 1.45);
  EXPECT_GT(tallest["sitting"], 0.75);
  EXPECT_LT(tallest["sitting"], 1.1);
  for (const std::string p : {"lying_back", "lying_front", "lying_side", "buried"}) {
    EXPECT_LT(tallest[p], 0.65) << p;
  }
}

// Renders victim:1 at 2.5 m and returns its labels.
FrameLabels RenderVictim(const OneVictim& v, double head_height_m, mjr::testing::TempDir& dir) {
  OneVictim placed = v;
  placed.body.Place({2.5, 0, 0}, M_PI);
  placed.doc.worldbody.children.push_back(placed.body);
  testing::Loaded s = testing::WriteAndLoad(placed.doc, dir.path());
  CameraSpec cam;
  cam.p_WC = {0, 0, head_height_m};
  cam.pitch_deg = -std::atan2(head_height_m * 0.5, 2.5) * 180 / M_PI;
  cam.fovy_deg = 60;
  return testing::RenderAndLabel(s, cam);
}

TEST(VictimTest, StandingVictimFacingTheCameraShowsEveryPartAndAFrontalFace) {
  AssetOptions o;
  o.variant = "standing";
  mjr::testing::TempDir dir;
  const FrameLabels L = RenderVictim(Make(4, o), 1.6, dir);
  const ObjectLabel* victim = FindLabel(L, "victim:1");
  ASSERT_NE(victim, nullptr);
  EXPECT_EQ(victim->cls, "victim");
  for (const std::string& part : VictimPartNames()) {
    const ObjectLabel* p = FindLabel(L, "victim:1", part);
    ASSERT_NE(p, nullptr) << part;
    EXPECT_GT(p->visible_pixels, 10) << part;
  }
  const ObjectLabel* head = FindLabel(L, "victim:1", "head");
  ASSERT_TRUE(head->face_yaw_deg.has_value());
  // The face looks straight at the camera: yaw 0 up to the few degrees the head is off
  // the optical axis.
  EXPECT_NEAR(*head->face_yaw_deg, 0.0, 10.0);
}

TEST(VictimTest, HeadYawTurnsTheFace) {
  for (double yaw : {90.0, -90.0, 45.0}) {
    AssetOptions o;
    o.variant = "standing";
    o.head_yaw_deg = yaw;
    mjr::testing::TempDir dir;
    const FrameLabels L = RenderVictim(Make(5, o), 1.6, dir);
    const ObjectLabel* head = FindLabel(L, "victim:1", "head");
    ASSERT_NE(head, nullptr);
    ASSERT_TRUE(head->face_yaw_deg.has_value());
    // Positive head yaw turns the face to the victim's left; facing the camera, that is
    // the image's right, which sim/labels.h counts as negative face yaw.
    EXPECT_NEAR(*head->face_yaw_deg, -yaw, 10.0) << yaw;
  }
}

TEST(VictimTest, BuriedVictimIsPartlyHiddenUnderLabelledRubble) {
  AssetOptions o;
  o.variant = "buried";
  const OneVictim v = Make(6, o);
  bool has_cover = false;
  for (const Body& c : v.body.children) has_cover = has_cover || c.name == "rubble:1_cover";
  EXPECT_TRUE(has_cover);
  mjr::testing::TempDir dir;
  const FrameLabels L = RenderVictim(v, 1.2, dir);
  const ObjectLabel* victim = FindLabel(L, "victim:1");
  ASSERT_NE(victim, nullptr);
  EXPECT_LT(victim->visible_fraction, 0.8);
  EXPECT_NE(FindLabel(L, "rubble:1_cover"), nullptr);
  const ObjectLabel* head = FindLabel(L, "victim:1", "head");
  ASSERT_NE(head, nullptr);
  EXPECT_GT(head->visible_fraction, 0.5);
}

TEST(VictimTest, SameSeedSameVictimDifferentSeedsDiffer) {
  const OneVictim a = Make(9, {}), b = Make(9, {}), c = Make(10, {});
  EXPECT_EQ(a.doc.ToXml(), b.doc.ToXml());
  EXPECT_EQ(a.doc.files(), b.doc.files());
  EXPECT_NE(a.doc.ToXml(), c.doc.ToXml());
}

TEST(VictimTest, BadOptionsThrow) {
  AssetOptions o;
  o.variant = "floating";
  EXPECT_THAT([&] { Make(1, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'floating'")));
  o.variant = "standing";
  o.params["height_m"] = 2.4;
  EXPECT_THAT([&] { Make(1, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("2.4")));
}

}  // namespace
}  // namespace mjr::scenes
