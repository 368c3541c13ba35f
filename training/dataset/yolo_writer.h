#pragma once
// DIR/yolo/ in the usual YOLO (Darknet / Ultralytics) layout: images/<name>.png (hard
// links to DIR/images), labels/<name>.txt with one line per sample
// "<class> <cx> <cy> <w> <h>" (class = ClassTable() index, the tight visible box's centre
// and size divided by the image width/height, 6 decimals), and data.yaml naming the
// folders and the classes.

#include <string>

#include "training/dataset/image_record.h"

namespace mjr::training {

/// labels/<name>.txt content of one image ("" when it has no samples).
std::string YoloLabelText(const ImageRecord& record);

/// data.yaml content (paths relative to the yolo folder).
std::string YoloDataYaml();

}  // namespace mjr::training
