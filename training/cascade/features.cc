#include "training/cascade/features.h"

#include <algorithm>
#include <stdexcept>

namespace mjr::training {
namespace {

using sensor::HaarFeature;
using sensor::HaarRect;

HaarFeature Feature(bool tilted, std::vector<HaarRect> rects) {
  HaarFeature f;
  f.tilted = tilted;
  f.rects = std::move(rects);
  return f;
}

}  // namespace

const char* HaarModeName(HaarMode mode) {
  switch (mode) {
    case HaarMode::kBasic:
      return "BASIC";
    case HaarMode::kCore:
      return "CORE";
    case HaarMode::kAll:
      return "ALL";
  }
  return "BASIC";
}

HaarMode ParseHaarMode(const std::string& name) {
  if (name == "BASIC") return HaarMode::kBasic;
  if (name == "CORE") return HaarMode::kCore;
  if (name == "ALL") return HaarMode::kAll;
  throw std::invalid_argument("Haar mode must be BASIC, CORE or ALL (value '" + name + "')");
}

std::vector<HaarFeature> GenerateHaarFeatures(int W, int H, HaarMode mode) {
  if (W < 3 || H < 3) {
    throw std::invalid_argument("window " + std::to_string(W) + "x" + std::to_string(H) +
                                " is smaller than 3x3");
  }
  const bool core = mode != HaarMode::kBasic, all = mode == HaarMode::kAll;
  std::vector<HaarFeature> out;
  for (int x = 0; x < W; ++x) {
    for (int y = 0; y < H; ++y) {
      for (int dx = 1; dx <= W; ++dx) {
        for (int dy = 1; dy <= H; ++dy) {
          // Upright: edges (x2, y2) and lines (x3, y3).
          if (x + 2 * dx <= W && y + dy <= H) {
            out.push_back(Feature(false, {{x, y, 2 * dx, dy, -1}, {x + dx, y, dx, dy, 2}}));
          }
          if (x + dx <= W && y + 2 * dy <= H) {
            out.push_back(Feature(false, {{x, y, dx, 2 * dy, -1}, {x, y + dy, dx, dy, 2}}));
          }
          if (x + 3 * dx <= W && y + dy <= H) {
            out.push_back(Feature(false, {{x, y, 3 * dx, dy, -1}, {x + dx, y, dx, dy, 3}}));
          }
          if (x + dx <= W && y + 3 * dy <= H) {
            out.push_back(Feature(false, {{x, y, dx, 3 * dy, -1}, {x, y + dy, dx, dy, 3}}));
          }
          // Wide lines (x4, y4).
          if (core && x + 4 * dx <= W && y + dy <= H) {
            out.push_back(Feature(false, {{x, y, 4 * dx, dy, -1}, {x + dx, y, 2 * dx, dy, 2}}));
          }
          if (core && x + dx <= W && y + 4 * dy <= H) {
            out.push_back(Feature(false, {{x, y, dx, 4 * dy, -1}, {x, y + dy, dx, 2 * dy, 2}}));
          }
          // Diagonal (x2_y2).
          if (x + 2 * dx <= W && y + 2 * dy <= H) {
            out.push_back(Feature(
                false,
                {{x, y, 2 * dx, 2 * dy, -1}, {x, y, dx, dy, 2}, {x + dx, y + dy, dx, dy, 2}}));
          }
          // Centre-surround.
          if (core && x + 3 * dx <= W && y + 3 * dy <= H) {
            out.push_back(
                Feature(false, {{x, y, 3 * dx, 3 * dy, -1}, {x + dx, y + dy, dx, dy, 9}}));
          }
          if (!all) continue;
          // Tilted by 45°: a rect (x, y, w, h) spans x − h .. x + w across and y .. y + w + h down.
          if (x + 2 * dx <= W && y + 2 * dx + dy <= H && x - dy >= 0) {
            out.push_back(Feature(true, {{x, y, 2 * dx, dy, -1}, {x, y, dx, dy, 2}}));
          }
          if (x + dx <= W && y + dx + 2 * dy <= H && x - 2 * dy >= 0) {
            out.push_back(Feature(true, {{x, y, dx, 2 * dy, -1}, {x, y, dx, dy, 2}}));
          }
          if (x + 3 * dx <= W && y + 3 * dx + dy <= H && x - dy >= 0) {
            out.push_back(Feature(true, {{x, y, 3 * dx, dy, -1}, {x + dx, y + dx, dx, dy, 3}}));
          }
          if (x + dx <= W && y + dx + 3 * dy <= H && x - 3 * dy >= 0) {
            out.push_back(Feature(true, {{x, y, dx, 3 * dy, -1}, {x - dy, y + dy, dx, dy, 3}}));
          }
          if (x + 4 * dx <= W && y + 4 * dx + dy <= H && x - dy >= 0) {
            out.push_back(Feature(true, {{x, y, 4 * dx, dy, -1}, {x + dx, y + dx, 2 * dx, dy, 2}}));
          }
          if (x + dx <= W && y + dx + 4 * dy <= H && x - 4 * dy >= 0) {
            out.push_back(Feature(true, {{x, y, dx, 4 * dy, -1}, {x - dy, y + dy, dx, 2 * dy, 2}}));
          }
        }
      }
    }
  }
  return out;
}

std::vector<sensor::LbpFeature> GenerateLbpFeatures(int W, int H) {
  if (W < 3 || H < 3) {
    throw std::invalid_argument("window " + std::to_string(W) + "x" + std::to_string(H) +
                                " is smaller than 3x3");
  }
  std::vector<sensor::LbpFeature> out;
  for (int x = 0; x < W; ++x) {
    for (int y = 0; y < H; ++y) {
      for (int w = 1; w <= W / 3; ++w) {
        for (int h = 1; h <= H / 3; ++h) {
          if (x + 3 * w <= W && y + 3 * h <= H) out.push_back({x, y, w, h});
        }
      }
    }
  }
  return out;
}

sensor::CascadeModel GenerateFeaturePool(sensor::CascadeFeatureType type, int width, int height,
                                         HaarMode mode, bool symmetric) {
  sensor::CascadeModel m;
  m.type = type;
  m.width = width;
  m.height = height;
  m.params.haar_mode = HaarModeName(mode);
  // Twice the bounding box's centre, compared with the window width: integers throughout.
  auto left_or_axis = [width](int min_x, int max_x) { return min_x + max_x <= width; };
  if (type == sensor::CascadeFeatureType::kHaar) {
    for (HaarFeature& f : GenerateHaarFeatures(width, height, mode)) {
      int lo = width, hi = 0;
      for (const sensor::HaarRect& r : f.rects) {
        // A tilted rectangle spans x − h .. x + w.
        lo = std::min(lo, f.tilted ? r.x - r.h : r.x);
        hi = std::max(hi, r.x + r.w);
      }
      if (!symmetric || left_or_axis(lo, hi)) m.haar.push_back(std::move(f));
    }
  } else {
    for (const sensor::LbpFeature& f : GenerateLbpFeatures(width, height)) {
      if (!symmetric || left_or_axis(f.x, f.x + 3 * f.w)) m.lbp.push_back(f);
    }
  }
  return m;
}

}  // namespace mjr::training
