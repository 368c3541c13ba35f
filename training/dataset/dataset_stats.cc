#include "training/dataset/dataset_stats.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "common/file_io.h"
#include "common/png.h"
#include "common/random.h"
#include "training/dataset/file_util.h"

namespace mjr::training {

namespace fs = std::filesystem;

namespace {

nlohmann::json ReadCoco(const fs::path& dir) {
  const fs::path file = dir / "coco.json";
  try {
    return nlohmann::json::parse(ReadFileBytes(file));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

// A text histogram over bins [edges[i], edges[i+1]); values beyond the ends go to the ends.
std::string Histogram(const std::string& title, const std::vector<double>& values,
                      const std::vector<double>& edges, const char* fmt) {
  std::vector<int> n(edges.size() - 1, 0);
  for (double v : values) {
    size_t b = 0;
    while (b + 1 < n.size() && v >= edges[b + 1]) ++b;
    n[b]++;
  }
  const int top = std::max(1, *std::max_element(n.begin(), n.end()));
  std::string out = title + " (" + std::to_string(values.size()) + ")\n";
  char label[64], lo[24], hi[24];
  for (size_t b = 0; b < n.size(); ++b) {
    std::snprintf(lo, sizeof lo, fmt, edges[b]);
    if (edges[b + 1] >= 1e8) {
      std::snprintf(hi, sizeof hi, "inf");
    } else {
      std::snprintf(hi, sizeof hi, fmt, edges[b + 1]);
    }
    std::snprintf(label, sizeof label, "  %8s..%-8s |", lo, hi);
    out += label + std::string(40 * n[b] / top, '#') + std::string(40 - 40 * n[b] / top, ' ') +
           "| " + std::to_string(n[b]) + "\n";
  }
  return out;
}

std::vector<double> Steps(double lo, double hi, double step) {
  std::vector<double> e;
  for (double v = lo; v <= hi + 1e-9; v += step) e.push_back(v);
  return e;
}

cv::Scalar ClassColour(int category_id) {
  static const cv::Scalar kColours[] = {{0, 0, 255},   {0, 165, 255}, {0, 255, 255}, {255, 0, 255},
                                        {255, 255, 0}, {0, 255, 0},   {40, 160, 40}, {255, 80, 80}};
  return kColours[(category_id - 1) % 8];
}

}  // namespace

std::string FormatDatasetStats(const fs::path& dir) {
  const nlohmann::json coco = ReadCoco(dir);
  std::map<int, std::string> cat_name;
  for (const auto& c : coco.at("categories"))
    cat_name[c.at("id").get<int>()] = c.at("name").get<std::string>();
  std::map<int, std::string> image_world;
  std::map<std::string, int> world_images, kind_images;
  for (const auto& im : coco.at("images")) {
    image_world[im.at("id").get<int>()] = im.at("world").get<std::string>();
    world_images[im.at("world").get<std::string>()]++;
    kind_images[im.at("kind").get<std::string>() + " " + im.at("class").get<std::string>()]++;
  }
  std::map<std::string, int> per_class, ignored_per_class;
  std::map<std::string, std::map<std::string, int>> per_world_class;
  // Distinct objects per class: (world, scene seed, object name) of its counted boxes.
  std::map<std::string, std::set<std::tuple<std::string, uint64_t, std::string>>> distinct;
  // Windows OpenCV's cascades reject outright (σ <= 10 grey levels), before and after the
  // camera's exposure, among the counted boxes where it was measured.
  std::map<std::string, std::array<int, 3>> flat;  // measured, flat before, flat after
  std::vector<double> size, dist, yaw, vis;
  for (const auto& a : coco.at("annotations")) {
    const std::string cls = cat_name.at(a.at("category_id").get<int>());
    const auto& at = a.at("attributes");
    if (a.value("iscrowd", 0) != 0) {
      ignored_per_class[cls]++;
      continue;
    }
    per_class[cls]++;
    per_world_class[image_world.at(a.at("image_id").get<int>())][cls]++;
    distinct[cls].emplace(at.at("world").get<std::string>(), at.at("scene_seed").get<uint64_t>(),
                          at.at("object").get<std::string>());
    const double before = at.value("window_sigma_raw", -1.0), after = at.value("window_sigma", -1.0);
    if (before >= 0 && after >= 0) {
      auto& f = flat[cls];
      ++f[0];
      f[1] += before <= 10;
      f[2] += after <= 10;
    }
    const auto& b = a.at("bbox");
    size.push_back(std::max(b.at(2).get<double>(), b.at(3).get<double>()));
    dist.push_back(at.at("distance_m").get<double>());
    vis.push_back(at.at("visible_fraction").get<double>());
    if (!at.at("face_yaw_deg").is_null()) yaw.push_back(at.at("face_yaw_deg").get<double>());
  }
  std::string out = "dataset " + dir.string() + ": " + std::to_string(coco.at("images").size()) +
                    " images, " + std::to_string(coco.at("annotations").size()) + " annotations\n";
  out += "images by purpose:\n";
  for (const auto& [k, n] : kind_images) out += "  " + k + ": " + std::to_string(n) + "\n";
  out += "annotations per class (distinct objects; ignore boxes):\n";
  for (const auto& [k, n] : per_class) {
    out += "  " + k + ": " + std::to_string(n) + " (" + std::to_string(distinct[k].size()) +
           " distinct; " + std::to_string(ignored_per_class[k]) + " ignored)\n";
  }
  for (const auto& [k, n] : ignored_per_class) {
    if (!per_class.count(k)) out += "  " + k + ": 0 (" + std::to_string(n) + " ignored)\n";
  }
  if (!flat.empty()) {
    out += "windows with sigma <= 10 grey levels (rejected by OpenCV cascades), before -> after "
           "exposure:\n";
    char line[160];
    for (const auto& [k, f] : flat) {
      std::snprintf(line, sizeof line, "  %s: %d -> %d of %d (%.1f%% -> %.1f%%)\n", k.c_str(),
                    f[1], f[2], f[0], 100.0 * f[1] / f[0], 100.0 * f[2] / f[0]);
      out += line;
    }
  }
  out += "per world (images; annotations per class):\n";
  for (const auto& [w, n] : world_images) {
    out += "  " + w + ": " + std::to_string(n) + " images;";
    for (const auto& [c, k] : per_world_class[w]) out += " " + c + " " + std::to_string(k);
    out += "\n";
  }
  out += Histogram("box size, larger side, px", size, {0, 20, 30, 45, 70, 100, 150, 225, 300, 1e9},
                   "%.0f");
  out += Histogram("distance, m", dist, Steps(0, 10, 1), "%.0f");
  out += Histogram("face yaw, deg", yaw, Steps(-180, 180, 30), "%.0f");
  out += Histogram("visible fraction", vis, {0, 0.5, 0.8, 0.9, 0.92, 0.94, 0.96, 0.98, 1.0001},
                   "%.2f");
  return out;
}

int WriteContactSheet(const fs::path& dir, const fs::path& png, int count, uint64_t seed) {
  const nlohmann::json coco = ReadCoco(dir);
  std::map<int, std::string> cat_name;
  for (const auto& c : coco.at("categories"))
    cat_name[c.at("id").get<int>()] = c.at("name").get<std::string>();
  std::map<int, std::vector<const nlohmann::json*>> anns;
  for (const auto& a : coco.at("annotations")) anns[a.at("image_id").get<int>()].push_back(&a);
  // Images with samples first, in a seeded random order.
  std::vector<const nlohmann::json*> with, without;
  for (const auto& im : coco.at("images"))
    (anns.count(im.at("id").get<int>()) ? with : without).push_back(&im);
  Rng rng(seed);
  auto shuffle = [&](std::vector<const nlohmann::json*>& v) {
    for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.UniformInt(0, i - 1)]);
  };
  shuffle(with);
  shuffle(without);
  with.insert(with.end(), without.begin(), without.end());
  const int n = std::min<int>(count, static_cast<int>(with.size()));
  if (n == 0) throw std::runtime_error((dir / "coco.json").string() + ": no images");
  const int cols = std::min(4, n), rows = (n + cols - 1) / cols;
  const int w = with[0]->at("width").get<int>() / 2, h = with[0]->at("height").get<int>() / 2;
  cv::Mat sheet(rows * h, cols * w, CV_8UC3, cv::Scalar(30, 30, 30));
  for (int i = 0; i < n; ++i) {
    const auto& im = *with[i];
    cv::Mat img =
        cv::imread((dir / im.at("file_name").get<std::string>()).string(), cv::IMREAD_COLOR);
    if (img.empty())
      throw std::runtime_error((dir / im.at("file_name").get<std::string>()).string() +
                               ": cannot read");
    for (const auto* a : anns[im.at("id").get<int>()]) {
      const int cat = a->at("category_id").get<int>();
      const auto& b = a->at("bbox");
      const auto& t = a->at("attributes").at("training_bbox");
      const cv::Scalar col = ClassColour(cat);
      cv::rectangle(img,
                    cv::Rect(t[0].get<int>(), t[1].get<int>(), t[2].get<int>(), t[3].get<int>()),
                    col, 1);
      cv::rectangle(img,
                    cv::Rect(b[0].get<int>(), b[1].get<int>(), b[2].get<int>(), b[3].get<int>()),
                    col, 2);
      cv::putText(img, cat_name[cat], cv::Point(b[0].get<int>(), std::max(10, b[1].get<int>() - 3)),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, col, 1, cv::LINE_AA);
    }
    cv::putText(img,
                im.at("file_name").get<std::string>() + " " + im.at("world").get<std::string>(),
                cv::Point(4, img.rows - 6), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    cv::Mat small;
    cv::resize(img, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    small.copyTo(sheet(cv::Rect((i % cols) * w, (i / cols) * h, w, h)));
  }
  WriteFileAtomic(png, EncodePng(sheet));
  return n;
}

}  // namespace mjr::training
