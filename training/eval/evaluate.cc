#include "training/eval/evaluate.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include "sensor/cascade.h"
#include "sensor/corruption.h"
#include "training/dataset/classes.h"
#include "training/dataset/image_record.h"
#include "training/dataset/training_box.h"

namespace mjr::training {

namespace fs = std::filesystem;

EvalCascade EvalCascade::Parse(const std::string& spec) {
  EvalCascade c;
  c.spec = spec;
  std::string file = spec;
  const std::string suffix = ":mirror";
  if (file.size() > suffix.size() && file.compare(file.size() - suffix.size(), suffix.size(),
                                                  suffix) == 0) {
    c.mirror = true;
    file.resize(file.size() - suffix.size());
  }
  c.file = file;
  if (!fs::is_regular_file(c.file))
    throw std::invalid_argument("--cascade " + spec + ": no such file '" + file + "'");
  c.name = c.file.stem().string() + (c.mirror ? "_mirror" : "");
  return c;
}

std::vector<ImageResult> LoadTruth(const fs::path& data, const std::string& cls,
                                   std::vector<std::string>* image_files, int max_images) {
  if (max_images < 0)
    throw std::invalid_argument("--images " + std::to_string(max_images) + " must be >= 0");
  if (ClassIndex(cls) < 0)
    throw std::runtime_error("unknown class '" + cls + "' (known: " + ClassNames() + ")");
  const ClassSpec& spec = ClassTable()[ClassIndex(cls)];
  const std::vector<fs::path> files = RecordFiles(data);
  std::vector<ImageResult> out;
  std::vector<std::string> classes_seen;
  image_files->clear();
  for (const fs::path& f : files) {
    const ImageRecord r = ReadImageRecord(f);
    if (std::find(classes_seen.begin(), classes_seen.end(), r.cls) == classes_seen.end())
      classes_seen.push_back(r.cls);
    if (r.cls != cls) continue;
    ImageResult im;
    im.world = r.world;
    im.lighting = r.lighting.empty() ? "unknown" : r.lighting;
    for (const SampleRecord& s : r.samples) {
      if (s.cls != cls) continue;
      TruthBox t;
      // A cascade answers with boxes of its window's aspect, so a counted object is matched
      // by its fixed-aspect training box (the box its training crops were cut with), as
      // the Caltech pedestrian benchmark standardises its boxes' aspect; a wide plant's
      // tight box is not a failure of a 3:4 detector. An ignore box is put in the same
      // convention (the class's training box around its tight box), so that a detection of
      // a wide plant too occluded to count is ignored as a tall one's is; it stays tight
      // where that box would not fit the image.
      PixelBox b = s.training_bbox;
      if (s.ignore) {
        const auto fit =
            FitTrainingBox(s.bbox, spec.aspect_w, spec.aspect_h, r.width, r.height, spec.fit);
        b = fit ? *fit : s.bbox;
      }
      t.box = cv::Rect(b.x, b.y, b.w, b.h);
      t.kind = s.ignore ? TruthBox::kIgnore : TruthBox::kCounted;
      t.distance_m = s.distance_m;
      im.truth.push_back(t);
    }
    out.push_back(std::move(im));
    image_files->push_back((data / "images" / r.image).string());
  }
  if (out.empty()) {
    std::string seen;
    for (const std::string& c : classes_seen) seen += (seen.empty() ? "" : ", ") + c;
    throw std::runtime_error(data.string() + ": no image made for class '" + cls + "' (" +
                             (files.empty() ? std::string("the dataset is empty")
                                            : "it has " + seen) +
                             ")");
  }
  const size_t total = out.size();
  const size_t n = static_cast<size_t>(max_images);
  if (n > 0 && n < total) {
    std::vector<ImageResult> kept;
    std::vector<std::string> kept_files;
    for (size_t k = 0; k < n; ++k) {
      const size_t i = k * total / n;
      kept.push_back(std::move(out[i]));
      kept_files.push_back(std::move((*image_files)[i]));
    }
    out = std::move(kept);
    *image_files = std::move(kept_files);
  }
  return out;
}

namespace {

std::vector<ScoredBox> ToScored(const std::vector<sensor::Detection>& dets, bool mirror,
                                int width) {
  std::vector<ScoredBox> out;
  out.reserve(dets.size());
  for (const sensor::Detection& d : dets) {
    cv::Rect b = d.box;
    if (mirror) b.x = width - b.x - b.width;
    out.push_back({b, d.score});
  }
  return out;
}

cv::Mat Crop(const cv::Mat& bgr, const cv::Rect& box, const cv::Scalar& colour) {
  // The box with half its size of context around it, the box drawn.
  const int mx = box.width / 2, my = box.height / 2;
  const cv::Rect wide =
      cv::Rect(box.x - mx, box.y - my, box.width + 2 * mx, box.height + 2 * my) &
      cv::Rect(0, 0, bgr.cols, bgr.rows);
  cv::Mat crop = bgr(wide).clone();
  cv::rectangle(crop, box - wide.tl(), colour, 1);
  return crop;
}

}  // namespace

std::vector<EvalResult> Evaluate(const EvalRequest& rq,
                                 const std::function<void(int, int, int)>& progress) {
  rq.detect.Validate();
  if (rq.cascades.empty()) throw std::invalid_argument("eval: give at least one --cascade");
  std::vector<std::string> files;
  const std::vector<ImageResult> truth = LoadTruth(rq.data, rq.cls, &files, rq.max_images);
  // Read every image once (grey for detection; colour only for the contact sheet later).
  std::vector<cv::Mat> grey(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    grey[i] = cv::imread(files[i], cv::IMREAD_GRAYSCALE);
    if (grey[i].empty()) throw std::runtime_error(files[i] + ": cannot read the image");
  }
  rq.skin.Validate();
  const bool skin = rq.skin.AppliesTo(rq.cls);
  // With the skin check: each image in colour and its window mask, made once for every
  // cascade (mirrored cascades make theirs from the mirrored candidates).
  std::vector<cv::Mat> rgb(skin ? files.size() : 0);
  std::vector<sensor::WindowMask> masks(rgb.size());
  for (size_t i = 0; i < rgb.size(); ++i) {
    rgb[i] = cv::imread(files[i], cv::IMREAD_COLOR);
    if (rgb[i].empty()) throw std::runtime_error(files[i] + ": cannot read the image");
    cv::cvtColor(rgb[i], rgb[i], cv::COLOR_BGR2RGB);
    masks[i] = rq.skin.Prefilter(rgb[i]);
  }

  std::vector<EvalResult> results;
  for (size_t c = 0; c < rq.cascades.size(); ++c) {
    const EvalCascade& spec = rq.cascades[c];
    const sensor::CascadeModel model = sensor::LoadCascade(spec.file);
    const sensor::CascadeDetector detector(model);
    const int stages = static_cast<int>(model.stages.size());
    std::vector<ImageResult> full = truth;
    // The ROC by cascade depth, at the level of windows (before grouping, whose merging of
    // ever more windows would make a curve by k zig-zag): with the first k stages, a counted
    // box is found when an accepted window overlaps it with IoU >= min_iou, and a window
    // overlapping no counted or ignore box is a false one. Accepted windows of k + 1 stages
    // are a subset of those of k, so recall and false windows never rise with k.
    std::vector<std::vector<long>> roc_found(rq.roc ? stages : 0,
                                             std::vector<long>(grey.size(), 0));
    std::vector<std::vector<long>> roc_false = roc_found, roc_windows = roc_found;
    sensor::DetectOptions raw = rq.detect;
    raw.min_neighbors = 0;
    // Images in parallel (OpenCV then runs each detection's own rows serially), each into
    // its own slot: the result does not depend on the thread count.
    std::atomic<int> done{0};
    std::mutex progress_mutex;
    cv::parallel_for_(cv::Range(0, static_cast<int>(grey.size())), [&](const cv::Range& range) {
      for (int i = range.start; i < range.end; ++i) {
        cv::Mat image = grey[i];
        if (spec.mirror) cv::flip(grey[i], image, 1);
        // The skin check as the vision sensor runs it: its prefilter on the windows, then
        // the check on each detection (sensor/skin.h).
        sensor::WindowMask mirrored;
        if (skin && spec.mirror) {
          cv::Mat flipped;
          cv::flip(rgb[i], flipped, 1);
          mirrored = rq.skin.Prefilter(flipped);
        }
        const sensor::WindowMask* mask = !skin ? nullptr : spec.mirror ? &mirrored : &masks[i];
        full[i].dets = ToScored(detector.DetectScored(image, rq.detect, nullptr, mask),
                                spec.mirror, image.cols);
        if (skin) {
          std::erase_if(full[i].dets, [&](const ScoredBox& d) {
            return !rq.skin.Passes(rgb[i], rq.cls, d.box);
          });
        }
        if (rq.roc) {
          const std::vector<std::vector<sensor::Detection>> windows =
              detector.DetectByStages(image, raw);
          const std::vector<TruthBox>& t = truth[i].truth;
          for (int k = 0; k < stages; ++k) {
            std::vector<char> hit(t.size(), 0);
            for (const ScoredBox& w : ToScored(windows[k], spec.mirror, image.cols)) {
              bool on_truth = false;
              for (size_t b = 0; b < t.size(); ++b) {
                if (t[b].kind == TruthBox::kPainted || IoU(w.box, t[b].box) < rq.min_iou)
                  continue;
                on_truth = true;
                if (t[b].kind == TruthBox::kCounted) hit[b] = 1;
              }
              roc_false[k][i] += !on_truth;
              ++roc_windows[k][i];
            }
            for (size_t b = 0; b < t.size(); ++b) roc_found[k][i] += hit[b];
          }
        }
        const int n = ++done;
        if (progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          progress(static_cast<int>(c), n, static_cast<int>(grey.size()));
        }
      }
    });
    EvalResult r;
    CascadeReport& rep = r.report;
    rep.name = spec.name;
    rep.path = spec.spec;
    rep.cls = rq.cls;
    rep.detect = rq.detect;
    rep.skin_gate = skin ? rq.skin.min_share : 0;
    for (ImageResult& im : full) im.match = MatchImage(im.truth, im.dets, rq.min_iou);
    rep.summary = Summarise(full);
    for (int k = 0; k < (rq.roc ? stages : 0); ++k) {
      long found = 0, fp = 0, windows = 0;
      for (size_t i = 0; i < grey.size(); ++i) {
        found += roc_found[k][i];
        fp += roc_false[k][i];
        windows += roc_windows[k][i];
      }
      const Summary& s = rep.summary;
      rep.roc.push_back({k + 1, s.positives ? double(found) / s.positives : 0,
                         double(fp) / static_cast<double>(grey.size()),
                         windows ? double(fp) / windows : 0});
    }
    // Detection time of the whole cascade alone, one image at a time (the ROC scan does
    // more work): a second pass.
    const auto t0 = std::chrono::steady_clock::now();
    for (const cv::Mat& g : grey) {
      cv::Mat image = g;
      if (spec.mirror) cv::flip(g, image, 1);
      detector.DetectScored(image, rq.detect);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rep.ms_per_image = 1000 * seconds / static_cast<double>(grey.size());
    rep.by_distance = RecallByValue(full, {0, 1, 2, 3, 4, 5, 7, 10, 1e9},
                                    [](const TruthBox& t) { return t.distance_m; }, "m");
    rep.by_size = RecallByValue(full, {0, 20, 30, 45, 70, 100, 150, 300, 1e9},
                                [](const TruthBox& t) { return double(t.box.height); }, "px");
    rep.by_world = RecallByTag(full, [](const ImageResult& im) { return im.world; });
    rep.by_lighting = RecallByTag(full, [](const ImageResult& im) { return im.lighting; });

    // Contact sheet: the largest counted boxes missed, then the highest-scored false
    // detections.
    struct Pick {
      size_t image;
      cv::Rect box;
      double key;
      std::string caption;
    };
    std::vector<Pick> misses, falses;
    char text[96];
    for (size_t i = 0; i < full.size(); ++i) {
      const ImageResult& im = full[i];
      for (size_t t = 0; t < im.truth.size(); ++t) {
        if (im.truth[t].kind != TruthBox::kCounted || im.match.matched_by[t] >= 0) continue;
        std::snprintf(text, sizeof text, "miss %s %.1fm %dpx", im.world.c_str(),
                      im.truth[t].distance_m, im.truth[t].box.height);
        misses.push_back({i, im.truth[t].box, double(im.truth[t].box.area()), text});
      }
      for (size_t d = 0; d < im.dets.size(); ++d) {
        if (im.match.outcome[d] != Outcome::kFalse) continue;
        std::snprintf(text, sizeof text, "false %s s=%.2f", im.world.c_str(), im.dets[d].score);
        falses.push_back({i, im.dets[d].box, im.dets[d].score, text});
      }
    }
    auto by_key = [](const Pick& a, const Pick& b) {
      return a.key != b.key ? a.key > b.key : a.image < b.image;
    };
    std::stable_sort(misses.begin(), misses.end(), by_key);
    std::stable_sort(falses.begin(), falses.end(), by_key);
    const size_t half = static_cast<size_t>(std::max(rq.sheet_tiles, 0) / 2);
    misses.resize(std::min(misses.size(), half));
    falses.resize(std::min(falses.size(), half));
    std::vector<Tile> tiles;
    for (const auto* list : {&misses, &falses}) {
      for (const Pick& p : *list) {
        const cv::Mat bgr = cv::imread(files[p.image], cv::IMREAD_COLOR);
        const cv::Scalar colour =
            list == &misses ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 0, 255);
        tiles.push_back({Crop(bgr, p.box, colour), p.caption + " " +
                                                        fs::path(files[p.image]).filename().string()});
      }
    }
    if (!tiles.empty()) r.contact_sheet = ContactSheet(tiles, 6, 160);
    results.push_back(std::move(r));
  }
  return results;
}

std::string SummaryTable(const std::vector<EvalResult>& results) {
  std::string out =
      "| cascade | images | positives | recall % | false % | FPPI | precision | AP50 | ms/image |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  char line[320];
  for (const EvalResult& r : results) {
    const Summary& s = r.report.summary;
    std::snprintf(line, sizeof line,
                  "| %s | %ld | %ld | %.1f | %.1f | %.3f | %.3f | %.3f | %.1f |\n",
                  r.report.name.c_str(), s.images, s.positives, 100 * s.recall,
                  100 * s.false_share, s.fppi, s.precision, s.ap50, r.report.ms_per_image);
    out += line;
  }
  return out;
}

std::pair<double, double> PerformanceUnderCorruption(const std::vector<RobustnessCell>& cells,
                                                     double clean_ap50) {
  if (cells.empty()) return {0.0, 0.0};
  double sum = 0;
  for (const RobustnessCell& c : cells) sum += c.summary.ap50;
  const double mpc = sum / static_cast<double>(cells.size());
  return {mpc, clean_ap50 > 0 ? mpc / clean_ap50 : 0.0};
}

const std::vector<std::string>& BenchmarkCorruptions() {
  static const std::vector<std::string> names = {
      "gaussian_noise", "shot_noise", "impulse_noise", "defocus_blur", "motion_blur",
      "jpeg",           "contrast",   "brightness",    "pixelate",     "fog"};
  return names;
}

void CheckRobustnessRequest(const RobustnessRequest& rq) {
  if (rq.corruptions.empty()) throw std::invalid_argument("eval: no corruption to score");
  for (const std::string& c : rq.corruptions) {
    if (sensor::FindCorruption(c).needs_depth) {
      throw std::invalid_argument("eval: corruption '" + c +
                                  "' needs the depth image, which a dataset does not hold");
    }
  }
  for (int s : rq.severities) {
    if (s < 1 || s > sensor::kMaxSeverity) {
      throw std::invalid_argument("eval: severity " + std::to_string(s) + " outside 1..5");
    }
  }
}

std::vector<RobustnessReport> EvaluateRobustness(const RobustnessRequest& rq,
                                                 const std::function<void(long, long)>& progress) {
  const EvalRequest& e = rq.eval;
  e.detect.Validate();
  if (e.cascades.empty()) throw std::invalid_argument("eval: give at least one --cascade");
  CheckRobustnessRequest(rq);
  std::vector<std::string> files;
  const std::vector<ImageResult> truth = LoadTruth(e.data, e.cls, &files, e.max_images);
  std::vector<cv::Mat> bgr(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    bgr[i] = cv::imread(files[i], cv::IMREAD_COLOR);
    if (bgr[i].empty()) throw std::runtime_error(files[i] + ": cannot read the image");
  }
  e.skin.Validate();
  const bool skin = e.skin.AppliesTo(e.cls);
  // Jobs: the clean images, then each corruption at each severity.
  std::vector<std::pair<std::string, int>> jobs = {{"clean", 0}};
  for (const std::string& c : rq.corruptions)
    for (int s : rq.severities) jobs.emplace_back(c, s);
  const long total = static_cast<long>(jobs.size() * e.cascades.size() * files.size());
  std::atomic<long> done{0};
  std::mutex progress_mutex;
  std::vector<RobustnessReport> out;
  for (const EvalCascade& spec : e.cascades) {
    const sensor::CascadeModel model = sensor::LoadCascade(spec.file);
    const sensor::CascadeDetector detector(model);
    RobustnessReport rep;
    rep.cascade = spec.name;
    rep.cls = e.cls;
    for (const auto& job : jobs) {
      // Named copies, not structured bindings: lambdas capture these (clang 14 cannot
      // capture a binding).
      const std::string& name = job.first;
      const int severity = job.second;
      std::vector<ImageResult> results = truth;
      cv::parallel_for_(cv::Range(0, static_cast<int>(files.size())), [&](const cv::Range& range) {
        for (int i = range.start; i < range.end; ++i) {
          cv::Mat image = bgr[i];
          if (severity > 0) {
            Rng rng = Rng::Derive(rq.seed, "eval/" + name + "/" + std::to_string(severity),
                                  static_cast<uint64_t>(i));
            image = sensor::Corrupt(name, image, severity, rng);
          }
          if (spec.mirror) cv::flip(image, image, 1);
          cv::Mat grey, rgb;
          cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
          sensor::WindowMask mask;
          if (skin) {
            cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
            mask = e.skin.Prefilter(rgb);
          }
          std::vector<sensor::Detection> dets =
              detector.DetectScored(grey, e.detect, nullptr, skin ? &mask : nullptr);
          if (skin) {
            std::erase_if(dets, [&](const sensor::Detection& d) {
              return !e.skin.Passes(rgb, e.cls, d.box);
            });
          }
          results[i].dets = ToScored(dets, spec.mirror, grey.cols);
          results[i].match = MatchImage(results[i].truth, results[i].dets, e.min_iou);
          const long n = ++done;
          if (progress) {
            std::lock_guard<std::mutex> lock(progress_mutex);
            progress(n, total);
          }
        }
      });
      const Summary s = Summarise(results);
      if (severity == 0) {
        rep.clean = s;
      } else {
        rep.cells.push_back({name, severity, s});
      }
    }
    std::tie(rep.mpc, rep.rpc) = PerformanceUnderCorruption(rep.cells, rep.clean.ap50);
    out.push_back(std::move(rep));
  }
  return out;
}

}  // namespace mjr::training
