#include "sensor/camera_sensor.h"

#include <cstdio>
#include <stdexcept>

#include "common/yaml_reader.h"
#include "sim/camera.h"
#include "sim/frame_io.h"
#include "sim/run_log.h"

namespace mjr::sensor {
namespace {

nlohmann::ordered_json Box(const PixelBox& b) { return {b.x, b.y, b.w, b.h}; }

nlohmann::ordered_json FrameJson(const CameraFrame& f) {
  nlohmann::ordered_json data = {{"frame", f.index},
                                 {"width", f.frame.intrinsics.width},
                                 {"height", f.frame.intrinsics.height},
                                 {"exposure_gain", RoundTo(f.exposure.gain, 1e-4)}};
  if (!f.labels) return data;
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (const ObjectLabel& o : f.labels->objects) {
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
  data["objects"] = std::move(objects);
  if (!f.saved.empty()) data["saved"] = f.saved;
  return data;
}

}  // namespace

void CameraOptions::Validate() const {
  RequireWithin("rate_hz", rate_hz, 1e-3, 1000);
  exposure.Validate();
}

CameraOptions CameraOptions::FromYaml(const YamlReader& reader, const YAML::Node& node) {
  const YamlMap m =
      reader.Map(node, "sensors.camera", {"rate_hz", "labels", "shadows", "exposure"});
  CameraOptions o;
  o.rate_hz = m.Double("rate_hz", o.rate_hz);
  o.labels = m.Bool("labels", o.labels);
  o.shadows = m.Bool("shadows", o.shadows);
  if (m.Has("exposure"))
    o.exposure = ExposureOptions::FromYaml(reader, m["exposure"], "sensors.camera.exposure");
  m.Validate([&] { o.Validate(); });
  return o;
}

uint64_t CameraCorruptionSeed(uint64_t run_seed, const std::string& robot, bool view) {
  return Rng::Derive(run_seed, (view ? "corruption-vision:" : "corruption:") + robot).NextU64();
}

SensorType CameraSensorType() {
  SensorType t = SensorTypeFor<CameraOptions>(
      "camera", [](const MountContext& c, const CameraOptions& o) -> std::unique_ptr<Sensor> {
        if (!c.render) return nullptr;
        CameraOutputOptions out;
        out.save_every = c.save_every;
        if (c.save_every > 0 && c.frames_dir.empty()) {
          throw std::invalid_argument("saving camera frames needs a frames folder");
        }
        out.save_dir = c.frames_dir / c.config->name;
        out.seed = c.seed;
        if (c.corruptions) out.corruptions = *c.corruptions;
        out.fog = c.sim_fog;
        const scenes::RobotCameraConfig& cam = c.config->camera;
        return std::make_unique<CameraSensor>(
            c.model, RobotNames::Camera(c.config->name), c.config->name, cam, o,
            VerticalFovFromHorizontal(cam.hfov_deg, cam.width, cam.height), out);
      });
  t.subscribe_log = [](SensorBus& bus, const SensorLogSink& sink) {
    bus.Subscribe<CameraFrame>(
        [sink](const SensorStamp& s, const CameraFrame& f) { sink(s, FrameJson(f), ""); });
  };
  return t;
}

CameraSensor::CameraSensor(const mjModel* m, std::string camera, std::string robot,
                           const scenes::RobotCameraConfig& camera_config,
                           const CameraOptions& options, double fovy_deg,
                           CameraOutputOptions output)
    : camera_(std::move(camera)),
      robot_(std::move(robot)),
      config_(options),
      fovy_deg_(fovy_deg),
      output_(std::move(output)) {
  try {
    config_.Validate();
  } catch (const OptionError& e) {
    throw std::invalid_argument("camera '" + name() + "': " + e.what());
  }
  if (output_.save_every > 0 && !config_.labels) {
    throw std::invalid_argument("camera: saving frames needs labels: true");
  }
  // dust_particles sizes its motes by this camera's focal length: resolved once, here.
  if (!output_.corruptions.empty()) output_.corruptions = output_.corruptions.ForCamera(fovy_deg_);
  RendererOptions ro;
  ro.width = camera_config.width;
  ro.height = camera_config.height;
  ro.shadows = config_.shadows;
  ro.reflections = false;
  ro.fog = output_.fog;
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

void CameraSensor::Update(const mjModel* m, const mjData* d, double t_s, SensorOutputs& out) {
  CameraSpec spec;
  spec.name = camera_;
  spec.fovy_deg = fovy_deg_;
  mjData* dm = const_cast<mjData*>(d);
  const bool corrupt = !output_.corruptions.empty();
  unsigned channels = labeller_ ? kRenderAll : kRenderRgb;
  if (corrupt && output_.corruptions.needs_depth()) channels |= kRenderDepth;
  CameraFrame f;
  f.index = frames_++;
  f.frame = renderer_->Render(dm, spec, channels);
  Rng noise = Rng::Derive(output_.seed, "exposure:" + robot_, static_cast<uint64_t>(f.index));
  f.frame.rgb = f.frame.rgb.clone();  // the renderer may reuse its buffer
  f.exposure = ApplyExposure(f.frame.rgb, config_.exposure, noise);
  if (corrupt) {
    // Dust, noise and the rest as the lens and the sensor see them: every consumer of the
    // frame (vision, saved frames) gets the corrupted image; labels stay exact.
    f.frame.rgb = output_.corruptions.ApplyRgb(f.frame.rgb, &f.frame.depth_m,
                                               CameraCorruptionSeed(output_.seed, robot_),
                                               static_cast<uint64_t>(f.index));
  }
  if (labeller_) {
    f.labels = labeller_->Label(d, f.frame, *renderer_);
    if (output_.save_every > 0 && f.index % output_.save_every == 0) {
      char dir[32];
      std::snprintf(dir, sizeof(dir), "%06ld", f.index);
      WriteFrame(output_.save_dir / dir, f.frame, *f.labels);
      f.saved = dir;
    }
  }
  out.Publish(f);
}

}  // namespace mjr::sensor
