#include "apps/train_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "training/cascade/train_run.h"

namespace mjr::app {
namespace {

struct TrainArgs {
  std::string data, cls, vec, bg, out, mode = "BASIC";
  training::CascadeTrainOptions options;
};

// Window sizes of the dissertation's classifiers (faces and hands 20×20, chairs 20×30,
// plants 10×20), used when --width/--height are not given.
void DefaultWindow(const std::string& cls, int* w, int* h) {
  if (cls == "chair") {
    *w = 20;
    *h = 30;
  } else if (cls == "plant") {
    *w = 10;
    *h = 20;
  }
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
  } else {
    if (a.vec.empty() || a.bg.empty())
      throw std::invalid_argument("give --data DIR --class C, or --vec and --bg");
    rq.vec = a.vec;
    rq.bg = a.bg;
  }
  a.options.mode = training::ParseHaarMode(a.mode);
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
  CLI::App* cmd = app.add_subcommand("train", "Train a Haar cascade (resumes in --out)");
  cmd->add_option("--data", a->data, "Dataset folder of mjrescue generate");
  cmd->add_option("--class", a->cls, "Class of the dataset (face_frontal, chair, ...)");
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
  return [cmd, a, w, h]() -> int {
    return cmd->parsed() ? RunTrain(*a, w->count() > 0, h->count() > 0) : -1;
  };
}

}  // namespace mjr::app
