#include "training/dataset/image_maker.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "sensor/exposure.h"
#include "training/dataset/classes.h"
#include "training/dataset/rle.h"
#include "training/dataset/sample_filters.h"
#include "training/dataset/viewpoint_sampler.h"

namespace mjr::training {

cv::Mat VisibleMask(const ObjectLabel& o, const FrameLabels& labels, const Frame& frame,
                    const LabelIndex& index) {
  cv::Mat mask = cv::Mat::zeros(frame.geom_ids.size(), CV_8UC1);
  if (!o.part) {
    cv::compare(labels.instance_ids, cv::Scalar(o.instance_id), mask, cv::CMP_EQ);
    mask /= 255;
    return mask;
  }
  int part = -1;
  for (size_t p = 0; p < index.parts().size(); ++p) {
    const auto& q = index.parts()[p];
    if (q.name == *o.part && index.instances()[q.instance].name == o.name)
      part = static_cast<int>(p);
  }
  if (part < 0) return mask;
  const PixelBox& b = o.bbox_visible;
  for (int y = b.y; y < b.y + b.h; ++y) {
    const int* row = frame.geom_ids.ptr<int>(y);
    uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = b.x; x < b.x + b.w; ++x) {
      if (row[x] >= 0 && index.geom_part(row[x]) == part) m[x] = 1;
    }
  }
  return mask;
}

namespace {

// Adds the time since the last lap to one of the counters' phases.
class Stopwatch {
 public:
  explicit Stopwatch(ImageMaker::Counters* c) : c_(c), last_(std::chrono::steady_clock::now()) {}
  void Lap(int phase) {
    const auto now = std::chrono::steady_clock::now();
    c_->seconds[phase] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  ImageMaker::Counters* c_;
  std::chrono::steady_clock::time_point last_;
};

// Positives: the target's visible pixels span at least min_box_px on both sides and (with
// max_truncation 0) do not touch the image border. Negatives: no pixel of `geoms`.
bool QuickCheck(const Frame& frame, bool positive, const std::vector<int>& geoms, int ngeom,
                const FilterOptions& f) {
  std::vector<char> in(ngeom, 0);
  for (int g : geoms) in[g] = 1;
  const int W = frame.geom_ids.cols, H = frame.geom_ids.rows;
  int x0 = W, y0 = H, x1 = -1, y1 = -1;
  for (int y = 0; y < H; ++y) {
    const int* row = frame.geom_ids.ptr<int>(y);
    for (int x = 0; x < W; ++x) {
      const int g = row[x];
      if (g < 0 || !in[g]) continue;
      if (!positive) return false;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (!positive) return true;
  if (x1 < 0 || std::min(x1 - x0 + 1, y1 - y0 + 1) < f.min_box_px) return false;
  if (f.max_truncation <= 0 && (x0 == 0 || y0 == 0 || x1 == W - 1 || y1 == H - 1)) return false;
  return true;
}

}  // namespace

ImageMaker::ImageMaker(const DatasetConfig& cfg, SceneInstance* scene, uint64_t run_seed)
    : cfg_(cfg), scene_(scene), run_seed_(run_seed), randomiser_(scene->model.get()) {
  RendererOptions ro;
  ro.width = cfg.width;
  ro.height = cfg.height;
  ro.shadows = cfg.shadows;
  ro.Validate();
  renderer_ = std::make_unique<Renderer>(scene->model.get(), ro);
  // Only what some configured class is made of needs labels (samples, and the test that
  // a negative holds none of its class).
  LabelOptions lo;
  std::vector<const ClassSpec*> specs;
  for (const auto& c : cfg.classes) specs.push_back(&ClassTable()[ClassIndex(c.name)]);
  lo.wanted = [specs](const std::string& cls, const std::string* part) {
    ObjectLabel probe;
    probe.cls = cls;
    if (part) probe.part = *part;
    for (const ClassSpec* spec : specs) {
      if (IsMaterialOf(probe, *spec)) return true;
    }
    return false;
  };
  labeller_ = std::make_unique<Labeller>(scene->model.get(), lo);
}

ImageMaker::Made ImageMaker::Make(const Job& job) {
  mjModel* m = scene_->model.get();
  mjData* d = scene_->data.get();
  const ClassSpec& spec = ClassTable()[job.class_index];
  const auto yaw_bin = cfg_.YawBin(spec.name);
  Stopwatch watch(&counters_);
  Rng rng = Rng::Derive(run_seed_, "image", static_cast<uint64_t>(job.index));
  const uint64_t image_seed = Rng(rng).NextU64();

  // Lights and colours of this image.
  randomiser_.Apply({cfg_.randomise.lighting, cfg_.randomise.colours}, rng);
  mj_kinematics(m, d);

  const LabelIndex& index = labeller_->index();
  std::vector<Target> targets;
  if (job.positive) {
    targets = FindTargets(m, d, index, spec);
    if (targets.empty()) {
      throw NoViewpointError("world '" + scene_->world + "' (seed " + std::to_string(scene_->seed) +
                             "): no object of class '" + spec.name + "' to aim at");
    }
  }
  // Negatives: the geoms of every object made of the class.
  std::vector<int> material_geoms;
  if (!job.positive) {
    for (const auto& inst : index.instances()) {
      if (inst.cls != spec.object_class) continue;
      for (int g : inst.geoms) {
        ObjectLabel probe;
        probe.cls = inst.cls;
        const int p = index.geom_part(g);
        if (p >= 0) probe.part = index.parts()[p].name;
        if (spec.source == ClassSource::kInstance || IsMaterialOf(probe, spec))
          material_geoms.push_back(g);
      }
    }
  }
  int renders = 0;
  watch.Lap(Counters::kSetup);
  for (int attempt = 1; attempt <= cfg_.viewpoint.max_attempts; ++attempt) {
    std::optional<CameraSpec> cam;
    const Target* target = nullptr;
    if (job.positive) {
      target = &targets[static_cast<size_t>(
          rng.UniformInt(0, static_cast<int64_t>(targets.size()) - 1))];
      cam = SampleTargetView(m, d, *scene_, *target, spec, yaw_bin, cfg_, rng);
    } else {
      cam = SampleFreeView(*scene_, cfg_, rng);
      // A negative that certainly shows its class needs no rendering to be refused.
      if (cam && SeesAnyGeomCentre(m, d, *cam, cfg_, material_geoms)) cam.reset();
    }
    ++counters_.views;
    watch.Lap(Counters::kSampling);
    if (!cam) {
      ++counters_.views_rejected;
      continue;
    }
    ++renders;
    ++counters_.renders;
    // Geom ids first, and only over the region where objects of the configured classes
    // can show (all that the labels need): most rejected views are rejected on them, and
    // the RGB image is rendered only for the accepted one.
    Frame frame = renderer_->Render(d, *cam, 0);
    const Labeller::IdRegion region = labeller_->RegionForIds(d, frame);
    counters_.id_pixels += region.roi.area();
    renderer_->RenderGeomIds(&frame, region.roi, region.max_depth_m);
    watch.Lap(Counters::kIds);
    // Cheap test on the geom ids before the full labels (which render isolated passes).
    if (!QuickCheck(frame, job.positive, job.positive ? target->geoms : material_geoms, m->ngeom,
                    cfg_.filters)) {
      ++counters_.quick_rejected;
      continue;
    }
    const FrameLabels labels = labeller_->Label(d, frame, *renderer_);
    const std::vector<Sample> samples = SelectSamples(labels, cfg_, m, d, index);
    watch.Lap(Counters::kLabels);
    int target_sample = -1;
    if (job.positive) {
      // Prefer the aimed-at object; any sample of the class will do.
      for (size_t s = 0; s < samples.size(); ++s) {
        if (samples[s].class_index != job.class_index) continue;
        const ObjectLabel& o = labels.objects[samples[s].object];
        if (target_sample < 0 || (o.name == target->name && o.part == target->part)) {
          target_sample = static_cast<int>(s);
        }
      }
      if (target_sample < 0) {
        ++counters_.label_rejected;
        continue;
      }
    } else if (ContainsMaterialOf(labels, spec)) {
      ++counters_.label_rejected;
      continue;
    }
    // Accepted: the record.
    Made out;
    ImageRecord& r = out.record;
    r.index = job.index;
    r.image = ImageName(job.index);
    r.world = scene_->world;
    r.lighting = scene_->lighting;
    r.scene_seed = scene_->seed;
    r.image_seed = image_seed;
    r.kind = job.positive ? "positive" : "negative";
    r.cls = spec.name;
    r.attempts = attempt;
    r.width = cfg_.width;
    r.height = cfg_.height;
    r.p_WC = cam->p_WC;
    r.yaw_deg = cam->yaw_deg;
    r.pitch_deg = cam->pitch_deg;
    r.fovy_deg = cfg_.fovy_deg;
    r.target = target_sample;
    auto record_of = [&](const ObjectLabel& o, int class_index, const PixelBox& box,
                         const PixelBox& training_box, bool ignore) {
      SampleRecord sr;
      sr.cls = ClassTable()[class_index].name;
      sr.object = o.name;
      sr.part = o.part;
      sr.bbox = box;
      sr.training_bbox = training_box;
      const std::vector<uint32_t> counts = EncodeRle(VisibleMask(o, labels, frame, index));
      sr.area = RleArea(counts);
      sr.rle = RleToString(counts);
      sr.visible_fraction = o.visible_fraction;
      sr.truncation = o.truncation;
      sr.distance_m = o.distance_m;
      sr.face_yaw_deg = o.face_yaw_deg;
      sr.ignore = ignore;
      return sr;
    };
    for (const Sample& s : samples) {
      r.samples.push_back(record_of(labels.objects[s.object], s.class_index, s.box,
                                    s.training_box, false));
    }
    // Honest ground truth: every other visible object of a configured class's family (a
    // profile head in a frontal set, a head 40% occluded, a hand too small) is written as
    // an ignore box, so a detection on it is neither true nor false.
    for (size_t oi = 0; oi < labels.objects.size(); ++oi) {
      const ObjectLabel& o = labels.objects[oi];
      if (o.bbox_visible.w <= 0 || o.bbox_visible.h <= 0) continue;
      for (const ClassCounts& cc : cfg_.classes) {
        const int ci = ClassIndex(cc.name);
        if (!IsMaterialOf(o, ClassTable()[ci])) continue;
        const bool sampled = std::any_of(samples.begin(), samples.end(), [&](const Sample& s) {
          return s.object == static_cast<int>(oi) && s.class_index == ci;
        });
        if (!sampled) r.samples.push_back(record_of(o, ci, o.bbox_visible, o.bbox_visible, true));
      }
    }
    watch.Lap(Counters::kRecord);
    const bool corrupt = !cfg_.corruptions.empty();
    const Frame rgb = renderer_->Render(
        d, *cam, kRenderRgb | (corrupt && cfg_.corruptions.needs_depth() ? kRenderDepth : 0u));
    // The camera's auto-exposure, with its own noise stream per image.
    cv::Mat exposed = rgb.rgb.clone();
    Rng exposure_rng = Rng::Derive(run_seed_, "exposure", static_cast<uint64_t>(job.index));
    const sensor::ExposureResult er = sensor::ApplyExposure(exposed, cfg_.exposure, exposure_rng);
    r.exposure_gain = er.gain;
    r.mean_grey_raw = er.mean_before;
    cv::cvtColor(exposed, out.bgr, cv::COLOR_RGB2BGR);
    // Then the configured corruptions, over the view's depth; the labels stay the render's.
    if (corrupt) {
      out.bgr = cfg_.corruptions.Apply(out.bgr, rgb.depth_m.empty() ? nullptr : &rgb.depth_m, run_seed_,
                                       static_cast<uint64_t>(job.index), &r.corruptions,
                                       cfg_.fovy_deg);
    }
    cv::Mat grey_raw, grey;
    cv::cvtColor(rgb.rgb, grey_raw, cv::COLOR_RGB2GRAY);
    cv::cvtColor(out.bgr, grey, cv::COLOR_BGR2GRAY);
    r.mean_grey = corrupt ? cv::mean(grey)[0] : er.mean_after;
    const cv::Rect image_rect(0, 0, grey.cols, grey.rows);
    for (SampleRecord& sr : r.samples) {
      const PixelBox& b = sr.training_bbox;
      const cv::Rect w = cv::Rect(b.x, b.y, b.w, b.h) & image_rect;
      if (w.area() <= 0) continue;
      cv::Scalar mean, sd;
      cv::meanStdDev(grey(w), mean, sd);
      sr.window_sigma = sd[0];
      cv::meanStdDev(grey_raw(w), mean, sd);
      sr.window_sigma_raw = sd[0];
    }
    watch.Lap(Counters::kRgb);
    out.renders = renders;
    return out;
  }
  throw NoViewpointError("world '" + scene_->world + "' (seed " + std::to_string(scene_->seed) +
                         "): no viewpoint gave a " + (job.positive ? "positive" : "negative") +
                         " image of class '" + spec.name + "' in " +
                         std::to_string(cfg_.viewpoint.max_attempts) + " attempts (job " +
                         std::to_string(job.index) + ")");
}

ImageMaker::Made MakeImageWithFallback(const DatasetConfig& cfg, const SceneSource& source,
                                       uint64_t run_seed, const Job& job, ImageMaker& maker) {
  try {
    return maker.Make(job);
  } catch (const NoViewpointError& first) {
    Rng seeds = Rng::Derive(run_seed, "fallback", static_cast<uint64_t>(job.index));
    std::string why;
    for (int k = 0; k < kFallbackScenes; ++k) {
      const uint64_t seed = seeds.NextU64();
      std::optional<SceneInstance> scene;
      try {
        scene = source.Build(job.world, seed);
      } catch (const std::exception& e) {
        // A fallback world that cannot be built is one more unusable fallback.
        why +=
            std::string("; fallback seed ") + std::to_string(seed) + " did not build: " + e.what();
        continue;
      }
      ImageMaker fallback(cfg, &*scene, run_seed);
      try {
        ImageMaker::Made made = fallback.Make(job);
        made.fallback_scenes = k + 1;
        return made;
      } catch (const NoViewpointError&) {
      }
    }
    throw NoViewpointError(std::string(first.what()) + "; also in " +
                           std::to_string(kFallbackScenes) + " fallback scenes" + why);
  }
}

}  // namespace mjr::training
