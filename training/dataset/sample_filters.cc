#include "training/dataset/sample_filters.h"

#include <algorithm>
#include <cmath>

#include "training/dataset/training_box.h"

namespace mjr::training {

double HeadTiltDeg(const mjModel* m, const mjData* d, const LabelIndex& index,
                   const std::string& instance_name) {
  for (const auto& p : index.parts()) {
    if (p.name != "head" || index.instances()[p.instance].name != instance_name) continue;
    const int b = m->geom_bodyid[p.geoms.front()];
    const double z = std::clamp(static_cast<double>(d->xmat[9 * b + 8]), -1.0, 1.0);
    return std::acos(z) * 180.0 / M_PI;
  }
  return 0;
}

bool IsMaterialOf(const ObjectLabel& o, const ClassSpec& spec) {
  if (o.cls != spec.object_class) return false;
  switch (spec.source) {
    case ClassSource::kInstance:
      return !o.part.has_value();
    case ClassSource::kHeadUpright:
    case ClassSource::kHeadLying:
      return o.part == "head";
    case ClassSource::kHandPart:
      return o.part.has_value() && o.part->rfind("hand", 0) == 0;
  }
  return false;
}

bool IsMemberOf(const ObjectLabel& o, const ClassSpec& spec, std::pair<double, double> yaw_bin,
                double head_tilt_deg) {
  if (!IsMaterialOf(o, spec)) return false;
  switch (spec.source) {
    case ClassSource::kHeadUpright:
      return head_tilt_deg <= kLyingTiltDeg && o.face_yaw_deg.has_value() &&
             *o.face_yaw_deg >= yaw_bin.first && *o.face_yaw_deg <= yaw_bin.second;
    case ClassSource::kHeadLying:
      // Any yaw unless a bin narrows it (say to faces that show: filters.yaw_bins).
      if (head_tilt_deg <= kLyingTiltDeg) return false;
      if (yaw_bin.first <= -180 && yaw_bin.second >= 180) return true;
      return o.face_yaw_deg.has_value() && *o.face_yaw_deg >= yaw_bin.first &&
             *o.face_yaw_deg <= yaw_bin.second;
    default:
      return true;
  }
}

FilterResult ApplyFilters(const ObjectLabel& o, const ClassSpec& spec, const FilterOptions& f,
                          int image_w, int image_h, Sample* sample) {
  const PixelBox& b = o.bbox_visible;
  if (b.empty() || std::min(b.w, b.h) < f.min_box_px) return FilterResult::kTooSmall;
  if (o.visible_fraction < f.min_visible_fraction) return FilterResult::kOccluded;
  if (o.truncation > f.max_truncation) return FilterResult::kTruncated;
  const auto tb = FitTrainingBox(b, spec.aspect_w, spec.aspect_h, image_w, image_h, spec.fit);
  if (!tb) return FilterResult::kNoTrainingBox;
  sample->box = b;
  sample->training_box = *tb;
  return FilterResult::kAccepted;
}

std::vector<Sample> SelectSamples(const FrameLabels& labels, const DatasetConfig& cfg,
                                  const mjModel* m, const mjData* d, const LabelIndex& index) {
  std::vector<Sample> out;
  for (size_t i = 0; i < labels.objects.size(); ++i) {
    const ObjectLabel& o = labels.objects[i];
    const double tilt = o.part == "head" ? HeadTiltDeg(m, d, index, o.name) : 0.0;
    for (const auto& cc : cfg.classes) {
      const int ci = ClassIndex(cc.name);
      const ClassSpec& spec = ClassTable()[ci];
      if (!IsMemberOf(o, spec, cfg.YawBin(cc.name), tilt)) continue;
      Sample s;
      s.class_index = ci;
      s.object = static_cast<int>(i);
      if (ApplyFilters(o, spec, cfg.filters, labels.intrinsics.width, labels.intrinsics.height,
                       &s) == FilterResult::kAccepted) {
        out.push_back(s);
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Sample& a, const Sample& b) {
    return a.object != b.object ? a.object < b.object : a.class_index < b.class_index;
  });
  return out;
}

bool ContainsMaterialOf(const FrameLabels& labels, const ClassSpec& spec) {
  for (const auto& o : labels.objects) {
    if (o.visible_pixels > 0 && IsMaterialOf(o, spec)) return true;
  }
  return false;
}

}  // namespace mjr::training
