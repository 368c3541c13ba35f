#include "training/cascade/stage_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <thread>

#include "common/option_error.h"
#include "sensor/cascade_evaluator.h"

namespace mjr::training {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kBins = 256;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Runs fn(begin, end, thread) over [0, n) split into `threads` contiguous chunks.
template <typename F>
void ParallelChunks(int n, int threads, F&& fn) {
  threads = std::max(1, std::min(threads, n));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    const int b = static_cast<int>(static_cast<long>(n) * t / threads);
    const int e = static_cast<int>(static_cast<long>(n) * (t + 1) / threads);
    pool.emplace_back([&fn, b, e, t] { fn(b, e, t); });
  }
  for (std::thread& th : pool) th.join();
}

struct Split {
  double gain = -1;
  int feature = -1, bin = 0;  // left = samples with bin < `bin`
};

bool Better(const Split& a, const Split& b) {
  if (a.gain != b.gain) return a.gain > b.gain;
  return a.feature < b.feature || (a.feature == b.feature && a.bin < b.bin);
}

// OpenCV's pass test for a stage sum.
bool Passes(double sum, double threshold) { return sum >= static_cast<float>(threshold) - 1e-5f; }

}  // namespace

void StageOptions::Validate() const {
  RequireWithin("min_hit_rate", min_hit_rate, 1e-6, 1);
  RequireWithin("max_false_alarm", max_false_alarm, 1e-6, 1 - 1e-9);
  RequireWithin("weight_trim_rate", weight_trim_rate, 1e-6, 1);
  RequireWithin("max_weak_count", max_weak_count, 1, 100000);
  RequireWithin("threads", threads, 0, 1024);
  RequireWithin("stall_rounds", stall_rounds, 1, 100000);
}

StageResult TrainHaarStage(const std::vector<sensor::HaarFeature>& pool, int width, int height,
                           const std::vector<cv::Mat>& positives,
                           const std::vector<cv::Mat>& negatives, const StageOptions& options) {
  options.Validate();
  if (pool.empty() || positives.empty() || negatives.empty()) {
    throw std::invalid_argument(
        "a stage needs features, positives and negatives (got " + std::to_string(pool.size()) +
        ", " + std::to_string(positives.size()) + ", " + std::to_string(negatives.size()) + ")");
  }
  const int threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  const int P = static_cast<int>(positives.size()), N = P + static_cast<int>(negatives.size());
  const int F = static_cast<int>(pool.size());
  const auto t0 = Clock::now();

  // The pool as a model, for the evaluator's exact feature values.
  sensor::CascadeModel shape;
  shape.width = width;
  shape.height = height;
  shape.haar = pool;
  shape.stages.push_back({0, {{{{0, -1, 0, 0, {}}}, {1, -1}}}});
  const sensor::CascadeEvaluator ev(shape);
  bool tilted = false;
  for (const sensor::HaarFeature& f : pool) tilted = tilted || f.tilted;
  std::vector<sensor::IntegralImages> ii(N);
  std::vector<double> inv(N);
  std::vector<int> y(N);
  for (int i = 0; i < N; ++i) {
    const cv::Mat& m = i < P ? positives[i] : negatives[i - P];
    if (m.type() != CV_8UC1 || m.cols != width || m.rows != height) {
      throw std::invalid_argument("sample " + std::to_string(i) + " is not a " +
                                  std::to_string(width) + "x" + std::to_string(height) +
                                  " grey window");
    }
    ii[i] = sensor::IntegralImages::Of(m, tilted);
    inv[i] = ev.InverseNorm(ii[i], 0, 0);
    y[i] = i < P ? 1 : -1;
  }
  auto value = [&](int f, int i) { return ev.HaarValue(ii[i], f, 0, 0, inv[i]); };

  // Quantise every feature's values into 256 bins between its minimum and maximum.
  std::vector<uint8_t> bins(static_cast<size_t>(F) * N);
  ParallelChunks(F, threads, [&](int b, int e, int) {
    std::vector<double> v(N);
    for (int f = b; f < e; ++f) {
      double lo = 1e300, hi = -1e300;
      for (int i = 0; i < N; ++i) {
        v[i] = value(f, i);
        lo = std::min(lo, v[i]);
        hi = std::max(hi, v[i]);
      }
      const double scale = hi > lo ? kBins / (hi - lo) : 0;
      uint8_t* out = &bins[static_cast<size_t>(f) * N];
      for (int i = 0; i < N; ++i)
        out[i] = static_cast<uint8_t>(std::min(kBins - 1, static_cast<int>((v[i] - lo) * scale)));
    }
  });
  StageResult result;
  result.feature_evaluations = static_cast<long>(F) * N;
  const auto t1 = Clock::now();
  result.seconds_features = Seconds(t0, t1);

  std::vector<double> w(N, 1.0 / N), score(N, 0.0);
  std::vector<char> use(N, 1);
  std::vector<Split> best_of(threads);
  double lowest_false_alarm = 2;
  int since_lowest = 0;
  for (int round = 0; round < options.max_weak_count; ++round) {
    // Weight trimming: splits are found on the heaviest samples holding weight_trim_rate
    // of the weight.
    std::vector<double> sorted = w;
    std::sort(sorted.begin(), sorted.end(), std::greater<double>());
    double acc = 0, cut = 0;
    for (double s : sorted) {
      acc += s;
      cut = s;
      if (acc >= options.weight_trim_rate) break;
    }
    for (int i = 0; i < N; ++i) use[i] = w[i] >= cut;

    // The best stump over the pool: maximise sum over sides of (Wp − Wn)² / (Wp + Wn).
    std::fill(best_of.begin(), best_of.end(), Split{});
    ParallelChunks(F, threads, [&](int b, int e, int t) {
      double hp[kBins], hn[kBins];
      for (int f = b; f < e; ++f) {
        std::fill(hp, hp + kBins, 0.0);
        std::fill(hn, hn + kBins, 0.0);
        const uint8_t* fb = &bins[static_cast<size_t>(f) * N];
        for (int i = 0; i < N; ++i) {
          if (!use[i]) continue;
          (y[i] > 0 ? hp : hn)[fb[i]] += w[i];
        }
        double tp = 0, tn = 0;
        for (int k = 0; k < kBins; ++k) {
          tp += hp[k];
          tn += hn[k];
        }
        double lp = 0, ln = 0;
        for (int k = 1; k < kBins; ++k) {
          lp += hp[k - 1];
          ln += hn[k - 1];
          const double rp = tp - lp, rn = tn - ln;
          if (lp + ln <= 0 || rp + rn <= 0) continue;
          const Split s{(lp - ln) * (lp - ln) / (lp + ln) + (rp - rn) * (rp - rn) / (rp + rn), f,
                        k};
          if (Better(s, best_of[t])) best_of[t] = s;
        }
      }
    });
    Split best;
    for (const Split& s : best_of) {
      if (s.feature >= 0 && (best.feature < 0 || Better(s, best))) best = s;
    }
    if (best.feature < 0) break;  // every feature is constant on the samples

    // Exact threshold between the two sides, and leaf values (weighted means of y).
    const uint8_t* fb = &bins[static_cast<size_t>(best.feature) * N];
    std::vector<double> v(N);
    double max_left = -1e300, min_right = 1e300, lp = 0, ln = 0, rp = 0, rn = 0;
    for (int i = 0; i < N; ++i) {
      v[i] = value(best.feature, i);
      const bool left = fb[i] < best.bin;
      if (left) {
        max_left = std::max(max_left, v[i]);
      } else {
        min_right = std::min(min_right, v[i]);
      }
      if (!use[i]) continue;
      (left ? (y[i] > 0 ? lp : ln) : (y[i] > 0 ? rp : rn)) += w[i];
    }
    float thr = static_cast<float>(0.5 * (max_left + min_right));
    while (!(max_left < thr)) thr = std::nextafter(thr, 1e30f);
    while (thr > min_right) thr = std::nextafter(thr, -1e30f);
    const float left_value = lp + ln > 0 ? static_cast<float>((lp - ln) / (lp + ln)) : 0.0f;
    const float right_value = rp + rn > 0 ? static_cast<float>((rp - rn) / (rp + rn)) : 0.0f;

    sensor::CascadeTree tree;
    tree.nodes.push_back({0, -1, best.feature, thr, {}});
    tree.leaves = {left_value, right_value};
    result.stage.trees.push_back(tree);

    // Update scores and weights with what OpenCV will compute: value < threshold -> left.
    double total = 0;
    for (int i = 0; i < N; ++i) {
      const double f = v[i] < thr ? left_value : right_value;
      score[i] += f;
      w[i] *= std::exp(-y[i] * f);
      total += w[i];
    }
    for (double& wi : w) wi /= total;

    // Stage threshold keeping min_hit_rate of the positives; stop at the false-alarm target.
    std::vector<double> pos(score.begin(), score.begin() + P);
    std::sort(pos.begin(), pos.end());
    const int k = std::min(P - 1, static_cast<int>((1.0 - options.min_hit_rate) * P));
    result.stage.threshold = pos[k];
    int hits = 0, alarms = 0;
    for (int i = 0; i < N; ++i) (i < P ? hits : alarms) += Passes(score[i], result.stage.threshold);
    result.hit_rate = static_cast<double>(hits) / P;
    result.false_alarm = static_cast<double>(alarms) / (N - P);
    if (result.false_alarm <= options.max_false_alarm) break;
    if (result.false_alarm < lowest_false_alarm) {
      lowest_false_alarm = result.false_alarm;
      since_lowest = 0;
    } else if (++since_lowest >= options.stall_rounds) {
      result.stalled = true;
      break;
    }
  }
  result.seconds_boosting = Seconds(t1, Clock::now());
  return result;
}

}  // namespace mjr::training
