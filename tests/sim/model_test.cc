// Model loading and MuJoCo errors as exceptions.

#include "sim/model.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sim/mujoco_error.h"
#include "tests/test_support.h"

namespace mjr {
namespace {

TEST(ModelTest, MissingFileNamesTheFile) {
  try {
    LoadModelFromFile("/nonexistent/dir/scene.xml");
    FAIL();
  } catch (const ModelLoadError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/scene.xml: no such file");
  }
}

TEST(ModelTest, MalformedXmlNamesFileAndLine) {
  testing::TempDir dir;
  const auto path = dir / "bad.xml";
  std::ofstream(path) << "<mujoco>\n  <worldbody>\n    <geom type=\"box\" size=\"1 1 1\">\n"
                         "  </worldbody>\n</mujoco>\n";
  try {
    LoadModelFromFile(path);
    FAIL();
  } catch (const ModelLoadError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path.string() + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("ine"), std::string::npos) << msg;  // MuJoCo reports a line
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(ModelTest, UnknownAttributeValueRejected) {
  try {
    LoadModelFromString("<mujoco><worldbody><geom type=\"blob\"/></worldbody></mujoco>",
                        "inline.xml");
    FAIL();
  } catch (const ModelLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("inline.xml: "), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("blob"), std::string::npos);
  }
}

TEST(ModelTest, LoadsFromStringAndFile) {
  auto m = LoadModelFromString("<mujoco><worldbody><geom size=\"1\"/></worldbody></mujoco>");
  EXPECT_EQ(m->ngeom, 1);
  Simulation s = LoadSimulation("/usr/share/mujoco/model/humanoid/humanoid.xml");
  EXPECT_GT(s.model->nbody, 10);
  EXPECT_EQ(s.source, "/usr/share/mujoco/model/humanoid/humanoid.xml");
}

TEST(MujocoErrorTest, ErrorsAndWarningsThrow) {
  InstallMujocoErrorHandlers();
  ScopedMujocoModelFile scope("model.xml");
  try {
    mju_error("broken");
    FAIL();
  } catch (const MujocoError& e) {
    EXPECT_FALSE(e.is_warning());
    EXPECT_EQ(e.model_file(), "model.xml");
    EXPECT_STREQ(e.what(), "model.xml: MuJoCo error: broken");
  }
  try {
    mju_warning("careful");
    FAIL();
  } catch (const MujocoError& e) {
    EXPECT_TRUE(e.is_warning());
  }
}

}  // namespace
}  // namespace mjr
