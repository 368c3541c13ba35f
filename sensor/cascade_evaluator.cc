#include "sensor/cascade_evaluator.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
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
  // In unsigned arithmetic: the 32-bit squared integral wraps on large images, and the
  // window's difference is still exact modulo 2^32.
  auto at = [&](int r, int c) { return static_cast<unsigned>(q[r * step + c]); };
  const unsigned valsqsum = at(ny, nx) - at(ny, nx + nw) - at(ny + nh, nx) + at(ny + nh, nx + nw);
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
  // OpenCV 4.6 keeps varianceNormFactor as a float and returns the product as a float.
  const float v = HaarSum(ii, f, x, y) * static_cast<float>(inverse_norm);
  return static_cast<double>(v);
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

WindowScanner::WindowScanner(const CascadeEvaluator& cascade, const IntegralImages& ii)
    : cascade_(cascade),
      sum_(ii.sum.ptr<int>(0)),
      sqsum_(ii.sqsum.ptr<int>(0)),
      cols_(ii.sum.cols),
      rows_(ii.sum.rows),
      step_(static_cast<int>(ii.sum.step1())),
      stage_count_(cascade.stage_count()) {
  const CascadeModel& m = cascade.model_;
  const int step = step_;
  if (static_cast<int>(ii.sqsum.step1()) != step ||
      (!ii.tilted.empty() && static_cast<int>(ii.tilted.step1()) != step)) {
    throw std::invalid_argument("WindowScanner: integral images of different strides");
  }
  auto at = [step](int x, int y) { return y * step + x; };
  const int nx = 1, ny = 1, nw = m.width - 2, nh = m.height - 2;
  norm_[0] = at(nx, ny);
  norm_[1] = at(nx + nw, ny);
  norm_[2] = at(nx, ny + nh);
  norm_[3] = at(nx + nw, ny + nh);
  norm_area_ = static_cast<double>(nw) * nh;
  reject_below_ = 100.0 * norm_area_ * norm_area_ * (1.0 - 1e-6);
  if (m.type == CascadeFeatureType::kHaar) {
    if (cascade.needs_tilted_ && ii.tilted.empty())
      throw std::invalid_argument("WindowScanner: the cascade needs the tilted integral");
    haar_.reserve(cascade.nodes_.size());
    for (const CascadeEvaluator::Node& n : cascade.nodes_) {
      const HaarFeature& f = m.haar[n.feature];
      HaarNode h{};
      h.base = f.tilted ? ii.tilted.ptr<int>(0) : sum_;
      for (size_t r = 0; r < f.rects.size() && r < 3; ++r) {
        const HaarRect& q = f.rects[r];
        h.weight[r] = q.weight;
        if (f.tilted) {
          h.ofs[r][0] = at(q.x, q.y);
          h.ofs[r][1] = at(q.x - q.h, q.y + q.h);
          h.ofs[r][2] = at(q.x + q.w, q.y + q.w);
          h.ofs[r][3] = at(q.x + q.w - q.h, q.y + q.w + q.h);
        } else {
          h.ofs[r][0] = at(q.x, q.y);
          h.ofs[r][1] = at(q.x + q.w, q.y);
          h.ofs[r][2] = at(q.x, q.y + q.h);
          h.ofs[r][3] = at(q.x + q.w, q.y + q.h);
        }
      }
      // A third rectangle with a negative weight adds weight · 0 in OpenCV: nothing.
      if (f.rects.size() < 3 || !(f.rects[2].weight > 0)) {
        h.weight[2] = 0.0f;
        std::copy(h.ofs[0], h.ofs[0] + 4, h.ofs[2]);
      }
      h.threshold = n.threshold;
      h.left = n.left;
      h.right = n.right;
      haar_.push_back(h);
    }
  } else {
    lbp_.reserve(cascade.nodes_.size());
    for (const CascadeEvaluator::Node& n : cascade.nodes_) {
      const LbpFeature& f = m.lbp[n.feature];
      LbpNode l{};
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) l.ofs[i * 4 + j] = at(f.x + j * f.w, f.y + i * f.h);
      }
      l.subset = n.subset.data();
      l.left = n.left;
      l.right = n.right;
      lbp_.push_back(l);
    }
  }
  trees_.reserve(cascade.trees_.size());
  for (const CascadeEvaluator::Tree& t : cascade.trees_) {
    const CascadeEvaluator::Node& root = cascade.nodes_[t.first_node];
    const bool stump = root.left <= 0 && root.right <= 0;
    trees_.push_back({t.first_node, t.first_leaf, stump});
    if (stump) {
      float* leaf = haar_.empty() ? lbp_[t.first_node].leaf : haar_[t.first_node].leaf;
      leaf[0] = cascade.leaves_[t.first_leaf - root.left];
      leaf[1] = cascade.leaves_[t.first_leaf - root.right];
    }
  }
}

template <bool kSums>
int WindowScanner::Scan(int x, int y, double* sums) const {
  const CascadeModel& m = cascade_.model_;
  if (x < 0 || y < 0 || x + m.width >= cols_ || y + m.height >= rows_) return -1;
  const int offset = y * step_ + x;
  float inverse_norm = 0;
  const bool haar = m.type == CascadeFeatureType::kHaar;
  if (haar) {
    const int* s = sum_ + offset;
    const int valsum = s[norm_[0]] - s[norm_[1]] - s[norm_[2]] + s[norm_[3]];
    const unsigned* q = reinterpret_cast<const unsigned*>(sqsum_) + offset;
    const unsigned valsqsum = q[norm_[0]] - q[norm_[1]] - q[norm_[2]] + q[norm_[3]];
    const double nf = norm_area_ * valsqsum - static_cast<double>(valsum) * valsum;
    // The gate below passes only nf > 100 · area² (up to float rounding of 1/√nf, far below
    // 1e-6): windows well under that are rejected without the square root.
    if (!(nf > reject_below_)) return -1;
    inverse_norm = static_cast<float>(1.0 / std::sqrt(nf));
    if (!(norm_area_ * inverse_norm < 0.1)) return -1;
  }
  const std::vector<CascadeEvaluator::Stage>& stages = cascade_.stages_;
  const float* leaves = cascade_.leaves_.data();
  // OpenCV's value: (w0·r0 + w1·r1) + w2·r2 in float, times the float 1/(A·σ).
  auto haar_value = [offset, inverse_norm](const HaarNode& n) {
    const int* b = n.base + offset;
    auto rect = [b](const int* o) {
      return static_cast<float>(b[o[0]] - b[o[1]] - b[o[2]] + b[o[3]]);
    };
    float v = n.weight[0] * rect(n.ofs[0]) + n.weight[1] * rect(n.ofs[1]);
    v += n.weight[2] * rect(n.ofs[2]);
    return v * inverse_norm;
  };
  for (int si = 0; si < stage_count_; ++si) {
    const CascadeEvaluator::Stage& st = stages[si];
    double sum = 0;
    for (int ti = st.first_tree; ti < st.first_tree + st.trees; ++ti) {
      const ScanTree& t = trees_[ti];
      int idx = 0;
      if (haar) {
        if (t.stump) {
          const HaarNode& n = haar_[t.first_node];
          sum += n.leaf[!(haar_value(n) < n.threshold)];
          continue;
        }
        do {
          const HaarNode& n = haar_[t.first_node + idx];
          idx = haar_value(n) < n.threshold ? n.left : n.right;
        } while (idx > 0);
      } else {
        // The 16 grid corners read once; the 9 block sums from them.
        auto goes_left = [this, offset](const LbpNode& n) {
          const int* s = sum_ + offset;
          int v[16];
          for (int k = 0; k < 16; ++k) v[k] = s[n.ofs[k]];
          auto block = [&v](int i, int j) {
            return v[i * 4 + j] - v[i * 4 + j + 1] - v[(i + 1) * 4 + j] + v[(i + 1) * 4 + j + 1];
          };
          const int c = block(1, 1);
          const int code = (block(0, 0) >= c ? 128 : 0) | (block(0, 1) >= c ? 64 : 0) |
                           (block(0, 2) >= c ? 32 : 0) | (block(1, 2) >= c ? 16 : 0) |
                           (block(2, 2) >= c ? 8 : 0) | (block(2, 1) >= c ? 4 : 0) |
                           (block(2, 0) >= c ? 2 : 0) | (block(1, 0) >= c ? 1 : 0);
          return (n.subset[code >> 5] >> (code & 31)) & 1;
        };
        if (t.stump) {
          const LbpNode& n = lbp_[t.first_node];
          sum += n.leaf[goes_left(n) ^ 1];
          continue;
        }
        do {
          const LbpNode& n = lbp_[t.first_node + idx];
          idx = goes_left(n) ? n.left : n.right;
        } while (idx > 0);
      }
      sum += leaves[t.first_leaf - idx];
    }
    if constexpr (kSums) sums[si] = sum;
    if (sum < st.threshold) return si;
  }
  return stage_count_;
}

int WindowScanner::StagesPassed(int x, int y) const { return Scan<false>(x, y, nullptr); }

int WindowScanner::StagesPassed(int x, int y, double* stage_sums) const {
  return Scan<true>(x, y, stage_sums);
}

}  // namespace mjr::sensor
