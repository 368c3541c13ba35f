#pragma once
// `mjrescue train`: a cascade trained into a run folder that holds what opencv_traincascade's
// -data folder holds, so the same command resumes after the last finished stage:
//   params.json        the options (a rerun with other options is refused, naming the first
//                      difference)
//   stageN.json        stage N: its stumps (features as indices of the generated pool) and
//                      the negative sweep's position after its mining
//   cascade.xml        the finished stages in OpenCV's format, rewritten after each stage
// Every file is written atomically, so a kill at any moment leaves a folder that resumes,
// and a resumed run gives the same bytes as an uninterrupted one.

#include <cstdio>
#include <filesystem>
#include <string>

#include "training/cascade/cascade_trainer.h"

namespace mjr::training {

/// What to train from and where to.
struct TrainRequest {
  std::filesystem::path out;  ///< the run folder
  std::filesystem::path vec;  ///< positives: an opencv_createsamples .vec of width × height
  std::filesystem::path bg;   ///< negatives: bg.txt, one image path per line (relative to it)
  CascadeTrainOptions options;
};

/// Where a mjrescue generate dataset keeps a class's OpenCV inputs:
/// DIR/opencv/<cls>/<cls>.vec and DIR/opencv/<cls>/bg.txt. Throws std::runtime_error
/// naming what is missing.
void UseDataset(const std::filesystem::path& dir, const std::string& cls, TrainRequest* request);

/// Trains (resuming from `out`), printing one line per stage to `progress` (may be null).
/// Throws std::runtime_error (bad inputs, a run folder of other options), OutputError.
CascadeTrainResult RunTraining(const TrainRequest& request, std::FILE* progress);

}  // namespace mjr::training
