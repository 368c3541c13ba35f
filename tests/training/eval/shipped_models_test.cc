// The shipped cascades (training/models/*.xml): each loads in OpenCV, the right-profile one
// is a left-profile cascade mirrored, and the face cascades find the faces in frames
// rendered from a test world they never saw, through OpenCV's own detectMultiScale with the
// default detect parameters.

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <filesystem>
#include <fstream>

#include "sensor/cascade.h"
#include "tests/test_support.h"
#include "tests/training/dataset/training_test_scene.h"
#include "training/dataset/dataset_config.h"
#include "training/dataset/dataset_generator.h"
#include "training/dataset/image_record.h"
#include "training/eval/metrics.h"

namespace mjr::training {
namespace {

namespace fs = std::filesystem;
const fs::path kModels = fs::path(MJRESCUE_SOURCE_DIR) / "training" / "models";

TEST(ShippedModelsTest, EveryCascadeLoadsInOpenCvAndHere) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kModels)) {
    if (e.path().extension() != ".xml") continue;
    SCOPED_TRACE(e.path().string());
    cv::CascadeClassifier c;
    EXPECT_TRUE(c.load(e.path().string()));
    EXPECT_FALSE(c.empty());
    const sensor::CascadeModel m = sensor::LoadCascade(e.path());
    EXPECT_GE(m.stages.size(), 10u);
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(ShippedModelsTest, RightProfileCascadeIsALeftProfileCascadeMirrored) {
  // reproduce.sh face_right writes `mjrescue cascade mirror RUN/cascade.xml face_right.xml`
  // for a left-profile run: mirroring the file back and again gives its bytes.
  const sensor::CascadeModel right = sensor::LoadCascade(kModels / "face_right.xml");
  const sensor::CascadeModel left = sensor::MirrorCascade(right);
  EXPECT_EQ(testing::ReadFile(kModels / "face_right.xml"),
            sensor::CascadeToXml(sensor::MirrorCascade(left)));
}

// Faces of class `cls` found by the shipped cascade `file` (IoU >= 0.5 with the tight box)
// in six frames rendered in `house` (a test world) with the test sets' settings, through
// OpenCV's own detectMultiScale with the default detect parameters.
void FindRenderedFaces(const std::string& cls, const std::string& file, int* faces, int* found) {
  testing::TempDir tmp;
  std::ofstream(tmp / "config.yaml")
      << "name: shipped_face\nimage: {width: 400, height: 300, fovy_deg: 45}\n"
         "worlds: [house]\nclasses:\n  "
      << cls
      << ": {positives: 6, negatives: 0}\n"
         "viewpoint: {images_per_scene: 3, max_attempts: 300}\n"
         "filters: {min_box_px: 30, min_visible_fraction: 0.9, max_truncation: 0.0}\n";
  testing::GenerateQuietly(tmp / "config.yaml", tmp / "data", 11);
  cv::CascadeClassifier opencv((kModels / file).string());
  ASSERT_FALSE(opencv.empty());
  *faces = *found = 0;
  for (const auto& e : fs::directory_iterator(tmp / "data" / "records")) {
    const ImageRecord r = ReadImageRecord(e.path());
    const cv::Mat grey =
        cv::imread((tmp / "data" / "images" / r.image).string(), cv::IMREAD_GRAYSCALE);
    std::vector<cv::Rect> dets;
    opencv.detectMultiScale(grey, dets, 1.2, 3, 0, {20, 20});
    for (const SampleRecord& s : r.samples) {
      if (s.ignore || s.cls != cls) continue;
      ++*faces;
      const cv::Rect truth(s.bbox.x, s.bbox.y, s.bbox.w, s.bbox.h);
      *found += std::any_of(dets.begin(), dets.end(),
                            [&](const cv::Rect& d) { return IoU(d, truth) >= 0.5; });
    }
  }
}

TEST(ShippedModelsTest, FrontalFaceCascadeFindsRenderedFacesOfATestWorld) {
  int faces = 0, found = 0;
  FindRenderedFaces("face_frontal", "face_frontal.xml", &faces, &found);
  EXPECT_EQ(faces, 6);
  // The cascade's recall on the 300-face test set is in training/models/README.md; here
  // most of six clear faces (at least 30 pixels) must be found.
  EXPECT_GE(found, 4) << found << " of " << faces;
}

TEST(ShippedModelsTest, ProfileCascadesFindRenderedProfilesOfATestWorld) {
  for (const std::string cls : {"face_left", "face_right"}) {
    SCOPED_TRACE(cls);
    int faces = 0, found = 0;
    FindRenderedFaces(cls, cls + ".xml", &faces, &found);
    EXPECT_EQ(faces, 6);
    EXPECT_GE(found, 4) << found << " of " << faces;
  }
}

}  // namespace
}  // namespace mjr::training
