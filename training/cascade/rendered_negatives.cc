#include "training/cascade/rendered_negatives.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <climits>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "common/file_io.h"
#include "common/random.h"
#include "training/dataset/classes.h"
#include "training/dataset/dataset_config.h"
#include "training/dataset/image_maker.h"
#include "training/dataset/job_plan.h"
#include "training/dataset/scene_source.h"

namespace mjr::training {

namespace fs = std::filesystem;

void RenderedNegativesOptions::Validate() const {
  const bool keep_size = width == 0 && height == 0;
  if (!keep_size && (width < 16 || width > 4096 || height < 16 || height > 4096)) {
    throw std::invalid_argument("rendered negatives: frame size " + std::to_string(width) + "x" +
                                std::to_string(height) +
                                " must be 0x0 (the dataset's) or in 16..4096 on both sides");
  }
  if (frames_per_scene < 0) {
    throw std::invalid_argument(
        "rendered negatives: frames_per_scene must be >= 0 (0 = the "
        "dataset's images_per_scene), got " +
        std::to_string(frames_per_scene));
  }
}

struct RenderedNegatives::Impl {
  DatasetConfig cfg;  // the dataset's, at the frame size; the makers keep a reference
  int class_index = -1;
  uint64_t run_seed = 0;
  int frames_per_scene = 1;
  std::unique_ptr<SceneSource> source;
  // The scene of the last batch used and its maker (which points into it, so it goes
  // first). Caching them is only a speed-up: an image of the generator depends on the
  // scene and its job alone, never on what the maker made before.
  int batch = -1;
  std::optional<SceneInstance> scene;
  std::unique_ptr<ImageMaker> maker;
};

namespace {

// The MJCF files of the dataset's worlds. job.json keeps each name as the configuration
// wrote it, so a relative one only resolves against the configuration's folder.
std::map<std::string, fs::path> ResolveWorldFiles(const DatasetConfig& cfg,
                                                  const fs::path& job_json,
                                                  const fs::path& world_dir) {
  std::map<std::string, fs::path> files;
  for (const std::string& w : cfg.worlds) {
    const fs::path p(w);
    if (p.extension() != ".xml") continue;
    if (p.is_relative() && world_dir.empty()) {
      throw std::runtime_error(job_json.string() + ": world '" + w +
                               "' is an MJCF file relative to the folder of the configuration "
                               "the dataset was generated from, which the dataset does not "
                               "record; give that folder as RenderedNegativesOptions::world_dir");
    }
    const fs::path file = p.is_absolute() ? p : world_dir / p;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      throw std::runtime_error(job_json.string() + ": world '" + w + "': MJCF file not found: '" +
                               file.string() + "'");
    }
    files[w] = fs::absolute(file).lexically_normal();
  }
  return files;
}

std::string DatasetClassNames(const DatasetConfig& cfg) {
  std::string s;
  for (const ClassCounts& c : cfg.classes) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

}  // namespace

RenderedNegatives::RenderedNegatives(const fs::path& dataset_dir, const std::string& cls,
                                     uint64_t seed, const RenderedNegativesOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.Validate();
  // The configuration and seed of the run, as generate recorded them.
  const fs::path job_json = dataset_dir / "job.json";
  std::error_code ec;
  if (!fs::is_regular_file(job_json, ec)) {
    throw std::runtime_error(job_json.string() +
                             ": not found; not a dataset folder written by mjrescue generate");
  }
  nlohmann::json jj;
  try {
    jj = nlohmann::json::parse(ReadFileBytes(job_json));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(job_json.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!jj.is_object() || !jj.contains("config") || !jj.contains("seed") ||
      !jj["seed"].is_number_unsigned()) {
    throw std::runtime_error(job_json.string() + ": expected an object with 'seed' and 'config'");
  }
  Impl& s = *impl_;
  s.cfg = DatasetConfig::FromJson(jj["config"], job_json.string());
  const uint64_t dataset_seed = jj["seed"].get<uint64_t>();

  // The class: only a configured class is labelled, so only its absence can be proved.
  s.class_index = ClassIndex(cls);
  if (s.class_index < 0) {
    throw std::runtime_error("rendered negatives: unknown class '" + cls +
                             "' (known: " + ClassNames() + ")");
  }
  bool configured = false;
  for (const ClassCounts& c : s.cfg.classes) configured |= c.name == cls;
  if (!configured) {
    throw std::runtime_error("rendered negatives: class '" + cls + "' is not a class of " +
                             job_json.string() + " (its classes: " + DatasetClassNames(s.cfg) +
                             ")");
  }

  if (options.width > 0) {
    s.cfg.width = options.width;
    s.cfg.height = options.height;
  }
  s.cfg.Validate();
  s.frames_per_scene =
      options.frames_per_scene > 0 ? options.frames_per_scene : s.cfg.viewpoint.images_per_scene;
  s.source = MakeSceneSource(ResolveWorldFiles(s.cfg, job_json, options.world_dir));
  for (const std::string& w : s.cfg.worlds) s.source->Check(w);
  // A run seed of its own: the dataset's scenes and images draw from streams under
  // dataset_seed itself, these from streams under a seed hashed from it, the class and
  // `seed`, so no frame repeats a dataset image (nor another class's or seed's frames).
  s.run_seed = Rng::Derive(dataset_seed, "rendered_negatives/" + cls, seed).NextU64();
}

RenderedNegatives::~RenderedNegatives() = default;

cv::Size RenderedNegatives::frame_size() const { return {impl_->cfg.width, impl_->cfg.height}; }

cv::Mat RenderedNegatives::Frame(long k, RenderedNegativeView* view) {
  if (k < 0 || k > INT_MAX) {
    throw std::out_of_range("rendered negatives: frame number " + std::to_string(k) +
                            " is outside 0.." + std::to_string(INT_MAX));
  }
  Impl& s = *impl_;
  // Frame k is job k of a plan that has only negatives of this class, so that
  // MakeImageWithFallback (the generator's path, fallback scenes included) makes it.
  Job job;
  job.index = static_cast<int>(k);
  job.class_index = s.class_index;
  job.positive = false;
  job.batch = job.index / s.frames_per_scene;
  job.world = s.cfg.worlds[static_cast<size_t>(job.batch) % s.cfg.worlds.size()];
  if (job.batch != s.batch) {
    // Forget the old scene first, so that a failed build leaves no stale one behind.
    s.maker.reset();
    s.scene.reset();
    s.batch = -1;
    s.scene = s.source->Build(job.world, SceneSeed(s.run_seed, job.batch));
    s.maker = std::make_unique<ImageMaker>(s.cfg, &*s.scene, s.run_seed);
    s.batch = job.batch;
  }
  const ImageMaker::Made made = MakeImageWithFallback(s.cfg, *s.source, s.run_seed, job, *s.maker);
  if (view) {
    view->world = made.record.world;
    view->scene_seed = made.record.scene_seed;
    view->camera = CameraSpec();
    view->camera.p_WC = made.record.p_WC;
    view->camera.yaw_deg = made.record.yaw_deg;
    view->camera.pitch_deg = made.record.pitch_deg;
    view->camera.fovy_deg = made.record.fovy_deg;
    view->attempts = made.record.attempts;
  }
  cv::Mat grey;
  cv::cvtColor(made.bgr, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

}  // namespace mjr::training
