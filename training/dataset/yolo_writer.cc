#include "training/dataset/yolo_writer.h"

#include <cstdio>

#include "training/dataset/classes.h"

namespace mjr::training {

std::string YoloLabelText(const ImageRecord& r) {
  std::string out;
  char line[128];
  for (const auto& s : r.samples) {
    if (s.ignore) continue;  // YOLO has no ignore flag: such boxes are left out
    const double cx = (s.bbox.x + 0.5 * s.bbox.w) / r.width;
    const double cy = (s.bbox.y + 0.5 * s.bbox.h) / r.height;
    std::snprintf(line, sizeof line, "%d %.6f %.6f %.6f %.6f\n", ClassIndex(s.cls), cx, cy,
                  double(s.bbox.w) / r.width, double(s.bbox.h) / r.height);
    out += line;
  }
  return out;
}

std::string YoloDataYaml() {
  std::string y =
      "# mjrescue generate: YOLO dataset. Paths are relative to this file's folder.\n"
      "path: .\n"
      "train: images\n"
      "val: images\n";
  const auto& t = ClassTable();
  y += "nc: " + std::to_string(t.size()) + "\n";
  y += "names:\n";
  for (size_t i = 0; i < t.size(); ++i) y += "  " + std::to_string(i) + ": " + t[i].name + "\n";
  return y;
}

}  // namespace mjr::training
