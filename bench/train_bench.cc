// train_bench: the face task of opencv_traincascade's measured run, on our data. Trains
// cascades from a dataset of `mjrescue generate` (by default 2000 positives, 4000
// negatives per stage, 20 stages, 20x20, GAB stumps) with Haar ALL, Haar BASIC and LBP,
// each in a child process and a fresh run folder, with negatives rendered on demand once
// the backgrounds are used up, and prints per stage the time split (mining / features /
// boosting), windows scanned per second and feature evaluations per second, then totals
// and each variant's peak memory.
//
//   train_bench --data DIR [--class face_frontal] [--num-pos 2000] [--num-neg 4000]
//               [--num-stages 20] [--only 'Haar ALL'|'Haar BASIC'|LBP] [--render on|off]
//
// DIR: e.g. `mjrescue generate training/configs/face_frontal_train.yaml --out DIR
// --count 3000` (about 22% of rendered faces have σ <= 10 and are never detectable, so
// the pool needs more than num-pos).

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "training/cascade/train_run.h"

int main(int argc, char** argv) {
  std::string data, cls = "face_frontal", only;
  bool render = true;
  mjr::training::CascadeTrainOptions o;
  o.num_pos = 2000;
  o.num_neg = 4000;
  o.num_stages = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--data")
      data = v;
    else if (k == "--class")
      cls = v;
    else if (k == "--num-pos")
      o.num_pos = std::atoi(v.c_str());
    else if (k == "--num-neg")
      o.num_neg = std::atoi(v.c_str());
    else if (k == "--num-stages")
      o.num_stages = std::atoi(v.c_str());
    else if (k == "--only")
      only = v;
    else if (k == "--render")
      render = v != "off";
  }
  if (data.empty()) {
    std::fprintf(
        stderr,
        "usage: train_bench --data DIR [--class C] [--num-pos N] [--num-neg N] [--num-stages N]\n"
        "                   [--only 'Haar ALL'|'Haar BASIC'|LBP] [--render on|off]\n");
    return 2;
  }
  // Each variant in a child process, so that its peak memory is its own.
  struct Variant {
    const char* name;
    mjr::sensor::CascadeFeatureType type;
    mjr::training::HaarMode mode;
  };
  const Variant variants[] = {
      {"Haar ALL", mjr::sensor::CascadeFeatureType::kHaar, mjr::training::HaarMode::kAll},
      {"Haar BASIC", mjr::sensor::CascadeFeatureType::kHaar, mjr::training::HaarMode::kBasic},
      {"LBP", mjr::sensor::CascadeFeatureType::kLbp, mjr::training::HaarMode::kBasic}};
  int failures = 0;
  for (const Variant& v : variants) {
    if (!only.empty() && only != v.name) continue;
    std::fflush(stdout);
    const pid_t child = fork();
    if (child < 0) {
      std::perror("train_bench: fork");
      return 1;
    }
    if (child > 0) {
      int status = 0;
      waitpid(child, &status, 0);
      failures += !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
      continue;
    }
    try {
      mjr::training::TrainRequest rq;
      mjr::training::UseDataset(data, cls, &rq);
      rq.render.enabled = render;
      rq.options = o;
      rq.options.type = v.type;
      rq.options.mode = v.mode;
      rq.out = std::filesystem::temp_directory_path() /
               ("mjrescue_train_bench_" + std::to_string(getpid()));
      std::filesystem::remove_all(rq.out);
      std::printf("== %s, %dx%d, %d positives, %d negatives, %d stages, rendered negatives %s\n",
                  v.name, o.width, o.height, o.num_pos, o.num_neg, o.num_stages,
                  render ? "on" : "off");
      const auto t0 = std::chrono::steady_clock::now();
      const mjr::training::CascadeTrainResult r = mjr::training::RunTraining(rq, stdout);
      const double total =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double mining = r.final_mining.seconds_mining, features = 0, boosting = 0;
      long windows = r.final_mining.windows_scanned, evals = 0;
      for (const auto& s : r.stages) {
        mining += s.seconds_mining;
        windows += s.windows_scanned;
        features += s.result.seconds_features;
        evals += s.result.feature_evaluations;
        boosting += s.result.seconds_boosting;
      }
      rusage ru{};
      getrusage(RUSAGE_SELF, &ru);
      std::printf(
          "%s: %zu stages in %.1f s (mining %.1f s for %.3g windows, %.2f M windows/s; features "
          "%.1f s, %.0f M evals/s; boosting %.1f s); %s; peak memory %.2f GB\n",
          v.name, r.stages.size(), total, mining, static_cast<double>(windows),
          mining > 0 ? windows / mining / 1e6 : 0, features,
          features > 0 ? evals / features / 1e6 : 0, boosting, r.stop_reason.c_str(),
          ru.ru_maxrss / 1048576.0);
      if (r.final_mining.windows_scanned > 0) {
        std::printf("  final mining (no stage trained): acceptance %.3e in %ld windows, %.1f s\n",
                    r.final_mining.acceptance_ratio, r.final_mining.windows_scanned,
                    r.final_mining.seconds_mining);
      }
      std::filesystem::remove_all(rq.out);
      std::fflush(stdout);
      std::_Exit(0);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "train_bench: %s\n", e.what());
      std::fflush(stderr);
      std::_Exit(1);
    }
  }
  return failures == 0 ? 0 : 1;
}
