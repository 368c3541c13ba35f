#include "training/cascade/cascade_trainer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace mjr::training {
namespace {

using Clock = std::chrono::steady_clock;

// A cascade that accepts every window σ > 10 (before the first stage).
sensor::CascadeModel AcceptAll(int width, int height,
                               const std::vector<sensor::HaarFeature>& pool) {
  sensor::CascadeModel m;
  m.width = width;
  m.height = height;
  m.haar = {pool.front()};
  m.stages.push_back({-1e9, {{{{0, -1, 0, 0, {}}}, {0, 0}}}});
  return m;
}

}  // namespace

NegativeSource::NegativeSource(std::vector<cv::Mat> images, int width, int height)
    : images_(std::move(images)), width_(width), height_(height) {
  for (size_t i = 0; i < images_.size(); ++i) {
    const cv::Mat& m = images_[i];
    if (m.type() != CV_8UC1 || m.cols < width || m.rows < height) {
      throw std::invalid_argument("background " + std::to_string(i) +
                                  " is not a grey image of at least " + std::to_string(width) +
                                  "x" + std::to_string(height));
    }
  }
}

std::vector<cv::Mat> NegativeSource::AcceptedIn(const sensor::CascadeEvaluator& cascade, size_t i,
                                                int p, long* scanned) const {
  const cv::Mat& img = images_[i];
  const int ox = p % (width_ / 2), oy = p / (width_ / 2);
  std::vector<cv::Mat> out;
  const bool tilted = cascade.needs_tilted();
  // Scales from "the image is about one window" to full resolution.
  double scale = std::max(static_cast<double>(width_ + ox) / img.cols,
                          static_cast<double>(height_ + oy) / img.rows);
  for (;; scale *= std::sqrt(2.0)) {
    const double s = std::min(scale, 1.0);
    cv::Mat scaled;
    cv::resize(img, scaled,
               cv::Size(std::max(width_ + ox, static_cast<int>(std::lround(img.cols * s))),
                        std::max(height_ + oy, static_cast<int>(std::lround(img.rows * s)))),
               0, 0, cv::INTER_LINEAR);
    const sensor::IntegralImages ii = sensor::IntegralImages::Of(scaled, tilted);
    for (int y = oy; y + height_ <= scaled.rows; y += std::max(1, height_ / 2)) {
      for (int x = ox; x + width_ <= scaled.cols; x += std::max(1, width_ / 2)) {
        ++*scanned;
        if (cascade.Accepts(ii, x, y))
          out.push_back(scaled(cv::Rect(x, y, width_, height_)).clone());
      }
    }
    if (s >= 1.0) break;
  }
  return out;
}

void NegativeSource::Seek(std::pair<int, size_t> position) {
  if (position.first < 0 || position.first > passes() ||
      position.second >= std::max<size_t>(1, images_.size())) {
    throw std::invalid_argument("negative sweep position " + std::to_string(position.first) + "/" +
                                std::to_string(position.second) +
                                " is outside this background set");
  }
  pass_ = position.first;
  next_ = position.second;
}

long NegativeSource::Mine(const sensor::CascadeEvaluator& cascade, int n, int threads,
                          std::vector<cv::Mat>* out) {
  long scanned = 0;
  threads = std::max(1, threads);
  while (static_cast<int>(out->size()) < n && !exhausted()) {
    // The next `threads` images of this pass, in parallel; merged in sweep order.
    const size_t batch = std::min(static_cast<size_t>(threads), images_.size() - next_);
    std::vector<std::vector<cv::Mat>> found(batch);
    std::vector<long> counts(batch, 0);
    std::vector<std::thread> pool;
    for (size_t k = 0; k < batch; ++k) {
      pool.emplace_back([&, k] { found[k] = AcceptedIn(cascade, next_ + k, pass_, &counts[k]); });
    }
    for (std::thread& t : pool) t.join();
    for (size_t k = 0; k < batch; ++k) {
      scanned += counts[k];
      for (cv::Mat& m : found[k]) {
        if (static_cast<int>(out->size()) < n) out->push_back(std::move(m));
      }
    }
    next_ += batch;
    if (next_ >= images_.size()) {
      next_ = 0;
      ++pass_;
    }
  }
  return scanned;
}

CascadeTrainResult TrainCascade(const std::vector<cv::Mat>& positive_pool,
                                NegativeSource& negatives, const CascadeTrainOptions& o,
                                const std::function<void(const CascadeTrainResult&)>& on_stage,
                                const std::vector<sensor::CascadeStage>& done) {
  o.stage.Validate();
  if (o.num_pos < 1 || o.num_neg < 1 || o.num_stages < 1) {
    throw std::invalid_argument("num_pos, num_neg and num_stages must be >= 1");
  }
  const std::vector<sensor::HaarFeature> pool = GenerateHaarFeatures(o.width, o.height, o.mode);
  const int threads =
      o.stage.threads > 0 ? o.stage.threads : std::max(1u, std::thread::hardware_concurrency());
  CascadeTrainResult r;
  r.model.width = o.width;
  r.model.height = o.height;
  r.model.haar = pool;
  r.model.params.min_hit_rate = o.stage.min_hit_rate;
  r.model.params.max_false_alarm = o.stage.max_false_alarm;
  r.model.params.weight_trim_rate = o.stage.weight_trim_rate;
  r.model.params.max_weak_count = o.stage.max_weak_count;
  r.model.params.haar_mode = HaarModeName(o.mode);
  const double required_ratio = std::pow(o.stage.max_false_alarm, o.num_stages);
  r.model.stages = done;
  for (int s = static_cast<int>(done.size()); s < o.num_stages; ++s) {
    const sensor::CascadeEvaluator current(
        r.model.stages.empty() ? AcceptAll(o.width, o.height, pool) : r.model);
    // Positives still accepted, from the start of the pool each stage; the rejected ones
    // are skipped, so later stages reach further into the pool.
    std::vector<cv::Mat> pos;
    size_t consumed = 0;
    while (static_cast<int>(pos.size()) < o.num_pos && consumed < positive_pool.size()) {
      const cv::Mat& p = positive_pool[consumed++];
      if (current.Accepts(sensor::IntegralImages::Of(p, current.needs_tilted()), 0, 0))
        pos.push_back(p);
    }
    if (static_cast<int>(pos.size()) < o.num_pos) {
      r.stop = CascadeTrainResult::Stop::kTooFewPositives;
      r.stop_reason = "too few positives: stage " + std::to_string(s) + " needs " +
                      std::to_string(o.num_pos) + " the cascade still accepts, the pool of " +
                      std::to_string(positive_pool.size()) + " gave " + std::to_string(pos.size()) +
                      "; add positives or lower num_pos";
      return r;
    }
    const auto t0 = Clock::now();
    std::vector<cv::Mat> neg;
    StageReport rep;
    rep.index = s;
    rep.windows_scanned = negatives.Mine(current, o.num_neg, threads, &neg);
    rep.seconds_mining = std::chrono::duration<double>(Clock::now() - t0).count();
    rep.acceptance_ratio =
        rep.windows_scanned > 0 ? static_cast<double>(neg.size()) / rep.windows_scanned : 0;
    rep.positives_consumed = static_cast<int>(consumed);
    if (static_cast<int>(neg.size()) < o.num_neg) {
      r.stop = CascadeTrainResult::Stop::kNegativesExhausted;
      r.stop_reason = "negatives exhausted before stage " + std::to_string(s) + ": " +
                      std::to_string(neg.size()) + " of " + std::to_string(o.num_neg) +
                      " found in " + std::to_string(rep.windows_scanned) +
                      " windows; add background images (or render more negatives)";
      return r;
    }
    if (!r.model.stages.empty() && rep.acceptance_ratio <= required_ratio) {
      r.stop = CascadeTrainResult::Stop::kAcceptance;
      r.stop_reason = "acceptance ratio " + std::to_string(rep.acceptance_ratio) +
                      " reached max_false_alarm^stages = " + std::to_string(required_ratio);
      return r;
    }
    rep.result = TrainHaarStage(pool, o.width, o.height, pos, neg, o.stage);
    if (rep.result.stalled) {
      r.stop = CascadeTrainResult::Stop::kStalled;
      r.stop_reason =
          "stalled at stage " + std::to_string(s) + ": the false-alarm rate stayed at " +
          std::to_string(rep.result.false_alarm) + " for " + std::to_string(o.stage.stall_rounds) +
          " rounds; the negatives look like the positives (check that the backgrounds hold no " +
          "instance of the class)";
      return r;
    }
    r.model.stages.push_back(rep.result.stage);
    r.stages.push_back(rep);
    if (on_stage) on_stage(r);
  }
  r.stop_reason = "finished " + std::to_string(o.num_stages) + " stages";
  return r;
}

}  // namespace mjr::training
