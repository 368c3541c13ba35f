#include "training/dataset/dataset_generator.h"

#include <map>
#include <stdexcept>

#include "common/file_io.h"
#include "common/png.h"
#include "common/progress_bar.h"
#include "training/dataset/dataset_writer.h"
#include "training/dataset/file_util.h"
#include "training/dataset/image_maker.h"

namespace mjr::training {

namespace fs = std::filesystem;

namespace {

fs::path RecordPath(const fs::path& dir, int index) {
  return dir / "records" / (ImageName(index).substr(0, 6) + ".json");
}

bool IsEmptyDir(const fs::path& dir) {
  std::error_code ec;
  return !fs::exists(dir, ec) || (fs::is_directory(dir, ec) && fs::is_empty(dir, ec));
}

// An output folder may be missing, or a folder; anything else (a file) is refused.
void RequireFolderOrNothing(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw std::runtime_error(dir.string() + ": output folder exists and is not a folder");
  }
}

// Checks that `dir` holds a run of exactly this config and seed (or starts one).
void PrepareOutput(const fs::path& dir, const std::string& job_json, bool resume) {
  const fs::path jj = dir / "job.json";
  RequireFolderOrNothing(dir);
  // What a killed run left between a write and its rename goes first: a run killed while
  // job.json was staged left nothing else, and is then started again.
  if (resume) RemoveStaleTemporaries(dir, /*recursive=*/true);
  if (!IsEmptyDir(dir)) {
    if (!resume) {
      throw std::runtime_error(dir.string() +
                               ": output folder is not empty (use --resume to continue a run)");
    }
    if (!fs::exists(jj)) {
      throw std::runtime_error(dir.string() +
                               ": not empty and has no job.json; not a dataset folder");
    }
    if (ReadFileBytes(jj) != job_json) {
      throw std::runtime_error(jj.string() +
                               ": was made with another configuration or seed; cannot resume");
    }
    return;
  }
  // job.json first: a folder without it was never started and is not resumable.
  WriteFileAtomic(jj, job_json);
  fs::create_directories(dir / "images");
  fs::create_directories(dir / "records");
}

GenerateResult RunJobs(const DatasetConfig& cfg, const GenerateOptions& o, const SceneSource& src);

int CountFiles(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir, ec)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

}  // namespace

GenerateResult GenerateDataset(const DatasetConfig& cfg, const GenerateOptions& o) {
  cfg.Validate();
  const std::string job_json = JobJson(cfg, o.seed);
  std::unique_ptr<SceneSource> own_source;
  const SceneSource* source = o.source;
  if (!source) {
    own_source = MakeSceneSource(cfg.world_files);
    source = own_source.get();
  }
  for (const auto& w : cfg.worlds) source->Check(w);
  const bool fresh = IsEmptyDir(o.out);
  PrepareOutput(o.out, job_json, o.resume);
  try {
    return RunJobs(cfg, o, *source);
  } catch (...) {
    // A fresh run that made nothing leaves nothing behind.
    if (fresh && CountFiles(o.out / "records") == 0) {
      std::error_code ec;
      fs::remove_all(o.out, ec);
    }
    throw;
  }
}

namespace {

GenerateResult RunJobs(const DatasetConfig& cfg, const GenerateOptions& o, const SceneSource& src) {
  const SceneSource* source = &src;
  CopyExternalNegatives(cfg, o.out);

  const std::vector<Job> jobs = PlanJobs(cfg);
  GenerateResult res;
  res.jobs_total = static_cast<int>(jobs.size());
  // This shard's pending jobs, grouped by scene batch.
  std::map<int, std::vector<const Job*>> pending;
  for (const Job& j : jobs) {
    if (!o.shard.Owns(j)) continue;
    ++res.jobs_owned;
    if (fs::exists(RecordPath(o.out, j.index))) {
      ++res.jobs_skipped;
      continue;
    }
    pending[j.batch].push_back(&j);
  }

  ProgressBar bar(res.jobs_owned, res.jobs_skipped, o.progress);
  for (const auto& [batch, batch_jobs] : pending) {
    SceneInstance scene = source->Build(batch_jobs.front()->world, SceneSeed(o.seed, batch));
    ImageMaker maker(cfg, &scene, o.seed);
    for (const Job* j : batch_jobs) {
      ImageMaker::Made made = MakeImageWithFallback(cfg, *source, o.seed, *j, maker);
      // Image first, then its record: a record never names a missing image.
      WriteFileAtomic(o.out / "images" / made.record.image, EncodePng(made.bgr));
      WriteFileAtomic(RecordPath(o.out, j->index), made.record.ToJson().dump(1) + "\n");
      ++res.jobs_made;
      bar.Step();
    }
  }
  bar.Finish();
  if (CountDone(o.out, jobs) == res.jobs_total) {
    FinaliseDataset(o.out, cfg, o.seed);
    res.finalised = true;
  }
  return res;
}

}  // namespace

void MergeDatasets(const std::vector<fs::path>& parts, const fs::path& out) {
  if (parts.empty()) throw std::runtime_error("dataset merge: no parts given");
  RequireFolderOrNothing(out);
  std::error_code ec;
  // Every part must come from the same config and seed.
  const std::string job_json = ReadFileBytes(parts.front() / "job.json");
  // A merge of these parts that was interrupted (its job.json is written first) is
  // continued: every file is copied again, each one atomically. What a killed merge left
  // staged goes first (one killed while job.json was staged left nothing else).
  RemoveStaleTemporaries(out, /*recursive=*/true);
  const bool empty = IsEmptyDir(out);
  const bool resumed =
      !empty && fs::exists(out / "job.json", ec) && ReadFileBytes(out / "job.json") == job_json;
  if (!empty && !resumed) {
    throw std::runtime_error(out.string() +
                             ": output folder is not empty (and not an interrupted merge of "
                             "these parts)");
  }
  for (const auto& p : parts) {
    if (ReadFileBytes(p / "job.json") != job_json) {
      throw std::runtime_error((p / "job.json").string() + ": differs from " +
                               (parts.front() / "job.json").string() + " (another config or seed)");
    }
  }
  const nlohmann::json jj = nlohmann::json::parse(job_json);
  const DatasetConfig cfg =
      DatasetConfig::FromJson(jj.at("config"), (parts.front() / "job.json").string());
  const uint64_t seed = jj.at("seed").get<uint64_t>();
  const std::vector<Job> jobs = PlanJobs(cfg);

  // Find each job's record and image in some part; all must be present.
  std::vector<fs::path> from(jobs.size());
  for (const Job& j : jobs) {
    for (const auto& p : parts) {
      if (fs::exists(RecordPath(p, j.index)) && fs::exists(p / "images" / ImageName(j.index))) {
        from[j.index] = p;
        break;
      }
    }
    if (from[j.index].empty()) {
      throw std::runtime_error("dataset merge: no part holds image " + ImageName(j.index) +
                               " (job " + std::to_string(j.index) +
                               "); a shard is missing or incomplete");
    }
  }
  // job.json first, so that an interrupted merge is known as one; a merge that could not
  // even write it leaves no folder behind.
  const bool created = !fs::exists(out, ec);
  try {
    WriteFileAtomic(out / "job.json", job_json);
  } catch (const OutputError&) {
    if (created) fs::remove_all(out, ec);
    throw;
  }
  fs::create_directories(out / "images");
  fs::create_directories(out / "records");
  for (const auto& name : ListExternalNegatives(parts.front())) {
    WriteFileAtomic(out / "negatives" / name, ReadFileBytes(parts.front() / "negatives" / name));
  }
  for (const Job& j : jobs) {
    const std::string img = ImageName(j.index);
    WriteFileAtomic(out / "images" / img, ReadFileBytes(from[j.index] / "images" / img));
    WriteFileAtomic(RecordPath(out, j.index), ReadFileBytes(RecordPath(from[j.index], j.index)));
  }
  FinaliseDataset(out, cfg, seed);
}

}  // namespace mjr::training
