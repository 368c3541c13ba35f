#include "training/dataset/dataset_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/test_support.h"
#include "training/dataset/classes.h"

namespace mjr::training {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseDatasetConfig(yaml, "bad.yaml", ".");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DatasetConfigTest, ShippedConfigsLoadWithTable51Sizes) {
  const std::filesystem::path dir =
      std::filesystem::path(MJRESCUE_SOURCE_DIR) / "training" / "configs";
  // Table 5.1: positive training / negative training per classifier.
  const std::map<std::string, std::pair<int, int>> table = {
      {"face_frontal", {4000, 8000}}, {"face_left", {4000, 8000}}, {"face_right", {4000, 8000}},
      {"hand", {2000, 8000}},         {"chair", {1000, 5000}},     {"plant", {400, 1000}}};
  int checked = 0;
  for (const auto& [cls, counts] : table) {
    const DatasetConfig c = LoadDatasetConfig(dir / (cls + "_train.yaml"));
    ASSERT_EQ(c.classes.size(), 1u);
    EXPECT_EQ(c.classes[0].name, cls);
    EXPECT_EQ(c.classes[0].positives, counts.first);
    EXPECT_EQ(c.classes[0].negatives, counts.second);
    EXPECT_EQ(c.width, 400);
    EXPECT_EQ(c.height, 300);
    ++checked;
  }
  EXPECT_EQ(checked, 6);
  // Every shipped file loads.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadDatasetConfig(e.path())) << e.path();
    ++files;
  }
  EXPECT_GE(files, 13);  // 6 train + 6 test + a small one
}

TEST(DatasetConfigTest, DefaultsAndOverrides) {
  const DatasetConfig c = ParseDatasetConfig(
      "worlds: [office]\nclasses:\n  chair: {positives: 3}\nfilters:\n  yaw_bins:\n    face_left: "
      "[50, 130]\n",
      "x.yaml", ".");
  EXPECT_EQ(c.width, 400);
  EXPECT_EQ(c.filters.min_box_px, 20);
  EXPECT_DOUBLE_EQ(c.filters.min_visible_fraction, 0.9);
  EXPECT_EQ(c.classes[0].negatives, 0);
  EXPECT_EQ(c.YawBin("face_left"), std::make_pair(50.0, 130.0));
  EXPECT_EQ(c.YawBin("face_frontal"), std::make_pair(-20.0, 20.0));
  EXPECT_EQ(c.YawBin("face_right"), std::make_pair(-120.0, -60.0));
  EXPECT_EQ(c.YawBin("face_lying"), std::make_pair(-180.0, 180.0));
  // ToJson/FromJson round trip gives the same bytes.
  const DatasetConfig d = DatasetConfig::FromJson(nlohmann::json::parse(c.ToJson().dump()), "j");
  EXPECT_EQ(d.ToJson().dump(), c.ToJson().dump());
}

TEST(DatasetConfigTest, LyingFacesTakeAYawBinWrittenOnlyWhenSet) {
  const DatasetConfig any =
      ParseDatasetConfig("worlds: [office]\nclasses:\n  face_lying: {positives: 3}\n", "x.yaml", ".");
  EXPECT_FALSE(any.ToJson()["filters"]["yaw_bins"].contains("face_lying"));
  const DatasetConfig c = ParseDatasetConfig(
      "worlds: [office]\nclasses:\n  face_lying: {positives: 3}\nfilters:\n  yaw_bins:\n    "
      "face_lying: [-90, 90]\n",
      "x.yaml", ".");
  EXPECT_EQ(c.YawBin("face_lying"), std::make_pair(-90.0, 90.0));
  const DatasetConfig d = DatasetConfig::FromJson(nlohmann::json::parse(c.ToJson().dump()), "j");
  EXPECT_EQ(d.YawBin("face_lying"), std::make_pair(-90.0, 90.0));
  EXPECT_EQ(d.ToJson().dump(), c.ToJson().dump());
  // Classes that are not faces still take no bin.
  EXPECT_THAT(ErrorOf("worlds: [office]\nclasses: {chair: {positives: 1}}\nfilters:\n  yaw_bins:\n"
                      "    hand: [0, 10]\n"),
              HasSubstr("bad.yaml:5:5: filters.yaw_bins: 'hand' is not a face class"));
}

TEST(DatasetConfigTest, ErrorsNameFileLineColumnAndValue) {
  // Unknown key on line 3, column 1.
  EXPECT_THAT(ErrorOf("worlds: [office]\nclasses: {chair: {positives: 1}}\ncolour: red\n"),
              HasSubstr("bad.yaml:3:1: the top level: unknown key 'colour'"));
  // Negative count on line 4, column 31 (columns are 1-based).
  EXPECT_THAT(ErrorOf("worlds: [office]\nclasses:\n  chair:\n    {positives: 1, negatives: -3}\n"),
              HasSubstr("bad.yaml:4:31: classes.chair.negatives: must be >= 0 (value '-3')"));
  EXPECT_THAT(ErrorOf("worlds: [office]\nclasses:\n  dog: {positives: 1}\n"),
              HasSubstr("bad.yaml:3:3: classes: unknown class 'dog'"));
  EXPECT_THAT(ErrorOf("worlds: [office]\nclasses: {chair: {positives: 1}}\nimage: {width: wide}\n"),
              HasSubstr("bad.yaml:3:16: image.width: expected an integer (value 'wide')"));
  EXPECT_THAT(
      ErrorOf("worlds: [office]\nclasses: {chair: {positives: 1}}\nfilters: {min_visible_fraction: "
              "1.5}\n"),
      HasSubstr("bad.yaml:3:33: filters.min_visible_fraction: must be in [0, 1] (value '1.5')"));
  EXPECT_THAT(ErrorOf("worlds: [office\nclasses: {}\n"), HasSubstr("bad.yaml:"));
  EXPECT_THAT(ErrorOf("worlds: [missing.xml]\nclasses: {chair: {positives: 1}}\n"),
              HasSubstr("bad.yaml:1:10: worlds: MJCF file not found"));
}

TEST(DatasetConfigTest, ClassTableHasTheClassAspects) {
  const auto& t = ClassTable();
  const ClassSpec& chair = t[ClassIndex("chair")];
  EXPECT_EQ(chair.aspect_w * 3, chair.aspect_h * 2);
  EXPECT_EQ(chair.sample_w, 20);
  EXPECT_EQ(chair.sample_h, 30);
  const ClassSpec& plant = t[ClassIndex("plant")];
  // Plants: 3:4, not the dissertation's 1:2 (tight boxes run from 0.3 to 1.24 wide per
  // unit of height, median 0.79; a 1:2 box padded the wide half of them 2.5 times).
  EXPECT_EQ(plant.aspect_w * 4, plant.aspect_h * 3);
  EXPECT_EQ(plant.sample_w, 15);
  EXPECT_EQ(plant.sample_h, 20);
  for (const auto& c : t) {
    EXPECT_EQ(c.sample_w * c.aspect_h, c.sample_h * c.aspect_w)
        << c.name;  // samples keep the aspect
  }
  EXPECT_EQ(ClassIndex("dog"), -1);
}

}  // namespace
}  // namespace mjr::training
