#include "sensor/cascade_evaluator.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace mjr::sensor {
namespace {

constexpr float kThresholdEps = 1e-5f;  // OpenCV's THRESHOLD_EPS, subtracted in float

}  // namespace

IntegralImages IntegralImages::Of(const cv::Mat& grey, bool with_tilted) {
  if (grey.type() != CV_8UC1)
    throw std::invalid_argument("IntegralImages: expected an 8-bit grey image");
  IntegralImages ii;
  if (with_tilted) {
    cv::integral(grey, ii.sum, ii.sqsum, ii.tilted, CV_32S, CV_32S);
  } else {
    cv::integral(grey, ii.sum, ii.sqsum, CV_32S, CV_32S);
  }
  return ii;
}

int IntegralImages::RectSum(int x, int y, int w, int h) const {
  return sum.at<int>(y, x) - sum.at<int>(y, x + w) - sum.at<int>(y + h, x) +
         sum.at<int>(y + h, x + w);
}

int IntegralImages::TiltedSum(int x, int y, int w, int h) const {
  return tilted.at<int>(y, x) - tilted.at<int>(y + h, x - h) - tilted.at<int>(y + w, x + w) +
         tilted.at<int>(y + w + h, x + w - h);
}

CascadeEvaluator::CascadeEvaluator(const CascadeModel& model) : model_(model) {
  model_.Validate();
  for (const CascadeStage& s : model_.stages) {
    Stage st;
    st.threshold = static_cast<float>(s.threshold) - kThresholdEps;
    st.first_tree = static_cast<int>(trees_.size());
    st.trees = static_cast<int>(s.trees.size());
    for (const CascadeTree& t : s.trees) {
      trees_.push_back({static_cast<int>(nodes_.size()), static_cast<int>(leaves_.size())});
      for (const CascadeNode& n : t.nodes) {
        nodes_.push_back({n.left, n.right, n.feature, static_cast<float>(n.threshold), n.subset});
        needs_tilted_ = needs_tilted_ ||
                        (model_.type == CascadeFeatureType::kHaar && model_.haar[n.feature].tilted);
      }
      for (double v : t.leaves) leaves_.push_back(static_cast<float>(v));
    }
    stages_.push_back(st);
  }
}

double CascadeEvaluator::InverseNorm(const IntegralImages& ii, int x, int y) const {
  const int nx = x + 1, ny = y + 1, nw = model_.width - 2, nh = model_.height - 2;
  const int valsum = ii.RectSum(nx, ny, nw, nh);
  const int* q = ii.sqsum.ptr<int>(0);
  const int step = static_cast<int>(ii.sqsum.step1());
  // 32-bit squared sums read as unsigned, as OpenCV does.
  const unsigned valsqsum =
      static_cast<unsigned>(q[ny * step + nx] - q[ny * step + nx + nw] - q[(ny + nh) * step + nx] +
                            q[(ny + nh) * step + nx + nw]);
  const double area = static_cast<double>(nw) * nh;
  const double nf = area * valsqsum - static_cast<double>(valsum) * valsum;
  if (!(nf > 0)) return 0;
  return static_cast<float>(1.0 / std::sqrt(nf));
}

float CascadeEvaluator::HaarSum(const IntegralImages& ii, int f, int x, int y) const {
  const HaarFeature& h = model_.haar[f];
  auto rect_sum = [&](const HaarRect& r) {
    return h.tilted ? ii.TiltedSum(x + r.x, y + r.y, r.w, r.h)
                    : ii.RectSum(x + r.x, y + r.y, r.w, r.h);
  };
  float ret = h.rects[0].weight * static_cast<float>(rect_sum(h.rects[0])) +
              h.rects[1].weight * static_cast<float>(rect_sum(h.rects[1]));
  // OpenCV reads the third rectangle only when its weight is positive, and adds it when the
  // weight is non-zero.
  if (h.rects.size() > 2 && h.rects[2].weight != 0.0f) {
    const int s = h.rects[2].weight > 0 ? rect_sum(h.rects[2]) : 0;
    ret += h.rects[2].weight * static_cast<float>(s);
  }
  return ret;
}

double CascadeEvaluator::HaarValue(const IntegralImages& ii, int f, int x, int y,
                                   double inverse_norm) const {
  return static_cast<double>(HaarSum(ii, f, x, y)) * inverse_norm;
}

int CascadeEvaluator::LbpCode(const IntegralImages& ii, int f, int x, int y) const {
  const LbpFeature& l = model_.lbp[f];
  auto block = [&](int i, int j) {
    return ii.RectSum(x + l.x + j * l.w, y + l.y + i * l.h, l.w, l.h);
  };
  const int c = block(1, 1);
  return (block(0, 0) >= c ? 128 : 0) | (block(0, 1) >= c ? 64 : 0) | (block(0, 2) >= c ? 32 : 0) |
         (block(1, 2) >= c ? 16 : 0) | (block(2, 2) >= c ? 8 : 0) | (block(2, 1) >= c ? 4 : 0) |
         (block(2, 0) >= c ? 2 : 0) | (block(1, 0) >= c ? 1 : 0);
}

int CascadeEvaluator::StagesPassed(const IntegralImages& ii, int x, int y) const {
  // OpenCV: the window must satisfy x + W < sum.cols (the integral is one wider).
  if (x < 0 || y < 0 || x + model_.width >= ii.sum.cols || y + model_.height >= ii.sum.rows)
    return -1;
  const bool haar = model_.type == CascadeFeatureType::kHaar;
  double inverse_norm = 0;
  if (haar) {
    inverse_norm = InverseNorm(ii, x, y);
    const double area = static_cast<double>(model_.width - 2) * (model_.height - 2);
    if (!(inverse_norm > 0) || !(area * inverse_norm < 0.1)) return -1;
  }
  for (int si = 0; si < stage_count(); ++si) {
    const Stage& st = stages_[si];
    double sum = 0;
    for (int ti = st.first_tree; ti < st.first_tree + st.trees; ++ti) {
      const Tree& t = trees_[ti];
      int idx = 0;
      do {
        const Node& n = nodes_[t.first_node + idx];
        if (haar) {
          idx = HaarValue(ii, n.feature, x, y, inverse_norm) < n.threshold ? n.left : n.right;
        } else {
          const int c = LbpCode(ii, n.feature, x, y);
          idx = (n.subset[c >> 5] & (1 << (c & 31))) ? n.left : n.right;
        }
      } while (idx > 0);
      sum += leaves_[t.first_leaf - idx];
    }
    if (sum < st.threshold) return si;
  }
  return stage_count();
}

}  // namespace mjr::sensor
