// Mesh import through assimp: files in two formats written by the test, rendered and
// labelled; scale, up axis and origin; missing and unreadable files.

#include "scenes/mesh_import.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/scenes/asset_test_util.h"

namespace mjr::scenes {
namespace {

void WriteText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A textured box 0.4 (x) by 0.2 (y, up) by 0.3 (z) with its corner at (1, 1, 1), y up, as
// OBJ + MTL + PNG (a red and white checkerboard).
std::filesystem::path WriteObj(const std::filesystem::path& dir) {
  cv::Mat tex(64, 64, CV_8UC3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      tex.at<cv::Vec3b>(y, x) =
          ((x / 16 + y / 16) % 2) ? cv::Vec3b(255, 255, 255) : cv::Vec3b(0, 0, 255);
  cv::imwrite((dir / "check.png").string(), tex);
  WriteText(dir / "box.mtl", "newmtl paint\nKd 1 1 1\nmap_Kd check.png\n");
  std::string obj = "mtllib box.mtl\no crate\n";
  const double X[2] = {1, 1.4}, Y[2] = {1, 1.2}, Z[2] = {1, 1.3};
  for (int i = 0; i < 8; ++i) {
    obj += "v " + std::to_string(X[i & 1]) + " " + std::to_string(Y[(i >> 1) & 1]) + " " +
           std::to_string(Z[(i >> 2) & 1]) + "\n";
  }
  obj += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl paint\n";
  // Faces (1-based corners, counter-clockwise from outside).
  const int faces[6][4] = {{1, 5, 7, 3}, {2, 4, 8, 6}, {1, 2, 6, 5},
                           {3, 7, 8, 4}, {1, 3, 4, 2}, {5, 6, 8, 7}};
  for (const auto& f : faces) {
    obj += "f " + std::to_string(f[0]) + "/1 " + std::to_string(f[1]) + "/2 " +
           std::to_string(f[2]) + "/3 " + std::to_string(f[3]) + "/4\n";
  }
  WriteText(dir / "box.obj", obj);
  return dir / "box.obj";
}

// A square pyramid, base 1 x 1 at z = 5, apex at z = 7 (z up), ASCII PLY with colours.
std::filesystem::path WritePly(const std::filesystem::path& dir) {
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float "
      "z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 6\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0 0 5 20 200 40\n1 0 5 20 200 40\n1 1 5 20 200 40\n0 1 5 20 200 40\n0.5 0.5 7 20 200 40\n"
      "3 0 2 1\n3 0 3 2\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";
  WriteText(dir / "pyramid.ply", ply);
  return dir / "pyramid.ply";
}

TEST(MeshImportTest, ObjWithTextureIsScaledUprightCentredAndLabelled) {
  mjr::testing::TempDir src;
  MjcfDocument doc = testing::Stage();
  ImportOptions o;
  o.cls = "crate";
  o.id = "7";
  o.height_m = 0.6;
  o.up_axis = "y";
  Body b = ImportMesh(doc, WriteObj(src.path()), o);
  EXPECT_EQ(b.name, "crate:7");
  // The file's y extent (0.2) becomes the height; scale 0.6 / 0.2 = 3, so its z extent
  // (0.3, the forward axis of a y-up file) becomes 0.9 along x and its x extent (0.4) 1.2
  // along y.
  const Aabb box = b.Bounds(&doc);
  EXPECT_NEAR(box.size().z(), 0.6, 1e-6);
  EXPECT_NEAR(box.size().x(), 0.9, 1e-6);
  EXPECT_NEAR(box.size().y(), 1.2, 1e-6);
  EXPECT_NEAR(box.lo.z(), 0.0, 1e-6);
  EXPECT_NEAR(box.centre().x(), 0.0, 1e-6);
  EXPECT_NEAR(box.centre().y(), 0.0, 1e-6);
  // Its texture travelled as a PNG file of the document.
  ASSERT_EQ(doc.textures.size(), 1u);
  EXPECT_EQ(doc.files().at(doc.textures[0].file).substr(1, 3), "PNG");

  b.Place({3, 0, 0}, 0);
  doc.worldbody.children.push_back(b);
  mjr::testing::TempDir out;
  testing::Loaded s = testing::WriteAndLoad(doc, out.path());
  Frame f;
  const FrameLabels L = testing::RenderAndLabel(s, testing::LookAlongX({3, 0, 0.3}, 3, 1.0), &f);
  const ObjectLabel* l = testing::FindLabel(L, "crate:7");
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->cls, "crate");
  EXPECT_GT(l->visible_pixels, 1000);
  EXPECT_NE(testing::FindLabel(L, "crate:7", std::string("crate")), nullptr);
  // Both checker colours show on the visible faces: strongly red and near-white pixels.
  int red = 0, white = 0;
  for (int y = l->bbox_visible.y; y < l->bbox_visible.y + l->bbox_visible.h; ++y)
    for (int x = l->bbox_visible.x; x < l->bbox_visible.x + l->bbox_visible.w; ++x) {
      const cv::Vec3b p = f.rgb.at<cv::Vec3b>(y, x);  // R, G, B
      if (p[0] > 100 && p[1] < 0.5 * p[0] && p[2] < 0.5 * p[0]) ++red;
      if (p[0] > 100 && p[1] > 0.8 * p[0] && p[2] > 0.8 * p[0]) ++white;
    }
  EXPECT_GT(red, 100);
  EXPECT_GT(white, 100);
}

TEST(MeshImportTest, PlyIsScaledAndLabelled) {
  mjr::testing::TempDir src;
  MjcfDocument doc = testing::Stage();
  ImportOptions o;
  o.cls = "cone";
  o.id = "1";
  o.height_m = 1.0;
  o.up_axis = "z";
  Body b = ImportMesh(doc, WritePly(src.path()), o);
  const Aabb box = b.Bounds(&doc);
  // Height 2 -> 1 m: scale 0.5; the 1 m base becomes 0.5 m.
  EXPECT_NEAR(box.size().z(), 1.0, 1e-6);
  EXPECT_NEAR(box.size().x(), 0.5, 1e-6);
  EXPECT_NEAR(box.lo.z(), 0.0, 1e-6);
  b.Place({3, 0, 0}, 0);
  doc.worldbody.children.push_back(b);
  mjr::testing::TempDir out;
  testing::Loaded s = testing::WriteAndLoad(doc, out.path());
  const FrameLabels L = testing::RenderAndLabel(s, testing::LookAlongX({3, 0, 0.5}, 3, 1.0));
  const ObjectLabel* l = testing::FindLabel(L, "cone:1");
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->cls, "cone");
  EXPECT_GT(l->visible_pixels, 500);
}

std::string Base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned b0 = static_cast<unsigned char>(bytes[i]);
    const unsigned b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const unsigned b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const unsigned v = (b0 << 16) | (b1 << 8) | b2;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return out;
}

// A tetrahedron with corners (0,0,0), (1,0,0), (0,0,1) and apex (0,1,0) (y up), as glTF 2.0
// with an embedded buffer and a blue base colour, moved by its node to y = 2.
std::filesystem::path WriteGltf(const std::filesystem::path& dir) {
  const float pos[12] = {0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0};
  const uint16_t idx[12] = {0, 1, 2, 0, 2, 3, 0, 3, 1, 1, 3, 2};
  std::string buf(reinterpret_cast<const char*>(pos), sizeof(pos));
  buf += std::string(reinterpret_cast<const char*>(idx), sizeof(idx));
  const std::string gltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"mesh":0,"translation":[0,2,0]}],
"meshes":[{"name":"tetra","primitives":[{"attributes":{"POSITION":0},"indices":1,"material":0}]}],
"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.1,0.3,0.9,1]}}],
"buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,)" +
                           Base64(buf) + R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48,"target":34962},
{"buffer":0,"byteOffset":48,"byteLength":24,"target":34963}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},
{"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}]})";
  WriteText(dir / "tetra.gltf", gltf);
  return dir / "tetra.gltf";
}

// The same tetrahedron, z up (apex at z = 1), as ASCII STL.
std::filesystem::path WriteStl(const std::filesystem::path& dir) {
  const char* tris[4] = {"0 0 0  1 0 0  0 1 0", "0 0 0  0 1 0  0 0 1", "0 0 0  0 0 1  1 0 0",
                         "1 0 0  0 0 1  0 1 0"};
  std::string stl = "solid tetra\n";
  for (const char* t : tris) {
    double v[9];
    std::sscanf(t, "%lf %lf %lf %lf %lf %lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                &v[6], &v[7], &v[8]);
    stl += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      stl += "vertex " + std::to_string(v[3 * k]) + " " + std::to_string(v[3 * k + 1]) + " " +
             std::to_string(v[3 * k + 2]) + "\n";
    }
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid tetra\n";
  WriteText(dir / "tetra.stl", stl);
  return dir / "tetra.stl";
}

TEST(MeshImportTest, GltfAndStlImportLoadAndRender) {
  mjr::testing::TempDir src;
  MjcfDocument doc = testing::Stage();
  ImportOptions o;
  o.cls = "statue";
  o.id = "1";
  o.height_m = 0.5;
  o.up_axis = "y";
  Body g = ImportMesh(doc, WriteGltf(src.path()), o);
  // Extent 1 along each axis, scaled by 0.5 / 1.
  const Aabb gb = g.Bounds(&doc);
  EXPECT_NEAR(gb.size().z(), 0.5, 1e-6);
  EXPECT_NEAR(gb.size().x(), 0.5, 1e-6);
  EXPECT_NEAR(gb.lo.z(), 0.0, 1e-6);
  ASSERT_EQ(g.geoms.size(), 1u);
  EXPECT_EQ(g.geoms[0].name, "statue:1/0/tetra");
  ASSERT_TRUE(g.geoms[0].rgba.has_value());
  EXPECT_NEAR((*g.geoms[0].rgba)[2], 0.9, 1e-3);  // the glTF base colour
  o.id = "2";
  o.height_m = 2.0;
  o.up_axis = "z";
  Body s = ImportMesh(doc, WriteStl(src.path()), o);
  EXPECT_NEAR(s.Bounds(&doc).size().z(), 2.0, 1e-6);
  g.Place({3, 0.6, 0}, 0);
  s.Place({3, -0.8, 0}, 0);
  doc.worldbody.children.push_back(g);
  doc.worldbody.children.push_back(s);
  mjr::testing::TempDir out;
  testing::Loaded l = testing::WriteAndLoad(doc, out.path());
  const FrameLabels L = testing::RenderAndLabel(l, testing::LookAlongX({3, 0, 0.6}, 3.5, 1.2));
  for (const std::string name : {"statue:1", "statue:2"}) {
    const ObjectLabel* x = testing::FindLabel(L, name);
    ASSERT_NE(x, nullptr) << name;
    EXPECT_GT(x->visible_pixels, 200) << name;
  }
}

TEST(MeshImportTest, MissingFileThrowsNamingIt) {
  MjcfDocument doc;
  ImportOptions o;
  o.cls = "thing";
  o.id = "1";
  EXPECT_THAT([&] { ImportMesh(doc, "/nonexistent/dir/statue.glb", o); },
              ::testing::ThrowsMessage<MeshImportError>(
                  ::testing::HasSubstr("/nonexistent/dir/statue.glb")));
}

TEST(MeshImportTest, UnreadableFileThrowsNamingIt) {
  mjr::testing::TempDir src;
  WriteText(src / "junk.stl", "this is not a mesh\n");
  MjcfDocument doc;
  ImportOptions o;
  o.cls = "thing";
  o.id = "1";
  const std::string path = (src / "junk.stl").string();
  EXPECT_THAT([&] { ImportMesh(doc, path, o); },
              ::testing::ThrowsMessage<MeshImportError>(::testing::HasSubstr(path)));
}

TEST(MeshImportTest, BadOptionsThrow) {
  mjr::testing::TempDir src;
  const auto file = WritePly(src.path());
  MjcfDocument doc;
  ImportOptions o;
  o.cls = "thing";
  o.id = "1";
  o.up_axis = "w";
  EXPECT_THAT([&] { ImportMesh(doc, file, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("'w'")));
  o.up_axis = "z";
  o.cls = "a:b";
  EXPECT_THROW(ImportMesh(doc, file, o), std::invalid_argument);
  o.cls = "thing";
  o.height_m = -1;
  EXPECT_THROW(ImportMesh(doc, file, o), std::invalid_argument);
}

}  // namespace
}  // namespace mjr::scenes
