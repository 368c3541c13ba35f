#include "apps/generate_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "sim/egl_context.h"
#include "sim/mujoco_error.h"
#include "training/dataset/dataset_config.h"
#include "training/dataset/dataset_generator.h"

namespace mjr::app {
namespace {

struct GenerateArgs {
  std::string config;
  std::string out;
  uint64_t seed = 1;
  int count = -1;
  std::string shard = "1/1";
  bool resume = false;
  bool quiet = false;
};

int RunGenerate(const GenerateArgs& a) {
  // Everything cheap is checked before the output folder is touched.
  training::DatasetConfig cfg = training::LoadDatasetConfig(a.config);
  if (a.count >= 0) cfg.OverrideCounts(a.count);
  training::GenerateOptions o;
  o.out = a.out;
  o.seed = a.seed;
  o.shard = training::Shard::Parse(a.shard);
  o.resume = a.resume;
  o.progress = a.quiet ? nullptr : stderr;
  auto egl = EglContext::Create();
  const training::GenerateResult r = training::GenerateDataset(cfg, o);
  std::printf("generate: %d of %d jobs in shard %s (%d made, %d already done); %s\n", r.jobs_owned,
              r.jobs_total, a.shard.c_str(), r.jobs_made, r.jobs_skipped,
              r.finalised ? ("dataset complete in " + a.out).c_str()
                          : "part written; join the shards with `mjrescue dataset merge`");
  return 0;
}

}  // namespace

std::function<int()> AddGenerateCommand(CLI::App& app) {
  auto args = std::make_shared<GenerateArgs>();
  CLI::App* cmd =
      app.add_subcommand("generate", "Generate labelled training data (OpenCV, COCO, YOLO)");
  cmd->add_option("config", args->config, "Dataset configuration (YAML)")->required();
  cmd->add_option("--out", args->out, "Output folder")->required();
  cmd->add_option("--seed", args->seed, "Run seed")->capture_default_str();
  cmd->add_option("--count", args->count, "Override every class's positive and negative counts");
  cmd->add_option("--shard", args->shard, "Write only part K of N (1-based), e.g. 2/4")
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume, "Continue an interrupted run in --out");
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  return [cmd, args]() -> int { return cmd->parsed() ? RunGenerate(*args) : -1; };
}

}  // namespace mjr::app
