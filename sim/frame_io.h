#pragma once
// Writing a rendered frame and its labels to disk: PNGs and labels.json.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "common/file_io.h"
#include "sim/labels.h"
#include "sim/renderer.h"

namespace mjr {

/// labels.json content for one frame (the format documented in README.md).
nlohmann::ordered_json LabelsToJson(const FrameLabels& labels);

/// 16-bit planar depth in millimetres; 0 = no hit or beyond 65.535 m.
cv::Mat DepthToMillimetres(const cv::Mat& depth_m);

/// Writes rgb.png, depth.png, instances.png and labels.json of one frame into `dir`.
void WriteFrame(const std::filesystem::path& dir, const Frame& frame, const FrameLabels& labels);

}  // namespace mjr
