#pragma once
// The dataset folder and its aggregate outputs. Layout of DIR:
//   job.json               configuration + seed of the run (checked by --resume and merge)
//   images/<n>.png         every generated image (n = job number, 6 digits)
//   records/<n>.json       its per-image record (image_record.h); written after the image
//   negatives/ext_<k>.<e>  copies of the external negative photographs
//   coco.json, yolo/, opencv/<class>/{info.dat,bg.txt,<class>.vec}, samples/<class>/<n>.png,
//   manifest.json          the aggregates, rebuilt from the records by FinaliseDataset()
// The aggregates are written only when every job's record is present.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "training/dataset/dataset_config.h"
#include "training/dataset/job_plan.h"

namespace mjr::training {

/// Software version written to manifest.json.
std::string SoftwareVersion();

/// job.json content: what identifies a run's output (not the shard, not the time).
std::string JobJson(const DatasetConfig& cfg, uint64_t seed);

/// Copies the external negatives of `cfg.negatives_dir` (image files, sorted by name) to
/// DIR/negatives/ext_<k><ext>; returns their names. No-op when none is configured.
std::vector<std::string> CopyExternalNegatives(const DatasetConfig& cfg,
                                               const std::filesystem::path& dir);

/// Names of the external negatives already under DIR/negatives/, sorted.
std::vector<std::string> ListExternalNegatives(const std::filesystem::path& dir);

/// Number of jobs of `jobs` whose record exists under DIR/records/.
int CountDone(const std::filesystem::path& dir, const std::vector<Job>& jobs);

/// Builds coco.json, yolo/, opencv/, samples/ and manifest.json from the records. Throws
/// std::runtime_error naming the first missing record.
void FinaliseDataset(const std::filesystem::path& dir, const DatasetConfig& cfg, uint64_t seed);

}  // namespace mjr::training
