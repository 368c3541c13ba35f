#pragma once
// The robot camera as a loop sensor: renders the pan-tilt camera with sim/renderer.h and,
// optionally, its ground-truth labels; logs a compact summary and can save every Nth frame.

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "scenes/robots_config.h"
#include "sim/labels.h"
#include "sim/renderer.h"
#include "sim/sensor.h"

namespace mjr::sensor {

/// Options beyond the scenario's camera settings.
struct CameraOutputOptions {
  int save_every = 0;                  ///< save every Nth frame (0 = none); needs labels
  std::filesystem::path save_dir;      ///< frames go to save_dir/<frame index, 6 digits>/
};

/// Renders one robot camera. Needs a current OpenGL context (EglContext) for its whole
/// life. Non-copyable (owns its Renderer).
class CameraSensor : public Sensor {
 public:
  /// `camera`: model camera name; `fovy_deg` its vertical FOV.
  CameraSensor(const mjModel* m, std::string camera, std::string robot,
               const scenes::RobotCameraConfig& camera_config,
               const scenes::CameraSensorConfig& config, double fovy_deg,
               CameraOutputOptions output = {});
  ~CameraSensor() override;

  std::string name() const override { return robot_ + "/camera"; }
  double period_s() const override { return 1.0 / config_.rate_hz; }
  /// Renders (and labels) one frame. mjv_updateScene reads d only, so the const_cast
  /// inside is safe.
  std::vector<SensorOutput> Update(const mjModel* m, const mjData* d, double t_s) override;

  long frames() const { return frames_; }

 private:
  std::string camera_, robot_;
  scenes::CameraSensorConfig config_;
  double fovy_deg_;
  CameraOutputOptions output_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<Labeller> labeller_;
  long frames_ = 0;
};

}  // namespace mjr::sensor
