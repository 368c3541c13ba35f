// train_bench: the face task of opencv_traincascade's measured run, on our data. Trains
// cascades from a dataset of `mjrescue generate` (by default 2000 positives, 4000
// negatives per stage, 20 stages, 20x20, GAB stumps) with Haar ALL and then BASIC, in
// fresh run folders, and prints per stage the time split (mining / features / boosting),
// windows scanned per second and feature evaluations per second, then totals and the
// process's peak memory.
//
//   train_bench --data DIR [--class face_frontal] [--num-pos 2000] [--num-neg 4000]
//               [--num-stages 20]
//
// DIR: e.g. `mjrescue generate training/configs/face_frontal_train.yaml --out DIR
// --count 3000` (about 22% of rendered faces have σ <= 10 and are never detectable, so
// the pool needs more than num-pos).

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "training/cascade/train_run.h"

int main(int argc, char** argv) {
  std::string data, cls = "face_frontal";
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
  }
  if (data.empty()) {
    std::fprintf(
        stderr,
        "usage: train_bench --data DIR [--class C] [--num-pos N] [--num-neg N] [--num-stages N]\n");
    return 2;
  }
  try {
    for (const mjr::training::HaarMode mode :
         {mjr::training::HaarMode::kAll, mjr::training::HaarMode::kBasic}) {
      mjr::training::TrainRequest rq;
      mjr::training::UseDataset(data, cls, &rq);
      rq.options = o;
      rq.options.mode = mode;
      rq.out = std::filesystem::temp_directory_path() /
               ("mjrescue_train_bench_" + std::string(HaarModeName(mode)));
      std::filesystem::remove_all(rq.out);
      std::printf("== Haar %s, %dx%d, %d positives, %d negatives, %d stages\n", HaarModeName(mode),
                  o.width, o.height, o.num_pos, o.num_neg, o.num_stages);
      const auto t0 = std::chrono::steady_clock::now();
      const mjr::training::CascadeTrainResult r = mjr::training::RunTraining(rq, stdout);
      const double total =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double mining = 0, features = 0, boosting = 0;
      for (const auto& s : r.stages) {
        mining += s.seconds_mining;
        features += s.result.seconds_features;
        boosting += s.result.seconds_boosting;
      }
      rusage ru{};
      getrusage(RUSAGE_SELF, &ru);
      std::printf(
          "%zu stages in %.1f s (mining %.1f s, features %.1f s, boosting %.1f s); %s; peak memory "
          "%.2f GB\n",
          r.stages.size(), total, mining, features, boosting, r.stop_reason.c_str(),
          ru.ru_maxrss / 1048576.0);
      std::filesystem::remove_all(rq.out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "train_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
