#include "training/cascade/cascade_trainer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace mjr::training {
namespace {

using Clock = std::chrono::steady_clock;

// A cascade that accepts every window (for Haar, every window σ > 10: OpenCV's gate) before
// the first stage.
sensor::CascadeModel AcceptAll(const sensor::CascadeModel& pool) {
  sensor::CascadeModel m = pool;
  m.stages = {{-1e9, {{{{0, -1, 0, 0, {}}}, {0, 0}}}}};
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

void NegativeSource::SetExclusions(std::vector<std::vector<Excluded>> boxes) {
  if (boxes.size() != images_.size()) {
    throw std::invalid_argument("negative exclusions: " + std::to_string(boxes.size()) +
                                " lists of boxes for " + std::to_string(images_.size()) +
                                " background images");
  }
  for (const std::vector<Excluded>& list : boxes) {
    for (const Excluded& e : list) {
      if (!(e.min_iou >= 0 && e.min_iou <= 1))
        throw std::invalid_argument("negative exclusions: IoU " + std::to_string(e.min_iou) +
                                    " outside [0, 1]");
    }
  }
  exclusions_ = std::move(boxes);
}

void NegativeSource::Scan(const sensor::CascadeEvaluator& cascade, const cv::Mat& img, double phase,
                          bool full_resolution, const std::vector<Unit*>& slots,
                          const std::vector<Excluded>* exclude) const {
  const int step_x = std::max(1, width_ / 2), step_y = std::max(1, height_ / 2);
  const bool tilted = cascade.needs_tilted();
  // The offsets of each row class y mod step_y, in ascending x: one dense sweep of a level
  // visits every pass's windows in (y, x) order, reading the integrals row by row instead
  // of once per pass.
  std::vector<std::vector<std::pair<int, Unit*>>> row_slots(step_y);
  for (int p = 0; p < static_cast<int>(slots.size()); ++p) {
    if (slots[p]) row_slots[p / step_x].push_back({p % step_x, slots[p]});
  }
  // The same scales for every pass, so that one integral image serves all of them.
  const double first =
      std::max(static_cast<double>(width_) / img.cols, static_cast<double>(height_) / img.rows);
  cv::Mat scaled;
  for (double scale = first * phase;; scale *= std::sqrt(2.0)) {
    if (scale >= 1.0 && !full_resolution) break;
    const double s = std::min(scale, 1.0);
    const cv::Mat* level = &img;
    if (s < 1.0) {
      cv::resize(img, scaled,
                 cv::Size(std::max(width_, static_cast<int>(std::lround(img.cols * s))),
                          std::max(height_, static_cast<int>(std::lround(img.rows * s)))),
                 0, 0, cv::INTER_LINEAR_EXACT);
      level = &scaled;
    }
    const sensor::IntegralImages ii = sensor::IntegralImages::Of(*level, tilted);
    const sensor::WindowScanner scan(cascade, ii);
    // The excluded boxes on this level, [x0, x1) × [y0, y1): window (x, y) overlaps one when
    // x < x1, x + width > x0, and likewise in y. Each row keeps those its y overlaps, so
    // the windows of rows without any are not checked at all. A box with a minimum IoU
    // skips an overlapping window only when their intersection is at least min_iou times
    // their union.
    struct Span {
      double x0, x1, y0, y1, min_iou;
    };
    const double sx = static_cast<double>(level->cols) / img.cols;
    const double sy = static_cast<double>(level->rows) / img.rows;
    const double window_area = static_cast<double>(width_) * height_;
    std::vector<Span> spans, row_spans;
    if (exclude) {
      for (const Excluded& e : *exclude) {
        const cv::Rect& b = e.box;
        spans.push_back(
            {b.x * sx, (b.x + b.width) * sx, b.y * sy, (b.y + b.height) * sy, e.min_iou});
      }
    }
    for (int y = 0; y + height_ <= level->rows; ++y) {
      const std::vector<std::pair<int, Unit*>>& row = row_slots[y % step_y];
      if (row.empty()) continue;
      row_spans.clear();
      for (const Span& b : spans) {
        if (y < b.y1 && y + height_ > b.y0) row_spans.push_back(b);
      }
      auto excluded = [&](int x) {
        for (const Span& b : row_spans) {
          if (!(x < b.x1 && x + width_ > b.x0)) continue;
          if (b.min_iou <= 0) return true;
          const double inter = (std::min<double>(x + width_, b.x1) - std::max<double>(x, b.x0)) *
                               (std::min<double>(y + height_, b.y1) - std::max<double>(y, b.y0));
          const double uni = window_area + (b.x1 - b.x0) * (b.y1 - b.y0) - inter;
          if (inter >= b.min_iou * uni) return true;
        }
        return false;
      };
      for (int bx = 0; bx + row[0].first + width_ <= level->cols; bx += step_x) {
        for (const auto& [ox, unit] : row) {
          const int x = bx + ox;
          if (x + width_ > level->cols) break;
          if (!row_spans.empty() && excluded(x)) continue;
          ++unit->scanned;
          if (scan.Accepts(x, y)) {
            unit->accepted.push_back((*level)(cv::Rect(x, y, width_, height_)).clone());
            unit->accepted_at.push_back(unit->scanned);
          }
        }
      }
    }
    if (s >= 1.0) break;
  }
}

void NegativeSource::ScanFrame(const sensor::CascadeEvaluator& cascade, const cv::Mat& frame,
                               Unit* unit) const {
  const std::vector<Unit*> every_offset(passes(), unit);
  cv::Mat mirrored;
  cv::flip(frame, mirrored, 1);
  // View v: scale chain v / 2 (chain c starts 2^(c/8) above the first, so the four chains
  // together step by 2^(1/8)), of the frame (even v) or its mirror image (odd v). Only
  // chain 0 reaches full resolution; the others stop short of it, where their windows
  // would be chain 0's.
  for (int view = 0; view < kFrameViews; ++view) {
    const int chain = view / 2;
    Scan(cascade, view % 2 ? mirrored : frame, std::pow(2.0, chain / 8.0), chain == 0,
         every_offset);
  }
}

void NegativeSource::Seek(long position) {
  if (position < 0 || (!render_ && position > background_units())) {
    throw std::invalid_argument("negative sweep position " + std::to_string(position) +
                                " is outside this background set of " +
                                std::to_string(background_units()) + " units");
  }
  next_ = position;
}

long NegativeSource::Mine(const sensor::CascadeEvaluator& cascade, int n, int threads,
                          long max_windows, std::vector<cv::Mat>* out,
                          const std::function<void(long, int)>& progress) {
  long scanned = 0;
  threads = std::max(1, threads);
  const long images = static_cast<long>(images_.size());
  while (static_cast<int>(out->size()) < n && scanned < max_windows && !exhausted()) {
    // Chunk size: from the windows a unit holds and the acceptance ratio measured so far,
    // about the units still needed (at least a few per thread; many more when few windows
    // pass, so that each image's pyramid serves many passes at once). Only speed depends
    // on it: the windows taken are the first n in sweep order either way.
    long units = 4L * threads;
    if (windows_per_unit_ > 0 && acceptance_ > 0) {
      const double needed = (n - static_cast<double>(out->size())) / acceptance_;
      units = std::max(units, static_cast<long>(1.2 * needed / windows_per_unit_));
    } else if (windows_per_unit_ > 0) {
      units = std::max(units, 2 * last_units_);  // nothing accepted yet: twice as far
    }
    // A chunk is of one kind: backgrounds, or rendered frames once those are used up.
    const bool rendering = next_ >= background_units();
    // Frames cost a render each: chunks of them stay short, so a stage renders few extra.
    units = std::min(units, rendering ? 64L : 64L * images + 1024);
    long end = next_ + units;
    if (!rendering) end = std::min(end, background_units());
    const long count = end - next_;
    last_units_ = count;
    std::vector<Unit> found(count);

    // Jobs: one per background image (slots[p]: the unit of its pass p in the chunk, null
    // for the others) or per rendered frame (its unit).
    struct Job {
      long image_or_frame;
      std::vector<Unit*> slots;
      Unit* frame_unit = nullptr;
    };
    std::vector<Job> jobs;
    if (!rendering) {
      std::vector<long> job_of(images, -1);
      for (long u = next_; u < end; ++u) {
        const long img = u % images;
        if (job_of[img] < 0) {
          job_of[img] = static_cast<long>(jobs.size());
          jobs.push_back({img, std::vector<Unit*>(passes(), nullptr)});
        }
        jobs[job_of[img]].slots[u / images] = &found[u - next_];
      }
    } else {
      for (long u = next_; u < end; ++u)
        jobs.push_back({u - background_units(), {}, &found[u - next_]});
    }
    // Frames are rendered here, on the calling thread (a renderer's GL context belongs to
    // the thread that made it), while the other threads scan the frames already rendered.
    std::vector<cv::Mat> frames(jobs.size());
    size_t rendered = 0;
    bool stop = false;
    std::mutex mutex;
    std::condition_variable frame_ready;
    std::atomic<size_t> next_job{0};
    std::exception_ptr error;
    auto fail = [&] {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
      next_job = jobs.size();
      frame_ready.notify_all();
    };
    auto scan_job = [&](size_t j) {
      Job& job = jobs[j];
      if (!rendering) {
        Scan(cascade, images_[job.image_or_frame], 1.0, true, job.slots,
             exclusions_.empty() ? nullptr : &exclusions_[job.image_or_frame]);
        return;
      }
      cv::Mat frame;
      {
        std::unique_lock<std::mutex> lock(mutex);
        frame_ready.wait(lock, [&] { return stop || rendered > j; });
        if (stop) return;
        frame = frames[j];  // shared: kept for the next chunk if this one stops before it
      }
      ScanFrame(cascade, frame, job.frame_unit);
    };
    auto work = [&] {
      try {
        for (size_t j; (j = next_job++) < jobs.size();) scan_job(j);
      } catch (...) {
        fail();
      }
    };
    std::vector<std::thread> pool;
    for (int t = rendering ? 0 : 1; t < threads; ++t) pool.emplace_back(work);
    if (rendering) {
      try {
        for (size_t j = 0; j < jobs.size() && !stop; ++j) {
          const auto spare = spare_frames_.find(jobs[j].image_or_frame);
          cv::Mat frame =
              spare != spare_frames_.end() ? spare->second : render_(jobs[j].image_or_frame);
          if (frame.type() != CV_8UC1 || frame.cols < width_ || frame.rows < height_) {
            throw std::runtime_error("rendered negative frame " +
                                     std::to_string(jobs[j].image_or_frame) +
                                     " is not a grey image of at least one window");
          }
          std::lock_guard<std::mutex> lock(mutex);
          frames[j] = std::move(frame);
          rendered = j + 1;
          frame_ready.notify_all();
        }
      } catch (...) {
        fail();
      }
    }
    work();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);

    // Merge in sweep order, up to the unit that completes n (or reaches max_windows).
    long chunk_windows = 0, chunk_accepted = 0;
    for (long k = 0; k < count; ++k) {
      chunk_windows += found[k].scanned;
      chunk_accepted += static_cast<long>(found[k].accepted.size());
    }
    // A chunk's measurements size the next chunk of its kind; the first chunk of frames
    // starts afresh.
    const bool frames_after = next_ + count >= background_units() && !rendering;
    windows_per_unit_ = frames_after ? 0 : static_cast<double>(chunk_windows) / count;
    acceptance_ = chunk_windows > 0 ? static_cast<double>(chunk_accepted) / chunk_windows : 0;
    for (long k = 0; k < count; ++k) {
      if (static_cast<int>(out->size()) >= n || scanned >= max_windows) break;
      Unit& u = found[k];
      const size_t take = std::min(u.accepted.size(), static_cast<size_t>(n) - out->size());
      for (size_t i = 0; i < take; ++i) out->push_back(std::move(u.accepted[i]));
      // The windows the sweep needed: up to the n-th accepted one when this unit completes
      // n (the rest of the unit is skipped all the same), as traincascade's acceptance
      // ratio counts them.
      scanned +=
          static_cast<int>(out->size()) == n && take > 0 ? u.accepted_at[take - 1] : u.scanned;
      ++next_;
    }
    // Frames rendered but not consumed (the stage had its negatives before them) serve the
    // next chunk, usually the next stage's first, instead of being rendered again.
    if (rendering) {
      spare_frames_.clear();
      for (size_t j = 0; j < jobs.size(); ++j) {
        if (jobs[j].image_or_frame >= frames_used())
          spare_frames_[jobs[j].image_or_frame] = frames[j];
      }
    }
    if (progress) progress(scanned, static_cast<int>(out->size()));
  }
  return scanned;
}

CascadeTrainResult TrainCascade(const std::vector<cv::Mat>& positive_pool,
                                NegativeSource& negatives, const CascadeTrainOptions& o,
                                const std::function<void(const CascadeTrainResult&)>& on_stage,
                                const std::vector<sensor::CascadeStage>& done,
                                const MiningProgress& on_mining) {
  o.stage.Validate();
  if (o.num_pos < 1 || o.num_neg < 1 || o.num_stages < 1) {
    throw std::invalid_argument("num_pos, num_neg and num_stages must be >= 1");
  }
  const sensor::CascadeModel pool =
      GenerateFeaturePool(o.type, o.width, o.height, o.mode, o.symmetric);
  if (pool.feature_count() == 0)
    throw std::invalid_argument("the window is too small for any feature");
  const int threads =
      o.stage.threads > 0 ? o.stage.threads : std::max(1u, std::thread::hardware_concurrency());
  CascadeTrainResult r;
  r.model = pool;
  r.model.params.boost_type = BoostTypeName(o.stage.boost);
  r.model.params.max_depth = o.stage.max_depth;
  r.model.params.min_hit_rate = o.stage.min_hit_rate;
  r.model.params.max_false_alarm = o.stage.max_false_alarm;
  r.model.params.weight_trim_rate = o.stage.weight_trim_rate;
  r.model.params.max_weak_count = o.stage.max_weak_count;
  r.model.params.haar_mode = HaarModeName(o.mode);
  // traincascade's requiredLeafFARate. Once num_neg / required_ratio windows are scanned the
  // acceptance ratio is at most required_ratio whatever the rest of the mining finds, so
  // mining stops there.
  const double required_ratio = std::pow(o.stage.max_false_alarm, o.num_stages) / o.stage.max_depth;
  const long max_windows = static_cast<long>(std::min(9e18, std::ceil(o.num_neg / required_ratio)));
  r.model.stages = done;
  for (int s = static_cast<int>(done.size()); s < o.num_stages; ++s) {
    const sensor::CascadeEvaluator current(r.model.stages.empty() ? AcceptAll(pool) : r.model);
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
    const long cap = r.model.stages.empty() ? std::numeric_limits<long>::max() : max_windows;
    rep.windows_scanned =
        negatives.Mine(current, o.num_neg, threads, cap, &neg, [&](long scanned, int found) {
          if (on_mining) on_mining(s, scanned, found);
        });
    rep.seconds_mining = std::chrono::duration<double>(Clock::now() - t0).count();
    rep.acceptance_ratio =
        rep.windows_scanned > 0 ? static_cast<double>(neg.size()) / rep.windows_scanned : 0;
    rep.positives_consumed = static_cast<int>(consumed);
    if (static_cast<int>(neg.size()) < o.num_neg && rep.windows_scanned >= cap) {
      r.stop = CascadeTrainResult::Stop::kAcceptance;
      r.stop_reason = "acceptance ratio below max_false_alarm^stages / max_depth = " +
                      std::to_string(required_ratio) + " before stage " + std::to_string(s) + ": " +
                      std::to_string(neg.size()) + " negatives in " +
                      std::to_string(rep.windows_scanned) + " windows";
      r.final_mining = rep;
      return r;
    }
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
      r.stop_reason =
          "acceptance ratio " + std::to_string(rep.acceptance_ratio) +
          " reached max_false_alarm^stages / max_depth = " + std::to_string(required_ratio);
      r.final_mining = rep;
      return r;
    }
    rep.result = TrainStage(pool, pos, neg, o.stage);
    rep.result.sums.clear();  // per-sample sums: only for checks, not kept per stage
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
