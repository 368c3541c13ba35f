#include "apps/detect_command.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/detect_options.h"
#include "common/file_io.h"
#include "common/png.h"
#include "sensor/cascade.h"
#include "sensor/cascade_detector.h"

namespace mjr::app {
namespace {

namespace fs = std::filesystem;

struct DetectArgs {
  std::string cascade;
  std::vector<std::string> inputs;
  DetectFlags flags;
  std::string draw;
  bool json = false;
};

bool IsImageFile(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".bmp" || e == ".pgm" || e == ".ppm";
}

// The images named: files as given, folders' image files sorted by name. Throws naming a
// path that does not exist or a folder without images.
std::vector<fs::path> ListImages(const std::vector<std::string>& inputs) {
  std::vector<fs::path> out;
  for (const std::string& in : inputs) {
    const fs::path p(in);
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(p)) {
        if (e.is_regular_file() && IsImageFile(e.path())) files.push_back(e.path());
      }
      if (files.empty()) throw std::invalid_argument(in + ": no image files in this folder");
      std::sort(files.begin(), files.end());
      out.insert(out.end(), files.begin(), files.end());
    } else if (fs::is_regular_file(p)) {
      out.push_back(p);
    } else {
      throw std::invalid_argument(in + ": no such image file or folder");
    }
  }
  return out;
}

double Ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int RunDetect(const DetectArgs& a) {
  const sensor::DetectOptions options = a.flags.Options();
  const std::vector<fs::path> images = ListImages(a.inputs);
  const sensor::CascadeDetector detector(sensor::LoadCascade(a.cascade));
  sensor::DetectOptions unpruned = options;
  unpruned.edges.enabled = false;

  nlohmann::ordered_json doc = {{"cascade", a.cascade}, {"images", nlohmann::ordered_json::array()}};
  double ms_total = 0, ms_unpruned_total = 0;
  long windows = 0, pruned = 0, found = 0;
  for (const fs::path& file : images) {
    const cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw std::runtime_error(file.string() + ": cannot read the image");
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    auto t0 = std::chrono::steady_clock::now();
    sensor::DetectStats stats;
    const std::vector<sensor::Detection> dets = detector.DetectScored(grey, options, &stats);
    const double ms = Ms(t0);
    ms_total += ms;
    windows += stats.windows;
    pruned += stats.pruned;
    found += static_cast<long>(dets.size());
    double ms_unpruned = ms;
    if (options.edges.enabled) {
      // The same image without pruning, for the time it saves.
      t0 = std::chrono::steady_clock::now();
      detector.DetectScored(grey, unpruned);
      ms_unpruned = Ms(t0);
    }
    ms_unpruned_total += ms_unpruned;

    nlohmann::ordered_json im = {{"file", file.string()},
                                 {"width", grey.cols},
                                 {"height", grey.rows},
                                 {"ms", ms},
                                 {"windows", stats.windows},
                                 {"pruned", stats.pruned},
                                 {"detections", nlohmann::ordered_json::array()}};
    if (!a.json) std::printf("%s: %zu detections (%.1f ms)\n", file.c_str(), dets.size(), ms);
    for (const sensor::Detection& d : dets) {
      im["detections"].push_back({{"box", {d.box.x, d.box.y, d.box.width, d.box.height}},
                                  {"score", d.score},
                                  {"neighbors", d.neighbors}});
      if (!a.json) {
        std::printf("  %d %d %d %d  score %.4f  neighbours %d\n", d.box.x, d.box.y, d.box.width,
                    d.box.height, d.score, d.neighbors);
      }
    }
    doc["images"].push_back(std::move(im));
    if (!a.draw.empty()) {
      cv::Mat drawn = bgr.clone();
      for (const sensor::Detection& d : dets) {
        cv::rectangle(drawn, d.box, cv::Scalar(0, 0, 255), 2);
        char label[32];
        std::snprintf(label, sizeof label, "%.2f", d.score);
        cv::putText(drawn, label, {d.box.x, std::max(10, d.box.y - 3)}, cv::FONT_HERSHEY_SIMPLEX,
                    0.4, cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
      }
      const fs::path out = fs::path(a.draw) / (file.stem().string() + ".png");
      WriteFileAtomic(out, EncodePng(drawn));
    }
  }
  const double n = static_cast<double>(images.size());
  if (options.edges.enabled) {
    doc["edge_pruning"] = {{"windows", windows},
                           {"pruned", pruned},
                           {"ms_per_image", ms_total / n},
                           {"ms_per_image_unpruned", ms_unpruned_total / n}};
  }
  if (a.json) {
    std::printf("%s\n", doc.dump(1).c_str());
    return 0;
  }
  std::printf("%s: %ld detections in %zu images, %.1f ms per image\n", a.cascade.c_str(), found,
              images.size(), ms_total / n);
  if (options.edges.enabled) {
    std::printf(
        "edge pruning: %.1f%% of %ld windows pruned; %.1f ms per image with, %.1f ms without "
        "(%.0f%% of the time saved)\n",
        windows ? 100.0 * pruned / windows : 0.0, windows, ms_total / n, ms_unpruned_total / n,
        ms_unpruned_total > 0 ? 100.0 * (1 - ms_total / ms_unpruned_total) : 0.0);
  }
  if (!a.draw.empty()) std::printf("drawn: %s/\n", a.draw.c_str());
  return 0;
}

}  // namespace

std::function<int()> AddDetectCommand(CLI::App& app) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Run a cascade (ours or OpenCV's) over images and print the detections");
  cmd->add_option("--cascade", args->cascade, "Cascade XML file")->required();
  cmd->add_option("inputs", args->inputs, "Image files or folders of images")->required();
  AddDetectFlags(cmd, &args->flags);
  cmd->add_option("--draw", args->draw, "Write each image with its detections drawn here");
  cmd->add_flag("--json", args->json, "Print the detections as one JSON document");
  return [cmd, args]() -> int { return cmd->parsed() ? RunDetect(*args) : -1; };
}

}  // namespace mjr::app
