#pragma once
// Per-image randomisation of a built scene without rebuilding the model: light intensity
// and position, the headlight, and material colours. Always starts from the values the
// model was built with, so an image's look depends only on its own random stream (which
// keeps resumed and sharded runs identical).

#include <mujoco/mujoco.h>

#include <vector>

#include "common/random.h"

namespace mjr::training {

/// What Apply() changes.
struct RandomiseSettings {
  bool lighting =
      true;  ///< each light's diffuse x U(0.55, 1.35), position +-0.4 m in x-y, headlight
  bool colours = true;  ///< each material's RGB x U(0.85, 1.15) per channel, clamped to [0, 1]
};

/// Holds a model's original lights and colours and re-randomises them per image.
class SceneRandomiser {
 public:
  /// Saves the baseline of `m`, which must outlive this object.
  explicit SceneRandomiser(mjModel* m);
  /// Restores the baseline, then draws new values from `rng`.
  void Apply(const RandomiseSettings& settings, Rng& rng);
  /// Restores the baseline.
  void Restore();

 private:
  mjModel* m_;
  std::vector<mjtNum> light_pos_;
  std::vector<float> light_diffuse_, mat_rgba_;
  float head_diffuse_[3], head_ambient_[3];
};

}  // namespace mjr::training
