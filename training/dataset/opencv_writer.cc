#include "training/dataset/opencv_writer.h"

#include <opencv2/imgproc.hpp>

namespace mjr::training {

std::string InfoDat(const std::vector<ImageRecord>& records, const std::string& cls) {
  std::string out;
  for (const auto& r : records) {
    if (r.kind != "positive" || r.cls != cls || r.target < 0) continue;
    const PixelBox& b = r.samples[r.target].training_bbox;
    out += "../../images/" + r.image + " 1 " + std::to_string(b.x) + " " + std::to_string(b.y) +
           " " + std::to_string(b.w) + " " + std::to_string(b.h) + "\n";
  }
  return out;
}

std::string BgTxt(const std::vector<ImageRecord>& records, const std::string& cls,
                  const std::vector<std::string>& external) {
  std::string out;
  for (const auto& r : records) {
    if (r.kind == "negative" && r.cls == cls) out += "../../images/" + r.image + "\n";
  }
  for (const auto& e : external) out += "../../negatives/" + e + "\n";
  return out;
}

cv::Mat NormalisedSample(const cv::Mat& image, const PixelBox& box, const ClassSpec& spec) {
  cv::Mat grey;
  if (image.channels() == 3) {
    cv::cvtColor(image(cv::Rect(box.x, box.y, box.w, box.h)), grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image(cv::Rect(box.x, box.y, box.w, box.h)).clone();
  }
  cv::Mat out;
  cv::resize(grey, out, cv::Size(spec.sample_w, spec.sample_h), 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace mjr::training
