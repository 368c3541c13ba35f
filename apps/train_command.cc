#include "apps/train_command.h"

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "training/cascade/train_run.h"
#include "training/dataset/classes.h"

namespace mjr::app {
namespace {

struct TrainArgs {
  std::string data, cls, vec, bg, out, mode = "BASIC", feature_type = "HAAR", boost = "GAB";
  std::string mirrored_data, mirrored_cls;
  std::string render_size = "1024x768";
  bool no_render = false;
  bool negatives_from_positives = false;
  double part_negatives_iou = 0;
  bool area_positives = false;
  training::CascadeTrainOptions options;
  training::RenderSettings render;
  training::PositiveAugment augment;
};

// "WxH" with both in 16..4096. Throws std::invalid_argument naming the value.
void ParseSize(const std::string& text, int* w, int* h) {
  char x = 0;
  std::istringstream in(text);
  if (!(in >> *w >> x >> *h) || x != 'x' || !in.eof() || *w < 16 || *h < 16 || *w > 4096 ||
      *h > 4096) {
    throw std::invalid_argument("--render-size '" + text +
                                "' must be WxH with each in 16..4096, e.g. 1024x768");
  }
}

// The class's sample size (training/dataset/classes.cc: faces and hands 20×20, chairs
// 20×30, plants 15×20), used when --width/--height are not given; unknown classes keep
// the defaults (UseDataset rejects them).
void DefaultWindow(const std::string& cls, int* w, int* h) {
  const int i = training::ClassIndex(cls);
  if (i < 0) return;
  *w = training::ClassTable()[i].sample_w;
  *h = training::ClassTable()[i].sample_h;
}

int RunTrain(TrainArgs a, bool width_given, bool height_given) {
  training::TrainRequest rq;
  rq.out = a.out;
  if (!a.data.empty()) {
    if (a.cls.empty()) throw std::invalid_argument("--data needs --class");
    int w = a.options.width, h = a.options.height;
    DefaultWindow(a.cls, &w, &h);
    if (!width_given) a.options.width = w;
    if (!height_given) a.options.height = h;
    training::UseDataset(a.data, a.cls, &rq);
    if (!a.mirrored_data.empty()) {
      rq.mirrored.dir = a.mirrored_data;
      rq.mirrored.cls = a.mirrored_cls.empty() ? a.cls : a.mirrored_cls;
    }
    // On by default for a dataset: the simulator's negatives never run out.
    rq.render.enabled = !a.no_render;
    // Positives cut as the detector sees them, unless asked for the .vec's averaged crops.
    a.augment.detector_view = !a.area_positives;
  } else {
    if (!a.mirrored_data.empty()) throw std::invalid_argument("--mirrored-data needs --data");
    if (a.vec.empty() || a.bg.empty())
      throw std::invalid_argument("give --data DIR --class C, or --vec and --bg");
    rq.vec = a.vec;
    rq.bg = a.bg;
  }
  a.options.mode = training::ParseHaarMode(a.mode);
  if (a.feature_type == "HAAR") {
    a.options.type = sensor::CascadeFeatureType::kHaar;
  } else if (a.feature_type == "LBP") {
    a.options.type = sensor::CascadeFeatureType::kLbp;
  } else {
    throw std::invalid_argument("--feature-type '" + a.feature_type + "' must be HAAR or LBP");
  }
  a.options.stage.boost = training::ParseBoostType(a.boost);
  rq.render.seed = a.render.seed;
  rq.augment = a.augment;
  rq.negatives_from_positives = a.negatives_from_positives;
  rq.part_negatives_iou = a.part_negatives_iou;
  rq.augment.seed = a.render.seed;
  ParseSize(a.render_size, &rq.render.width, &rq.render.height);
  rq.options = a.options;
  const training::CascadeTrainResult r = training::RunTraining(rq, stdout);
  std::printf("%zu stages in %s/cascade.xml: %s\n", r.model.stages.size(), a.out.c_str(),
              r.stop_reason.c_str());
  // A run that stopped early for a cause keeps its finished stages but fails.
  return r.complete() ? 0 : 3;
}

}  // namespace

std::function<int()> AddTrainCommand(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "Train a Haar or LBP cascade (resumes in --out)");
  cmd->add_option("--data", a->data, "Dataset folder of mjrescue generate");
  cmd->add_option("--class", a->cls, "Class of the dataset (face_frontal, chair, ...)");
  cmd->add_option("--mirrored-data", a->mirrored_data,
                  "With --data: a second dataset whose images join the training flipped left "
                  "to right (a right-profile set read as left profiles)");
  cmd->add_option("--mirrored-class", a->mirrored_cls,
                  "Class of --mirrored-data that, mirrored, stands for --class (default: --class)");
  cmd->add_option("--vec", a->vec, "Positives: opencv_createsamples .vec file");
  cmd->add_option("--bg", a->bg, "Negatives: bg.txt listing background images");
  cmd->add_option("--out", a->out, "Run folder (params.json, stageN.json, cascade.xml)")
      ->required();
  training::CascadeTrainOptions& o = a->options;
  cmd->add_option("--num-pos", o.num_pos, "Positives per stage (-numPos)")->capture_default_str();
  cmd->add_option("--num-neg", o.num_neg, "Negatives per stage (-numNeg)")->capture_default_str();
  cmd->add_option("--num-stages", o.num_stages, "Stages (-numStages)")->capture_default_str();
  cmd->add_option("--min-hit-rate", o.stage.min_hit_rate, "Per stage (-minHitRate)")
      ->capture_default_str();
  cmd->add_option("--max-false-alarm", o.stage.max_false_alarm, "Per stage (-maxFalseAlarmRate)")
      ->capture_default_str();
  cmd->add_option("--weight-trim-rate", o.stage.weight_trim_rate, "(-weightTrimRate)")
      ->capture_default_str();
  cmd->add_option("--max-weak-count", o.stage.max_weak_count,
                  "Stumps per stage at most (-maxWeakCount)")
      ->capture_default_str();
  cmd->add_option("--stall-rounds", o.stage.stall_rounds,
                  "Rounds without fewer false alarms before a stage stalls")
      ->capture_default_str();
  cmd->add_option("--mode", a->mode, "Haar features: BASIC, CORE or ALL (-mode)")
      ->capture_default_str();
  CLI::Option* w = cmd->add_option("--width", o.width, "Window width (-w)")->capture_default_str();
  CLI::Option* h =
      cmd->add_option("--height", o.height, "Window height (-h)")->capture_default_str();
  cmd->add_option("--threads", o.stage.threads, "0 = all cores (-numThreads)")
      ->capture_default_str();
  cmd->add_option("--feature-type", a->feature_type, "HAAR or LBP (-featureType)")
      ->capture_default_str();
  cmd->add_option("--boost", a->boost, "DAB, RAB, LB or GAB (-bt)")->capture_default_str();
  cmd->add_option("--max-depth", o.stage.max_depth, "Tree depth, 1 = stumps (-maxDepth)")
      ->capture_default_str();
  cmd->add_option("--precalc-mb", o.stage.precalc_mb,
                  "Memory for cached feature values, MB (-precalcValBufSize)")
      ->capture_default_str();
  cmd->add_flag("--symmetric", o.symmetric,
                "The object is vertically symmetric: features of the left half only");
  cmd->add_flag("--no-render-negatives", a->no_render,
                "With --data: mine only the dataset's backgrounds, never render more");
  cmd->add_flag("--negatives-from-positives", a->negatives_from_positives,
                "With --data: mine the positive images too, outside every labelled instance");
  cmd->add_option("--part-negatives", a->part_negatives_iou,
                  "With --negatives-from-positives: mine windows on the class's objects too "
                  "when their IoU with the training box is below this (0 < IOU <= 0.5; "
                  "0: none)")
      ->capture_default_str();
  cmd->add_option("--render-size", a->render_size, "Size of rendered negative frames, WxH")
      ->capture_default_str();
  cmd->add_option("--seed", a->render.seed, "Seed of the rendered negatives and of the jitter")
      ->capture_default_str();
  cmd->add_option("--jitter-copies", a->augment.jitter_copies,
                  "With --data: this many shifted and scaled crops of each positive as well")
      ->capture_default_str();
  cmd->add_option("--jitter-shift", a->augment.shift, "Jitter shift, share of the box side")
      ->capture_default_str();
  cmd->add_option("--jitter-scale", a->augment.scale, "Jitter scale, up to 1 + this either way")
      ->capture_default_str();
  cmd->add_option("--jitter-rotate", a->augment.rotate_deg,
                  "Jitter rotation in the image plane, up to this many degrees either way")
      ->capture_default_str();
  cmd->add_flag("--area-positives", a->area_positives,
                "With --data: positives box-averaged (INTER_AREA, as the .vec) instead of cut "
                "as the detector sees them (the frame scaled bilinearly, noise and aliasing kept)");
  cmd->add_flag("--mirror-positives", a->augment.mirror,
                "With --data: each positive crop mirrored as well (left-right symmetric classes)");
  return [cmd, a, w, h]() -> int {
    return cmd->parsed() ? RunTrain(*a, w->count() > 0, h->count() > 0) : -1;
  };
}

}  // namespace mjr::app
