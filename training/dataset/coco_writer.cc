#include "training/dataset/coco_writer.h"

#include "training/dataset/classes.h"

namespace mjr::training {

nlohmann::ordered_json MakeCoco(const std::vector<ImageRecord>& records, const DatasetConfig& cfg) {
  nlohmann::ordered_json coco;
  coco["info"] = {
      {"description", cfg.name}, {"version", "1"}, {"contributor", "mjrescue generate"}};
  coco["licenses"] = nlohmann::ordered_json::array();
  nlohmann::ordered_json images = nlohmann::ordered_json::array();
  nlohmann::ordered_json anns = nlohmann::ordered_json::array();
  int ann_id = 1;
  for (const auto& r : records) {
    images.push_back({{"id", r.index + 1},
                      {"file_name", "images/" + r.image},
                      {"width", r.width},
                      {"height", r.height},
                      {"world", r.world},
                      {"lighting", r.lighting},
                      {"scene_seed", r.scene_seed},
                      {"kind", r.kind},
                      {"class", r.cls},
                      {"exposure_gain", r.exposure_gain},
                      {"mean_grey_raw", r.mean_grey_raw},
                      {"mean_grey", r.mean_grey}});
    for (const auto& s : r.samples) {
      nlohmann::ordered_json a;
      a["id"] = ann_id++;
      a["image_id"] = r.index + 1;
      a["category_id"] = ClassIndex(s.cls) + 1;
      a["bbox"] = {s.bbox.x, s.bbox.y, s.bbox.w, s.bbox.h};
      a["area"] = s.area;
      a["segmentation"] = {{"size", {r.height, r.width}}, {"counts", s.rle}};
      a["iscrowd"] = s.ignore ? 1 : 0;
      a["attributes"] = {
          {"visible_fraction", s.visible_fraction},
          {"truncation", s.truncation},
          {"distance_m", s.distance_m},
          {"face_yaw_deg",
           s.face_yaw_deg ? nlohmann::ordered_json(*s.face_yaw_deg) : nlohmann::ordered_json()},
          {"world", r.world},
          {"scene_seed", r.scene_seed},
          {"training_bbox",
           {s.training_bbox.x, s.training_bbox.y, s.training_bbox.w, s.training_bbox.h}},
          {"object", s.object},
          {"part", s.part ? nlohmann::ordered_json(*s.part) : nlohmann::ordered_json()},
          {"window_sigma", s.window_sigma},
          {"window_sigma_raw", s.window_sigma_raw}};
      anns.push_back(a);
    }
  }
  nlohmann::ordered_json cats = nlohmann::ordered_json::array();
  const auto& table = ClassTable();
  for (size_t i = 0; i < table.size(); ++i) {
    cats.push_back({{"id", static_cast<int>(i) + 1},
                    {"name", table[i].name},
                    {"supercategory", table[i].object_class == "victim" ? "victim" : "object"}});
  }
  coco["images"] = images;
  coco["annotations"] = anns;
  coco["categories"] = cats;
  return coco;
}

}  // namespace mjr::training
