// CascadeDetector: the scan of OpenCV 4.6's detectMultiScale (CPU path) re-done over our
// CascadeEvaluator, and the grouping of its groupRectangles. See cascade_detector.h.

#include "sensor/cascade_detector.h"

#include <opencv2/imgproc.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace mjr::sensor {
namespace {

constexpr double kGroupEps = 0.2;  // OpenCV's GROUP_EPS in detectMultiScale

// OpenCV's cvRound: to nearest, ties to even (the default rounding mode). The float and the
// double overloads differ where OpenCV's arithmetic is float (scales) or double (factors).
int Round(float v) { return static_cast<int>(std::lrint(v)); }
int Round(double v) { return static_cast<int>(std::lrint(v)); }

std::string SizeText(cv::Size s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

[[noreturn]] void Bad(const std::string& what) {
  throw std::invalid_argument("DetectOptions: " + what);
}

}  // namespace

nlohmann::ordered_json DetectOptions::ToJson() const {
  return {{"scale_factor", scale_factor},
          {"min_neighbors", min_neighbors},
          {"min_size", {min_size.width, min_size.height}},
          {"max_size", {max_size.width, max_size.height}},
          {"edge_pruning", edges.enabled},
          {"canny_low", edges.canny_low},
          {"canny_high", edges.canny_high},
          {"min_edge_density", edges.min_density}};
}

void DetectOptions::Validate() const {
  if (!(std::isfinite(scale_factor) && scale_factor > 1)) {
    std::ostringstream s;
    s << "scale_factor (" << scale_factor << ") must be finite and > 1";
    Bad(s.str());
  }
  if (min_neighbors < 0) Bad("min_neighbors (" + std::to_string(min_neighbors) + ") must be >= 0");
  if (min_size.width < 0 || min_size.height < 0)
    Bad("min_size (" + SizeText(min_size) + ") must not be negative");
  if (max_size.width < 0 || max_size.height < 0)
    Bad("max_size (" + SizeText(max_size) + ") must not be negative");
  if (max_size.width > 0 && max_size.height > 0 &&
      (min_size.width > max_size.width || min_size.height > max_size.height))
    Bad("min_size (" + SizeText(min_size) + ") must not exceed max_size (" + SizeText(max_size) +
        ")");
  if (edges.enabled) {
    const EdgePruning& e = edges;
    if (!(std::isfinite(e.canny_low) && e.canny_low >= 0 && std::isfinite(e.canny_high) &&
          e.canny_high >= e.canny_low)) {
      std::ostringstream s;
      s << "Canny thresholds (" << e.canny_low << ", " << e.canny_high
        << ") must be finite, >= 0 and low <= high";
      Bad(s.str());
    }
    if (!(e.min_density >= 0 && e.min_density <= 1)) {
      std::ostringstream s;
      s << "min_edge_density (" << e.min_density << ") must be in [0, 1]";
      Bad(s.str());
    }
  }
}

namespace internal {

cv::Rect CentralPart(const cv::Rect& box, double centre) {
  const int w = std::max(1, static_cast<int>(std::lround(box.width * centre)));
  const int h = std::max(1, static_cast<int>(std::lround(box.height * centre)));
  return {box.x + (box.width - w) / 2, box.y + (box.height - h) / 2, w, h};
}

cv::Size LevelSize(cv::Size image, float s) {
  return cv::Size(Round(image.width / s), Round(image.height / s));  // int / float: float
}

IntegralImages PyramidLevel(const cv::Mat& grey, cv::Size size, bool tilted) {
  // OpenCV 4.6 resizes the whole image to the rounded size with the bit-exact bilinear
  // filter (plain INTER_LINEAR differs by a grey level here and there, which moves
  // detections) and integrates it; its per-scale integrals, packed in one buffer, equal
  // IntegralImages of the resized image.
  cv::Mat level;
  cv::resize(grey, level, size, 0, 0, cv::INTER_LINEAR_EXACT);
  return IntegralImages::Of(level, tilted);
}

std::vector<float> DetectionScales(cv::Size image, cv::Size window, const DetectOptions& options) {
  std::vector<float> all, scales;
  // OpenCV returns before anything else when the model's window does not fit.
  if (image.width < window.width || image.height < window.height) return scales;
  const cv::Size max_size =
      options.max_size.width == 0 || options.max_size.height == 0 ? image : options.max_size;

  // Every scale whose window fits in the image. OpenCV multiplies a double factor and
  // rounds the double window size; the list keeps the factors as floats.
  for (double f = 1;; f *= options.scale_factor) {
    const double w = window.width * f, h = window.height * f;
    if (!(w <= image.width + 1.0 && h <= image.height + 1.0)) break;  // also stops at inf
    if (Round(w) > image.width || Round(h) > image.height) break;
    all.push_back(static_cast<float>(f));
  }
  // From here window sizes come from the float factors (int × float is float arithmetic).
  auto window_at = [&](float s) {
    return cv::Size(Round(window.width * s), Round(window.height * s));
  };
  for (float s : all) {
    const cv::Size ws = window_at(s);
    if (ws.width > max_size.width || ws.height > max_size.height) break;
    if (ws.width < options.min_size.width || ws.height < options.min_size.height) continue;
    scales.push_back(s);
  }
  // No scale between min_size and max_size (say min_size == max_size between two scales):
  // OpenCV then scans the one scale whose window is nearest to min_size (squared distance,
  // first of equals), whatever max_size says.
  if (scales.empty() && !all.empty()) {
    size_t best = 0;
    double best_d = 0;
    for (size_t i = 0; i < all.size(); ++i) {
      const cv::Size ws = window_at(all[i]);
      const double dw = options.min_size.width - ws.width, dh = options.min_size.height - ws.height;
      const double d = dw * dw + dh * dh;
      if (i == 0 || best_d > d) {
        best = i;
        best_d = d;
      }
    }
    scales.push_back(all[best]);
  }
  return scales;
}

std::vector<cv::Rect> GroupRectangles(const std::vector<cv::Rect>& rects, int group_threshold,
                                      double eps, std::vector<int>* weights,
                                      const std::vector<double>* level_weights,
                                      std::vector<double>* out_level_weights) {
  if (level_weights && level_weights->size() != rects.size())
    throw std::invalid_argument("GroupRectangles: " + std::to_string(level_weights->size()) +
                                " level weights for " + std::to_string(rects.size()) +
                                " rectangles");
  if (group_threshold <= 0 || rects.empty()) {
    if (weights) weights->assign(rects.size(), 1);
    if (out_level_weights) {
      if (level_weights)
        *out_level_weights = *level_weights;
      else
        out_level_weights->assign(rects.size(), 0);
    }
    return rects;
  }
  // OpenCV's SimilarRects: every edge within eps × the mean of the smaller sides.
  auto similar = [eps](const cv::Rect& a, const cv::Rect& b) {
    const double delta = eps * (std::min(a.width, b.width) + std::min(a.height, b.height)) * 0.5;
    return std::abs(a.x - b.x) <= delta && std::abs(a.y - b.y) <= delta &&
           std::abs(a.x + a.width - b.x - b.width) <= delta &&
           std::abs(a.y + a.height - b.y - b.height) <= delta;
  };

  // Clusters: connected components of the similarity graph (cv::partition), numbered in
  // order of their first member. Components do not depend on the order pairs are joined in,
  // so the pairs are found in a sweep by x: a rectangle similar to r lies at most
  // eps · (r.width + r.height) / 2 to its right (that bounds delta), which keeps a scan of
  // tens of thousands of windows (ROC with few stages) far from quadratic.
  const int n = static_cast<int>(rects.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<int> by_x(n);
  std::iota(by_x.begin(), by_x.end(), 0);
  std::stable_sort(by_x.begin(), by_x.end(),
                   [&rects](int a, int b) { return rects[a].x < rects[b].x; });
  for (int a = 0; a < n; ++a) {
    const cv::Rect& ra = rects[by_x[a]];
    const double reach = eps * (ra.width + ra.height) * 0.5;
    for (int b = a + 1; b < n && rects[by_x[b]].x - ra.x <= reach; ++b) {
      if (similar(ra, rects[by_x[b]])) {
        const int i = find(by_x[a]), j = find(by_x[b]);
        if (i != j) parent[std::max(i, j)] = std::min(i, j);
      }
    }
  }
  std::vector<int> class_of_root(n, -1);
  std::vector<cv::Rect> sums;
  std::vector<int> counts;
  std::vector<double> best_weight;
  for (int i = 0; i < n; ++i) {
    int& c = class_of_root[find(i)];
    if (c < 0) {
      c = static_cast<int>(sums.size());
      sums.emplace_back();
      counts.push_back(0);
      best_weight.push_back(-std::numeric_limits<double>::infinity());
    }
    sums[c].x += rects[i].x;
    sums[c].y += rects[i].y;
    sums[c].width += rects[i].width;
    sums[c].height += rects[i].height;
    ++counts[c];
    if (level_weights) best_weight[c] = std::max(best_weight[c], (*level_weights)[i]);
  }

  // The mean of each cluster, as OpenCV computes it: float reciprocal, float products.
  const int classes = static_cast<int>(sums.size());
  std::vector<cv::Rect> means(classes);
  for (int c = 0; c < classes; ++c) {
    const float s = 1.f / static_cast<float>(counts[c]);
    means[c] =
        cv::Rect(Round(static_cast<float>(sums[c].x) * s), Round(static_cast<float>(sums[c].y) * s),
                 Round(static_cast<float>(sums[c].width) * s),
                 Round(static_cast<float>(sums[c].height) * s));
  }

  // Keep clusters with more than group_threshold members, but drop one that lies inside
  // another such cluster's mean grown by eps when that one has more than max(3, n1) members,
  // or when this one has fewer than 3 (a small face inside a large one).
  std::vector<cv::Rect> out;
  if (weights) weights->clear();
  if (out_level_weights) out_level_weights->clear();
  for (int i = 0; i < classes; ++i) {
    const cv::Rect& r1 = means[i];
    const int n1 = counts[i];
    if (n1 <= group_threshold) continue;
    bool inside = false;
    for (int j = 0; j < classes && !inside; ++j) {
      const int n2 = counts[j];
      if (j == i || n2 <= group_threshold) continue;
      const cv::Rect& r2 = means[j];
      const int dx = Round(r2.width * eps), dy = Round(r2.height * eps);
      inside = r1.x >= r2.x - dx && r1.y >= r2.y - dy && r1.x + r1.width <= r2.x + r2.width + dx &&
               r1.y + r1.height <= r2.y + r2.height + dy && (n2 > std::max(3, n1) || n1 < 3);
    }
    if (inside) continue;
    out.push_back(r1);
    if (weights) weights->push_back(n1);
    if (out_level_weights) out_level_weights->push_back(level_weights ? best_weight[i] : 0);
  }
  return out;
}

}  // namespace internal

CascadeDetector::CascadeDetector(const CascadeModel& model) : evaluator_(model) {}

// What one scan of an image found: the accepted windows of the whole cascade with their
// last stage's sums, or (all_stages) every window that passed at least one stage with the
// sums of all the stages it was evaluated on, `stride` values per window.
struct CascadeDetector::Scan {
  std::vector<cv::Rect> boxes;
  std::vector<int> passed;
  std::vector<double> sums;
  int stride = 1;
  DetectStats stats;
};

CascadeDetector::Scan CascadeDetector::Run(const cv::Mat& grey, const DetectOptions& options,
                                           bool all_stages, const WindowMask* mask,
                                           const cv::Mat* edge_integral,
                                           const ImagePyramid* pyramid) const {
  options.Validate();
  Scan out;
  const int stages = evaluator_.stage_count();
  out.stride = all_stages ? std::max(stages, 1) : 1;
  if (grey.empty()) return out;
  if (grey.type() != CV_8UC1)
    throw std::invalid_argument("CascadeDetector::Detect: expected a CV_8UC1 image, got type " +
                                std::to_string(grey.type()));
  const CascadeModel& model = evaluator_.model();
  const cv::Size window(model.width, model.height);
  const std::vector<float> scales = internal::DetectionScales(grey.size(), window, options);
  if (scales.empty()) return out;

  // Edge pruning: the count of Canny edge pixels of the original image in each window, from
  // the integral of the edge map.
  cv::Mat edge_sum;
  if (options.edges.enabled && edge_integral) {
    if (edge_integral->type() != CV_32SC1 || edge_integral->rows != grey.rows + 1 ||
        edge_integral->cols != grey.cols + 1)
      throw std::invalid_argument("CascadeDetector: the edge integral must be CV_32S of " +
                                  SizeText({grey.cols + 1, grey.rows + 1}) + ", got " +
                                  SizeText(edge_integral->size()));
    edge_sum = *edge_integral;
  } else if (options.edges.enabled) {
    edge_sum = EdgeIntegral(grey, options.edges);
  }
  auto too_flat = [&](const cv::Rect& r) {
    const cv::Rect c = r & cv::Rect(0, 0, grey.cols, grey.rows);
    if (c.area() <= 0) return true;
    const int n = edge_sum.at<int>(c.y, c.x) - edge_sum.at<int>(c.y, c.x + c.width) -
                  edge_sum.at<int>(c.y + c.height, c.x) +
                  edge_sum.at<int>(c.y + c.height, c.x + c.width);
    return n < options.edges.min_density * c.area();
  };

  // The caller's mask: the count of candidate pixels in the central part of each window,
  // from the integral it carries.
  if (mask) {
    if (mask->integral.type() != CV_32SC1 || mask->integral.rows != grey.rows + 1 ||
        mask->integral.cols != grey.cols + 1)
      throw std::invalid_argument("CascadeDetector: the window mask must be made from an image of " +
                                  SizeText(grey.size()) + ", got an integral of " +
                                  SizeText(mask->integral.size()));
    if (!(mask->centre > 0 && mask->centre <= 1) || !(mask->min_share >= 0 && mask->min_share <= 1))
      throw std::invalid_argument("CascadeDetector: window mask centre " +
                                  std::to_string(mask->centre) + " or share " +
                                  std::to_string(mask->min_share) + " out of range");
  }
  auto masked_out = [&](const cv::Rect& r) {
    const cv::Rect c = internal::CentralPart(r, mask->centre) & cv::Rect(0, 0, grey.cols, grey.rows);
    if (c.area() <= 0) return true;
    const cv::Mat& sum = mask->integral;
    const int n = sum.at<int>(c.y, c.x) - sum.at<int>(c.y, c.x + c.width) -
                  sum.at<int>(c.y + c.height, c.x) + sum.at<int>(c.y + c.height, c.x + c.width);
    return n < mask->min_share * c.area();
  };

  // OpenCV splits each scale's rows into the same number of stripes, one per 32 window
  // positions of the first scale's row, each a whole number of steps high; rows past the
  // last stripe are never scanned (it can drop the bottom row of windows).
  auto resized_size = [&](float s) { return internal::LevelSize(grey.size(), s); };
  if (pyramid && pyramid->image_size() != grey.size())
    throw std::invalid_argument("CascadeDetector: the pyramid is of an image of " +
                                SizeText(pyramid->image_size()) + ", not " + SizeText(grey.size()));
  auto working_size = [&](cv::Size resized) {  // window positions per row and column
    return cv::Size(std::max(resized.width + 1 - window.width, 0),
                    std::max(resized.height + 1 - window.height, 0));
  };
  const int stripes =
      static_cast<int>(std::ceil(working_size(resized_size(scales[0])).width / 32.0));
  if (stripes == 0) return out;

  struct Row {
    std::vector<cv::Rect> boxes;
    std::vector<int> passed;
    std::vector<double> sums;
    long windows = 0, pruned = 0, masked = 0;
  };
  // Scales and, inside each, rows as nested tasks (TBB's work stealing balances one scan
  // across the cores, and several scans run side by side, as the vision sensor runs its
  // cascades), each into its own slot, concatenated in scale then row order: the result
  // does not depend on the number of threads or on which thread ran what.
  std::vector<std::vector<Row>> by_scale(scales.size());
  tbb::parallel_for(size_t{0}, scales.size(), [&](size_t si) {
    const float s = scales[si];
    const cv::Size resized = resized_size(s);
    const cv::Size positions = working_size(resized);
    const int step = s >= 2 ? 1 : 2;
    const int stripe = std::max((positions.height / step + stripes - 1) / stripes, 1) * step;
    const int y_end = std::min(stripes * stripe, positions.height);
    if (y_end <= 0) return;

    // The pyramid level: the caller's (made once for several cascades) or its own.
    const IntegralImages* shared = pyramid ? pyramid->Level(resized) : nullptr;
    if (shared && evaluator_.needs_tilted() && shared->tilted.empty()) shared = nullptr;
    IntegralImages own;
    if (!shared) own = internal::PyramidLevel(grey, resized, evaluator_.needs_tilted());
    const WindowScanner scanner(evaluator_, shared ? *shared : own);
    const cv::Size box(Round(window.width * s), Round(window.height * s));

    const int rows = (y_end + step - 1) / step;
    std::vector<Row>& found = by_scale[si];
    found.resize(rows);
    tbb::parallel_for(tbb::blocked_range<int>(0, rows), [&](const tbb::blocked_range<int>& range) {
      std::vector<double> sums(std::max(stages, 1));
      for (int r = range.begin(); r < range.end(); ++r) {
        const int y = r * step;
        Row& row = found[r];
        for (int x = 0; x < positions.width; x += step) {
          const cv::Rect rect(Round(static_cast<float>(x) * s), Round(static_cast<float>(y) * s),
                              box.width, box.height);
          ++row.windows;
          // A pruned window counts as rejected by the first stage: it skips the next
          // position too.
          if (options.edges.enabled && too_flat(rect)) {
            ++row.pruned;
            x += step;
            continue;
          }
          if (mask && masked_out(rect)) {
            ++row.masked;
            x += step;
            continue;
          }
          const int passed = scanner.StagesPassed(x, y, sums.data());
          if (all_stages ? passed >= 1 : passed == stages) {
            row.boxes.push_back(rect);
            row.passed.push_back(passed);
            if (all_stages)
              row.sums.insert(row.sums.end(), sums.begin(), sums.begin() + out.stride);
            else
              row.sums.push_back(stages > 0 ? sums[stages - 1] : 0);
          }
          // A window rejected by the first stage skips the next position too.
          if (passed == 0) x += step;
        }
      }
    });
  });
  for (std::vector<Row>& found : by_scale) {
    for (Row& row : found) {
      out.boxes.insert(out.boxes.end(), row.boxes.begin(), row.boxes.end());
      out.passed.insert(out.passed.end(), row.passed.begin(), row.passed.end());
      out.sums.insert(out.sums.end(), row.sums.begin(), row.sums.end());
      out.stats.windows += row.windows;
      out.stats.pruned += row.pruned;
      out.stats.masked += row.masked;
    }
  }
  return out;
}

std::vector<Detection> CascadeDetector::Group(const cv::Mat& grey, const DetectOptions& options,
                                              const std::vector<cv::Rect>& boxes,
                                              const std::vector<double>& weights) const {
  // Group, then clip to the image (cv::CascadeClassifier clips after grouping).
  std::vector<int> counts;
  std::vector<double> scores;
  const std::vector<cv::Rect> grouped = internal::GroupRectangles(
      boxes, options.min_neighbors, kGroupEps, &counts, &weights, &scores);
  const cv::Rect image(0, 0, grey.cols, grey.rows);
  std::vector<Detection> kept;
  for (size_t i = 0; i < grouped.size(); ++i) {
    const cv::Rect r = grouped[i] & image;
    if (r.area() > 0) kept.push_back({r, counts[i], scores[i]});
  }
  std::sort(kept.begin(), kept.end(), [](const Detection& a, const Detection& b) {
    return std::tie(a.box.x, a.box.y, a.box.width, a.box.height, a.neighbors, a.score) <
           std::tie(b.box.x, b.box.y, b.box.width, b.box.height, b.neighbors, b.score);
  });
  return kept;
}

std::vector<Detection> CascadeDetector::DetectScored(const cv::Mat& grey,
                                                     const DetectOptions& options,
                                                     DetectStats* stats,
                                                     const WindowMask* mask,
                                                     const cv::Mat* edge_integral,
                                                     const ImagePyramid* pyramid) const {
  const Scan scan = Run(grey, options, false, mask, edge_integral, pyramid);
  if (stats) *stats = scan.stats;
  if (scan.boxes.empty()) return {};
  return Group(grey, options, scan.boxes, scan.sums);
}

ImagePyramid ImagePyramid::Of(const cv::Mat& grey, const std::vector<Use>& uses) {
  if (grey.type() != CV_8UC1)
    throw std::invalid_argument("ImagePyramid: expected a CV_8UC1 image, got type " +
                                std::to_string(grey.type()));
  // Each level size any use scans, and whether one of them needs the tilted integral.
  std::map<std::pair<int, int>, bool> wanted;
  for (const Use& u : uses) {
    if (!u.detector || !u.options) throw std::invalid_argument("ImagePyramid: a use without a detector or options");
    const CascadeModel& model = u.detector->evaluator().model();
    const bool tilted = u.detector->evaluator().needs_tilted();
    for (float s : internal::DetectionScales(grey.size(), {model.width, model.height}, *u.options)) {
      const cv::Size z = internal::LevelSize(grey.size(), s);
      bool& t = wanted[{z.width, z.height}];
      t = t || tilted;
    }
  }
  ImagePyramid p;
  p.image_ = grey.size();
  for (const auto& [z, tilted] : wanted) p.levels_.push_back({cv::Size(z.first, z.second), {}});
  tbb::parallel_for(size_t{0}, p.levels_.size(), [&](size_t i) {
    const cv::Size z = p.levels_[i].first;
    p.levels_[i].second = internal::PyramidLevel(grey, z, wanted.at({z.width, z.height}));
  });
  return p;
}

const IntegralImages* ImagePyramid::Level(cv::Size size) const {
  const auto it = std::lower_bound(levels_.begin(), levels_.end(), size, [](const auto& l, cv::Size z) {
    return std::make_pair(l.first.width, l.first.height) < std::make_pair(z.width, z.height);
  });
  return it != levels_.end() && it->first == size ? &it->second : nullptr;
}

WindowMask WindowMask::Of(const cv::Mat& candidates, double centre, double min_share) {
  if (candidates.type() != CV_8UC1)
    throw std::invalid_argument("WindowMask: candidates must be CV_8UC1, got type " +
                                std::to_string(candidates.type()));
  WindowMask m;
  cv::Mat ones;
  cv::threshold(candidates, ones, 0, 1, cv::THRESH_BINARY);
  cv::integral(ones, m.integral, CV_32S);
  m.centre = centre;
  m.min_share = min_share;
  return m;
}

cv::Mat CascadeDetector::EdgeIntegral(const cv::Mat& grey, const EdgePruning& edges) {
  cv::Mat map, sum;
  cv::Canny(grey, map, edges.canny_low, edges.canny_high);
  cv::integral(map / 255, sum, CV_32S);
  return sum;
}

std::vector<cv::Rect> CascadeDetector::Detect(const cv::Mat& grey, const DetectOptions& options,
                                              std::vector<int>* neighbors) const {
  const std::vector<Detection> found = DetectScored(grey, options);
  if (neighbors) neighbors->clear();
  std::vector<cv::Rect> out;
  out.reserve(found.size());
  for (const Detection& d : found) {
    out.push_back(d.box);
    if (neighbors) neighbors->push_back(d.neighbors);
  }
  return out;
}

std::vector<std::vector<Detection>> CascadeDetector::DetectByStages(
    const cv::Mat& grey, const DetectOptions& options) const {
  const Scan scan = Run(grey, options, true);
  const int stages = evaluator_.stage_count();
  std::vector<std::vector<Detection>> out(stages);
  std::vector<cv::Rect> boxes;
  std::vector<double> weights;
  for (int k = 1; k <= stages; ++k) {
    boxes.clear();
    weights.clear();
    for (size_t w = 0; w < scan.boxes.size(); ++w) {
      if (scan.passed[w] < k) continue;
      boxes.push_back(scan.boxes[w]);
      weights.push_back(scan.sums[w * scan.stride + k - 1]);
    }
    if (!boxes.empty()) out[k - 1] = Group(grey, options, boxes, weights);
  }
  return out;
}

}  // namespace mjr::sensor
