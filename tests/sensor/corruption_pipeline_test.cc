// The corruption pipeline (sensor/corruption_pipeline.h): how stages are read, the
// strength rule, the per-stage streams, and YAML errors at file:line:column.
#include "sensor/corruption_pipeline.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "common/yaml_reader.h"
#include "tests/test_support.h"

namespace mjr::sensor {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

cv::Mat Textured(int w = 64, int h = 48, uint64_t seed = 5) {
  Rng rng(seed);
  cv::Mat m(h, w, CV_8UC3);
  for (auto it = m.begin<cv::Vec3b>(); it != m.end<cv::Vec3b>(); ++it) {
    for (int c = 0; c < 3; ++c) (*it)[c] = static_cast<uint8_t>(rng.UniformInt(30, 220));
  }
  return m;
}

bool Same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// The message of the YamlError that parsing `text` as p.yaml raises ("" if none).
std::string ParseError(const std::string& text) {
  try {
    CorruptionPipeline::Parse(text, "p.yaml");
  } catch (const YamlError& e) {
    return e.what();
  }
  return "";
}

const char* kExample = R"(- {name: depth_haze, visibility_m: 15}
- {name: motion_blur, severity: 2, angle_deg: 30}
- {name: gaussian_noise, severity: 2}
- {name: jpeg, severity: 0}
)";

TEST(CorruptionPipelineTest, ReadsStagesBySeverityParametersOrBoth) {
  const CorruptionPipeline p = CorruptionPipeline::Parse(kExample, "p.yaml");
  ASSERT_EQ(p.stages().size(), 4u);
  const auto& s = p.stages();
  EXPECT_EQ(s[0].name, "depth_haze");
  EXPECT_EQ(s[0].severity, -1);
  EXPECT_EQ(s[0].params, (CorruptionParams{{"visibility_m", {15}}}));
  EXPECT_EQ(s[0].where, "p.yaml:1:3");
  // Severity 2 is radius 15, sigma 5; the angle given beside it is added.
  EXPECT_EQ(s[1].params, (CorruptionParams{{"radius", {15}}, {"sigma", {5}}, {"angle_deg", {30}}}));
  EXPECT_EQ(s[2].params, (CorruptionParams{{"sigma", {0.12}}}));
  EXPECT_TRUE(s[3].off());
  EXPECT_FALSE(s[2].off());
  EXPECT_TRUE(p.needs_depth());
  EXPECT_FALSE(CorruptionPipeline::Parse("- {name: jpeg, severity: 3}", "q.yaml").needs_depth());
  EXPECT_FALSE(
      CorruptionPipeline::Parse("- {name: depth_haze, severity: 0}", "q.yaml").needs_depth());
  // A parameter given with a severity replaces the tabled one.
  const CorruptionPipeline q =
      CorruptionPipeline::Parse("- {name: gaussian_noise, severity: 5, sigma: 0.01}", "q.yaml");
  EXPECT_EQ(q.stages()[0].params, (CorruptionParams{{"sigma", {0.01}}}));
  // A colour parameter is a list.
  const CorruptionPipeline c = CorruptionPipeline::Parse(
      "- {name: depth_haze, severity: 4, airlight: [200, 200, 200]}", "q.yaml");
  EXPECT_EQ(c.stages()[0].params,
            (CorruptionParams{{"visibility_m", {8}}, {"airlight", {200, 200, 200}}}));
}

TEST(CorruptionPipelineTest, AppliesTheStagesInOrderEachWithItsOwnStream) {
  const CorruptionPipeline p = CorruptionPipeline::Parse(kExample, "p.yaml");
  const cv::Mat in = Textured();
  const cv::Mat depth(in.size(), CV_32FC1, cv::Scalar(6));
  // By hand: stage i of frame 7 draws from Derive(seed, "corruption/<i>/<name>", 7).
  cv::Mat expected = in;
  for (size_t i = 0; i < 3; ++i) {
    Rng rng = Rng::Derive(42, "corruption/" + std::to_string(i) + "/" + p.stages()[i].name, 7);
    expected = Corrupt(p.stages()[i].name, expected, p.stages()[i].params, rng, &depth);
  }
  const cv::Mat out = p.Apply(in, &depth, 42, 7);
  EXPECT_TRUE(Same(out, expected));
  EXPECT_TRUE(Same(out, p.Apply(in, &depth, 42, 7)));
  EXPECT_FALSE(Same(out, p.Apply(in, &depth, 42, 8))) << "another frame, other draws";
  EXPECT_FALSE(Same(out, p.Apply(in, &depth, 43, 7))) << "another seed, other draws";
  // Turning the first stage off leaves the noise stage's draws as they were: the noise
  // alone, from its own stream, on the clean image.
  const CorruptionPipeline noise_only = CorruptionPipeline::Parse(
      "- {name: fog, severity: 0}\n- {name: gaussian_noise, severity: 3}\n", "p.yaml");
  Rng rng = CorruptionPipeline::StageRng(42, 1, "gaussian_noise", 7);
  EXPECT_TRUE(Same(noise_only.Apply(in, nullptr, 42, 7), Corrupt("gaussian_noise", in, 3, rng)));
  // No stages: an identical copy.
  const CorruptionPipeline none = CorruptionPipeline::Parse("[]", "p.yaml");
  EXPECT_TRUE(Same(none.Apply(in, nullptr, 1, 0), in));
  EXPECT_NE(none.Apply(in, nullptr, 1, 0).data, in.data);
}

TEST(CorruptionPipelineTest, ForCameraGivesDustMotesTheCamerasFieldOfView) {
  // dust_particles takes fovy_deg (its motes' size in pixels follows the focal length): a
  // stage without one gets the camera's, a stage that gives one keeps it, and stages that
  // take none (or are off) are left as they were.
  const CorruptionPipeline p = CorruptionPipeline::Parse(
      "- {name: dust_particles, severity: 3}\n"
      "- {name: dust_particles, severity: 2, fovy_deg: 60}\n"
      "- {name: gaussian_noise, severity: 1}\n"
      "- {name: dust_particles, severity: 0}\n",
      "p.yaml");
  const CorruptionPipeline cam = p.ForCamera(34.5);
  ASSERT_EQ(cam.stages().size(), 4u);
  EXPECT_EQ(cam.stages()[0].params.at("fovy_deg"), std::vector<double>{34.5});
  EXPECT_EQ(cam.stages()[1].params.at("fovy_deg"), std::vector<double>{60});
  EXPECT_EQ(cam.stages()[2].params, p.stages()[2].params);
  EXPECT_EQ(cam.stages()[3].params.count("fovy_deg"), 0u);
  EXPECT_EQ(p.stages()[0].params.count("fovy_deg"), 0u) << "the original is unchanged";
  // A narrower view has a longer focal length, so the same motes cover more pixels: the
  // frames differ, and equal a pipeline given the value by hand.
  const cv::Mat in = Textured(160, 120);
  const cv::Mat depth(in.size(), CV_32FC1, cv::Scalar(10));
  const CorruptionPipeline by_hand = CorruptionPipeline::Parse(
      "- {name: dust_particles, severity: 3, fovy_deg: 34.5}\n", "p.yaml");
  const CorruptionPipeline first = CorruptionPipeline::Parse(
      "- {name: dust_particles, severity: 3}\n", "p.yaml");
  EXPECT_TRUE(Same(first.ForCamera(34.5).Apply(in, &depth, 3, 1), by_hand.Apply(in, &depth, 3, 1)));
  EXPECT_FALSE(Same(first.ForCamera(34.5).Apply(in, &depth, 3, 1), first.Apply(in, &depth, 3, 1)));
  EXPECT_TRUE(Same(first.ForCamera(45).Apply(in, &depth, 3, 1), first.Apply(in, &depth, 3, 1)))
      << "45 degrees is the default";
  EXPECT_THROW(p.ForCamera(0.5), std::invalid_argument);
  EXPECT_THROW(p.ForCamera(175), std::invalid_argument);
}

TEST(CorruptionPipelineTest, ApplyNamesTheStageThatLacksDepth) {
  const CorruptionPipeline p = CorruptionPipeline::Parse(kExample, "p.yaml");
  try {
    p.Apply(Textured(), nullptr, 1, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(
        e.what(),
        StartsWith("p.yaml:1:3: corruption stage 1: depth_haze: needs a metric depth image"));
  }
  const cv::Mat wrong(10, 10, CV_32FC1, cv::Scalar(1));
  EXPECT_THROW(p.Apply(Textured(), &wrong, 1, 0), std::invalid_argument);
  EXPECT_THROW(p.Apply(cv::Mat(4, 4, CV_32FC3), nullptr, 1, 0), std::invalid_argument);
}

TEST(CorruptionPipelineTest, YamlErrorsCarryFileLineAndColumn) {
  // Columns by hand: in "- {name: dust, ..." the value dust starts at column 10; in
  // "- {name: jpeg, severty: 3}" the key severty at column 16; the others likewise.
  EXPECT_THAT(ParseError("- {name: gaussian_noise, severity: 2}\n- {name: dust, severity: 1}\n"),
              StartsWith("p.yaml:2:10: unknown corruption (known: gaussian_noise, shot_noise"));
  EXPECT_THAT(ParseError("- {name: dust, severity: 1}"), HasSubstr("(value 'dust')"));
  EXPECT_THAT(ParseError("- {name: jpeg, severty: 3}"),
              StartsWith("p.yaml:1:16: corruption stage 'jpeg': unknown key 'severty' (allowed: "
                         "name, quality, severity) (value 'severty')"));
  EXPECT_EQ(ParseError("- {name: gaussian_noise, sigma: 2}"),
            "p.yaml:1:33: sigma: must be within [0, 1] (value '2')");
  EXPECT_EQ(ParseError("- {name: gaussian_noise, severity: 7}"),
            "p.yaml:1:36: severity: must be within [0, 5] (value '7')");
  EXPECT_EQ(ParseError("- {name: jpeg, quality: 25.5}"),
            "p.yaml:1:25: quality: expected an integer (value '25.5')");
  EXPECT_THAT(ParseError("- {name: depth_haze, visibility_m: 9, airlight: [1, 2]}"),
              StartsWith("p.yaml:1:49: airlight: expected a list of 3 numbers"));
  EXPECT_THAT(ParseError("- {name: depth_haze, airlight: [1, 2, 300], severity: 1}"),
              StartsWith("p.yaml:1:39: airlight: must be within [0, 255] (value '300')"));
  // The strength rule.
  EXPECT_THAT(ParseError("- {name: gaussian_noise, severity: 1}\n- jpeg\n"),
              StartsWith("p.yaml:2:3: a corruption stage must say how strong it is: write "
                         "{name: jpeg, severity: 1..5} or give its parameters (value 'jpeg')"));
  EXPECT_THAT(ParseError("- {name: jpeg}"),
              StartsWith("p.yaml:1:10: corruption stage needs a severity (0..5) or its parameters "
                         "(quality) (value 'jpeg')"));
  EXPECT_THAT(ParseError("- {name: motion_blur, radius: 10}"),
              StartsWith("p.yaml:1:10: corruption stage without a severity needs 'sigma'"));
  EXPECT_THAT(ParseError("- {name: jpeg, severity: 0, quality: 5}"),
              StartsWith("p.yaml:1:26: severity 0 turns the stage off"));
  EXPECT_THAT(ParseError("- {severity: 2}"),
              StartsWith("p.yaml:1:3: corruption stage: missing required key 'name'"));
  EXPECT_THAT(ParseError("name: jpeg\n"),
              StartsWith("p.yaml:1:1: a corruption pipeline file must be a list"));
  EXPECT_THAT(ParseError(""), HasSubstr("must be a list of stages"));
  EXPECT_THAT(ParseError("- {name: jpeg, severity: 3"), StartsWith("p.yaml:"));
  EXPECT_THAT(ParseError("- {name: jpeg, severity: 3"), HasSubstr("YAML syntax error"));
  EXPECT_THAT(ParseError("- [jpeg, 3]"),
              StartsWith("p.yaml:1:3: a corruption stage must be a map"));
}

TEST(CorruptionPipelineTest, ReadsAScenarioListAndFiles) {
  // A scenario's `corruptions:` handed over as a node keeps the whole file's positions.
  const YamlReader reader("scenario.yaml");
  const YAML::Node root = reader.Parse(
      "world: office\ncorruptions:\n  - {name: gaussian_noise, severity: 1}\n  - {name: fgo, "
      "severity: 1}\n");
  try {
    CorruptionPipeline::FromYaml(reader, root["corruptions"]);
    FAIL();
  } catch (const YamlError& e) {
    EXPECT_THAT(e.what(), StartsWith("scenario.yaml:4:12: unknown corruption"));
  }
  EXPECT_TRUE(CorruptionPipeline::FromYaml(reader, root["absent"]).stages().empty());
  EXPECT_THROW(CorruptionPipeline::FromYaml(reader, root["world"]), YamlError);

  testing::TempDir tmp;
  const auto file = tmp / "pipeline.yaml";
  std::ofstream(file) << kExample;
  EXPECT_EQ(CorruptionPipeline::Load(file).stages().size(), 4u);
  EXPECT_EQ(CorruptionPipeline::Load(file).stages()[2].where, file.string() + ":3:3");
  try {
    CorruptionPipeline::Load(tmp / "missing.yaml");
    FAIL();
  } catch (const YamlError& e) {
    EXPECT_EQ(std::string(e.what()),
              (tmp / "missing.yaml").string() + ": cannot read corruption pipeline (no such file)");
  }
}

TEST(CorruptionPipelineTest, StagesBuiltInCodeAreCheckedAndDescribed) {
  EXPECT_THROW(CorruptionPipeline(std::vector<CorruptionStage>{{"dust", 2, {}, ""}}),
               std::invalid_argument);
  try {
    CorruptionPipeline(std::vector<CorruptionStage>{{"jpeg", 2, {{"quality", {500}}}, ""}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("corruption stage 1 (jpeg): quality (500) must be within [1, 100]"));
  }
  EXPECT_THROW(
      CorruptionPipeline(std::vector<CorruptionStage>{{"jpeg", 9, {{"quality", {50}}}, ""}}),
      std::invalid_argument);
  const CorruptionPipeline p = CorruptionPipeline::Parse(kExample, "p.yaml");
  const nlohmann::ordered_json j = p.ToJson();
  ASSERT_EQ(j.size(), 4u);
  EXPECT_EQ(j[0], nlohmann::ordered_json::parse(R"({"name": "depth_haze", "visibility_m": 15})"));
  EXPECT_EQ(j[1]["severity"], 2);
  EXPECT_EQ(j[1]["angle_deg"], 30);
  EXPECT_EQ(j[3], nlohmann::ordered_json::parse(R"({"name": "jpeg", "severity": 0})"));
}

}  // namespace
}  // namespace mjr::sensor
