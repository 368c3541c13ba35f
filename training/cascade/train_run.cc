#include "training/cascade/train_run.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "common/file_io.h"
#include "common/progress_bar.h"
#include "common/random.h"
#include "sim/egl_context.h"
#include "training/cascade/rendered_negatives.h"
#include "training/dataset/classes.h"
#include "training/dataset/image_record.h"
#include "training/dataset/opencv_writer.h"
#include "training/dataset/vec_file.h"

namespace mjr::training {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

ordered_json ParamsJson(const TrainRequest& rq) {
  const CascadeTrainOptions& o = rq.options;
  ordered_json j = {{"format", "mjrescue-train/2"},
                    {"width", o.width},
                    {"height", o.height},
                    {"feature_type", o.type == sensor::CascadeFeatureType::kHaar ? "HAAR" : "LBP"},
                    {"mode", HaarModeName(o.mode)},
                    {"symmetric", o.symmetric},
                    {"boost", BoostTypeName(o.stage.boost)},
                    {"max_depth", o.stage.max_depth},
                    {"num_pos", o.num_pos},
                    {"num_neg", o.num_neg},
                    {"num_stages", o.num_stages},
                    {"min_hit_rate", o.stage.min_hit_rate},
                    {"max_false_alarm", o.stage.max_false_alarm},
                    {"weight_trim_rate", o.stage.weight_trim_rate},
                    {"max_weak_count", o.stage.max_weak_count},
                    {"rendered_negatives", rq.render.enabled},
                    {"render_width", rq.render.enabled ? rq.render.width : 0},
                    {"render_height", rq.render.enabled ? rq.render.height : 0},
                    {"seed", rq.render.enabled ? rq.render.seed : 0}};
  if (rq.negatives_from_positives) j["negatives_from_positives"] = true;
  if (rq.part_negatives_iou > 0) j["part_negatives_iou"] = rq.part_negatives_iou;
  if (!rq.mirrored.empty()) {
    fs::path d = rq.mirrored.dir;
    if (d.filename().empty()) d = d.parent_path();  // "dir/"
    j["mirrored_data"] = {{"name", d.filename().string()}, {"class", rq.mirrored.cls}};
  }
  // Only runs that augment record it, so folders of earlier runs still resume.
  if (rq.augment.enabled()) {
    j["augment"] = {{"jitter_copies", rq.augment.jitter_copies},
                    {"shift", rq.augment.shift},
                    {"scale", rq.augment.scale},
                    {"mirror", rq.augment.mirror},
                    {"seed", rq.augment.seed}};
    if (rq.augment.rotate_deg > 0) j["augment"]["rotate_deg"] = rq.augment.rotate_deg;
    if (rq.augment.detector_view) j["augment"]["detector_view"] = true;
  }
  return j;
}

fs::path StageFile(const fs::path& out, size_t i) {
  return out / ("stage" + std::to_string(i) + ".json");
}

// A stage as trees of nodes [left, right, feature, threshold] (Haar) or [left, right, feature,
// [8 subset words]] (LBP), with the sweep position after its mining.
ordered_json StageJson(const sensor::CascadeStage& s, bool lbp, long sweep) {
  ordered_json trees = ordered_json::array();
  for (const sensor::CascadeTree& t : s.trees) {
    ordered_json nodes = ordered_json::array();
    for (const sensor::CascadeNode& n : t.nodes) {
      if (lbp) {
        nodes.push_back({n.left, n.right, n.feature, n.subset});
      } else {
        nodes.push_back({n.left, n.right, n.feature, n.threshold});
      }
    }
    trees.push_back({{"nodes", nodes}, {"leaves", t.leaves}});
  }
  return {{"threshold", s.threshold}, {"sweep", sweep}, {"trees", trees}};
}

sensor::CascadeStage ParseStage(const fs::path& file, bool lbp, long* sweep) {
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadFileBytes(file));
    sensor::CascadeStage s;
    s.threshold = j.at("threshold").get<double>();
    *sweep = j.at("sweep").get<long>();
    for (const auto& t : j.at("trees")) {
      sensor::CascadeTree tree;
      for (const auto& n : t.at("nodes")) {
        sensor::CascadeNode node;
        node.left = n.at(0).get<int>();
        node.right = n.at(1).get<int>();
        node.feature = n.at(2).get<int>();
        if (lbp) {
          node.subset = n.at(3).get<std::array<int, 8>>();
        } else {
          node.threshold = n.at(3).get<double>();
        }
        tree.nodes.push_back(node);
      }
      tree.leaves = t.at("leaves").get<std::vector<double>>();
      s.trees.push_back(tree);
    }
    if (s.trees.empty()) throw std::runtime_error("no trees");
    return s;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": cannot resume from this stage file (" + e.what() +
                             ")");
  }
}

// Peak resident memory of this process, MB.
double PeakMemoryMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

// Negative frames rendered on demand, on the calling thread, from an EGL context made on
// the first frame asked for: a run whose backgrounds suffice never starts a renderer.
class LazyRenderer {
 public:
  explicit LazyRenderer(const TrainRequest& rq) : rq_(rq) {}
  cv::Mat operator()(long k) {
    if (!negatives_) {
      egl_ = EglContext::Create();
      egl_->MakeCurrent();
      RenderedNegativesOptions ro;
      ro.width = rq_.render.width;
      ro.height = rq_.render.height;
      ro.frames_per_scene = rq_.render.frames_per_scene;
      ro.world_dir = rq_.render.world_dir;
      negatives_ = std::make_unique<RenderedNegatives>(rq_.render.dataset, rq_.render.cls,
                                                       rq_.render.seed, ro);
    }
    return negatives_->Frame(k);
  }
  ~LazyRenderer() {
    if (egl_) egl_->MakeCurrent();
    negatives_.reset();  // its GL objects need the context current
  }

 private:
  const TrainRequest& rq_;
  std::unique_ptr<EglContext> egl_;
  std::unique_ptr<RenderedNegatives> negatives_;
};

}  // namespace

std::vector<cv::Mat> ReadBackgroundList(const fs::path& bg, int width, int height, bool mirror) {
  const std::string text = ReadFileBytes(bg);
  std::vector<cv::Mat> out;
  size_t start = 0;
  for (int n = 1; start < text.size(); ++n) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    const std::string where = bg.string() + ":" + std::to_string(n) + ": ";
    if (line.find('\0') != std::string::npos) {
      throw std::runtime_error(where + "a NUL byte in an image path");
    }
    const fs::path p = fs::path(line).is_absolute() ? fs::path(line) : bg.parent_path() / line;
    cv::Mat img = cv::imread(p.string(), cv::IMREAD_GRAYSCALE);
    if (img.empty()) throw std::runtime_error(where + "cannot read image (value '" + line + "')");
    if (img.cols < width || img.rows < height) {
      throw std::runtime_error(where + "image " + std::to_string(img.cols) + "x" +
                               std::to_string(img.rows) + " is smaller than the " +
                               std::to_string(width) + "x" + std::to_string(height) +
                               " window (value '" + line + "')");
    }
    if (mirror) cv::flip(img, img, 1);
    out.push_back(std::move(img));
  }
  if (out.empty()) throw std::runtime_error(bg.string() + ": no background images listed");
  return out;
}

void PositiveImageNegatives(const fs::path& dataset, const std::string& cls,
                            std::vector<cv::Mat>* images,
                            std::vector<std::vector<NegativeSource::Excluded>>* exclusions,
                            double part_iou, bool mirror) {
  size_t found = 0;
  for (const fs::path& f : RecordFiles(dataset)) {
    const ImageRecord r = ReadImageRecord(f);
    if (r.cls != cls || r.kind != "positive") continue;
    const fs::path image_file = dataset / "images" / r.image;
    cv::Mat grey = cv::imread(image_file.string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty()) throw std::runtime_error(image_file.string() + ": cannot read the image");
    const int cols = grey.cols;
    auto rect = [&](const PixelBox& b) {
      return cv::Rect(mirror ? cols - b.x - b.w : b.x, b.y, b.w, b.h);
    };
    if (mirror) cv::flip(grey, grey, 1);
    std::vector<NegativeSource::Excluded> boxes;
    for (const SampleRecord& s : r.samples) {
      const PixelBox& t = s.training_bbox;
      if (part_iou > 0 && !s.ignore && s.cls == cls) {
        boxes.push_back({rect(t), part_iou});
        continue;
      }
      for (const PixelBox& b : {s.bbox, t}) boxes.push_back({rect(b), 0});
    }
    images->push_back(std::move(grey));
    exclusions->push_back(std::move(boxes));
    ++found;
  }
  if (found == 0)
    throw std::runtime_error(dataset.string() + ": no positive image of class " + cls);
}

cv::Mat DetectorViewSample(const cv::Mat& grey, const cv::Rect& box, int width, int height) {
  if (grey.channels() != 1 || box.width <= 0 || box.height <= 0 || width <= 0 || height <= 0)
    throw std::invalid_argument("detector view: a grey image, a non-empty box and window");
  const double f =
      std::max(static_cast<double>(box.width) / width, static_cast<double>(box.height) / height);
  const cv::Size level(std::max(width, static_cast<int>(std::lround(grey.cols / f))),
                       std::max(height, static_cast<int>(std::lround(grey.rows / f))));
  cv::Mat scaled;
  cv::resize(grey, scaled, level, 0, 0, cv::INTER_LINEAR_EXACT);
  const double sx = static_cast<double>(level.width) / grey.cols;
  const double sy = static_cast<double>(level.height) / grey.rows;
  const int x = std::clamp(static_cast<int>(std::lround(box.x * sx)), 0, level.width - width);
  const int y = std::clamp(static_cast<int>(std::lround(box.y * sy)), 0, level.height - height);
  return scaled(cv::Rect(x, y, width, height)).clone();
}

namespace {

// The class's spec, checked against the window. Throws std::runtime_error.
const ClassSpec& SampleSpec(const std::string& cls, int width, int height) {
  const int ci = ClassIndex(cls);
  if (ci < 0) throw std::runtime_error("unknown class '" + cls + "' (known: " + ClassNames() + ")");
  const ClassSpec& spec = ClassTable()[ci];
  if (spec.sample_w != width || spec.sample_h != height)
    throw std::runtime_error("positive jitter: the window " + std::to_string(width) + "x" +
                             std::to_string(height) + " is not class " + cls + "'s sample size " +
                             std::to_string(spec.sample_w) + "x" + std::to_string(spec.sample_h));
  return spec;
}

// Appends the crops of AugmentedPositives for one dataset to `out`, unshuffled; with
// `flip` each image (and its box) is flipped left to right first. The draws of image k come
// from Rng::Derive(a.seed, stream, k).
void AppendAugmented(const fs::path& dataset, const std::string& cls, const ClassSpec& spec,
                     const PositiveAugment& a, bool flip, const char* stream,
                     std::vector<cv::Mat>* out) {
  const size_t before = out->size();
  for (const fs::path& f : RecordFiles(dataset)) {
    const ImageRecord r = ReadImageRecord(f);
    if (r.cls != cls || r.kind != "positive" || r.target < 0) continue;
    const fs::path image_file = dataset / "images" / r.image;
    cv::Mat bgr = cv::imread(image_file.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw std::runtime_error(image_file.string() + ": cannot read the image");
    PixelBox box = r.samples[r.target].training_bbox;
    if (flip) {
      cv::flip(bgr, bgr, 1);
      box.x = bgr.cols - box.x - box.w;
    }
    // The detector view is cut from the grey frame, the averaged sample from the colour one.
    cv::Mat src = bgr;
    if (a.detector_view) cv::cvtColor(bgr, src, cv::COLOR_BGR2GRAY);
    auto sample = [&](const cv::Mat& image, const PixelBox& b) {
      return a.detector_view
                 ? DetectorViewSample(image, {b.x, b.y, b.w, b.h}, spec.sample_w, spec.sample_h)
                 : NormalisedSample(image, b, spec);
    };
    std::vector<cv::Mat> crops = {sample(src, box)};
    Rng rng = Rng::Derive(a.seed, stream, static_cast<uint64_t>(r.index));
    for (int c = 0; c < a.jitter_copies; ++c) {
      const double k = std::exp(rng.Uniform(-std::log1p(a.scale), std::log1p(a.scale)));
      const double dx = rng.Uniform(-a.shift, a.shift) * box.w;
      const double dy = rng.Uniform(-a.shift, a.shift) * box.h;
      PixelBox j;
      j.w = std::max(1, static_cast<int>(std::lround(box.w * k)));
      j.h = std::max(1, static_cast<int>(std::lround(box.h * k)));
      j.x = static_cast<int>(std::lround(box.x + 0.5 * box.w + dx - 0.5 * j.w));
      j.y = static_cast<int>(std::lround(box.y + 0.5 * box.h + dy - 0.5 * j.h));
      const double angle = a.rotate_deg > 0 ? rng.Uniform(-a.rotate_deg, a.rotate_deg) : 0;
      if (j.x < 0 || j.y < 0 || j.x + j.w > bgr.cols || j.y + j.h > bgr.rows) continue;
      if (angle == 0) {
        crops.push_back(sample(src, j));
        continue;
      }
      // The box's content turned about its centre: the rotation, then a shift that puts
      // the box at the patch's origin.
      cv::Mat m =
          cv::getRotationMatrix2D(cv::Point2f(j.x + 0.5f * j.w, j.y + 0.5f * j.h), angle, 1);
      m.at<double>(0, 2) -= j.x;
      m.at<double>(1, 2) -= j.y;
      cv::Mat patch;
      cv::warpAffine(src, patch, m, cv::Size(j.w, j.h), cv::INTER_LINEAR, cv::BORDER_REFLECT);
      crops.push_back(sample(patch, PixelBox{0, 0, j.w, j.h}));
    }
    for (const cv::Mat& m : crops) {
      out->push_back(m);
      if (a.mirror) {
        cv::Mat flipped;
        cv::flip(m, flipped, 1);
        out->push_back(flipped);
      }
    }
  }
  if (out->size() == before)
    throw std::runtime_error(dataset.string() + ": no positive image of class " + cls);
}

}  // namespace

std::vector<cv::Mat> AugmentedPositives(const fs::path& dataset, const std::string& cls,
                                        const PositiveAugment& a, int width, int height,
                                        const MirroredDataset& mirrored) {
  if (a.jitter_copies < 0 || !(a.shift >= 0 && a.shift <= 0.5) || !(a.scale >= 0 && a.scale <= 1) ||
      !(a.rotate_deg >= 0 && a.rotate_deg <= 90))
    throw std::invalid_argument(
        "positive jitter: copies >= 0, shift in [0, 0.5], scale in [0, 1], rotation in [0, 90] "
        "degrees");
  const ClassSpec& spec = SampleSpec(cls, width, height);
  std::vector<cv::Mat> out;
  AppendAugmented(dataset, cls, spec, a, false, "jitter", &out);
  if (!mirrored.empty()) {
    const ClassSpec& other = SampleSpec(mirrored.cls, width, height);
    AppendAugmented(mirrored.dir, mirrored.cls, other, a, true, "jitter_mirrored", &out);
  }
  // Shuffled (seeded), so the positives a stage takes come from every image, not the first.
  Rng order = Rng::Derive(a.seed, "jitter_order");
  for (size_t i = out.size(); i > 1; --i)
    std::swap(out[i - 1],
              out[static_cast<size_t>(order.UniformInt(0, static_cast<int64_t>(i) - 1))]);
  return out;
}

namespace {

// DIR/opencv/<cls>/<name>, as mjrescue generate writes it. Throws std::runtime_error when
// it is missing.
fs::path ClassInput(const fs::path& dir, const std::string& cls, const std::string& name) {
  const fs::path p = dir / "opencv" / cls / name;
  if (!fs::is_regular_file(p)) {
    throw std::runtime_error(p.string() + ": missing (is '" + cls + "' a class of the dataset in " +
                             dir.string() + "?)");
  }
  return p;
}

}  // namespace

void UseDataset(const fs::path& dir, const std::string& cls, TrainRequest* request) {
  request->render.dataset = dir;
  request->render.cls = cls;
  request->vec = ClassInput(dir, cls, cls + ".vec");
  request->bg = ClassInput(dir, cls, "bg.txt");
}

CascadeTrainResult RunTraining(const TrainRequest& rq, std::FILE* progress) {
  const CascadeTrainOptions& o = rq.options;
  o.stage.Validate();
  // Inputs first: nothing is written before they are read.
  if (rq.part_negatives_iou != 0 && !rq.negatives_from_positives)
    throw std::runtime_error("part negatives need negatives from the positive images");
  if (!(rq.part_negatives_iou >= 0 && rq.part_negatives_iou <= 0.5))
    throw std::runtime_error("part negatives: IoU " + std::to_string(rq.part_negatives_iou) +
                             " outside [0, 0.5] (the scorer's match)");
  if (rq.augment.enabled() && rq.render.dataset.empty())
    throw std::runtime_error("positive jitter and mirroring need a dataset (--data), not --vec");
  const bool mirrored = !rq.mirrored.empty();
  fs::path mirrored_bg;
  if (mirrored) {
    if (rq.render.dataset.empty())
      throw std::runtime_error("a mirrored dataset joins a dataset (--data), not --vec");
    mirrored_bg = ClassInput(rq.mirrored.dir, rq.mirrored.cls, "bg.txt");
  }
  // A mirrored dataset has no .vec of the request's class: its positives are cut from its
  // images, so both datasets' are.
  const std::vector<cv::Mat> positives =
      rq.augment.enabled() || mirrored
          ? AugmentedPositives(rq.render.dataset, rq.render.cls, rq.augment, o.width, o.height,
                               rq.mirrored)
          : ReadVecFile(rq.vec, o.width, o.height);
  std::vector<cv::Mat> backgrounds = ReadBackgroundList(rq.bg, o.width, o.height);
  if (mirrored) {
    std::vector<cv::Mat> more = ReadBackgroundList(mirrored_bg, o.width, o.height, true);
    for (cv::Mat& m : more) backgrounds.push_back(std::move(m));
  }
  std::vector<std::vector<NegativeSource::Excluded>> exclusions;
  if (rq.negatives_from_positives) {
    if (rq.render.dataset.empty())
      throw std::runtime_error("negatives from positive images need a dataset (--data), not --vec");
    std::vector<cv::Mat> shown;
    std::vector<std::vector<NegativeSource::Excluded>> boxes;
    PositiveImageNegatives(rq.render.dataset, rq.render.cls, &shown, &boxes, rq.part_negatives_iou);
    if (mirrored) {
      PositiveImageNegatives(rq.mirrored.dir, rq.mirrored.cls, &shown, &boxes,
                             rq.part_negatives_iou, true);
    }
    // Interleaved (background 0, positive image 0, background 1, ...), so that every
    // stage's mining, the first ones' included, meets both kinds.
    std::vector<cv::Mat> merged;
    for (size_t i = 0; i < std::max(backgrounds.size(), shown.size()); ++i) {
      if (i < backgrounds.size()) {
        merged.push_back(std::move(backgrounds[i]));
        exclusions.emplace_back();
      }
      if (i < shown.size()) {
        merged.push_back(std::move(shown[i]));
        exclusions.push_back(std::move(boxes[i]));
      }
    }
    backgrounds = std::move(merged);
  }
  NegativeSource negatives(std::move(backgrounds), o.width, o.height);
  if (rq.negatives_from_positives) negatives.SetExclusions(std::move(exclusions));
  const bool lbp = o.type == sensor::CascadeFeatureType::kLbp;
  std::shared_ptr<LazyRenderer> renderer;
  if (rq.render.enabled) {
    if (rq.render.dataset.empty())
      throw std::runtime_error("rendered negatives need a dataset (--data), not --vec/--bg");
    // Checked now, so that a bad dataset fails before training rather than at the stage
    // whose backgrounds run out.
    if (!fs::is_regular_file(rq.render.dataset / "job.json")) {
      throw std::runtime_error((rq.render.dataset / "job.json").string() +
                               ": missing, so negatives cannot be rendered (give "
                               "--no-render-negatives to mine the backgrounds only)");
    }
    renderer = std::make_shared<LazyRenderer>(rq);
    negatives.SetRenderer([renderer](long k) { return (*renderer)(k); });
  }

  // The run folder: its options must be these; finished stages are resumed. Only the
  // number of stages may change: more extends a finished cascade (its stages are kept as
  // they are), fewer cuts it.
  const ordered_json params = ParamsJson(rq);
  const fs::path params_file = rq.out / "params.json";
  RemoveStaleTemporaries(rq.out, /*recursive=*/false);  // what a killed run left
  if (fs::exists(params_file)) {
    const nlohmann::json old = nlohmann::json::parse(ReadFileBytes(params_file), nullptr, false);
    if (old.is_discarded()) throw std::runtime_error(params_file.string() + ": not JSON");
    for (const auto& [key, value] : params.items()) {
      if (key == "num_stages") continue;
      if (!old.contains(key) || old.at(key) != nlohmann::json(value)) {
        throw std::runtime_error(
            params_file.string() + ": this run folder was started with other options (" + key +
            " " + (old.contains(key) ? old.at(key).dump() : "unset") + ", now " +
            nlohmann::json(value).dump() + "); use another --out or the same options");
      }
    }
    if (!old.contains("num_stages") ||
        old.at("num_stages") != nlohmann::json(params.at("num_stages"))) {
      if (progress)
        std::fprintf(progress, "%s: number of stages changed to %d\n", params_file.c_str(),
                     o.num_stages);
      WriteFileAtomic(params_file, params.dump(1) + "\n");
    }
  } else {
    WriteFileAtomic(params_file, params.dump(1) + "\n");
  }
  std::vector<sensor::CascadeStage> done;
  long sweep = 0;
  while (fs::exists(StageFile(rq.out, done.size())) &&
         static_cast<int>(done.size()) < o.num_stages) {
    done.push_back(ParseStage(StageFile(rq.out, done.size()), lbp, &sweep));
  }
  if (!done.empty()) {
    // The stages read back must form a valid cascade over this run's feature pool.
    sensor::CascadeModel check =
        GenerateFeaturePool(o.type, o.width, o.height, o.mode, o.symmetric);
    check.stages = done;
    try {
      check.Validate(rq.out.string());
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string(e.what()) + " (cannot resume from this run folder)");
    }
  }
  negatives.Seek(sweep);
  if (progress && !done.empty())
    std::fprintf(progress, "resuming after %zu finished stages\n", done.size());

  // How many positives the stages may need: each stage may reject up to 1 − min_hit_rate
  // of the positives it is trained on, and those are replaced from the pool.
  const long need =
      std::lround(o.num_pos * (1.0 + (o.num_stages - 1) * (1.0 - o.stage.min_hit_rate)));
  if (progress) {
    std::fprintf(progress,
                 "positives: %zu in the pool; %d stages of %d may need up to %ld "
                 "(num_pos * (1 + (stages - 1) * (1 - min_hit_rate)))\n",
                 positives.size(), o.num_stages, o.num_pos, need);
  }
  std::unique_ptr<ProgressBar> bar;
  int bar_stage = -1;
  long frames_before = negatives.frames_used();
  CascadeTrainResult r = TrainCascade(
      positives, negatives, o,
      [&](const CascadeTrainResult& so_far) {
        const StageReport& s = so_far.stages.back();
        WriteFileAtomic(
            StageFile(rq.out, s.index),
            StageJson(so_far.model.stages.back(), lbp, negatives.position()).dump(1) + "\n");
        WriteFileAtomic(rq.out / "cascade.xml", sensor::CascadeToXml(so_far.model));
        if (bar) bar->Finish();
        bar.reset();
        if (!progress) return;
        const StageResult& sr = s.result;
        const long frames = negatives.frames_used() - frames_before;
        frames_before = negatives.frames_used();
        std::fprintf(
            progress,
            "stage %2d: %3zu trees  hit %.4f  false alarm %.4f  acceptance %.3e (%ld windows, "
            "%ld rendered frames)  mining %.1f s (%.2f M windows/s)  features %.1f s (%.0f M "
            "evals/s)  boosting %.1f s  peak %.0f MB\n",
            s.index, sr.stage.trees.size(), sr.hit_rate, sr.false_alarm, s.acceptance_ratio,
            s.windows_scanned, frames, s.seconds_mining,
            s.seconds_mining > 0 ? s.windows_scanned / s.seconds_mining / 1e6 : 0,
            sr.seconds_features,
            sr.seconds_features > 0 ? sr.feature_evaluations / sr.seconds_features / 1e6 : 0,
            sr.seconds_boosting, PeakMemoryMb());
        std::fflush(progress);
      },
      done,
      [&](int stage, long /*scanned*/, int found) {
        if (!progress) return;
        if (stage != bar_stage) {
          bar = std::make_unique<ProgressBar>(o.num_neg, 0, progress,
                                              ProgressStyle{"negatives", "neg/s", 0, 24});
          bar_stage = stage;
        }
        bar->Update(found);
      });
  if (bar) bar->Finish();
  if (r.stop == CascadeTrainResult::Stop::kTooFewPositives) {
    r.stop_reason += " (these stages may need up to " + std::to_string(need) + " positives)";
  }
  if (progress) std::fprintf(progress, "peak memory %.0f MB\n", PeakMemoryMb());
  if (!r.model.stages.empty())
    WriteFileAtomic(rq.out / "cascade.xml", sensor::CascadeToXml(r.model));
  return r;
}

}  // namespace mjr::training
