#pragma once
// Writing a rendered frame and its labels to disk: PNGs and labels.json.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/labels.h"
#include "sim/renderer.h"

namespace mjr {

/// An output could not be written; what() names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// labels.json content for one frame (the format documented in README.md).
nlohmann::ordered_json LabelsToJson(const FrameLabels& labels);

/// 16-bit planar depth in millimetres; 0 = no hit or beyond 65.535 m.
cv::Mat DepthToMillimetres(const cv::Mat& depth_m);

/// Writes files into `dir` all or nothing: each is written to a temporary name first and
/// renamed once every one succeeded; on failure the temporaries (and `dir`, if this call
/// created it) are removed and OutputError is thrown.
class AtomicFileSet {
 public:
  explicit AtomicFileSet(std::filesystem::path dir);
  ~AtomicFileSet();
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;

  /// Stages an encoded image (format from the extension of `name`).
  void AddImage(const std::string& name, const cv::Mat& image);
  /// Stages a text file.
  void AddText(const std::string& name, const std::string& text);
  /// Moves every staged file into place. Throws OutputError.
  void Commit();

 private:
  void Stage(const std::string& name, const std::vector<unsigned char>& bytes);
  void Abort() noexcept;
  std::filesystem::path dir_;
  bool created_dir_ = false;
  bool committed_ = false;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // tmp, final
};

/// Writes rgb.png, depth.png, instances.png and labels.json of one frame into `dir`.
void WriteFrame(const std::filesystem::path& dir, const Frame& frame, const FrameLabels& labels);

}  // namespace mjr
