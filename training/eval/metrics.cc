#include "training/eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>
#include <stdexcept>

#include "common/check.h"

namespace mjr::training {
namespace {

// Area of a box in pixels, 0 for an empty one (64-bit: large boxes do not overflow).
double Area(const cv::Rect& r) {
  if (r.width <= 0 || r.height <= 0) return 0;
  return static_cast<double>(r.width) * static_cast<double>(r.height);
}

// A bin edge with at least one decimal and as many more as it needs (up to six):
// 1 -> "1.0", 0.25 -> "0.25".
std::string EdgeText(double v) {
  char buf[64];
  for (int digits = 1; digits <= 6; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    if (std::fabs(std::strtod(buf, nullptr) - v) <= 1e-9 * std::max(1.0, std::fabs(v))) break;
  }
  return buf;
}

// Checks that a test set's matches are sized to their detections and truth.
void CheckSized(const ImageResult& r, size_t image) {
  MJR_CHECK_MSG(
      r.match.outcome.size() == r.dets.size() && r.match.truth_of.size() == r.dets.size() &&
          r.match.on_painted.size() == r.dets.size() && r.match.matched_by.size() == r.truth.size(),
      "image " << image << ": match not made for its " << r.dets.size() << " detection(s) and "
               << r.truth.size() << " truth box(es)");
}

}  // namespace

double IoU(const cv::Rect& a, const cv::Rect& b) {
  const double inter = Area(a & b);
  const double uni = Area(a) + Area(b) - inter;
  return uni > 0 ? inter / uni : 0.0;
}

ImageMatch MatchImage(const std::vector<TruthBox>& truth, const std::vector<ScoredBox>& dets,
                      double min_iou) {
  if (!(min_iou > 0 && min_iou <= 1)) {
    throw std::invalid_argument("MatchImage: min_iou (" + std::to_string(min_iou) +
                                ") must be in (0, 1]");
  }
  for (size_t d = 0; d < dets.size(); ++d) {
    if (!std::isfinite(dets[d].score)) {
      throw std::invalid_argument("MatchImage: detection " + std::to_string(d) + " has score " +
                                  std::to_string(dets[d].score) + "; scores must be finite");
    }
  }
  ImageMatch m;
  m.outcome.assign(dets.size(), Outcome::kFalse);
  m.truth_of.assign(dets.size(), -1);
  m.matched_by.assign(truth.size(), -1);
  m.on_painted.assign(dets.size(), 0);

  // Visit detections by descending score, ties by ascending index.
  std::vector<int> order(dets.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return dets[a].score > dets[b].score; });

  for (const int d : order) {
    // The best unmatched counted box (strict > keeps the lowest index on ties).
    int best = -1;
    double best_iou = min_iou;
    for (size_t t = 0; t < truth.size(); ++t) {
      if (truth[t].kind != TruthBox::kCounted || m.matched_by[t] >= 0) continue;
      const double iou = IoU(dets[d].box, truth[t].box);
      if (iou >= best_iou && (best < 0 || iou > best_iou)) {
        best = static_cast<int>(t);
        best_iou = iou;
      }
    }
    if (best >= 0) {
      m.outcome[d] = Outcome::kTrue;
      m.truth_of[d] = best;
      m.matched_by[best] = d;
      continue;
    }
    // Else an ignore box may absorb it (any number of detections each).
    int ignore = -1;
    double ignore_iou = min_iou;
    for (size_t t = 0; t < truth.size(); ++t) {
      if (truth[t].kind != TruthBox::kIgnore) continue;
      const double iou = IoU(dets[d].box, truth[t].box);
      if (iou >= ignore_iou && (ignore < 0 || iou > ignore_iou)) {
        ignore = static_cast<int>(t);
        ignore_iou = iou;
      }
    }
    if (ignore >= 0) {
      m.outcome[d] = Outcome::kIgnored;
      m.truth_of[d] = ignore;
      continue;
    }
    // Else false; flagged when it sits on a painted face.
    for (const TruthBox& t : truth) {
      if (t.kind == TruthBox::kPainted && IoU(dets[d].box, t.box) >= min_iou) {
        m.on_painted[d] = 1;
        break;
      }
    }
  }
  return m;
}

Summary Summarise(const std::vector<ImageResult>& results) {
  Summary s;
  s.images = static_cast<long>(results.size());
  std::vector<std::pair<double, bool>> pooled;
  for (size_t i = 0; i < results.size(); ++i) {
    const ImageResult& r = results[i];
    CheckSized(r, i);
    for (const TruthBox& t : r.truth) s.positives += t.kind == TruthBox::kCounted;
    for (size_t d = 0; d < r.dets.size(); ++d) {
      switch (r.match.outcome[d]) {
        case Outcome::kTrue:
          ++s.true_positives;
          pooled.emplace_back(r.dets[d].score, true);
          break;
        case Outcome::kFalse:
          ++s.false_positives;
          s.painted_false += r.match.on_painted[d] != 0;
          pooled.emplace_back(r.dets[d].score, false);
          break;
        case Outcome::kIgnored:
          ++s.ignored;
          break;
      }
    }
  }
  const long counted = s.true_positives + s.false_positives;
  s.recall = s.positives > 0 ? static_cast<double>(s.true_positives) / s.positives : 0.0;
  s.false_share = counted > 0 ? static_cast<double>(s.false_positives) / counted : 0.0;
  s.fppi = s.images > 0 ? static_cast<double>(s.false_positives) / s.images : 0.0;
  s.precision = counted > 0 ? static_cast<double>(s.true_positives) / counted : 1.0;
  s.ap50 = AveragePrecision101(std::move(pooled), s.positives);
  return s;
}

double AveragePrecision101(std::vector<std::pair<double, bool>> score_is_true, long positives) {
  if (positives <= 0) return 0.0;
  std::stable_sort(score_is_true.begin(), score_is_true.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });

  // Cumulative precision and recall after each detection.
  const size_t n = score_is_true.size();
  std::vector<double> precision(n), recall(n);
  long tp = 0;
  for (size_t i = 0; i < n; ++i) {
    tp += score_is_true[i].second;
    precision[i] = static_cast<double>(tp) / static_cast<double>(i + 1);
    recall[i] = static_cast<double>(tp) / static_cast<double>(positives);
  }
  // Precision envelope: non-increasing from the right.
  for (size_t i = n; i-- > 1;) precision[i - 1] = std::max(precision[i - 1], precision[i]);

  // Sample at r = k / 100 (recall is non-decreasing, so the first index is a lower bound).
  double sum = 0;
  for (int k = 0; k <= 100; ++k) {
    const double r = k / 100.0;
    const auto it = std::lower_bound(recall.begin(), recall.end(), r);
    if (it != recall.end()) sum += precision[it - recall.begin()];
  }
  return sum / 101.0;
}

std::vector<Bin> RecallByValue(const std::vector<ImageResult>& results,
                               const std::vector<double>& edges,
                               const std::function<double(const TruthBox&)>& value,
                               const std::string& unit) {
  if (edges.size() < 2) {
    throw std::invalid_argument("RecallByValue: needs at least two edges, got " +
                                std::to_string(edges.size()));
  }
  for (size_t i = 0; i < edges.size(); ++i) {
    if (!std::isfinite(edges[i]) || (i > 0 && !(edges[i] > edges[i - 1]))) {
      throw std::invalid_argument("RecallByValue: edge " + std::to_string(i) + " (" +
                                  std::to_string(edges[i]) +
                                  ") is not finite and above the one before");
    }
  }
  std::vector<Bin> bins(edges.size() - 1);
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    bins[i].lo = edges[i];
    bins[i].hi = edges[i + 1];
    bins[i].label = EdgeText(edges[i]) + "-" + EdgeText(edges[i + 1]);
    if (!unit.empty()) bins[i].label += " " + unit;
  }

  // Count each counted box into the bin whose [lo, hi) holds its value.
  for (size_t i = 0; i < results.size(); ++i) {
    const ImageResult& r = results[i];
    CheckSized(r, i);
    for (size_t t = 0; t < r.truth.size(); ++t) {
      if (r.truth[t].kind != TruthBox::kCounted) continue;
      const double v = value(r.truth[t]);
      if (!(v >= edges.front() && v < edges.back())) continue;  // outside, or NaN
      const size_t b = std::upper_bound(edges.begin(), edges.end(), v) - edges.begin() - 1;
      ++bins[b].positives;
      bins[b].found += r.match.matched_by[t] >= 0;
    }
  }
  for (Bin& b : bins) {
    b.recall = b.positives > 0 ? static_cast<double>(b.found) / b.positives : 0.0;
  }
  return bins;
}

std::vector<Bin> RecallByTag(const std::vector<ImageResult>& results,
                             const std::function<std::string(const ImageResult&)>& tag) {
  std::map<std::string, Bin> by_tag;  // sorted by label
  for (size_t i = 0; i < results.size(); ++i) {
    const ImageResult& r = results[i];
    CheckSized(r, i);
    const std::string label = tag(r);
    Bin& b = by_tag[label];
    b.label = label;
    for (size_t t = 0; t < r.truth.size(); ++t) {
      if (r.truth[t].kind != TruthBox::kCounted) continue;
      ++b.positives;
      b.found += r.match.matched_by[t] >= 0;
    }
  }
  std::vector<Bin> bins;
  for (auto& [label, b] : by_tag) {
    b.recall = b.positives > 0 ? static_cast<double>(b.found) / b.positives : 0.0;
    bins.push_back(std::move(b));
  }
  return bins;
}

bool RocIsMonotone(const std::vector<RocPoint>& points) {
  std::vector<RocPoint> sorted = points;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const RocPoint& a, const RocPoint& b) { return a.stages < b.stages; });
  for (size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i].recall > sorted[i - 1].recall || sorted[i].fppi > sorted[i - 1].fppi) {
      return false;
    }
  }
  return true;
}

}  // namespace mjr::training
