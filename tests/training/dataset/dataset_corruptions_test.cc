#include "training/dataset/dataset_corruptions.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "training/dataset/dataset_config.h"

namespace mjr::training {
namespace {

using ::testing::HasSubstr;

const char* kHead =
    "worlds: [office]\n"
    "classes:\n"
    "  face_frontal: {positives: 1}\n";

DatasetConfig Parse(const std::string& tail) {
  return ParseDatasetConfig(std::string(kHead) + tail, "aug.yaml", ".");
}

std::string ErrorOf(const std::string& tail) {
  try {
    Parse(tail);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

cv::Mat Ramp() {
  cv::Mat m(30, 40, CV_8UC3);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) m.at<cv::Vec3b>(y, x) = cv::Vec3b(x * 6, y * 8, 128);
  return m;
}

bool Same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(DatasetCorruptionsTest, NoSectionMeansNoneAndTheManifestKeepsItsKeys) {
  const DatasetConfig c = Parse("");
  EXPECT_TRUE(c.corruptions.empty());
  EXPECT_FALSE(c.ToJson().contains("corruptions"));
}

TEST(DatasetCorruptionsTest, AugmentationFormRoundTripsThroughTheManifest) {
  const DatasetConfig c = Parse(
      "corruptions:\n"
      "  share: 0.25\n"
      "  one_of: [speckle_noise, depth_haze]\n"
      "  severities: [2, 4]\n");
  EXPECT_FALSE(c.corruptions.empty());
  EXPECT_TRUE(c.corruptions.needs_depth());  // depth_haze may be drawn
  const nlohmann::ordered_json j = c.ToJson();
  EXPECT_EQ(j["corruptions"].dump(),
            R"({"share":0.25,"one_of":["speckle_noise","depth_haze"],"severities":[2,4]})");
  const DatasetConfig back = DatasetConfig::FromJson(nlohmann::json::parse(j.dump()), "m.json");
  EXPECT_EQ(back.ToJson().dump(), j.dump());
}

TEST(DatasetCorruptionsTest, PipelineFormRoundTripsThroughTheManifest) {
  const DatasetConfig c = Parse(
      "corruptions:\n"
      "  - {name: gaussian_noise, severity: 2}\n"
      "  - {name: jpeg, quality: 40}\n");
  EXPECT_FALSE(c.corruptions.needs_depth());
  const nlohmann::ordered_json j = c.ToJson();
  const DatasetConfig back = DatasetConfig::FromJson(nlohmann::json::parse(j.dump()), "m.json");
  EXPECT_EQ(back.ToJson().dump(), j.dump());
}

TEST(DatasetCorruptionsTest, BadValuesFailWithFileLineAndColumn) {
  EXPECT_THAT(ErrorOf("corruptions:\n  one_of: [speckle_noise, dust_storm]\n"),
              HasSubstr("aug.yaml:5:27: corruptions.one_of: unknown corruption"));
  EXPECT_THAT(ErrorOf("corruptions:\n  share: 0\n  one_of: [jpeg]\n"),
              HasSubstr("aug.yaml:5:10: corruptions.share: must be above 0"));
  EXPECT_THAT(ErrorOf("corruptions:\n  share: 1.5\n  one_of: [jpeg]\n"), HasSubstr("aug.yaml:5:10"));
  EXPECT_THAT(ErrorOf("corruptions:\n  one_of: [jpeg]\n  severities: [0, 5]\n"),
              HasSubstr("aug.yaml:6:15: corruptions.severities: must lie within [1, 5]"));
  EXPECT_THAT(ErrorOf("corruptions:\n  one_of: [jpeg]\n  severities: [1.5, 3]\n"),
              HasSubstr("corruptions.severities: must be whole numbers"));
  EXPECT_THAT(ErrorOf("corruptions:\n  share: 0.5\n"), HasSubstr("'one_of'"));
  EXPECT_THAT(ErrorOf("corruptions:\n  one_of: [jpeg]\n  odds: 2\n"), HasSubstr("odds"));
  EXPECT_THAT(ErrorOf("corruptions:\n  - {name: fog, severity: 9}\n"), HasSubstr("aug.yaml:5"));
  EXPECT_THAT(ErrorOf("corruptions: heavy\n"), HasSubstr("aug.yaml:4:14"));
}

TEST(DatasetCorruptionsTest, AugmentationCorruptsItsShareWithTheDrawnCorruption) {
  const DatasetCorruptions aug({"gaussian_noise", "pixelate", "contrast"}, 0.5, 2, 4);
  const cv::Mat clean = Ramp();
  int corrupted = 0;
  std::set<std::string> names;
  std::set<int> severities;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    std::vector<AppliedCorruption> applied;
    const cv::Mat out = aug.Apply(clean, nullptr, 7, static_cast<uint64_t>(i), &applied);
    if (applied.empty()) {
      EXPECT_TRUE(Same(out, clean)) << i;  // left clean: an identical copy
      continue;
    }
    ++corrupted;
    ASSERT_EQ(applied.size(), 1u);
    names.insert(applied[0].name);
    severities.insert(applied[0].severity);
    if (i < 100) {
      // Exactly the named corruption at the named severity, from its own stream.
      Rng rng = Rng::Derive(7, "corruptions/" + applied[0].name, static_cast<uint64_t>(i));
      EXPECT_TRUE(Same(out, sensor::Corrupt(applied[0].name, clean, applied[0].severity, rng)));
    }
  }
  // Binomial(2000, 0.5): sd 22.4 images; 5 sd either side.
  EXPECT_NEAR(corrupted, n / 2, 112);
  EXPECT_EQ(names, (std::set<std::string>{"gaussian_noise", "pixelate", "contrast"}));
  EXPECT_EQ(severities, (std::set<int>{2, 3, 4}));
}

TEST(DatasetCorruptionsTest, SameSeedSameBytesOtherSeedOtherDraws) {
  const DatasetCorruptions aug({"gaussian_noise"}, 1.0, 3, 3);
  std::vector<AppliedCorruption> a, b;
  const cv::Mat x = aug.Apply(Ramp(), nullptr, 1, 5, &a), y = aug.Apply(Ramp(), nullptr, 1, 5, &b);
  EXPECT_TRUE(Same(x, y));
  EXPECT_FALSE(Same(x, aug.Apply(Ramp(), nullptr, 2, 5, &b)));
  EXPECT_FALSE(Same(x, aug.Apply(Ramp(), nullptr, 1, 6, &b)));
}

TEST(DatasetCorruptionsTest, TheCamerasFieldOfViewReachesTheDustMotes) {
  // Both forms hand the generator's camera FOV to dust_particles (its motes' pixel size);
  // 0 leaves the corruption's default of 45 degrees.
  const cv::Mat clean = Ramp();
  const cv::Mat depth(clean.size(), CV_32FC1, cv::Scalar(5.0f));
  const DatasetCorruptions aug({"dust_particles"}, 1.0, 5, 5);
  std::vector<AppliedCorruption> a;
  const cv::Mat narrow = aug.Apply(clean, &depth, 1, 2, &a, 30);
  sensor::CorruptionParams params = sensor::SeverityParams("dust_particles", 5);
  params["fovy_deg"] = {30};
  Rng rng = Rng::Derive(1, "corruptions/dust_particles", 2);
  EXPECT_TRUE(Same(narrow, sensor::Corrupt("dust_particles", clean, params, rng, &depth)));
  EXPECT_FALSE(Same(narrow, aug.Apply(clean, &depth, 1, 2, &a)));
  EXPECT_TRUE(Same(aug.Apply(clean, &depth, 1, 2, &a, 45), aug.Apply(clean, &depth, 1, 2, &a)));
  const DatasetCorruptions pipe(
      sensor::CorruptionPipeline::Parse("- {name: dust_particles, severity: 5}\n", "p.yaml"));
  const DatasetCorruptions pipe30(sensor::CorruptionPipeline::Parse(
      "- {name: dust_particles, severity: 5, fovy_deg: 30}\n", "p.yaml"));
  EXPECT_TRUE(Same(pipe.Apply(clean, &depth, 1, 2, &a, 30), pipe30.Apply(clean, &depth, 1, 2, &a)));
}

TEST(DatasetCorruptionsTest, PipelineFormRunsEveryStageOnEveryImage) {
  const DatasetCorruptions pipe(sensor::CorruptionPipeline::Parse(
      "- {name: depth_haze, visibility_m: 2}\n- {name: jpeg, severity: 0}\n", "p.yaml"));
  EXPECT_TRUE(pipe.needs_depth());
  // A wall at 1 m: transmission exp(-3.912 / 2) = 0.1414, so a black pixel becomes 0.8586 A.
  const cv::Mat black(10, 10, CV_8UC3, cv::Scalar(0, 0, 0));
  const cv::Mat depth(10, 10, CV_32FC1, cv::Scalar(1.0f));
  std::vector<AppliedCorruption> applied;
  const cv::Mat out = pipe.Apply(black, &depth, 3, 0, &applied);
  ASSERT_EQ(applied.size(), 1u);  // the stage that is off is not listed
  EXPECT_EQ(applied[0].name, "depth_haze");
  EXPECT_EQ(applied[0].severity, -1);
  const double t = std::exp(-3.912 / 2);
  const cv::Vec3b p = out.at<cv::Vec3b>(5, 5);
  EXPECT_EQ(p[0], static_cast<int>(std::lround(150 * (1 - t))));
  EXPECT_EQ(p[1], static_cast<int>(std::lround(170 * (1 - t))));
  EXPECT_EQ(p[2], static_cast<int>(std::lround(185 * (1 - t))));
}

}  // namespace
}  // namespace mjr::training
