#include "training/dataset/dataset_writer.h"

#include <mujoco/mujoco.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "common/file_io.h"
#include "common/png.h"
#include "training/dataset/classes.h"
#include "training/dataset/coco_writer.h"
#include "training/dataset/file_util.h"
#include "training/dataset/image_record.h"
#include "training/dataset/opencv_writer.h"
#include "training/dataset/vec_file.h"
#include "training/dataset/yolo_writer.h"

namespace mjr::training {

namespace fs = std::filesystem;

std::string SoftwareVersion() {
#ifdef MJRESCUE_VERSION
  return std::string("mjrescue ") + MJRESCUE_VERSION + ", MuJoCo " + mj_versionString();
#else
  return std::string("mjrescue, MuJoCo ") + mj_versionString();
#endif
}

std::string JobJson(const DatasetConfig& cfg, uint64_t seed) {
  nlohmann::ordered_json j;
  j["seed"] = seed;
  j["config"] = cfg.ToJson();
  return j.dump(1) + "\n";
}

std::vector<std::string> CopyExternalNegatives(const DatasetConfig& cfg, const fs::path& dir) {
  std::vector<std::string> names;
  if (cfg.negatives_dir.empty()) return names;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(cfg.negatives_dir)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".pgm" ||
        ext == ".ppm" || ext == ".tif" || ext == ".tiff") {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  for (size_t k = 0; k < files.size(); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "ext_%05zu", k);
    std::string ext = files[k].extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    const std::string name = buf + ext;
    const fs::path out = dir / "negatives" / name;
    if (!fs::exists(out)) WriteFileAtomic(out, ReadFileBytes(files[k]));
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> ListExternalNegatives(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(dir / "negatives", ec)) return names;
  for (const auto& e : fs::directory_iterator(dir / "negatives")) {
    const std::string n = e.path().filename().string();
    if (e.is_regular_file() && n.rfind("ext_", 0) == 0) names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  return names;
}

int CountDone(const fs::path& dir, const std::vector<Job>& jobs) {
  int n = 0;
  for (const Job& j : jobs) {
    if (fs::exists(dir / "records" / (ImageName(j.index).substr(0, 6) + ".json"))) ++n;
  }
  return n;
}

void FinaliseDataset(const fs::path& dir, const DatasetConfig& cfg, uint64_t seed) {
  const std::vector<Job> jobs = PlanJobs(cfg);
  std::vector<ImageRecord> records;
  records.reserve(jobs.size());
  for (const Job& j : jobs) {
    const fs::path rec = dir / "records" / (ImageName(j.index).substr(0, 6) + ".json");
    if (!fs::exists(rec))
      throw std::runtime_error(rec.string() + ": missing; the dataset is incomplete");
    records.push_back(ReadImageRecord(rec));
  }
  const std::vector<std::string> external = ListExternalNegatives(dir);

  // COCO.
  WriteFileAtomic(dir / "coco.json", MakeCoco(records, cfg).dump(1) + "\n");

  // YOLO.
  for (const auto& r : records) {
    internal::LinkOrCopy(dir / "images" / r.image, dir / "yolo" / "images" / r.image);
    WriteFileAtomic(dir / "yolo" / "labels" / (r.image.substr(0, r.image.size() - 4) + ".txt"),
                    YoloLabelText(r));
  }
  WriteFileAtomic(dir / "yolo" / "data.yaml", YoloDataYaml());

  // OpenCV: info.dat, bg.txt, normalised samples and .vec per configured class.
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  std::map<std::string, int> annotations_per_class, ignored_per_class;
  for (const auto& r : records) {
    for (const auto& s : r.samples) (s.ignore ? ignored_per_class : annotations_per_class)[s.cls]++;
  }
  for (const auto& cc : cfg.classes) {
    const ClassSpec& spec = ClassTable()[ClassIndex(cc.name)];
    const fs::path cdir = dir / "opencv" / cc.name;
    WriteFileAtomic(cdir / "info.dat", InfoDat(records, cc.name));
    WriteFileAtomic(cdir / "bg.txt", BgTxt(records, cc.name, external));
    std::vector<cv::Mat> samples;
    int negatives = 0;
    for (const auto& r : records) {
      if (r.cls != cc.name) continue;
      if (r.kind == "negative") {
        ++negatives;
        continue;
      }
      const cv::Mat img = cv::imread((dir / "images" / r.image).string(), cv::IMREAD_COLOR);
      if (img.empty())
        throw std::runtime_error((dir / "images" / r.image).string() + ": cannot read image");
      const cv::Mat s = NormalisedSample(img, r.samples[r.target].training_bbox, spec);
      WriteFileAtomic(dir / "samples" / cc.name / r.image, EncodePng(s));
      samples.push_back(s);
    }
    WriteFileAtomic(cdir / (cc.name + ".vec"), EncodeVec(samples, spec.sample_w, spec.sample_h));
    counts[cc.name] = {{"positives", static_cast<int>(samples.size())},
                       {"negatives_rendered", negatives},
                       {"negatives_external", static_cast<int>(external.size())},
                       {"annotations", annotations_per_class[cc.name]},
                       {"ignored", ignored_per_class[cc.name]},
                       {"sample_size", {spec.sample_w, spec.sample_h}}};
  }

  // Manifest.
  std::map<std::string, int> per_world;
  for (const auto& r : records) per_world[r.world]++;
  nlohmann::ordered_json m;
  m["software"] = SoftwareVersion();
  m["seed"] = seed;
  m["config"] = cfg.ToJson();
  m["images"] = static_cast<int>(records.size());
  m["counts"] = counts;
  m["images_per_world"] = per_world;
  m["files"] = {{"coco", "coco.json"},
                {"yolo", "yolo/data.yaml"},
                {"opencv", "opencv/<class>/{info.dat,bg.txt,<class>.vec}"},
                {"samples", "samples/<class>/<image>.png"},
                {"records", "records/<image>.json"}};
  WriteFileAtomic(dir / "manifest.json", m.dump(1) + "\n");
}

}  // namespace mjr::training
