// Negatives rendered on demand (training/cascade/rendered_negatives.h) from a tiny dataset
// generated in a temp folder over the inline test room: frame k is reproducible whatever
// was asked before, frames differ from each other and from the dataset's own negatives,
// no pixel of the class shows (checked on a full geom-id render of the frame's view), and
// bad inputs are named.

#include "training/cascade/rendered_negatives.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/labels.h"
#include "sim/model.h"
#include "sim/renderer.h"
#include "tests/test_support.h"
#include "tests/training/dataset/training_test_scene.h"
#include "training/dataset/classes.h"
#include "training/dataset/dataset_config.h"
#include "training/dataset/dataset_generator.h"
#include "training/dataset/image_record.h"
#include "training/dataset/sample_filters.h"
#include "training/dataset/scene_source.h"

namespace mjr::training {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

// Jobs: 0 face_frontal positive, 1-2 its negatives, 3 chair positive, 4-5 its negatives.
constexpr char kConfig[] =
    "name: rendered_negatives_test\n"
    "image: {width: 160, height: 120, fovy_deg: 50}\n"
    "worlds: [room.xml]\n"
    "classes:\n"
    "  face_frontal: {positives: 1, negatives: 2}\n"
    "  chair: {positives: 1, negatives: 2}\n"
    "viewpoint: {images_per_scene: 3, max_attempts: 200}\n"
    "filters: {min_box_px: 16, min_visible_fraction: 0.9, max_truncation: 0.0}\n";

class RenderedNegativesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new mjr::testing::TempDir();
    std::ofstream(*tmp_ / "room.xml") << mjr::testing::kTrainingSceneXml;
    std::ofstream(*tmp_ / "config.yaml") << kConfig;
    mjr::testing::GenerateQuietly(*tmp_ / "config.yaml", Data(), 5);
  }
  static void TearDownTestSuite() {
    delete tmp_;
    tmp_ = nullptr;
  }
  void SetUp() override { mjr::testing::Gl(); }

  static fs::path Data() { return *tmp_ / "data"; }
  // Options that find room.xml next to the configuration.
  static RenderedNegativesOptions Room() {
    RenderedNegativesOptions o;
    o.world_dir = tmp_->path();
    return o;
  }

  static mjr::testing::TempDir* tmp_;
};
mjr::testing::TempDir* RenderedNegativesTest::tmp_ = nullptr;

bool SameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

// Mean absolute grey difference.
double MeanDiff(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L1) / a.total();
}

// What a full, unrestricted geom-id render of `view` shows: the labels the generator's
// negative filter reads, and the names of every geom seen.
struct Seen {
  FrameLabels labels;
  std::vector<std::string> geom_names;
};

Seen RenderView(const fs::path& world_dir, const RenderedNegativeView& view, cv::Size size) {
  const auto source = MakeSceneSource({{view.world, world_dir / view.world}});
  SceneInstance scene = source->Build(view.world, view.scene_seed);
  mj_kinematics(scene.model.get(), scene.data.get());
  Renderer renderer(scene.model.get(), mjr::testing::NoShadows(size.width, size.height));
  const Frame f = renderer.Render(scene.data.get(), view.camera, kRenderGeomIds);
  Labeller labeller(scene.model.get(), LabelOptions());
  Seen seen;
  seen.labels = labeller.Label(scene.data.get(), f, renderer);
  std::vector<char> listed(scene.model->ngeom, 0);
  for (int y = 0; y < f.geom_ids.rows; ++y) {
    for (int x = 0; x < f.geom_ids.cols; ++x) {
      const int g = f.geom_ids.at<int>(y, x);
      if (g < 0 || listed[g]) continue;
      listed[g] = 1;
      const char* name = mj_id2name(scene.model.get(), mjOBJ_GEOM, g);
      seen.geom_names.push_back(name ? name : "");
    }
  }
  return seen;
}

bool ShowsAHead(const Seen& s) {
  for (const std::string& n : s.geom_names) {
    if (n.size() >= 5 && n.compare(n.size() - 5, 5, "/head") == 0) return true;
  }
  return false;
}

TEST_F(RenderedNegativesTest, FrameKIsTheSameFromAnotherInstanceAndAfterOtherFrames) {
  RenderedNegatives a(Data(), "face_frontal", 7, Room());
  EXPECT_EQ(a.frame_size(), cv::Size(160, 120));
  const cv::Mat f4 = a.Frame(4);
  ASSERT_EQ(f4.type(), CV_8UC1);
  EXPECT_EQ(f4.size(), cv::Size(160, 120));

  // Another instance that first renders frames of the same scene (3, 5) and of others.
  RenderedNegatives b(Data(), "face_frontal", 7, Room());
  b.Frame(5);
  b.Frame(0);
  b.Frame(3);
  EXPECT_TRUE(SameBytes(b.Frame(4), f4));
  // And the first instance again, after moving to another scene and back.
  a.Frame(11);
  EXPECT_TRUE(SameBytes(a.Frame(4), f4));
}

TEST_F(RenderedNegativesTest, FramesDifferFromEachOtherAndFromTheDatasetsNegatives) {
  RenderedNegatives r(Data(), "face_frontal", 7, Room());
  std::vector<cv::Mat> frames;
  for (int k = 0; k < 6; ++k) frames.push_back(r.Frame(k));
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) {
      EXPECT_GT(MeanDiff(frames[i], frames[j]), 1.0) << "frames " << i << " and " << j;
    }
  }
  // Another seed, another sequence.
  RenderedNegatives other(Data(), "face_frontal", 8, Room());
  EXPECT_GT(MeanDiff(other.Frame(0), frames[0]), 1.0);
  // The dataset's rendered negatives of the class are none of them (PNG grey may differ
  // from cvtColor's by a level, so compare by mean difference, not bytes).
  std::ifstream bg(Data() / "opencv" / "face_frontal" / "bg.txt");
  std::string line;
  int listed = 0;
  while (std::getline(bg, line)) {
    const cv::Mat neg =
        cv::imread((Data() / "opencv" / "face_frontal" / line).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(neg.empty()) << line;
    ++listed;
    for (int k = 0; k < 6; ++k) EXPECT_GT(MeanDiff(neg, frames[k]), 1.0) << line << ", frame " << k;
  }
  EXPECT_EQ(listed, 2);
}

TEST_F(RenderedNegativesTest, NoPixelOfTheClassIsVisible) {
  // The check is not vacuous: the dataset's positive (job 0) shows a head by it.
  const ImageRecord pos = ReadImageRecord(Data() / "records" / "000000.json");
  RenderedNegativeView pos_view;
  pos_view.world = pos.world;
  pos_view.scene_seed = pos.scene_seed;
  pos_view.camera.p_WC = pos.p_WC;
  pos_view.camera.yaw_deg = pos.yaw_deg;
  pos_view.camera.pitch_deg = pos.pitch_deg;
  pos_view.camera.fovy_deg = pos.fovy_deg;
  const Seen pos_seen = RenderView(tmp_->path(), pos_view, {160, 120});
  ASSERT_TRUE(ShowsAHead(pos_seen));
  const ClassSpec& face = ClassTable()[ClassIndex("face_frontal")];
  ASSERT_TRUE(ContainsMaterialOf(pos_seen.labels, face));

  // Faces: no head at all, by the labels and by the raw geom ids.
  RenderedNegatives faces(Data(), "face_frontal", 7, Room());
  for (int k = 0; k < 8; ++k) {
    RenderedNegativeView view;
    faces.Frame(k, &view);
    EXPECT_EQ(view.world, "room.xml");
    const Seen seen = RenderView(tmp_->path(), view, faces.frame_size());
    EXPECT_FALSE(ContainsMaterialOf(seen.labels, face)) << "frame " << k;
    EXPECT_FALSE(ShowsAHead(seen)) << "frame " << k;
  }
  // Chairs: no pixel of the chair instance, also in frames larger than the dataset's.
  RenderedNegativesOptions big = Room();
  big.width = 320;
  big.height = 240;
  RenderedNegatives chairs(Data(), "chair", 7, big);
  EXPECT_EQ(chairs.frame_size(), cv::Size(320, 240));
  const ClassSpec& chair = ClassTable()[ClassIndex("chair")];
  for (int k = 0; k < 4; ++k) {
    RenderedNegativeView view;
    EXPECT_EQ(chairs.Frame(k, &view).size(), cv::Size(320, 240));
    const Seen seen = RenderView(tmp_->path(), view, chairs.frame_size());
    EXPECT_FALSE(ContainsMaterialOf(seen.labels, chair)) << "frame " << k;
    for (const std::string& n : seen.geom_names) EXPECT_THAT(n, ::testing::Not(HasSubstr("chair")));
  }
}

TEST_F(RenderedNegativesTest, BadInputsAreNamed) {
  auto message = [](const auto& make) {
    try {
      make();
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_THAT(message([] { RenderedNegatives(*tmp_ / "nothing", "face_frontal", 1, Room()); }),
              AllOf(HasSubstr("nothing/job.json"), HasSubstr("not found")));
  EXPECT_THAT(message([] { RenderedNegatives(Data(), "dragon", 1, Room()); }),
              AllOf(HasSubstr("unknown class 'dragon'"), HasSubstr("face_frontal")));
  EXPECT_THAT(message([] { RenderedNegatives(Data(), "plant", 1, Room()); }),
              AllOf(HasSubstr("'plant' is not a class of"), HasSubstr("face_frontal, chair")));
  // The dataset keeps "room.xml" as written, relative to the configuration's folder.
  EXPECT_THAT(message([] { RenderedNegatives(Data(), "chair", 1); }),
              AllOf(HasSubstr("job.json"), HasSubstr("'room.xml'"), HasSubstr("world_dir")));
  EXPECT_THAT(message([] {
                RenderedNegativesOptions o;
                o.world_dir = *tmp_ / "elsewhere";
                RenderedNegatives(Data(), "chair", 1, o);
              }),
              HasSubstr("MJCF file not found: '" + (*tmp_ / "elsewhere" / "room.xml").string()));
  EXPECT_THAT(message([] {
                RenderedNegativesOptions o = Room();
                o.width = 8;
                o.height = 8;
                RenderedNegatives(Data(), "chair", 1, o);
              }),
              HasSubstr("frame size 8x8"));
  EXPECT_THAT(message([] {
                RenderedNegatives r(Data(), "chair", 1, Room());
                r.Frame(-1);
              }),
              HasSubstr("frame number -1"));
}

}  // namespace
}  // namespace mjr::training
