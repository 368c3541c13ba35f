#include "sensor/vision_sensor.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "common/option_error.h"
#include "common/yaml_reader.h"
#include "sensor/camera_sensor.h"
#include "sensor/cascade.h"
#include "sim/camera.h"
#include "sim/robot.h"
#include "sim/run_log.h"

#ifndef MJRESCUE_SOURCE_DIR
#define MJRESCUE_SOURCE_DIR "."
#endif

namespace mjr::sensor {
namespace {

bool IsClassName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

const ShippedCascade* FindShipped(const std::string& cls) {
  for (const ShippedCascade& s : ShippedCascades()) {
    if (s.cls == cls) return &s;
  }
  return nullptr;
}

std::string ShippedNames() {
  std::string out;
  for (const ShippedCascade& s : ShippedCascades()) out += (out.empty() ? "" : ", ") + s.cls;
  return out;
}


}  // namespace

const std::vector<ShippedCascade>& ShippedCascades() {
  // The parameters each was scored with (training/models/reproduce.sh, `detect=`).
  static const std::vector<ShippedCascade> kShipped = {
      {"face_frontal", 1.2, 3}, {"face_left", 1.2, 3}, {"face_right", 1.2, 3},
      {"face_lying", 1.2, 3},   {"hand", 1.2, 3},      {"chair", 1.1, 5},
      {"plant", 1.1, 5},
  };
  return kShipped;
}

std::filesystem::path ShippedCascadeFile(const std::string& cls) {
  return std::filesystem::path(MJRESCUE_SOURCE_DIR) / "training" / "models" / (cls + ".xml");
}

std::vector<VisionCascade> VisionOptions::DefaultCascades() {
  std::vector<VisionCascade> out;
  for (const ShippedCascade& s : ShippedCascades()) {
    out.push_back({s.cls, ShippedCascadeFile(s.cls), s.scale_factor, s.min_neighbors, {}});
  }
  return out;
}

DetectOptions VisionOptions::DefaultDetect() {
  DetectOptions d;
  d.scale_factor = 1.2;
  d.min_neighbors = 3;
  d.min_size = {20, 20};
  return d;
}

DetectOptions VisionOptions::DetectFor(size_t i) const {
  DetectOptions d = detect;
  const VisionCascade& c = cascades.at(i);
  if (c.scale_factor) d.scale_factor = *c.scale_factor;
  if (c.min_neighbors) d.min_neighbors = *c.min_neighbors;
  if (c.edge_pruning) d.edges.enabled = *c.edge_pruning;
  return d;
}

void VisionOptions::Validate() const {
  if (every_n < 1 || every_n > 1000)
    throw OptionError("every_n", std::to_string(every_n), "must be in [1, 1000]");
  if (cascades.empty()) throw OptionError("cascades", "[]", "must name at least one cascade");
  for (size_t i = 0; i < cascades.size(); ++i) {
    const std::string at = "cascades[" + std::to_string(i) + "]";
    if (!IsClassName(cascades[i].cls))
      throw OptionError(at + ".class", "'" + cascades[i].cls + "'",
                        "must be a class name of a-z, 0-9 and _");
    if (cascades[i].file.empty()) throw OptionError(at + ".file", "''", "must name a file");
    if (cascades[i].every < 1 || cascades[i].every > 100)
      throw OptionError(at + ".every", std::to_string(cascades[i].every), "must be in [1, 100]");
    try {
      DetectFor(i).Validate();
    } catch (const std::invalid_argument& e) {
      throw OptionError(at, cascades[i].cls, std::string("detect options: ") + e.what());
    }
  }
  try {
    skin.Validate();
  } catch (const std::invalid_argument& e) {
    throw OptionError("skin_gate", std::to_string(skin.min_share), e.what());
  }
  if (resolution && (resolution->first < 16 || resolution->first > 4096 ||
                     resolution->second < 16 || resolution->second > 4096)) {
    throw OptionError("resolution",
                      std::to_string(resolution->first) + "x" + std::to_string(resolution->second),
                      "must be [width, height], each in [16, 4096]");
  }
}

VisionOptions VisionOptions::FromYaml(const YamlReader& reader, const YAML::Node& node) {
  const YamlMap m = reader.Map(node, "sensors.vision",
                               {"every_n", "cascades", "scale_factor", "min_neighbors", "min_size",
                                "max_size", "edge_pruning", "canny", "min_edge_density",
                                "resolution", "skin_gate", "skin_classes"});
  VisionOptions o;
  if (m.Has("resolution")) {
    const YAML::Node r = m["resolution"];
    reader.Require(r.IsSequence() && r.size() == 2, r, "resolution must be [width, height]");
    const int w = static_cast<int>(reader.IntIn(r[0], 16, 4096, "resolution"));
    const int h = static_cast<int>(reader.IntIn(r[1], 16, 4096, "resolution"));
    o.resolution = std::make_pair(w, h);
  }
  o.every_n = m.Int("every_n", o.every_n, 1, 1000);
  DetectOptions& d = o.detect;
  d.scale_factor = m.Double("scale_factor", d.scale_factor);
  reader.Require(d.scale_factor > 1, m["scale_factor"], "scale_factor must be > 1");
  d.min_neighbors = m.Int("min_neighbors", d.min_neighbors, 0, 1000);
  const int min_size = m.Int("min_size", d.min_size.width, 0, 100000);
  const int max_size = m.Int("max_size", d.max_size.width, 0, 100000);
  d.min_size = {min_size, min_size};
  d.max_size = {max_size, max_size};
  reader.Require(max_size == 0 || min_size <= max_size, m.Has("max_size") ? m["max_size"] : node,
                 "max_size must be 0 or at least min_size");
  d.edges.enabled = m.Bool("edge_pruning", d.edges.enabled);
  if (m.Has("canny")) {
    const auto [lo, hi] = reader.Range(m["canny"], "canny");
    reader.Require(lo >= 0, m["canny"], "canny: thresholds must be >= 0");
    d.edges.canny_low = lo;
    d.edges.canny_high = hi;
  }
  d.edges.min_density = m.Double("min_edge_density", d.edges.min_density, 0, 1);
  o.skin.min_share = m.Double("skin_gate", o.skin.min_share, 0, 1);
  if (m.Has("skin_classes")) {
    o.skin.classes = reader.Strings(m["skin_classes"], "skin_classes");
    for (const std::string& c : o.skin.classes)
      reader.Require(IsClassName(c), m["skin_classes"], "skin_classes: '" + c + "' is not a class name");
  }

  if (m.Has("cascades")) {
    const YAML::Node list = m["cascades"];
    reader.Require(list.IsSequence() && list.size() > 0, list,
                   "cascades must be a non-empty list of shipped classes (" + ShippedNames() +
                       ") or {class, file} entries");
    const std::filesystem::path base =
        std::filesystem::path(reader.file()).has_parent_path()
            ? std::filesystem::path(reader.file()).parent_path()
            : std::filesystem::path();
    o.cascades.clear();
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node e = list[i];
      VisionCascade c;
      // A shipped class without a file: its file and the parameters it was scored with.
      auto shipped = [&](const std::string& hint) {
        const ShippedCascade* s = FindShipped(c.cls);
        reader.Require(s != nullptr, e,
                       "'" + c.cls + "' is not a shipped cascade (" + ShippedNames() + ")" + hint);
        c.file = ShippedCascadeFile(c.cls);
        c.scale_factor = s->scale_factor;
        c.min_neighbors = s->min_neighbors;
      };
      if (e.IsScalar()) {
        c.cls = reader.String(e);
        shipped("; give {class, file} for another cascade");
      } else {
        const YamlMap em =
            reader.Map(e, "cascades entry",
                       {"class", "file", "scale_factor", "min_neighbors", "edge_pruning", "every"});
        reader.Require(em.Has("class"), e, "a cascades entry needs a class");
        c.cls = reader.String(em["class"], "class");
        reader.Require(IsClassName(c.cls), em["class"], "class must be of a-z, 0-9 and _");
        if (em.Has("file")) {
          const std::filesystem::path f = reader.String(em["file"], "file");
          c.file = f.is_absolute() || base.empty() ? f : base / f;
        } else {
          shipped(": the entry needs a file");
        }
        if (em.Has("scale_factor")) {
          c.scale_factor = em.Double("scale_factor", 1.2);
          reader.Require(*c.scale_factor > 1, em["scale_factor"], "scale_factor must be > 1");
        }
        if (em.Has("min_neighbors")) c.min_neighbors = em.Int("min_neighbors", 3, 0, 1000);
        if (em.Has("edge_pruning")) c.edge_pruning = em.Bool("edge_pruning", false);
        c.every = em.Int("every", 1, 1, 100);
      }
      // A missing or corrupt cascade fails here, at its entry, before the run starts.
      try {
        const CascadeModel model = LoadCascade(c.file);
        model.Validate();
      } catch (const std::exception& ex) {
        reader.Fail(e.IsMap() && e["file"].IsDefined() ? e["file"] : e, ex.what());
      }
      o.cascades.push_back(std::move(c));
    }
  }
  m.Validate([&] { o.Validate(); });
  return o;
}

nlohmann::ordered_json ToJson(const VisionDetections& d) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const VisionDetection& v : d.detections) {
    list.push_back({{"class", v.cls},
                    {"box", {v.box.x, v.box.y, v.box.width, v.box.height}},
                    {"score", RoundTo(v.score, 1e-4)},
                    {"neighbors", v.neighbors}});
  }
  nlohmann::ordered_json j = {
      {"frame", d.frame}, {"width", d.width}, {"height", d.height}, {"detections", list}};
  if (d.skin_gated) j["skin_gated"] = *d.skin_gated;
  if (!d.skipped.empty()) j["skipped"] = d.skipped;
  return j;
}

SensorType VisionSensorType() {
  SensorType t = SensorTypeFor<VisionOptions>(
      "vision", [](const MountContext& c, const VisionOptions& o) -> std::unique_ptr<Sensor> {
        if (!c.render) return nullptr;  // no camera frames without rendering
        if (!c.bus || !c.settings) throw std::invalid_argument("vision: mounted without a bus");
        const auto mounted = MountedSensors(*c.config, *c.settings);
        bool camera = false;
        for (const std::string& s : mounted) camera = camera || s == "camera";
        if (!camera) {
          throw std::invalid_argument("robot '" + c.config->name +
                                      "': the vision sensor needs the robot's camera");
        }
        const CameraOptions& camera_options = c.settings->Get<CameraOptions>("camera");
        const double period = 1.0 / camera_options.rate_hz;
        if (!o.resolution) return std::make_unique<VisionSensor>(*c.bus, c.config->name, period, o);
        VisionView view;
        view.model = c.model;
        view.camera = RobotNames::Camera(c.config->name);
        view.width = o.resolution->first;
        view.height = o.resolution->second;
        view.fovy_deg = VerticalFovFromHorizontal(c.config->camera.hfov_deg, view.width, view.height);
        view.shadows = camera_options.shadows;
        view.fog = c.sim_fog;
        view.exposure = camera_options.exposure;
        view.seed = c.seed;
        if (c.corruptions) view.corruptions = *c.corruptions;
        return std::make_unique<VisionSensor>(*c.bus, c.config->name, period, o, view);
      });
  t.subscribe_log = [](SensorBus& bus, const SensorLogSink& sink) {
    bus.Subscribe<VisionDetections>(
        [sink](const SensorStamp& s, const VisionDetections& d) { sink(s, ToJson(d), ""); });
  };
  t.header = [](const SensorOptions& any) -> std::optional<std::pair<std::string, nlohmann::ordered_json>> {
    const auto& o = std::any_cast<const VisionOptions&>(any);
    nlohmann::ordered_json cascades = nlohmann::ordered_json::array();
    for (size_t i = 0; i < o.cascades.size(); ++i) {
      const VisionCascade& c = o.cascades[i];
      // A shipped cascade by its place in the source tree (logs do not depend on where
      // the tree is); another by the path as the scenario resolved it.
      const std::string file = c.file == ShippedCascadeFile(c.cls)
                                   ? "training/models/" + c.cls + ".xml"
                                   : c.file.string();
      cascades.push_back({{"class", c.cls},
                          {"file", file},
                          {"detect", o.DetectFor(i).ToJson()}});
      if (c.every > 1) cascades.back()["every"] = c.every;
    }
    nlohmann::ordered_json header = {{"every_n", o.every_n}, {"cascades", cascades}};
    if (o.resolution) header["resolution"] = {o.resolution->first, o.resolution->second};
    if (o.skin.enabled())
      header["skin_gate"] = {{"min_share", o.skin.min_share}, {"classes", o.skin.classes}};
    return std::make_pair(std::string("vision"), header);
  };
  return t;
}

VisionSensor::VisionSensor(SensorBus& bus, std::string robot, double camera_period_s,
                           const VisionOptions& options, const VisionView& view)
    : VisionSensor(bus, std::move(robot), camera_period_s, options) {
  if (!view.model) throw std::invalid_argument("vision sensor '" + name() + "': view without a model");
  view_ = view;
  // dust_particles sizes its motes by the view's focal length: resolved once, here.
  if (!view_->corruptions.empty()) view_->corruptions = view.corruptions.ForCamera(view.fovy_deg);
  RendererOptions ro;
  ro.width = view.width;
  ro.height = view.height;
  ro.shadows = view.shadows;
  ro.reflections = false;
  ro.fog = view.fog;
  renderer_ = std::make_unique<Renderer>(view.model, ro);
}

VisionSensor::~VisionSensor() = default;

VisionDetector::VisionDetector(const VisionOptions& options) : options_(options) {
  try {
    options_.Validate();
  } catch (const OptionError& e) {
    throw std::invalid_argument(e.what());
  }
  for (size_t i = 0; i < options_.cascades.size(); ++i) {
    const VisionCascade& c = options_.cascades[i];
    try {
      detectors_.push_back(std::make_unique<CascadeDetector>(LoadCascade(c.file)));
    } catch (const std::exception& e) {
      throw std::invalid_argument("class " + c.cls + ": " + e.what());
    }
    detect_.push_back(options_.DetectFor(i));
  }
}

VisionDetector::~VisionDetector() = default;

std::vector<VisionDetection> VisionDetector::Detect(const cv::Mat& grey,
                                                    const WindowMask* skin_mask,
                                                    long examined) const {
  // One edge map for every pruned cascade that scans (the Canny thresholds are the
  // section's), and one pyramid for all of them: cascades of one scale factor scan the
  // same levels.
  cv::Mat edges;
  std::vector<ImagePyramid::Use> uses;
  for (size_t i = 0; i < detectors_.size(); ++i) {
    if (!Scans(i, examined)) continue;
    if (detect_[i].edges.enabled && edges.empty())
      edges = CascadeDetector::EdgeIntegral(grey, detect_[i].edges);
    uses.push_back({detectors_[i].get(), &detect_[i]});
  }
  const ImagePyramid pyramid = ImagePyramid::Of(grey, uses);
  // The cascades side by side, one task each; each scan's scales and rows are tasks too
  // (sensor/cascade_detector.cc), so the cores stay busy to the end of the longest scan.
  // Gathered in the options' order.
  std::vector<std::vector<Detection>> found(detectors_.size());
  tbb::parallel_for(size_t{0}, detectors_.size(), [&](size_t i) {
    if (!Scans(i, examined)) return;
    const bool masked = skin_mask && options_.skin.AppliesTo(options_.cascades[i].cls);
    found[i] = detectors_[i]->DetectScored(grey, detect_[i], nullptr, masked ? skin_mask : nullptr,
                                           detect_[i].edges.enabled ? &edges : nullptr, &pyramid);
  });
  std::vector<VisionDetection> out;
  for (size_t i = 0; i < found.size(); ++i) {
    for (const Detection& d : found[i]) out.push_back({options_.cascades[i].cls, d.box, d.score, d.neighbors});
  }
  return out;
}

std::vector<VisionDetection> VisionDetector::DetectFrame(const cv::Mat& rgb, int* skin_gated,
                                                         long examined) const {
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  if (skin_gated) *skin_gated = 0;
  if (!options_.skin.enabled()) return Detect(grey, nullptr, examined);
  const WindowMask mask = options_.skin.Prefilter(rgb);
  std::vector<VisionDetection> out = Detect(grey, &mask, examined);
  const size_t before = out.size();
  std::erase_if(out, [&](const VisionDetection& v) { return !options_.skin.Passes(rgb, v.cls, v.box); });
  if (skin_gated) *skin_gated = static_cast<int>(before - out.size());
  return out;
}

VisionSensor::VisionSensor(SensorBus& bus, std::string robot, double camera_period_s,
                           const VisionOptions& options)
    : robot_(std::move(robot)),
      period_s_(camera_period_s),
      pending_(std::make_shared<std::optional<Pending>>()) {
  try {
    detector_ = std::make_unique<VisionDetector>(options);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("vision sensor '" + name() + "': " + e.what());
  }
  if (!(period_s_ > 0) || !std::isfinite(period_s_))
    throw std::invalid_argument("vision sensor '" + name() + "': bad camera period");
  // Keep the frame this robot's camera publishes; Update() takes it in the same tick.
  bus.Subscribe<CameraFrame>(
      [pending = pending_, robot = robot_](const SensorStamp& s, const CameraFrame& f) {
        if (s.robot != robot || s.kind != "camera") return;
        *pending = Pending{s.t_s, f.index, f.frame.rgb};
      });
}

void VisionSensor::Update(const mjModel*, const mjData* d, double t_s, SensorOutputs& out) {
  if (!pending_->has_value()) return;
  Pending p = std::move(**pending_);
  pending_->reset();
  // Only a frame of this tick, and only every n-th.
  if (p.t_s != t_s || p.index % detector_->options().every_n != 0) return;
  if (view_) {
    // The second view, from the same camera in the same state, exposed as the camera is.
    CameraSpec spec;
    spec.name = view_->camera;
    spec.fovy_deg = view_->fovy_deg;
    const bool corrupt = !view_->corruptions.empty();
    const bool depth = corrupt && view_->corruptions.needs_depth();
    Frame f = renderer_->Render(const_cast<mjData*>(d), spec,
                                depth ? (kRenderRgb | kRenderDepth) : kRenderRgb);
    p.rgb = f.rgb.clone();
    Rng noise = Rng::Derive(view_->seed, "exposure-vision:" + robot_, static_cast<uint64_t>(p.index));
    ApplyExposure(p.rgb, view_->exposure, noise);
    if (corrupt) {
      p.rgb = view_->corruptions.ApplyRgb(p.rgb, &f.depth_m,
                                          CameraCorruptionSeed(view_->seed, robot_, true),
                                          static_cast<uint64_t>(p.index));
    }
  }
  VisionDetections v;
  v.frame = p.index;
  v.width = p.rgb.cols;
  v.height = p.rgb.rows;
  int rejected = 0;
  v.detections = detector_->DetectFrame(p.rgb, &rejected, examined_);
  if (detector_->options().skin.enabled()) v.skin_gated = rejected;
  for (size_t i = 0; i < detector_->options().cascades.size(); ++i) {
    if (!detector_->Scans(i, examined_)) v.skipped.push_back(detector_->options().cascades[i].cls);
  }
  ++examined_;
  out.Publish(v);
}

}  // namespace mjr::sensor
