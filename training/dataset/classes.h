#pragma once
// The one table of training classes: which labelled objects each class covers, the yaw
// bins of the face classes, and the fixed aspect ratio and sample size of its training box.
//
// Classes are read from the labels of sim/labels.h (the "<class>:<id>" naming convention):
//   face_frontal  part "head" of a "victim", upright, |face yaw| <= 20 deg
//   face_left     part "head" of a "victim", upright, face yaw in [+60, +120] deg
//                 (positive yaw = nose towards the image's left: the left profile)
//   face_right    part "head" of a "victim", upright, face yaw in [-120, -60] deg
//   face_lying    part "head" of a "victim" whose head is tilted more than 45 deg from
//                 upright (victims lying down), any yaw
//   hand          parts "hand_left", "hand_right" (or any part starting "hand") of a "victim"
//   chair         whole "chair" instances
//   plant         whole "plant" instances
//   victim        whole "victim" instances
// "Upright" means the head body's +z axis is within 45 deg of world +z.

#include <optional>
#include <string>
#include <vector>

namespace mjr::training {

/// How a class's training box meets the tight box.
enum class BoxFit {
  kCover,       ///< the smallest box of the aspect that contains the tight box
  kKeepHeight,  ///< the tight box's height (rounded up to the aspect), centred: wider
                ///< objects are cut at the sides (the Caltech pedestrian benchmark's way)
};

/// What a class is made of.
enum class ClassSource {
  kHeadUpright,  ///< part "head", head body's +z within 45 deg of world +z
  kHeadLying,    ///< part "head", head body's +z more than 45 deg from world +z
  kHandPart,     ///< parts whose name starts with "hand"
  kInstance,     ///< the whole instance
};

/// One row of the class table.
struct ClassSpec {
  std::string name;          ///< e.g. "face_frontal"
  std::string object_class;  ///< class of the labelled body, e.g. "victim"
  ClassSource source = ClassSource::kInstance;
  double yaw_min_deg = -180;  ///< face yaw bin lower bound, degrees (inclusive)
  double yaw_max_deg = 180;   ///< face yaw bin upper bound, degrees (inclusive)
  int aspect_w = 1;           ///< training box aspect ratio, width part (w:h)
  int aspect_h = 1;           ///< training box aspect ratio, height part
  int sample_w = 20;          ///< normalised sample (.vec) width, pixels
  int sample_h = 20;          ///< normalised sample (.vec) height, pixels
  /// How the training box meets the tight box (FitTrainingBox): plants keep their height,
  /// so that a wide plant's box is not mostly the air above it.
  BoxFit fit = BoxFit::kCover;
};

/// Tilt of the head's +z axis from world +z beyond which a head counts as lying, degrees.
inline constexpr double kLyingTiltDeg = 45.0;

/// The class table, in the order that gives COCO category ids (index + 1) and YOLO ids.
const std::vector<ClassSpec>& ClassTable();

/// Index of class `name` in ClassTable(), or -1.
int ClassIndex(const std::string& name);

/// Names of all classes, comma-separated (for error messages).
std::string ClassNames();

}  // namespace mjr::training
