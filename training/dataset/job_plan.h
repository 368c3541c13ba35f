#pragma once
// The fixed list of images a configuration asks for, and how they group into scenes and
// shards. Job j is one image; jobs are numbered class by class in config order, each
// class's positives then its negatives. Consecutive runs of images_per_scene jobs form a
// scene batch b, rendered from world worlds[b % #worlds] built with seed
// Rng::Derive(seed, "scene", b); image j draws from Rng::Derive(seed, "image", j). Shard
// K/N (1-based) owns the batches with b % N == K - 1, so shards are disjoint, cover every
// job, and draw exactly the numbers one unsharded run draws.

#include <cstdint>
#include <string>
#include <vector>

#include "training/dataset/dataset_config.h"

namespace mjr::training {

/// One image to make.
struct Job {
  int index = 0;         ///< 0-based job number; the image is images/<index:06d>.png
  int class_index = 0;   ///< into ClassTable()
  bool positive = true;  ///< positive (one sample of the class) or rendered negative
  int batch = 0;         ///< scene batch
  std::string world;     ///< world of the batch
};

/// Every job of `cfg`, in order.
std::vector<Job> PlanJobs(const DatasetConfig& cfg);

/// Seed the world of batch `batch` is built from.
uint64_t SceneSeed(uint64_t run_seed, int batch);

/// A shard K/N, 1 <= K <= N.
struct Shard {
  int k = 1, n = 1;
  bool Owns(const Job& j) const { return j.batch % n == k - 1; }
  /// Parses "K/N". Throws std::invalid_argument naming the text.
  static Shard Parse(const std::string& text);
};

/// Image file name of job `index` ("000042.png").
std::string ImageName(int index);

}  // namespace mjr::training
