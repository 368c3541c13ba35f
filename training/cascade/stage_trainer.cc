#include "training/cascade/stage_trainer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <thread>

#include "common/option_error.h"
#include "sensor/cascade_evaluator.h"

namespace mjr::training {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kBins = 256;
constexpr int kMaxDepth = 8;
// RAB's leaf class probability and DAB's tree error are kept this far from 0 and 1, so a
// pure leaf is worth ±0.5·log(1e5) ≈ ±5.8 (RAB) and a perfect tree C = log(1e5) ≈ 11.5
// (DAB) instead of infinity.
constexpr double kProbabilityEps = 1e-5;
// LogitBoost's working response is clipped to ±10 and its weights p(1 − p) kept at least
// FLT_EPSILON, as in OpenCV's CvBoost, so confidently classified samples stay finite.
constexpr double kLogitMaxResponse = 10;
constexpr double kLogitMinWeight = FLT_EPSILON;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Runs fn(item, thread) for every item of [0, n) on up to `threads` threads, each taking the
// next `block` items in turn. Callers make each item's work independent of the thread.
template <typename F>
void ParallelFor(int n, int threads, int block, F&& fn) {
  std::atomic<int> next{0};
  auto work = [&](int t) {
    for (int b = next.fetch_add(block); b < n; b = next.fetch_add(block)) {
      for (int i = b; i < std::min(n, b + block); ++i) fn(i, t);
    }
  };
  threads = std::max(1, std::min(threads, (n + block - 1) / block));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& th : pool) th.join();
}

// A node's split. Haar: left = samples in bins < cut. LBP: left = the first `cut` codes in
// order of mean response, the set bits of `subset`. `gain` is the criterion of the two sides
// together (larger is better).
struct Split {
  double gain = -1;
  int feature = -1, cut = 0;
  std::array<int, 8> subset{};
};

// A total order on splits, so the chosen one does not depend on how features were shared
// among threads.
bool Better(const Split& a, const Split& b) {
  if (a.gain != b.gain) return a.gain > b.gain;
  return a.feature < b.feature || (a.feature == b.feature && a.cut < b.cut);
}

// Criterion of one side of a split from its weight w and weighted response sum s, larger
// is better. Least squares (GAB, LB) gives s²/w. RAB grows classification trees on the
// Gini index, which for y = ±1 ranks splits exactly as least squares does (Σ s²/w =
// Σ w − 4·Σ w₊w₋/w), so it shares it. DAB's misclassified weight min(w₊, w₋) =
// (w − |s|)/2 is least when |s| is largest.
double SideCriterion(bool misclass, double w, double s) {
  return misclass ? std::abs(s) : s * s / w;
}

// OpenCV's pass test for a stage sum.
bool Passes(double sum, double threshold) { return sum >= static_cast<float>(threshold) - 1e-5f; }

// A tree as it grows: node 0 is the root, children index the same list.
struct GrowNode {
  bool split = false;
  int feature = -1;
  float threshold = 0;
  std::array<int, 8> subset{};
  int left = -1, right = -1;
  double value = 0;  // leaves: the tree's output
};

// Everything a tree is grown from in one round.
struct RoundData {
  const internal::WindowFeatures& values;
  const std::vector<uint8_t>& bins;  // [feature][sample], features < cached
  int cached, threads, max_depth;
  bool misclass;                      // DAB's criterion, else least squares
  bool class_targets;                 // responses are the labels ±1 (all but LB)
  const std::vector<char>& use;       // samples that survived trimming
  const std::vector<double>& w;       // weights
  const std::vector<double>& target;  // responses
};

// Per-thread buffers of the split search.
struct ThreadBuffers {
  std::vector<float> scratch;  // a feature's values
  std::vector<uint8_t> bins;   // a feature quantised on the fly
  std::vector<double> hist;    // per node, as LevelSamples builds them
  std::vector<double> node;    // one node's [bin][weight, weighted response]
  std::vector<Split> best;     // per node
  long evaluations = 0;
};

// The bins of feature f: cached, or quantised into `buffer` (N bytes; `scratch`: N floats).
const uint8_t* FeatureBins(const RoundData& d, int f, float* scratch, uint8_t* buffer) {
  if (f < d.cached) return &d.bins[static_cast<size_t>(f) * d.values.window_count()];
  d.values.Quantise(f, scratch, buffer);
  return buffer;
}

// Best threshold cut of a Haar feature's histogram `h` (weight, response pairs per bin).
void ScanHaarCuts(const double* h, int f, bool misclass, Split& best) {
  double tw = 0, ts = 0;
  for (int b = 0; b < kBins; ++b) {
    tw += h[2 * b];
    ts += h[2 * b + 1];
  }
  double lw = 0, ls = 0;
  for (int cut = 1; cut < kBins; ++cut) {
    // An empty bin repeats the previous cut's split, which wins the tie.
    if (h[2 * cut - 2] == 0) continue;
    lw += h[2 * cut - 2];
    ls += h[2 * cut - 1];
    const double rw = tw - lw, rs = ts - ls;
    if (rw <= 0) continue;
    const Split s{SideCriterion(misclass, lw, ls) + SideCriterion(misclass, rw, rs), f, cut, {}};
    if (Better(s, best)) best = s;
  }
}

// Best subset of an LBP feature's codes, histogram `h`: the codes sorted by mean response,
// cut into a prefix and the rest (the optimal 2-class split of a categorical variable, for
// least squares and misclassification alike).
void ScanLbpSubsets(const double* h, int f, bool misclass, Split& best) {
  std::array<int, kBins> codes;
  int m = 0;
  for (int c = 0; c < kBins; ++c) {
    if (h[2 * c] > 0) codes[m++] = c;
  }
  auto mean = [h](int c) { return h[2 * c + 1] / h[2 * c]; };
  std::sort(codes.begin(), codes.begin() + m,
            [&](int a, int b) { return mean(a) < mean(b) || (mean(a) == mean(b) && a < b); });
  double tw = 0, ts = 0;
  for (int k = 0; k < m; ++k) {
    tw += h[2 * codes[k]];
    ts += h[2 * codes[k] + 1];
  }
  double lw = 0, ls = 0;
  for (int cut = 1; cut < m; ++cut) {
    lw += h[2 * codes[cut - 1]];
    ls += h[2 * codes[cut - 1] + 1];
    const double rw = tw - lw, rs = ts - ls;
    if (rw <= 0) continue;
    Split s{SideCriterion(misclass, lw, ls) + SideCriterion(misclass, rw, rs), f, cut, {}};
    if (!Better(s, best)) continue;
    for (int k = 0; k < cut; ++k)
      s.subset[codes[k] >> 5] |= static_cast<int>(1u << (codes[k] & 31));
    best = s;
  }
}

// The samples a tree level's histograms are built from: every sample (dense; idx empty) or
// the listed ones. Sample j adds its weight at hist[offset[j] + bin], and with responses
// other than ±1 (LB) its weighted response beside it: a node's histogram is then
// [bin][weight, response]. With ±1 responses it is [class][bin] of weights, one add per
// sample, the offset picking the class.
struct LevelSamples {
  std::vector<int> idx, offset;
  std::vector<double> w, s;  // s: LB only
};

// Two interleaved copies of the histograms (`copy` doubles apart: even samples into the
// first, odd ones into the second, then added up), so that neighbouring samples in the same
// bin do not wait on each other's store.
template <bool kDense, bool kPairs>
void Accumulate(const uint8_t* fb, const LevelSamples& ls, double* hist, size_t copy) {
  const int m = static_cast<int>(ls.w.size());
  double* second = hist + copy;
  auto add = [&](double* h, int j) {
    const int bin = fb[kDense ? j : ls.idx[j]];
    if (kPairs) {
      double* p = h + ls.offset[j] + 2 * bin;
      p[0] += ls.w[j];
      p[1] += ls.s[j];
    } else {
      h[ls.offset[j] + bin] += ls.w[j];
    }
  };
  int j = 0;
  for (; j + 1 < m; j += 2) {
    add(hist, j);
    add(second, j + 1);
  }
  if (j < m) add(hist, j);
  for (size_t i = 0; i < copy; ++i) hist[i] += second[i];
}

// Grows one tree greedily, level by level: at each level one pass over the feature pool
// finds every open node's best split (each node's choice depends only on its own samples,
// so this is the tree a depth-first growth gives, with one quantisation per level of the
// features that are not cached). The root splits whenever any feature separates its
// samples; deeper nodes only when the split improves the criterion. Returns the nodes;
// leaf_of[i] is sample i's leaf. Empty when the root cannot be split.
std::vector<GrowNode> GrowTree(const RoundData& d, std::vector<ThreadBuffers>& tbs,
                               std::vector<int>& leaf_of) {
  const int N = d.values.window_count(), F = d.values.feature_count();
  const bool haar = d.values.haar();
  std::vector<GrowNode> nodes(1);
  std::fill(leaf_of.begin(), leaf_of.end(), 0);
  std::vector<int> open = {0};
  std::vector<float> exact(N);
  std::vector<uint8_t> quantised(N);
  std::vector<float> scratch(N);
  for (int depth = 0; depth < d.max_depth && !open.empty(); ++depth) {
    const int K = static_cast<int>(open.size());
    // The used samples of the open nodes, with their histogram offsets, weights and
    // responses.
    std::vector<int> slot_of(nodes.size(), -1);
    for (int k = 0; k < K; ++k) slot_of[open[k]] = k;
    LevelSamples ls;
    std::vector<double> node_w(K, 0.0), node_s(K, 0.0);
    int m = 0;
    for (int i = 0; i < N; ++i) m += slot_of[leaf_of[i]] >= 0 && d.use[i];
    // When most samples are in, a pass over all of them (weight 0 for the others, which adds
    // nothing to a bin) is faster than following a list of indices.
    const bool dense = 5 * m >= 3 * N;
    const bool pairs = !d.class_targets;
    for (int i = 0; i < N; ++i) {
      const int k = slot_of[leaf_of[i]];
      const bool in = k >= 0 && d.use[i];
      if (!in && !dense) continue;
      if (!dense) ls.idx.push_back(i);
      const int node_offset = 2 * kBins * std::max(k, 0);
      ls.offset.push_back(pairs || d.target[i] > 0 ? node_offset : node_offset + kBins);
      ls.w.push_back(in ? d.w[i] : 0.0);
      if (pairs) ls.s.push_back(in ? d.w[i] * d.target[i] : 0.0);
      if (!in) continue;
      node_w[k] += d.w[i];
      node_s[k] += d.w[i] * d.target[i];
    }

    // Every open node's best split over the pool.
    for (ThreadBuffers& tb : tbs) {
      tb.hist.resize(static_cast<size_t>(K) * kBins * 2 * 2);  // two copies
      tb.node.resize(kBins * 2);
      tb.best.assign(K, Split{});
    }
    ParallelFor(F, d.threads, 16, [&](int f, int t) {
      ThreadBuffers& tb = tbs[t];
      const uint8_t* fb = FeatureBins(d, f, tb.scratch.data(), tb.bins.data());
      if (f >= d.cached) tb.evaluations += N;
      double* hist = tb.hist.data();
      std::fill(tb.hist.begin(), tb.hist.end(), 0.0);
      const size_t copy = tb.hist.size() / 2;
      if (dense) {
        pairs ? Accumulate<true, true>(fb, ls, hist, copy)
              : Accumulate<true, false>(fb, ls, hist, copy);
      } else {
        pairs ? Accumulate<false, true>(fb, ls, hist, copy)
              : Accumulate<false, false>(fb, ls, hist, copy);
      }
      for (int k = 0; k < K; ++k) {
        const double* h = hist + static_cast<size_t>(k) * kBins * 2;
        if (!pairs) {
          // Class weights to weight and response sum per bin.
          for (int b = 0; b < kBins; ++b) {
            tb.node[2 * b] = h[b] + h[kBins + b];
            tb.node[2 * b + 1] = h[b] - h[kBins + b];
          }
          h = tb.node.data();
        }
        if (haar) {
          ScanHaarCuts(h, f, d.misclass, tb.best[k]);
        } else {
          ScanLbpSubsets(h, f, d.misclass, tb.best[k]);
        }
      }
    });

    // Split the nodes whose best split is worth it, and send their samples down.
    std::vector<int> next_open;
    for (int k = 0; k < K; ++k) {
      Split best;
      for (const ThreadBuffers& tb : tbs) {
        if (tb.best[k].feature >= 0 && (best.feature < 0 || Better(tb.best[k], best)))
          best = tb.best[k];
      }
      if (best.feature < 0) continue;
      const double parent = SideCriterion(d.misclass, node_w[k], node_s[k]);
      // A split that changes nothing can still gain about 1e-16 of the weight by rounding.
      if (depth > 0 && !(best.gain > parent + 1e-9 * node_w[k])) continue;
      const int node = open[k], left = static_cast<int>(nodes.size()), right = left + 1;
      nodes.resize(nodes.size() + 2);
      GrowNode& g = nodes[node];
      g.split = true;
      g.feature = best.feature;
      g.left = left;
      g.right = right;
      const uint8_t* fb = FeatureBins(d, best.feature, scratch.data(), quantised.data());
      if (haar) {
        // A float threshold t with max_left < t <= min_right over all the node's samples,
        // trimmed ones included: OpenCV's value < t then sends each where its bin did.
        d.values.HaarValues(best.feature, exact.data());
        double max_left = -1e300, min_right = 1e300;
        for (int i = 0; i < N; ++i) {
          if (leaf_of[i] != node) continue;
          if (fb[i] < best.cut) {
            max_left = std::max(max_left, static_cast<double>(exact[i]));
          } else {
            min_right = std::min(min_right, static_cast<double>(exact[i]));
          }
        }
        float thr = static_cast<float>(0.5 * (max_left + min_right));
        while (!(max_left < thr)) thr = std::nextafter(thr, 1e30f);
        while (thr > min_right) thr = std::nextafter(thr, -1e30f);
        g.threshold = thr;
        for (int i = 0; i < N; ++i) {
          if (leaf_of[i] == node) leaf_of[i] = static_cast<double>(exact[i]) < thr ? left : right;
        }
      } else {
        g.subset = best.subset;
        for (int i = 0; i < N; ++i) {
          const int c = fb[i];
          if (leaf_of[i] == node) leaf_of[i] = (g.subset[c >> 5] >> (c & 31)) & 1 ? left : right;
        }
      }
      if (depth + 1 < d.max_depth) {
        next_open.push_back(left);
        next_open.push_back(right);
      }
    }
    if (depth == 0 && !nodes[0].split) return {};
    open = std::move(next_open);
  }
  return nodes;
}

// The tree in OpenCV's encoding, numbered as traincascade writes it: internal nodes in
// breadth-first order (children > 0 index them), leaves 0, −1, −2, … in the order they are
// met, leaves[−child] their values.
sensor::CascadeTree EncodeTree(const std::vector<GrowNode>& nodes) {
  sensor::CascadeTree tree;
  std::vector<int> queue = {0};
  for (size_t q = 0; q < queue.size(); ++q) {
    const GrowNode& g = nodes[queue[q]];
    auto child = [&](int c) {
      if (nodes[c].split) {
        queue.push_back(c);
        return static_cast<int>(queue.size()) - 1;
      }
      tree.leaves.push_back(nodes[c].value);
      return 1 - static_cast<int>(tree.leaves.size());
    };
    sensor::CascadeNode n;
    n.feature = g.feature;
    n.threshold = g.threshold;
    n.subset = g.subset;
    n.left = child(g.left);
    n.right = child(g.right);
    tree.nodes.push_back(n);
  }
  return tree;
}

// LogitBoost's weight and working response of a sample with label y whose stage sum is
// `sum`. OpenCV's CvBoost adds half of each tree's output to F and keeps the trees' outputs
// as they are, so the stage sum is 2F and p = 1/(1 + exp(−2F)) = 1/(1 + exp(−sum)).
void LogitTarget(double sum, int y, double& w, double& z) {
  const double p = 1 / (1 + std::exp(-sum));
  w = std::max(p * (1 - p), kLogitMinWeight);
  z = y > 0 ? std::min(1 / p, kLogitMaxResponse) : -std::min(1 / (1 - p), kLogitMaxResponse);
}

void Normalise(std::vector<double>& w) {
  double total = 0;
  for (double wi : w) total += wi;
  for (double& wi : w) wi /= total;
}

}  // namespace

const char* BoostTypeName(BoostType type) {
  switch (type) {
    case BoostType::kDiscrete:
      return "DAB";
    case BoostType::kReal:
      return "RAB";
    case BoostType::kLogit:
      return "LB";
    case BoostType::kGentle:
      return "GAB";
  }
  return "?";
}

BoostType ParseBoostType(const std::string& name) {
  for (BoostType t :
       {BoostType::kDiscrete, BoostType::kReal, BoostType::kLogit, BoostType::kGentle})
    if (name == BoostTypeName(t)) return t;
  throw std::invalid_argument("boost type must be DAB, RAB, LB or GAB (value '" + name + "')");
}

void StageOptions::Validate() const {
  RequireWithin("boost", static_cast<int>(boost), 0, 3);
  RequireWithin("min_hit_rate", min_hit_rate, 1e-6, 1);
  RequireWithin("max_false_alarm", max_false_alarm, 1e-6, 1 - 1e-9);
  RequireWithin("weight_trim_rate", weight_trim_rate, 1e-6, 1);
  RequireWithin("max_depth", max_depth, 1, kMaxDepth);
  RequireWithin("max_weak_count", max_weak_count, 1, 100000);
  RequireWithin("threads", threads, 0, 1024);
  RequireWithin("stall_rounds", stall_rounds, 1, 100000);
  RequireWithin("precalc_mb", precalc_mb, 1, 1 << 20);
}

StageResult TrainStage(const sensor::CascadeModel& features, const std::vector<cv::Mat>& positives,
                       const std::vector<cv::Mat>& negatives, const StageOptions& options) {
  options.Validate();
  const int F = features.feature_count();
  if (F == 0 || positives.empty() || negatives.empty()) {
    throw std::invalid_argument("a stage needs features, positives and negatives (got " +
                                std::to_string(F) + ", " + std::to_string(positives.size()) + ", " +
                                std::to_string(negatives.size()) + ")");
  }
  const int threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  const int P = static_cast<int>(positives.size()), N = P + static_cast<int>(negatives.size());
  const auto t0 = Clock::now();

  // Quantise the features that fit in precalc_mb, once.
  std::vector<cv::Mat> windows = positives;
  windows.insert(windows.end(), negatives.begin(), negatives.end());
  const internal::WindowFeatures values(features, windows);
  windows.clear();
  const int cached =
      static_cast<int>(std::min<long>(F, (static_cast<long>(options.precalc_mb) << 20) / N));
  std::vector<uint8_t> bins(static_cast<size_t>(cached) * N);
  std::vector<ThreadBuffers> tbs(threads);
  for (ThreadBuffers& tb : tbs) {
    tb.scratch.resize(N);
    tb.bins.resize(N);
  }
  ParallelFor(cached, threads, 64, [&](int f, int t) {
    values.Quantise(f, tbs[t].scratch.data(), &bins[static_cast<size_t>(f) * N]);
  });
  StageResult result;
  result.precalculated_features = cached;
  result.feature_evaluations = static_cast<long>(cached) * N;
  const auto t1 = Clock::now();
  result.seconds_features = Seconds(t0, t1);

  const bool logit = options.boost == BoostType::kLogit;
  const bool discrete = options.boost == BoostType::kDiscrete;
  std::vector<int> y(N);
  std::vector<double> w(N, 1.0), target(N), score(N, 0.0);
  for (int i = 0; i < N; ++i) {
    y[i] = i < P ? 1 : -1;
    target[i] = y[i];
    if (logit) LogitTarget(0, y[i], w[i], target[i]);
  }
  Normalise(w);
  std::vector<char> use(N, 1);
  std::vector<int> leaf_of(N);
  double lowest_false_alarm = 2;
  int since_lowest = 0;
  for (int round = 0; round < options.max_weak_count; ++round) {
    // Weight trimming: trees are grown on the heaviest samples holding weight_trim_rate of
    // the weight.
    std::vector<double> sorted = w;
    std::sort(sorted.begin(), sorted.end(), std::greater<double>());
    double acc = 0, cut = 0;
    for (double s : sorted) {
      acc += s;
      cut = s;
      if (acc >= options.weight_trim_rate) break;
    }
    for (int i = 0; i < N; ++i) use[i] = w[i] >= cut;

    const RoundData data{values,   bins,   cached, threads, options.max_depth,
                         discrete, !logit, use,    w,       target};
    std::vector<GrowNode> nodes = GrowTree(data, tbs, leaf_of);
    if (nodes.empty()) break;  // every feature is constant on the samples

    // Leaf values from the used samples: GAB and LB the weighted mean response, RAB half the
    // log-odds of the class weights, DAB the majority class.
    std::vector<double> leaf_w(nodes.size(), 0.0), leaf_s(nodes.size(), 0.0);
    for (int i = 0; i < N; ++i) {
      if (!use[i]) continue;
      leaf_w[leaf_of[i]] += w[i];
      leaf_s[leaf_of[i]] += w[i] * target[i];
    }
    for (size_t n = 0; n < nodes.size(); ++n) {
      if (nodes[n].split || !(leaf_w[n] > 0)) continue;
      const double mean = leaf_s[n] / leaf_w[n];
      switch (options.boost) {
        case BoostType::kGentle:
        case BoostType::kLogit:
          nodes[n].value = mean;
          break;
        case BoostType::kReal: {
          const double p = std::clamp(0.5 * (1 + mean), kProbabilityEps, 1 - kProbabilityEps);
          nodes[n].value = 0.5 * std::log(p / (1 - p));
          break;
        }
        case BoostType::kDiscrete:
          nodes[n].value = mean > 0 ? 1 : -1;
          break;
      }
    }
    // DAB: the leaves ±1 scaled by C = log((1 − err)/err), err the weight of all samples
    // the tree misclassifies, whose weights then grow by exp(C).
    double c = 0;
    std::vector<char> miss(N, 0);
    if (discrete) {
      double err = 0;
      for (int i = 0; i < N; ++i) {
        miss[i] = nodes[leaf_of[i]].value * y[i] < 0;
        err += miss[i] ? w[i] : 0;
      }
      err = std::clamp(err, kProbabilityEps, 1 - kProbabilityEps);
      c = std::log((1 - err) / err);
      for (GrowNode& g : nodes) g.value *= c;
    }
    // The leaves as OpenCV keeps them (float), and the stage sums it will compute.
    for (GrowNode& g : nodes) g.value = static_cast<float>(g.value);
    result.stage.trees.push_back(EncodeTree(nodes));
    for (int i = 0; i < N; ++i) {
      const double f = nodes[leaf_of[i]].value;
      score[i] += f;
      if (discrete) {
        if (miss[i]) w[i] *= std::exp(c);
      } else if (logit) {
        LogitTarget(score[i], y[i], w[i], target[i]);
      } else {
        w[i] *= std::exp(-y[i] * f);
      }
    }
    Normalise(w);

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
  for (const ThreadBuffers& tb : tbs) result.feature_evaluations += tb.evaluations;
  result.sums = std::move(score);
  result.seconds_boosting = Seconds(t1, Clock::now());
  return result;
}

StageResult TrainHaarStage(const std::vector<sensor::HaarFeature>& pool, int width, int height,
                           const std::vector<cv::Mat>& positives,
                           const std::vector<cv::Mat>& negatives, const StageOptions& options) {
  sensor::CascadeModel features;
  features.type = sensor::CascadeFeatureType::kHaar;
  features.width = width;
  features.height = height;
  features.haar = pool;
  return TrainStage(features, positives, negatives, options);
}

namespace internal {

WindowFeatures::WindowFeatures(const sensor::CascadeModel& features,
                               const std::vector<cv::Mat>& windows)
    : haar_(features.type == sensor::CascadeFeatureType::kHaar),
      n_(static_cast<int>(windows.size())),
      features_(features.feature_count()) {
  const int W = features.width, H = features.height, stride = W + 1;
  auto at = [stride](int row, int col) { return row * stride + col; };
  bool tilted = false;
  if (haar_) {
    for (const sensor::HaarFeature& f : features.haar) tilted = tilted || f.tilted;
  }
  // The evaluator checks the pool's geometry and gives the exact 1/(A·σ) of each window;
  // it needs a stage, any will do.
  std::unique_ptr<sensor::CascadeEvaluator> ev;
  if (features_ > 0) {
    sensor::CascadeModel shape = features;
    shape.stages = {{0, {{{{0, -1, 0, 0, {}}}, {1, -1}}}}};
    ev = std::make_unique<sensor::CascadeEvaluator>(shape);
  }

  // Integral images, position-major.
  const size_t positions = static_cast<size_t>(stride) * (H + 1);
  sum_.resize(positions * n_);
  if (tilted) tilted_.resize(positions * n_);
  if (haar_) inverse_norm_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    const cv::Mat& m = windows[i];
    if (m.type() != CV_8UC1 || m.cols != W || m.rows != H) {
      throw std::invalid_argument("sample " + std::to_string(i) + " is not a " + std::to_string(W) +
                                  "x" + std::to_string(H) + " grey window");
    }
    const sensor::IntegralImages ii = sensor::IntegralImages::Of(m, tilted);
    for (int r = 0; r <= H; ++r) {
      const int* s = ii.sum.ptr<int>(r);
      for (int c = 0; c <= W; ++c) sum_[static_cast<size_t>(at(r, c)) * n_ + i] = s[c];
      if (!tilted) continue;
      const int* t = ii.tilted.ptr<int>(r);
      for (int c = 0; c <= W; ++c) tilted_[static_cast<size_t>(at(r, c)) * n_ + i] = t[c];
    }
    if (haar_ && ev) inverse_norm_[i] = static_cast<float>(ev->InverseNorm(ii, 0, 0));
  }

  // Corner tables, with the corner formulas of IntegralImages::RectSum and TiltedSum.
  if (haar_) {
    for (const sensor::HaarFeature& f : features.haar) {
      HaarCorners c{};
      c.rects = static_cast<int>(f.rects.size());
      c.tilted = f.tilted;
      for (int k = 0; k < c.rects; ++k) {
        const sensor::HaarRect& r = f.rects[k];
        c.weight[k] = r.weight;
        if (f.tilted) {
          c.corner[k][0] = at(r.y, r.x);
          c.corner[k][1] = at(r.y + r.h, r.x - r.h);
          c.corner[k][2] = at(r.y + r.w, r.x + r.w);
          c.corner[k][3] = at(r.y + r.w + r.h, r.x + r.w - r.h);
        } else {
          c.corner[k][0] = at(r.y, r.x);
          c.corner[k][1] = at(r.y, r.x + r.w);
          c.corner[k][2] = at(r.y + r.h, r.x);
          c.corner[k][3] = at(r.y + r.h, r.x + r.w);
        }
      }
      haar_corners_.push_back(c);
    }
  } else {
    for (const sensor::LbpFeature& f : features.lbp) {
      LbpCorners c;
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) c.grid[i][j] = at(f.y + i * f.h, f.x + j * f.w);
      }
      lbp_corners_.push_back(c);
    }
  }
}

void WindowFeatures::HaarValues(int f, float* out) const {
  const HaarCorners& c = haar_corners_[f];
  const std::vector<int32_t>& table = c.tilted ? tilted_ : sum_;
  const int32_t *a0 = Row(table, c.corner[0][0]), *a1 = Row(table, c.corner[0][1]),
                *a2 = Row(table, c.corner[0][2]), *a3 = Row(table, c.corner[0][3]);
  const int32_t *b0 = Row(table, c.corner[1][0]), *b1 = Row(table, c.corner[1][1]),
                *b2 = Row(table, c.corner[1][2]), *b3 = Row(table, c.corner[1][3]);
  const float wa = c.weight[0], wb = c.weight[1], wc = c.weight[2];
  const float* inv = inverse_norm_.data();
  // CascadeEvaluator::HaarSum: float(weight · float(rect sum)) summed in rectangle order; a
  // third rectangle only when its weight is non-zero, read only when it is positive (else
  // it adds weight · 0 = −0, which changes no sum, so it is left out). Then HaarValue: the
  // float product with the float 1/(A·σ).
  if (c.rects > 2 && wc > 0) {
    const int32_t *c0 = Row(table, c.corner[2][0]), *c1 = Row(table, c.corner[2][1]),
                  *c2 = Row(table, c.corner[2][2]), *c3 = Row(table, c.corner[2][3]);
    for (int i = 0; i < n_; ++i) {
      const float s = wa * static_cast<float>(a0[i] - a1[i] - a2[i] + a3[i]) +
                      wb * static_cast<float>(b0[i] - b1[i] - b2[i] + b3[i]) +
                      wc * static_cast<float>(c0[i] - c1[i] - c2[i] + c3[i]);
      out[i] = s * inv[i];
    }
  } else {
    for (int i = 0; i < n_; ++i) {
      const float s = wa * static_cast<float>(a0[i] - a1[i] - a2[i] + a3[i]) +
                      wb * static_cast<float>(b0[i] - b1[i] - b2[i] + b3[i]);
      out[i] = s * inv[i];
    }
  }
}

void WindowFeatures::LbpCodes(int f, uint8_t* out) const {
  const LbpCorners& c = lbp_corners_[f];
  const int32_t* g[4][4];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) g[i][j] = Row(sum_, c.grid[i][j]);
  }
  // A local count: stores through a byte pointer could otherwise change n_, which keeps the
  // compiler from vectorising.
  const int n = n_;
  for (int k = 0; k < n; ++k) {
    auto block = [&](int i, int j) {
      return g[i][j][k] - g[i][j + 1][k] - g[i + 1][j][k] + g[i + 1][j + 1][k];
    };
    const int centre = block(1, 1);
    // CascadeEvaluator::LbpCode's bit order: clockwise from the top-left block.
    out[k] = static_cast<uint8_t>((block(0, 0) >= centre) << 7 | (block(0, 1) >= centre) << 6 |
                                  (block(0, 2) >= centre) << 5 | (block(1, 2) >= centre) << 4 |
                                  (block(2, 2) >= centre) << 3 | (block(2, 1) >= centre) << 2 |
                                  (block(2, 0) >= centre) << 1 | (block(1, 0) >= centre));
  }
}

void WindowFeatures::Quantise(int f, float* scratch, uint8_t* out) const {
  if (!haar_) {
    LbpCodes(f, out);
    return;
  }
  HaarValues(f, scratch);
  const int n = n_;  // as in LbpCodes
  // Minimum and maximum through integer keys that order like the floats (a float's bits,
  // with the magnitude bits flipped when negative): integer min/max may be reordered, so the
  // compiler vectorises them, which it may not do with float min/max.
  auto key = [](float v) {
    const int32_t b = std::bit_cast<int32_t>(v);
    return b ^ ((b >> 31) & 0x7fffffff);
  };
  int32_t lo = key(scratch[0]), hi = lo;
  for (int i = 1; i < n; ++i) {
    const int32_t k = key(scratch[i]);
    lo = std::min(lo, k);
    hi = std::max(hi, k);
  }
  const float min = std::bit_cast<float>(lo ^ ((lo >> 31) & 0x7fffffff));
  const float max = std::bit_cast<float>(hi ^ ((hi >> 31) & 0x7fffffff));
  // Bins in float arithmetic, which vectorises 4 wide: v − min rounds monotonically, so bins
  // still grow with the value. The scale is capped at 1e30 to be a finite float even when
  // max and min are a few ulps apart; (v − min)·scale then stays within [0, about 256].
  const float scale =
      max > min ? static_cast<float>(std::min(kBins / (static_cast<double>(max) - min), 1e30))
                : 0.0f;
  for (int i = 0; i < n; ++i) {
    const int bin = static_cast<int>((scratch[i] - min) * scale);
    out[i] = static_cast<uint8_t>(bin < kBins - 1 ? bin : kBins - 1);
  }
}

}  // namespace internal
}  // namespace mjr::training
