#include "training/dataset/image_record.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/file_io.h"

namespace mjr::training {
namespace {

nlohmann::ordered_json BoxJson(const PixelBox& b) { return {b.x, b.y, b.w, b.h}; }
PixelBox BoxFrom(const nlohmann::json& j) {
  PixelBox b;
  b.x = j.at(0).get<int>();
  b.y = j.at(1).get<int>();
  b.w = j.at(2).get<int>();
  b.h = j.at(3).get<int>();
  return b;
}

}  // namespace

nlohmann::ordered_json ImageRecord::ToJson() const {
  nlohmann::ordered_json j;
  j["index"] = index;
  j["image"] = image;
  j["world"] = world;
  j["lighting"] = lighting;
  j["scene_seed"] = scene_seed;
  j["image_seed"] = image_seed;
  j["kind"] = kind;
  j["class"] = cls;
  j["attempts"] = attempts;
  j["width"] = width;
  j["height"] = height;
  j["camera"] = {{"p_WC", {p_WC.x(), p_WC.y(), p_WC.z()}},
                 {"yaw_deg", yaw_deg},
                 {"pitch_deg", pitch_deg},
                 {"fovy_deg", fovy_deg}};
  j["target"] = target;
  nlohmann::ordered_json s = nlohmann::ordered_json::array();
  for (const auto& r : samples) {
    nlohmann::ordered_json o;
    o["class"] = r.cls;
    o["object"] = r.object;
    o["part"] = r.part ? nlohmann::ordered_json(*r.part) : nlohmann::ordered_json();
    o["bbox"] = BoxJson(r.bbox);
    o["training_bbox"] = BoxJson(r.training_bbox);
    o["area"] = r.area;
    o["rle"] = r.rle;
    o["visible_fraction"] = r.visible_fraction;
    o["truncation"] = r.truncation;
    o["distance_m"] = r.distance_m;
    o["face_yaw_deg"] =
        r.face_yaw_deg ? nlohmann::ordered_json(*r.face_yaw_deg) : nlohmann::ordered_json();
    o["ignore"] = r.ignore;
    o["window_sigma"] = r.window_sigma;
    o["window_sigma_raw"] = r.window_sigma_raw;
    s.push_back(o);
  }
  j["samples"] = s;
  j["exposure"] = {
      {"gain", exposure_gain}, {"mean_grey_raw", mean_grey_raw}, {"mean_grey", mean_grey}};
  if (!corruptions.empty()) {
    nlohmann::ordered_json c = nlohmann::ordered_json::array();
    for (const AppliedCorruption& a : corruptions) {
      c.push_back({{"name", a.name}, {"severity", a.severity}});
    }
    j["corruptions"] = c;
  }
  return j;
}

ImageRecord ImageRecord::FromJson(const nlohmann::json& j, const std::string& source) {
  try {
    ImageRecord r;
    r.index = j.at("index").get<int>();
    r.image = j.at("image").get<std::string>();
    r.world = j.at("world").get<std::string>();
    r.lighting = j.value("lighting", std::string());
    r.scene_seed = j.at("scene_seed").get<uint64_t>();
    r.image_seed = j.at("image_seed").get<uint64_t>();
    r.kind = j.at("kind").get<std::string>();
    r.cls = j.at("class").get<std::string>();
    r.attempts = j.at("attempts").get<int>();
    r.width = j.at("width").get<int>();
    r.height = j.at("height").get<int>();
    const auto& c = j.at("camera");
    r.p_WC = Eigen::Vector3d(c.at("p_WC").at(0).get<double>(), c.at("p_WC").at(1).get<double>(),
                             c.at("p_WC").at(2).get<double>());
    r.yaw_deg = c.at("yaw_deg").get<double>();
    r.pitch_deg = c.at("pitch_deg").get<double>();
    r.fovy_deg = c.at("fovy_deg").get<double>();
    r.target = j.at("target").get<int>();
    for (const auto& o : j.at("samples")) {
      SampleRecord s;
      s.cls = o.at("class").get<std::string>();
      s.object = o.at("object").get<std::string>();
      if (!o.at("part").is_null()) s.part = o.at("part").get<std::string>();
      s.bbox = BoxFrom(o.at("bbox"));
      s.training_bbox = BoxFrom(o.at("training_bbox"));
      s.area = o.at("area").get<long>();
      s.rle = o.at("rle").get<std::string>();
      s.visible_fraction = o.at("visible_fraction").get<double>();
      s.truncation = o.at("truncation").get<double>();
      s.distance_m = o.at("distance_m").get<double>();
      if (!o.at("face_yaw_deg").is_null()) s.face_yaw_deg = o.at("face_yaw_deg").get<double>();
      // Records written before these fields existed read as measured nothing, ignore none.
      s.ignore = o.value("ignore", false);
      s.window_sigma = o.value("window_sigma", -1.0);
      s.window_sigma_raw = o.value("window_sigma_raw", -1.0);
      r.samples.push_back(s);
    }
    if (const auto e = j.find("exposure"); e != j.end()) {
      r.exposure_gain = e->at("gain").get<double>();
      r.mean_grey_raw = e->at("mean_grey_raw").get<double>();
      r.mean_grey = e->at("mean_grey").get<double>();
    }
    if (const auto c = j.find("corruptions"); c != j.end()) {
      for (const auto& a : *c) {
        r.corruptions.push_back({a.at("name").get<std::string>(), a.at("severity").get<int>()});
      }
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(source + ": bad image record (" + e.what() + ")");
  }
}

ImageRecord ReadImageRecord(const std::filesystem::path& file) {
  const std::string text = ReadFileBytes(file);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not valid JSON (" + e.what() + ")");
  }
  return ImageRecord::FromJson(j, file.string());
}

std::vector<std::filesystem::path> RecordFiles(const std::filesystem::path& dataset) {
  const std::filesystem::path dir = dataset / "records";
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error(dataset.string() +
                             ": not a dataset (no records/ folder; make one with mjrescue generate)");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace mjr::training
