#pragma once
// Which labelled objects of a frame are training samples of which class: class membership
// (classes.h), then the configurable filters, then the training box.

#include <mujoco/mujoco.h>

#include <optional>
#include <string>
#include <vector>

#include "sim/labels.h"
#include "training/dataset/classes.h"
#include "training/dataset/dataset_config.h"

namespace mjr::training {

/// One accepted sample: an object of a frame's labels that passed every filter.
struct Sample {
  int class_index = -1;   ///< into ClassTable()
  int object = -1;        ///< index into FrameLabels::objects
  PixelBox box;           ///< tight visible box
  PixelBox training_box;  ///< fixed-aspect box of the class (FitTrainingBox)
};

/// Tilt of each labelled head from upright, degrees, by instance name: the angle between
/// the head body's +z axis and world +z.
double HeadTiltDeg(const mjModel* m, const mjData* d, const LabelIndex& index,
                   const std::string& instance_name);

/// True if `o` is made of the stuff of class `spec`, ignoring filters and yaw bins (any
/// head for the face classes, any hand part, any instance of the object class).
/// Negative images must contain no visible pixel of such an object.
bool IsMaterialOf(const ObjectLabel& o, const ClassSpec& spec);

/// Class membership with the yaw bin and lying/upright test. `head_tilt_deg` is the
/// object's HeadTiltDeg (used for heads only).
bool IsMemberOf(const ObjectLabel& o, const ClassSpec& spec, std::pair<double, double> yaw_bin,
                double head_tilt_deg);

/// Why an object of a class was rejected; kAccepted when it was not.
enum class FilterResult { kAccepted, kTooSmall, kOccluded, kTruncated, kNoTrainingBox };

/// Applies the filters of `f` to a member object of `spec`; fills `*sample`'s boxes when
/// accepted.
FilterResult ApplyFilters(const ObjectLabel& o, const ClassSpec& spec, const FilterOptions& f,
                          int image_w, int image_h, Sample* sample);

/// Every accepted sample of the configured classes in a frame, ordered by object then class.
std::vector<Sample> SelectSamples(const FrameLabels& labels, const DatasetConfig& cfg,
                                  const mjModel* m, const mjData* d, const LabelIndex& index);

/// True if a visible pixel of any object made of class `spec` is in the frame.
bool ContainsMaterialOf(const FrameLabels& labels, const ClassSpec& spec);

}  // namespace mjr::training
