#pragma once
// `mjrescue generate`: runs the jobs of a configuration (or of one shard), writing each
// image and its record atomically, then the aggregates. Resumable: a job is done when its
// record exists (the records are the progress journal; the image is renamed into place
// before its record), so a run killed at any point (kill -9) continues with --resume
// without duplicates, and produces the same bytes as an uninterrupted run.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "training/dataset/dataset_config.h"
#include "training/dataset/job_plan.h"
#include "training/dataset/scene_source.h"

namespace mjr::training {

/// Options of one generate run.
struct GenerateOptions {
  std::filesystem::path out;            ///< dataset folder
  uint64_t seed = 1;                    ///< run seed
  Shard shard;                          ///< 1/1 = everything
  bool resume = false;                  ///< continue an interrupted run in `out`
  std::FILE* progress = stderr;         ///< progress bar stream, nullptr = none
  const SceneSource* source = nullptr;  ///< nullptr = MakeSceneSource(cfg.world_files)
};

/// What a run did.
struct GenerateResult {
  int jobs_total = 0;      ///< jobs of the configuration
  int jobs_owned = 0;      ///< jobs of this shard
  int jobs_skipped = 0;    ///< already done (resume)
  int jobs_made = 0;       ///< made by this run
  bool finalised = false;  ///< aggregates written (all jobs present)
};

/// Runs generation. Throws ConfigError/std::runtime_error: `out` not empty without
/// --resume, or made with another config/seed; a world without the objects a class needs.
GenerateResult GenerateDataset(const DatasetConfig& cfg, const GenerateOptions& options);

/// Joins shard folders `parts` (made with the same config and seed) into `out`, which must
/// not exist or be empty, and writes the aggregates: byte-identical to an unsharded run.
/// Throws std::runtime_error naming a mismatched part or a missing image.
void MergeDatasets(const std::vector<std::filesystem::path>& parts,
                   const std::filesystem::path& out);

}  // namespace mjr::training
