#pragma once
// DIR/coco.json in the COCO detection format (as read by pycocotools' COCO class):
//   images:      id (job + 1), file_name ("images/000000.png"), width, height,
//                and world, scene_seed, kind, class
//   annotations: id (1-based, in image then sample order), image_id, category_id, bbox
//                [x, y, w, h] (tight visible box, pixels), area (visible mask pixels),
//                segmentation {size: [h, w], counts: COCO compressed RLE string, column-
//                major}, iscrowd 0, and attributes {visible_fraction, truncation,
//                distance_m, face_yaw_deg (null if not a head), world, scene_seed,
//                training_bbox, object, part}
//   categories:  every ClassTable() class, id = index + 1, supercategory "victim" for
//                the victim classes, "object" otherwise.

#include <nlohmann/json.hpp>

#include <vector>

#include "training/dataset/dataset_config.h"
#include "training/dataset/image_record.h"

namespace mjr::training {

/// The coco.json content of `records` (in job order).
nlohmann::ordered_json MakeCoco(const std::vector<ImageRecord>& records, const DatasetConfig& cfg);

}  // namespace mjr::training
