// Surface materials: every kind, idempotence, and walls textured at true scale.

#include "scenes/surface_textures.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "tests/scenes/asset_test_util.h"

namespace mjr::scenes {
namespace {

TEST(SurfaceTexturesTest, EveryKindMakesAPngMaterial) {
  EXPECT_EQ(SurfaceKinds().size(), 9u);
  MjcfDocument doc;
  for (const std::string& kind : SurfaceKinds()) {
    Rng rng = Rng::Derive(1, kind);
    const std::string name = MakeSurfaceMaterial(doc, kind, rng);
    EXPECT_EQ(name.rfind("surface_" + kind + "_", 0), 0u) << name;
    ASSERT_TRUE(doc.HasMaterial(name));
    ASSERT_TRUE(doc.HasTexture(name));
    const std::string& png = doc.files().at("assets/" + name + ".png");
    EXPECT_EQ(png.substr(1, 3), "PNG");
  }
  EXPECT_EQ(doc.materials.size(), SurfaceKinds().size());
}

TEST(SurfaceTexturesTest, IdempotentForTheSameDrawAndDifferentOtherwise) {
  MjcfDocument doc;
  Rng a(3), b(3);
  const std::string n1 = MakeSurfaceMaterial(doc, "brick", a);
  const std::string n2 = MakeSurfaceMaterial(doc, "brick", b);
  EXPECT_EQ(n1, n2);
  EXPECT_EQ(doc.materials.size(), 1u);
  const std::string n3 = MakeSurfaceMaterial(doc, "brick", a);  // the next draw
  EXPECT_NE(n1, n3);
  EXPECT_NE(doc.files().at("assets/" + n1 + ".png"), doc.files().at("assets/" + n3 + ".png"));
}

TEST(SurfaceTexturesTest, UnknownKindThrowsNamingIt) {
  MjcfDocument doc;
  Rng rng(1);
  EXPECT_THAT([&] { MakeSurfaceMaterial(doc, "marble", rng); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'marble'")));
}

// A brick wall 4 m wide and 2.5 m high facing the camera. With true-scale texture
// coordinates its mortar courses (16 per metre) make the image vary from row to row;
// MuJoCo's own 2d mapping on a box side would be constant along each column.
TEST(SurfaceTexturesTest, SurfaceBoxShowsTheTextureOnVerticalFaces) {
  MjcfDocument doc = testing::Stage();
  Rng rng(11);
  const std::string mat = MakeSurfaceMaterial(doc, "brick", rng);
  Body wall;
  wall.name = "wall:1";
  wall.pos = {3, 0, 1.25};
  wall.geoms.push_back(MakeSurfaceBox(doc, mat, {0.1, 2.0, 1.25}));
  doc.worldbody.children.push_back(wall);
  // The same size again reuses the mesh.
  MakeSurfaceBox(doc, mat, {0.1, 2.0, 1.25});
  EXPECT_EQ(doc.meshes.size(), 1u);
  mjr::testing::TempDir dir;
  testing::Loaded s = testing::WriteAndLoad(doc, dir.path());
  Frame f;
  CameraSpec cam;
  cam.p_WC = {0, 0, 1.25};
  cam.fovy_deg = 30;
  const FrameLabels L = testing::RenderAndLabel(s, cam, &f);
  const ObjectLabel* o = testing::FindLabel(L, "wall:1");
  ASSERT_NE(o, nullptr);
  // Inside the wall's box, the standard deviation of row means (in grey levels) is what a
  // course pattern gives; a streaked face would give about 0.
  cv::Mat grey;
  cv::cvtColor(f.rgb(cv::Rect(o->bbox_visible.x + 10, o->bbox_visible.y + 10,
                              o->bbox_visible.w - 20, o->bbox_visible.h - 20)),
               grey, cv::COLOR_RGB2GRAY);
  cv::Mat rows;
  cv::reduce(grey, rows, 1, cv::REDUCE_AVG, CV_64F);
  cv::Scalar mean, sd;
  cv::meanStdDev(rows, mean, sd);
  EXPECT_GT(sd[0], 4.0);
}

}  // namespace
}  // namespace mjr::scenes
