#include "training/dataset/job_plan.h"

#include <cstdio>
#include <stdexcept>

#include "common/random.h"
#include "training/dataset/classes.h"

namespace mjr::training {

std::vector<Job> PlanJobs(const DatasetConfig& cfg) {
  std::vector<Job> jobs;
  auto add = [&](int ci, bool positive) {
    Job j;
    j.index = static_cast<int>(jobs.size());
    j.class_index = ci;
    j.positive = positive;
    j.batch = j.index / cfg.viewpoint.images_per_scene;
    j.world = cfg.worlds[j.batch % cfg.worlds.size()];
    jobs.push_back(j);
  };
  for (const auto& c : cfg.classes) {
    const int ci = ClassIndex(c.name);
    for (int i = 0; i < c.positives; ++i) add(ci, true);
    for (int i = 0; i < c.negatives; ++i) add(ci, false);
  }
  return jobs;
}

uint64_t SceneSeed(uint64_t run_seed, int batch) {
  return Rng::Derive(run_seed, "scene", static_cast<uint64_t>(batch)).NextU64();
}

Shard Shard::Parse(const std::string& text) {
  Shard s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &s.k, &s.n, &tail) != 2 || s.n < 1 || s.k < 1 ||
      s.k > s.n) {
    throw std::invalid_argument("--shard '" + text + "': expected K/N with 1 <= K <= N");
  }
  return s;
}

std::string ImageName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06d.png", index);
  return buf;
}

}  // namespace mjr::training
