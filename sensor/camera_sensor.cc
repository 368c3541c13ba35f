#include "sensor/camera_sensor.h"

#include <cstdio>
#include <stdexcept>

#include "sim/frame_io.h"
#include "sim/run_log.h"

namespace mjr::sensor {
namespace {

nlohmann::ordered_json Box(const PixelBox& b) { return {b.x, b.y, b.w, b.h}; }

}  // namespace

CameraSensor::CameraSensor(const mjModel* m, std::string camera, std::string robot,
                           const scenes::RobotCameraConfig& camera_config,
                           const scenes::CameraSensorConfig& config, double fovy_deg,
                           CameraOutputOptions output)
    : camera_(std::move(camera)),
      robot_(std::move(robot)),
      config_(config),
      fovy_deg_(fovy_deg),
      output_(std::move(output)) {
  if (!(config_.rate_hz > 0)) throw std::invalid_argument("camera: rate_hz must be > 0");
  if (output_.save_every > 0 && !config_.labels) {
    throw std::invalid_argument("camera: saving frames needs labels: true");
  }
  RendererOptions ro;
  ro.width = camera_config.width;
  ro.height = camera_config.height;
  ro.shadows = config_.shadows;
  ro.reflections = false;
  ro.Validate();
  if (ro.width > m->vis.global.offwidth || ro.height > m->vis.global.offheight) {
    throw std::invalid_argument("camera " + std::to_string(ro.width) + "x" +
                                std::to_string(ro.height) +
                                " is larger than the model's offscreen buffer");
  }
  renderer_ = std::make_unique<Renderer>(m, ro);
  if (config_.labels) labeller_ = std::make_unique<Labeller>(m, LabelOptions{});
}

CameraSensor::~CameraSensor() = default;

std::vector<SensorOutput> CameraSensor::Update(const mjModel* m, const mjData* d, double t_s) {
  CameraSpec spec;
  spec.name = camera_;
  spec.fovy_deg = fovy_deg_;
  mjData* dm = const_cast<mjData*>(d);
  const unsigned channels = labeller_ ? kRenderAll : kRenderRgb;
  const Frame frame = renderer_->Render(dm, spec, channels);
  SensorOutput out;
  out.kind = "camera";
  out.robot = robot_;
  out.data = {{"frame", frames_}, {"width", frame.intrinsics.width},
              {"height", frame.intrinsics.height}};
  if (labeller_) {
    const FrameLabels labels = labeller_->Label(d, frame, *renderer_);
    nlohmann::ordered_json objects = nlohmann::ordered_json::array();
    for (const ObjectLabel& o : labels.objects) {
      // Instances, and the heads of victims (what a face detector should find).
      if (o.part && *o.part != "head") continue;
      nlohmann::ordered_json j = {{"name", o.name}};
      if (o.part) j["part"] = *o.part;
      j["bbox_visible"] = Box(o.bbox_visible);
      j["visible_fraction"] = RoundTo(o.visible_fraction, 1e-4);
      j["distance_m"] = RoundTo(o.distance_m, 1e-4);
      if (o.face_yaw_deg) j["face_yaw_deg"] = RoundTo(*o.face_yaw_deg, 1e-2);
      objects.push_back(std::move(j));
    }
    out.data["objects"] = std::move(objects);
    if (output_.save_every > 0 && frames_ % output_.save_every == 0) {
      char dir[32];
      std::snprintf(dir, sizeof(dir), "%06ld", frames_);
      WriteFrame(output_.save_dir / dir, frame, labels);
      out.data["saved"] = dir;
    }
  }
  ++frames_;
  return {out};
}

}  // namespace mjr::sensor
