#include "training/cascade/train_run.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/file_io.h"
#include "training/dataset/vec_file.h"

namespace mjr::training {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

ordered_json ParamsJson(const CascadeTrainOptions& o) {
  return {{"format", "mjrescue-train/1"},
          {"width", o.width},
          {"height", o.height},
          {"mode", HaarModeName(o.mode)},
          {"num_pos", o.num_pos},
          {"num_neg", o.num_neg},
          {"num_stages", o.num_stages},
          {"min_hit_rate", o.stage.min_hit_rate},
          {"max_false_alarm", o.stage.max_false_alarm},
          {"weight_trim_rate", o.stage.weight_trim_rate},
          {"max_weak_count", o.stage.max_weak_count}};
}

std::vector<cv::Mat> ReadBackgrounds(const fs::path& bg, int width, int height) {
  std::ifstream in(bg);
  if (!in) throw std::runtime_error(bg.string() + ": cannot read the background list");
  std::vector<cv::Mat> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    const fs::path p = fs::path(line).is_absolute() ? fs::path(line) : bg.parent_path() / line;
    cv::Mat img = cv::imread(p.string(), cv::IMREAD_GRAYSCALE);
    const std::string where = bg.string() + ":" + std::to_string(n) + ": ";
    if (img.empty()) throw std::runtime_error(where + "cannot read image (value '" + line + "')");
    if (img.cols < width || img.rows < height) {
      throw std::runtime_error(where + "image " + std::to_string(img.cols) + "x" +
                               std::to_string(img.rows) + " is smaller than the " +
                               std::to_string(width) + "x" + std::to_string(height) +
                               " window (value '" + line + "')");
    }
    out.push_back(std::move(img));
  }
  if (out.empty()) throw std::runtime_error(bg.string() + ": no background images listed");
  return out;
}

fs::path StageFile(const fs::path& out, size_t i) {
  return out / ("stage" + std::to_string(i) + ".json");
}

ordered_json StageJson(const sensor::CascadeStage& s, long sweep) {
  ordered_json trees = ordered_json::array();
  for (const sensor::CascadeTree& t : s.trees) {
    trees.push_back({{"feature", t.nodes[0].feature},
                     {"threshold", t.nodes[0].threshold},
                     {"leaves", t.leaves}});
  }
  return {{"threshold", s.threshold}, {"sweep", sweep}, {"stumps", trees}};
}

sensor::CascadeStage ParseStage(const fs::path& file, int features, long* sweep) {
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadFileBytes(file));
    sensor::CascadeStage s;
    s.threshold = j.at("threshold").get<double>();
    *sweep = j.at("sweep").get<long>();
    for (const auto& t : j.at("stumps")) {
      sensor::CascadeTree tree;
      const int f = t.at("feature").get<int>();
      if (f < 0 || f >= features)
        throw std::runtime_error("feature " + std::to_string(f) + " outside the pool");
      tree.nodes.push_back({0, -1, f, t.at("threshold").get<double>(), {}});
      tree.leaves = t.at("leaves").get<std::vector<double>>();
      if (tree.leaves.size() != 2) throw std::runtime_error("a stump needs 2 leaves");
      s.trees.push_back(tree);
    }
    if (s.trees.empty()) throw std::runtime_error("no stumps");
    return s;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": cannot resume from this stage file (" + e.what() +
                             ")");
  }
}

}  // namespace

void UseDataset(const fs::path& dir, const std::string& cls, TrainRequest* request) {
  const fs::path d = dir / "opencv" / cls;
  request->vec = d / (cls + ".vec");
  request->bg = d / "bg.txt";
  for (const fs::path& p : {request->vec, request->bg}) {
    if (!fs::is_regular_file(p)) {
      throw std::runtime_error(p.string() + ": missing (is '" + cls +
                               "' a class of the dataset in " + dir.string() + "?)");
    }
  }
}

CascadeTrainResult RunTraining(const TrainRequest& rq, std::FILE* progress) {
  const CascadeTrainOptions& o = rq.options;
  o.stage.Validate();
  // Inputs first: nothing is written before they are read.
  const std::vector<cv::Mat> positives = ReadVecFile(rq.vec, o.width, o.height);
  NegativeSource negatives(ReadBackgrounds(rq.bg, o.width, o.height), o.width, o.height);
  const int features = static_cast<int>(GenerateHaarFeatures(o.width, o.height, o.mode).size());

  // The run folder: its options must be these; finished stages are resumed.
  const ordered_json params = ParamsJson(o);
  const fs::path params_file = rq.out / "params.json";
  if (fs::exists(params_file)) {
    const nlohmann::json old = nlohmann::json::parse(ReadFileBytes(params_file), nullptr, false);
    if (old.is_discarded()) throw std::runtime_error(params_file.string() + ": not JSON");
    for (const auto& [key, value] : params.items()) {
      if (!old.contains(key) || old.at(key) != nlohmann::json(value)) {
        throw std::runtime_error(
            params_file.string() + ": this run folder was started with other options (" + key +
            " " + (old.contains(key) ? old.at(key).dump() : "unset") + ", now " +
            nlohmann::json(value).dump() + "); use another --out or the same options");
      }
    }
  } else {
    WriteFileAtomic(params_file, params.dump(1) + "\n");
  }
  std::vector<sensor::CascadeStage> done;
  long sweep = 0;
  while (fs::exists(StageFile(rq.out, done.size())) &&
         static_cast<int>(done.size()) < o.num_stages) {
    done.push_back(ParseStage(StageFile(rq.out, done.size()), features, &sweep));
  }
  negatives.Seek(sweep);
  if (progress && !done.empty())
    std::fprintf(progress, "resuming after %zu finished stages\n", done.size());

  CascadeTrainResult r = TrainCascade(
      positives, negatives, o,
      [&](const CascadeTrainResult& so_far) {
        const StageReport& s = so_far.stages.back();
        WriteFileAtomic(StageFile(rq.out, s.index),
                        StageJson(so_far.model.stages.back(), negatives.position()).dump(1) + "\n");
        WriteFileAtomic(rq.out / "cascade.xml", sensor::CascadeToXml(so_far.model));
        if (!progress) return;
        const StageResult& sr = s.result;
        std::fprintf(
            progress,
            "stage %2d: %3zu stumps  hit %.4f  false alarm %.4f  acceptance %.3e (%ld windows)  "
            "mining %.1f s (%.2f M windows/s)  features %.1f s (%.0f M evals/s)  boosting %.1f s\n",
            s.index, sr.stage.trees.size(), sr.hit_rate, sr.false_alarm, s.acceptance_ratio,
            s.windows_scanned, s.seconds_mining,
            s.seconds_mining > 0 ? s.windows_scanned / s.seconds_mining / 1e6 : 0,
            sr.seconds_features,
            sr.seconds_features > 0 ? sr.feature_evaluations / sr.seconds_features / 1e6 : 0,
            sr.seconds_boosting);
        std::fflush(progress);
      },
      done);
  if (!r.model.stages.empty())
    WriteFileAtomic(rq.out / "cascade.xml", sensor::CascadeToXml(r.model));
  return r;
}

}  // namespace mjr::training
