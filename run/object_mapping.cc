#include "run/object_mapping.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <opencv2/imgproc.hpp>

#include "common/png.h"
#include "mapping/localisation.h"
#include "sensor/camera_sensor.h"
#include "sensor/laser.h"
#include "sensor/odometry.h"
#include "sensor/victim_sensor.h"
#include "sensor/vision_sensor.h"
#include "sim/run_log.h"

namespace mjr::run {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kMinViewPx = 20;  // the detectors' smallest window
// A frame shows a track's place to the detector when its box would be at least this wide:
// the cascades fire on objects a little smaller than their 20-pixel window (the classes'
// widths are medians), so a tenth less.
constexpr double kViewPx = 18;

// Median of `v` (the mean of the middle two for an even count); 0 for none.
double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string PartOf(const std::string& name) {
  const size_t slash = name.rfind('/');
  return slash == std::string::npos ? "" : name.substr(slash + 1);
}

std::string InstanceOf(const std::string& name) {
  const size_t slash = name.find('/');
  return slash == std::string::npos ? name : name.substr(0, slash);
}

nlohmann::ordered_json Point(const Eigen::Vector2d& p) {
  return {RoundTo(p.x(), 1e-3), RoundTo(p.y(), 1e-3)};
}

// The VictimSensor's noise is r N(0, 0.05) per axis (sensor/victim_sensor.h): 5 % of the
// range along and across the ray; parts of one victim lie within about a metre.
mapping::TrackerOptions VictimSensorTracking() {
  mapping::TrackerOptions o;
  o.gate_m = 1.0;
  o.range_sigma = 0.05;
  o.bearing_sigma_rad = 0.05;
  o.families = {};
  return o;
}

}  // namespace

void MappingOptions::Validate() const {
  RequireWithin("size_gate", size_gate, 0, 10);
  for (const auto& [cls, range] : height_gate) {
    if (!(range.first < range.second) || !std::isfinite(range.first) || !std::isfinite(range.second))
      throw OptionError("height_gate." + cls,
                        "[" + std::to_string(range.first) + ", " + std::to_string(range.second) + "]",
                        "must be [min, max] with min < max");
  }
  RequireWithin("confirm_after", confirm_after, 1, 100);
  RequireWithin("hit_ratio", hit_ratio, 0, 1);
  RequireWithin("cell_m", cell_m, 0.01, 1);
}

MappingOptions MappingOptions::FromYaml(const YamlReader& reader, const YAML::Node& node) {
  const YamlMap m = reader.Map(node, "mapping",
                               {"pose", "range", "width_model", "size_gate", "size_gate_classes",
                                "height_gate", "confirm_after", "hit_ratio",
                                "cell_m", "crops"});
  MappingOptions o;
  if (m.Has("pose")) {
    const std::string v = reader.String(m["pose"], "pose");
    if (v == "true") o.pose = PoseSource::kTrue;
    else if (v == "odometry") o.pose = PoseSource::kOdometry;
    else reader.Fail(m["pose"], "pose: must be true or odometry");
  }
  if (m.Has("range")) {
    const std::string v = reader.String(m["range"], "range");
    if (v == "width") o.range = RangeSource::kWidth;
    else if (v == "depth") o.range = RangeSource::kDepth;
    else if (v == "laser") o.range = RangeSource::kLaser;
    else reader.Fail(m["range"], "range: must be width, depth or laser");
  }
  if (m.Has("width_model")) {
    try {
      o.width_model = mapping::ParseRangeModel(reader.String(m["width_model"], "width_model"));
    } catch (const std::invalid_argument&) {
      reader.Fail(m["width_model"], "width_model: must be pinhole, arc or stadiometry");
    }
  }
  o.size_gate = m.Double("size_gate", o.size_gate);
  if (m.Has("size_gate_classes")) o.size_gate_classes = reader.Strings(m["size_gate_classes"], "size_gate_classes");
  if (m.Has("height_gate")) {
    const YAML::Node g = m["height_gate"];
    reader.Require(g.IsMap(), g, "height_gate must map classes to [min, max] heights");
    for (const auto& e : g) {
      const std::string cls = reader.String(e.first, "height_gate");
      const auto range = reader.Range(e.second, "height_gate." + cls);
      o.height_gate[cls] = range;
    }
  }
  o.confirm_after = m.Int("confirm_after", o.confirm_after, 1, 100);
  o.hit_ratio = m.Double("hit_ratio", o.hit_ratio);
  o.cell_m = m.Double("cell_m", o.cell_m);
  o.crops = m.Bool("crops", o.crops);
  m.Validate([&] { o.Validate(); });
  return o;
}

std::string ToString(RangeSource s) {
  switch (s) {
    case RangeSource::kWidth: return "width";
    case RangeSource::kDepth: return "depth";
    case RangeSource::kLaser: return "laser";
  }
  return "width";
}

namespace {

// Median of the positive depths in the middle half of `box` (a face box holds background at
// its corners); 0 when none.
double MedianDepth(const cv::Mat& depth_m, const cv::Rect& box) {
  const cv::Rect inner(box.x + box.width / 4, box.y + box.height / 4, std::max(1, box.width / 2),
                       std::max(1, box.height / 2));
  const cv::Rect r = inner & cv::Rect(0, 0, depth_m.cols, depth_m.rows);
  std::vector<float> v;
  for (int y = r.y; y < r.y + r.height; ++y) {
    const float* row = depth_m.ptr<float>(y);
    for (int x = r.x; x < r.x + r.width; ++x) {
      if (row[x] > 0) v.push_back(row[x]);
    }
  }
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// `box` in an image of w x h pixels, scaled to one of the size of `to` (the vision sensor
// may detect on a larger view of the same camera).
cv::Rect ScaledBox(const cv::Rect& box, int w, int h, const cv::Mat& to) {
  if (to.cols == w && to.rows == h) return box;
  const double sx = static_cast<double>(to.cols) / w, sy = static_cast<double>(to.rows) / h;
  return cv::Rect(static_cast<int>(std::floor(box.x * sx)), static_cast<int>(std::floor(box.y * sy)),
                  std::max(1, static_cast<int>(std::lround(box.width * sx))),
                  std::max(1, static_cast<int>(std::lround(box.height * sy))));
}

// A crop of `rgb` (RGB order) around `box` with a quarter of its size as margin, as BGR.
cv::Mat CropOf(const cv::Mat& rgb, const cv::Rect& box) {
  const int mx = box.width / 4, my = box.height / 4;
  const cv::Rect r =
      cv::Rect(box.x - mx, box.y - my, box.width + 2 * mx, box.height + 2 * my) &
      cv::Rect(0, 0, rgb.cols, rgb.rows);
  if (r.area() <= 0) return {};
  cv::Mat bgr;
  cv::cvtColor(rgb(r), bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

ObjectMapping::ObjectMapping(SensorBus& bus, const mjModel* m, const mjData* d,
                             const std::vector<scenes::RobotConfig>& configs,
                             const std::vector<Robot>& robots, bool vision, bool victim_sensor,
                             MappingOptions options)
    : model_(m),
      data_(d),
      configs_(configs),
      robots_(robots),
      vision_(vision),
      victim_sensor_(victim_sensor),
      options_(options),
      poses_(bus, options.pose, robots),
      laser_(configs.size()),
      frames_(configs.size()),
      tracker_([&] {
        mapping::TrackerOptions o;
        o.confirm_after = options.confirm_after;
        o.min_hit_ratio = options.hit_ratio;
        return o;
      }()),
      vs_tracker_([&] {
        mapping::TrackerOptions o = VictimSensorTracking();
        o.confirm_after = options.confirm_after;
        return o;
      }()) {
  options_.Validate();
  for (const std::string& cls : mapping::ClassesWithWidths()) widths_[cls] = mapping::ClassWidthM(cls);
  bus.Subscribe<sensor::LaserScan>([this](const SensorStamp& s, const sensor::LaserScan& scan) {
    const size_t i = RobotIndex(s.robot);
    if (i == configs_.size()) return;
    const int site = robots_[i].model().laser_site;
    if (site < 0) return;
    // The site's pose now, moved by the pose source's correction.
    const Eigen::Vector3d p(data_->site_xpos[3 * site], data_->site_xpos[3 * site + 1],
                            data_->site_xpos[3 * site + 2]);
    const mjtNum* R = data_->site_xmat + 9 * site;
    const Eigen::Isometry3d C = poses_.Correction(i);
    const Eigen::Vector3d o = C * p;
    const double yaw = std::atan2(R[3], R[0]) + std::atan2(C.linear()(1, 0), C.linear()(0, 0));
    LaserView v;
    v.origin_W = o.head<2>();
    v.yaw_rad = yaw;
    v.angle_min_rad = scan.angle_min_deg * kDeg;
    v.angle_step_rad = scan.angle_step_deg * kDeg;
    v.max_range_m = scan.max_range_m;
    v.ranges_m = scan.ranges_m;
    laser_[i] = std::move(v);
  });
  bus.Subscribe<sensor::VictimReport>([this](const SensorStamp& s, const sensor::VictimReport& r) {
    OnVictimReport(s, r);
  });
  bus.Subscribe<sensor::VisionDetections>([this](const SensorStamp& s,
                                                 const sensor::VisionDetections& v) {
    OnVision(s, v);
  });
  bus.Subscribe<sensor::CameraFrame>([this](const SensorStamp& s, const sensor::CameraFrame& f) {
    const size_t i = RobotIndex(s.robot);
    if (i < frames_.size()) {
      LastFrame& last = frames_[i];
      last.index = f.index;
      last.rgb = f.frame.rgb;  // cv::Mat shares the pixels; crops are cloned in this tick
      last.depth_m = f.frame.depth_m;
      last.X_WC = f.frame.X_WC;
      last.fx = f.frame.intrinsics.fx;
      last.fy = f.frame.intrinsics.fy;
      last.cx = f.frame.intrinsics.cx;
      last.cy = f.frame.intrinsics.cy;
    }
    if (!f.labels) return;
    for (const ObjectLabel& o : f.labels->objects) {
      std::string key;
      if (o.cls == "victim") {
        if (!o.part) continue;
        if (*o.part == "head") key = o.name;
        else if (*o.part == "hand_left" || *o.part == "hand_right") key = o.name + "/" + *o.part;
      } else if ((o.cls == "chair" || o.cls == "plant") && !o.part) {
        key = o.name;
      }
      // In view when the square box a detector would need around it fits its windows.
      if (key.empty() || std::max(o.bbox_visible.w, o.bbox_visible.h) < kMinViewPx) continue;
      auto [it, fresh] = in_view_.try_emplace(key, 0, o.distance_m);
      ++it->second.first;
      it->second.second = std::min(it->second.second, o.distance_m);
    }
  });
}

size_t ObjectMapping::RobotIndex(const std::string& robot) const {
  size_t i = 0;
  while (i < configs_.size() && configs_[i].name != robot) ++i;
  return i;
}

void ObjectMapping::KeepCrop(const mapping::Tracker& tracker, int id, const std::string& sensor,
                             const cv::Mat& crop) {
  if (!options_.crops || crop.empty()) return;
  const mapping::Track& t = tracker.tracks()[static_cast<size_t>(id - 1)];
  const std::string name = sensor + "_" + std::to_string(id) + ".png";
  // The best sighting's, or the first one a camera showed (a VictimSensor part near the
  // edge of its 40-degree fan can lie outside the camera's narrower vertical view).
  if (t.best + 1 != t.sightings.size() && crops_.count(name)) return;
  crops_[name] = crop.clone();
}

void ObjectMapping::OnVictimReport(const SensorStamp& s, const sensor::VictimReport& r) {
  const size_t i = RobotIndex(s.robot);
  const Eigen::Isometry3d C = poses_.Correction(i);
  for (const sensor::VictimPart& part : r.parts) {
    const Eigen::Vector3d p = C * (part.X_WS * part.p_S);
    const Eigen::Vector3d c3 = C * part.X_WS.translation();
    const Eigen::Vector2d c = c3.head<2>();
    const Eigen::Vector2d d = p.head<2>() - c;
    if (d.norm() < 1e-6) continue;
    mapping::Sighting sg;
    sg.cls = "victim_sensor";
    sg.t_s = part.t_s;
    sg.robot = s.robot;
    sg.camera_W = c;
    sg.bearing_W_rad = std::atan2(d.y(), d.x());
    sg.ground_range_m = d.norm();
    const int id = vs_tracker_.Add(sg);
    // What the robot's camera showed of the part: its true point projected into the latest
    // frame (the crop is for a person reading the report).
    if (i < frames_.size() && !frames_[i].rgb.empty()) {
      const LastFrame& f = frames_[i];
      const Eigen::Vector3d p_C = f.X_WC.inverse() * (part.X_WS * part.p_S);
      if (p_C.z() > 0.1) {
        const double u = f.cx + f.fx * p_C.x() / p_C.z(), v = f.cy + f.fy * p_C.y() / p_C.z();
        const int half = std::clamp(static_cast<int>(0.3 * f.fx / p_C.z()), 10, 120);
        const cv::Rect box(static_cast<int>(u) - half, static_cast<int>(v) - half, 2 * half, 2 * half);
        if ((box & cv::Rect(0, 0, f.rgb.cols, f.rgb.rows)).area() > 0)
          KeepCrop(vs_tracker_, id, "victim_sensor", CropOf(f.rgb, box));
      }
    }
  }
}

void ObjectMapping::OnVision(const SensorStamp& s, const sensor::VisionDetections& v) {
  const size_t i = RobotIndex(s.robot);
  if (i == configs_.size()) return;
  const RobotState& state = robots_[i].state();
  const PlanarPose base = poses_.Base(i);
  mapping::CameraGeometry cam;
  cam.width_px = v.width;
  cam.height_px = v.height;
  cam.hfov_rad = configs_[i].camera.hfov_deg * kDeg;
  const mapping::CameraPose2d pose = mapping::CameraPoseOf(
      base.x_m, base.y_m, base.yaw_rad, state.pan_deg * kDeg, state.tilt_deg * kDeg);
  const LastFrame& frame = frames_[i];
  const bool same_frame = frame.index == v.frame;
  std::set<int> hit;  // tracks this frame's detections joined
  for (const sensor::VisionDetection& d : v.detections) {
    const auto width = widths_.find(d.cls);
    if (width == widths_.end()) continue;  // a class without a physical width
    const double cx = d.box.x + 0.5 * d.box.width, cy = d.box.y + 0.5 * d.box.height;
    // Every range source available, as ground ranges along the ray.
    const double w_range =
        mapping::RangeFromWidth(d.box.width, width->second, cam, options_.width_model);
    const mapping::Location by_width = mapping::LocateDetection(
        cx, cy, w_range, mapping::KindOf(options_.width_model), cam, pose);
    RangeSample sample;
    sample.camera_W = pose.p_W;
    sample.width_m = by_width.ground_range_m;
    std::optional<mapping::Location> by_depth;
    if (same_frame && !frame.depth_m.empty()) {
      const double depth =
          MedianDepth(frame.depth_m, ScaledBox(d.box, v.width, v.height, frame.depth_m));
      if (depth > 0) {
        by_depth = mapping::LocateDetection(cx, cy, depth, mapping::RangeKind::kDepth, cam, pose);
        sample.depth_m = by_depth->ground_range_m;
      }
    }
    if (laser_[i]) {
      // The beam from the laser origin towards the point on the ray, refined twice from the
      // width range (the laser sits a few centimetres from the camera).
      const LaserView& l = *laser_[i];
      const Eigen::Vector2d u(std::cos(by_width.bearing_W_rad), std::sin(by_width.bearing_W_rad));
      double t = sample.width_m;
      bool hit = false;
      for (int k = 0; k < 2; ++k) {
        const Eigen::Vector2d q = pose.p_W + t * u - l.origin_W;
        const double a = std::remainder(std::atan2(q.y(), q.x()) - l.yaw_rad, 2 * M_PI);
        const long b = std::lround((a - l.angle_min_rad) / l.angle_step_rad);
        if (b < 0 || b >= static_cast<long>(l.ranges_m.size())) break;
        const double r = l.ranges_m[static_cast<size_t>(b)];
        if (r >= l.max_range_m) break;
        const double ab = l.yaw_rad + l.angle_min_rad + static_cast<double>(b) * l.angle_step_rad;
        const Eigen::Vector2d p = l.origin_W + r * Eigen::Vector2d(std::cos(ab), std::sin(ab));
        t = (p - pose.p_W).dot(u);
        hit = t > 0;
        if (!hit) break;
      }
      if (hit) sample.laser_m = t;
    }
    // The size gate: a face whose width says 3 m where the depth image says 9 m is not a face.
    const bool gated_class = std::find(options_.size_gate_classes.begin(),
                                       options_.size_gate_classes.end(),
                                       d.cls) != options_.size_gate_classes.end();
    if (options_.size_gate > 0 && gated_class && sample.depth_m > 0 &&
        std::abs(sample.width_m - sample.depth_m) > options_.size_gate * sample.depth_m) {
      ++gated_;
      continue;
    }
    // The height gate: the point's height above the ground (camera height plus the rise
    // along the ray to the depth image's range, else the width's) within the class's band.
    const mapping::Location& at = by_depth ? *by_depth : by_width;
    const double camera_z = same_frame ? frame.X_WC.translation().z() : configs_[i].camera.height_m;
    const double z = camera_z + at.rise_m;
    const auto band = options_.height_gate.find(d.cls);
    if (band != options_.height_gate.end() && (z < band->second.first || z > band->second.second)) {
      ++height_gated_;
      continue;
    }
    const double range = options_.range == RangeSource::kDepth   ? sample.depth_m
                         : options_.range == RangeSource::kLaser ? sample.laser_m
                                                                 : sample.width_m;
    if (!(range > 0)) continue;  // the chosen source has no range for it
    mapping::Sighting sg;
    sg.cls = d.cls;
    sg.t_s = s.t_s;
    sg.robot = s.robot;
    sg.camera_W = pose.p_W;
    sg.bearing_W_rad = by_width.bearing_W_rad;
    sg.ground_range_m = range;
    sg.score = d.score;
    sample.track = tracker_.Add(sg);
    samples_.push_back(sample);
    hit.insert(sample.track);
    track_z_.resize(tracker_.tracks().size());
    track_z_[static_cast<size_t>(sample.track - 1)].first += z;
    ++track_z_[static_cast<size_t>(sample.track - 1)].second;
    if (same_frame) {
      KeepCrop(tracker_, sample.track, "vision",
               CropOf(frame.rgb, ScaledBox(d.box, v.width, v.height, frame.rgb)));
    }
  }
  CountViews(i, v, hit, s.t_s);
}

void ObjectMapping::CountViews(size_t i, const sensor::VisionDetections& v, const std::set<int>& hit,
                               double t_s) {
  const LastFrame& f = frames_[i];
  if (f.index != v.frame || f.rgb.empty()) {
    for (int id : hit) tracker_.CountView(id, true, t_s);  // no camera to judge the rest by
    return;
  }
  // The camera in the pose source's world (the tracks' frame), and the vision image's scale.
  const Eigen::Isometry3d X_CW = (poses_.Correction(i) * f.X_WC).inverse();
  const double scale = static_cast<double>(v.width) / f.rgb.cols;
  // Families a cascade of which did not scan this frame: no view of theirs (a hit still counts).
  std::set<std::string> skipped;
  for (const std::string& cls : v.skipped) skipped.insert(tracker_.FamilyOf(cls));
  for (const mapping::Track& t : tracker_.tracks()) {
    const bool is_hit = hit.count(t.id) > 0;
    if (skipped.count(t.family) && !is_hit) continue;
    const auto width = widths_.find(t.family);
    const std::pair<double, int>& zs = track_z_[static_cast<size_t>(t.id - 1)];
    if (width == widths_.end() || zs.second == 0) continue;
    const Eigen::Vector3d p_C = X_CW * Eigen::Vector3d(t.p_W.x(), t.p_W.y(), zs.first / zs.second);
    bool shown = p_C.z() > 0.5;
    if (shown) {
      // Where its box would be, and whether it would fill the detector's smallest window.
      const double u = f.cx + f.fx * p_C.x() / p_C.z(), vv = f.cy + f.fy * p_C.y() / p_C.z();
      const double half = 0.5 * f.fx * width->second / p_C.z();
      shown = 2 * half * scale >= kViewPx && u - half >= 0 && u + half <= f.rgb.cols &&
              vv - half >= 0 && vv + half <= f.rgb.rows;
      // Not hidden: the depth image at its centre is not much nearer than it.
      if (shown && !f.depth_m.empty()) {
        const float d = f.depth_m.at<float>(static_cast<int>(vv), static_cast<int>(u));
        shown = !(d > 0 && d < p_C.z() - std::max(0.5, 0.1 * p_C.z()));
      }
    }
    if (shown || is_hit) tracker_.CountView(t.id, is_hit, t_s);
  }
}

std::vector<mapping::TrueObject> ObjectMapping::TrueObjects(const mjModel* m, const mjData* d) {
  std::vector<mapping::TrueObject> out;
  std::map<std::string, std::vector<Eigen::Vector2d>> parts;  // by victim
  std::set<std::string> hands;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    if (!n) continue;
    const std::string name(n);
    if (name.rfind("victim:", 0) != 0) continue;
    const std::string part = PartOf(name);
    const Eigen::Vector2d p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]);
    const std::string victim = InstanceOf(name);
    parts[victim].push_back(p);
    if (part == "head" && name == victim + "/head") {
      out.push_back({victim, "face_frontal", p, {}});
    } else if ((part == "hand_left" || part == "hand_right") && hands.insert(victim + "/" + part).second) {
      out.push_back({victim + "/" + part, "hand", p, {}});  // at its first geom
    }
  }
  for (int b = 0; b < m->nbody; ++b) {
    const char* n = mj_id2name(m, mjOBJ_BODY, b);
    if (!n) continue;
    const std::string name(n);
    for (const char* cls : {"chair", "plant"}) {
      if (name.rfind(std::string(cls) + ":", 0) == 0)
        out.push_back({name, cls, {d->xpos[3 * b], d->xpos[3 * b + 1]}, {}});
    }
  }
  for (mapping::TrueObject& o : out) {
    if (o.family == "face_frontal") o.parts = parts[o.name];
  }
  return out;
}

nlohmann::ordered_json ObjectMapping::Section(const mapping::Tracker& tracker,
                                              const std::string& sensor,
                                              const std::vector<mapping::TrueObject>& truth) const {
  const mapping::ScoreResult score = mapping::Score(tracker, truth);
  nlohmann::ordered_json tracks = nlohmann::ordered_json::array();
  for (const mapping::Track& t : tracker.tracks()) {
    const mapping::Sighting& best = t.sightings[t.best];
    tracks.push_back({{"id", t.id},
                      {"family", t.family},
                      {"confirmed", t.confirmed},
                      {"p_W", Point(t.p_W)},
                      {"sightings", t.sightings.size()},
                      {"robots", t.robots()},
                      {"frames", t.frames},
                      {"views", t.views},
                      {"hits", t.hits},
                      {"first_t", RoundTo(t.sightings.front().t_s, 1e-6)},
                      {"confirmed_t", RoundTo(t.confirmed_t_s, 1e-6)},
                      {"best", {{"t", RoundTo(best.t_s, 1e-6)},
                                {"robot", best.robot},
                                {"class", best.cls},
                                {"score", RoundTo(best.score, 1e-4)}}}});
    const std::string crop = sensor + "_" + std::to_string(t.id) + ".png";
    if (t.confirmed && crops_.count(crop)) tracks.back()["crop"] = "crops/" + crop;
  }
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (size_t i = 0; i < truth.size(); ++i) {
    const mapping::ObjectScore& o = score.objects[i];
    const auto view = in_view_.find(o.name);
    nlohmann::ordered_json j = {{"name", o.name},
                                {"family", o.family},
                                {"p_W", Point(truth[i].p_W)},
                                {"in_view_frames", view == in_view_.end() ? 0 : view->second.first},
                                {"found", o.found}};
    if (view != in_view_.end()) j["nearest_view_m"] = RoundTo(view->second.second, 1e-3);
    if (o.found) {
      j["track"] = o.track;
      j["confirmed_t"] = RoundTo(o.confirmed_t_s, 1e-6);
      j["confirmed_robot"] = o.confirmed_robot;
      j["confirmed_range_m"] = RoundTo(o.confirmed_range_m, 1e-3);
      j["error_m"] = RoundTo(o.error_m, 1e-3);
      // The distance to the object's own point too (a victim's head): the match distance is
      // to its nearest part, which a track anywhere on the body nearly touches.
      const Eigen::Vector2d& p = tracker.tracks()[static_cast<size_t>(o.track - 1)].p_W;
      j["point_error_m"] = RoundTo((p - truth[i].p_W).norm(), 1e-3);
    }
    objects.push_back(std::move(j));
  }
  nlohmann::ordered_json out = {{"objects", objects},
                                {"false_tracks", score.false_tracks},
                                {"duplicate_tracks", score.duplicate_tracks},
                                {"rejected", score.rejected}};
  if (sensor == "vision") {
    out["size_gated"] = gated_;
    out["height_gated"] = height_gated_;
    out["range_sources"] = RangeSources(score, truth);
  }
  out["tracks"] = std::move(tracks);
  return out;
}

nlohmann::ordered_json ObjectMapping::RangeSources(
    const mapping::ScoreResult& score, const std::vector<mapping::TrueObject>& truth) const {
  // Each sighting on a track that was matched to a true object, against the true ground
  // range from its camera to the object (a victim's head, a chair's or plant's centre).
  std::map<int, size_t> object_of;  // track id -> truth index
  for (size_t i = 0; i < score.objects.size(); ++i) {
    if (score.objects[i].found) object_of[score.objects[i].track] = i;
  }
  std::map<std::string, std::map<std::string, std::vector<double>>> errors;  // family, source
  for (const RangeSample& r : samples_) {
    const auto it = object_of.find(r.track);
    if (it == object_of.end()) continue;
    const mapping::TrueObject& o = truth[it->second];
    const double true_m = (o.p_W - r.camera_W).norm();
    auto& e = errors[o.family];
    e["width"].push_back(r.width_m - true_m);
    if (r.depth_m > 0) e["depth"].push_back(r.depth_m - true_m);
    if (r.laser_m > 0) e["laser"].push_back(r.laser_m - true_m);
  }
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [family, by_source] : errors) {
    nlohmann::ordered_json f = nlohmann::ordered_json::object();
    for (const char* source : {"width", "depth", "laser"}) {
      const auto e = by_source.find(source);
      if (e == by_source.end() || e->second.empty()) {
        f[source] = {{"sightings", 0}};
        continue;
      }
      std::vector<double> abs_e;
      for (double x : e->second) abs_e.push_back(std::abs(x));
      f[source] = {{"sightings", e->second.size()},
                   {"median_error_m", RoundTo(Median(e->second), 1e-3)},
                   {"median_abs_error_m", RoundTo(Median(abs_e), 1e-3)}};
    }
    out[family] = std::move(f);
  }
  return out;
}

std::map<std::string, std::string> ObjectMapping::CropPngs() const {
  std::map<std::string, std::string> out;
  for (const auto& [sensor, tracker] : {std::pair<std::string, const mapping::Tracker*>{"vision", &tracker_},
                                        {"victim_sensor", &vs_tracker_}}) {
    for (const mapping::Track& t : tracker->tracks()) {
      const std::string name = sensor + "_" + std::to_string(t.id) + ".png";
      const auto it = crops_.find(name);
      if (t.confirmed && it != crops_.end()) out[name] = EncodePng(it->second);
    }
  }
  return out;
}

nlohmann::ordered_json ObjectMapping::Result(const std::vector<mapping::TrueObject>& truth) const {
  nlohmann::ordered_json out = {{"match_radius_m", mapping::kMatchRadiusM}};
  out["pose_source"] = ToString(options_.pose);
  out["range_source"] = ToString(options_.range);
  if (vision_) out["vision"] = Section(tracker_, "vision", truth);
  std::vector<mapping::TrueObject> victims;
  for (mapping::TrueObject o : truth) {
    if (o.family != "face_frontal") continue;
    o.family = "victim_sensor";
    victims.push_back(std::move(o));
  }
  if (victim_sensor_) out["victim_sensor"] = Section(vs_tracker_, "victim_sensor", victims);
  // Per victim, both sensors side by side.
  nlohmann::ordered_json comparison = nlohmann::ordered_json::array();
  auto entry = [](const nlohmann::ordered_json& o) -> nlohmann::ordered_json {
    if (!o.value("found", false)) return {{"found", false}};
    return {{"found", true},
            {"confirmed_t", o["confirmed_t"]},
            {"robot", o["confirmed_robot"]},
            {"range_m", o["confirmed_range_m"]},
            {"error_m", o["error_m"]},
            {"head_error_m", o["point_error_m"]}};
  };
  for (const mapping::TrueObject& v : victims) {
    nlohmann::ordered_json row = {{"victim", v.name}};
    for (const char* sensor : {"vision", "victim_sensor"}) {
      if (!out.contains(sensor)) continue;
      for (const auto& o : out[sensor]["objects"]) {
        if (o["name"] != v.name) continue;
        row["in_view_frames"] = o["in_view_frames"];  // the same in every section
        row[sensor] = entry(o);
      }
    }
    comparison.push_back(std::move(row));
  }
  out["comparison"] = std::move(comparison);
  return out;
}

namespace {

// Totals of one sensor's section for one family.
nlohmann::ordered_json FamilyTotals(const nlohmann::ordered_json& section, const std::string& family) {
  std::map<int, std::string> family_of;
  for (const auto& t : section["tracks"]) family_of[t["id"].get<int>()] = t["family"];
  int total = 0, in_view = 0, found = 0, found_in_view = 0, false_reports = 0;
  std::vector<double> errors, point_errors, ranges;
  for (const auto& o : section["objects"]) {
    if (o["family"] != family) continue;
    ++total;
    const bool seen = o["in_view_frames"].get<long>() > 0;
    in_view += seen;
    if (o["found"].get<bool>()) {
      ++found;
      found_in_view += seen;
      errors.push_back(o["error_m"].get<double>());
      point_errors.push_back(o["point_error_m"].get<double>());
      ranges.push_back(o["confirmed_range_m"].get<double>());
    }
  }
  for (const auto& id : section["false_tracks"]) false_reports += family_of[id.get<int>()] == family;
  return {{"total", total},
          {"in_view", in_view},
          {"found", found},
          {"found_in_view", found_in_view},
          {"false_reports", false_reports},
          {"median_range_m", RoundTo(Median(ranges), 1e-3)},
          {"median_error_m", RoundTo(Median(errors), 1e-3)},
          {"median_point_error_m", RoundTo(Median(point_errors), 1e-3)}};
}

std::string Fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

}  // namespace

nlohmann::ordered_json ObjectMapping::Totals(const nlohmann::ordered_json& result) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  if (result.contains("vision")) {
    nlohmann::ordered_json v = nlohmann::ordered_json::object();
    for (const char* family : {"face_frontal", "hand", "chair", "plant"}) {
      const std::string key =
          std::string(family) == "face_frontal" ? "victims" : std::string(family) + "s";
      v[key] = FamilyTotals(result["vision"], family);
    }
    out["vision"] = std::move(v);
  }
  if (result.contains("victim_sensor"))
    out["victim_sensor"] = {{"victims", FamilyTotals(result["victim_sensor"], "victim_sensor")}};
  return out;
}

std::string ObjectMapping::ComparisonMarkdown(const nlohmann::ordered_json& result) {
  const bool vision = result.contains("vision"), vs = result.contains("victim_sensor");
  std::string md = "# Victims found: vision against the VictimSensor\n\n";
  md += "Per victim, the range of the first confirmed detection (the confirming robot's camera "
        "to the victim's nearest part) and the final position error (to its nearest part; "
        "the totals give the error to the head too); the better of the two "
        "starred. A victim is found when a confirmed track lies within " +
        Fixed(result["match_radius_m"].get<double>(), 1) +
        " m of it. \"in view\": camera frames that showed its head at least 20 pixels "
        "high or wide.\n\n";
  md += "| victim | in view | ";
  if (vision) md += "vision range | vision error | ";
  if (vs) md += "VictimSensor range | VictimSensor error | ";
  md += "\n|---|---:|";
  if (vision) md += "---:|---:|";
  if (vs) md += "---:|---:|";
  md += "\n";
  for (const auto& row : result["comparison"]) {
    auto cell = [&](const char* sensor, const char* key, bool higher_better) {
      if (!row.contains(sensor) || !row[sensor]["found"].get<bool>()) return std::string("—");
      const double v = row[sensor][key].get<double>();
      const char* other = std::string(sensor) == "vision" ? "victim_sensor" : "vision";
      bool star = false;
      if (row.contains(other)) {
        star = !row[other]["found"].get<bool>() ||
               (higher_better ? v > row[other][key].get<double>() : v < row[other][key].get<double>());
      }
      return (star ? "★ " : "") + Fixed(v, 1) + " m";
    };
    md += "| " + row["victim"].get<std::string>() + " | " +
          std::to_string(row.value("in_view_frames", 0L)) + " | ";
    if (vision) md += cell("vision", "range_m", true) + " | " + cell("vision", "error_m", false) + " | ";
    if (vs)
      md += cell("victim_sensor", "range_m", true) + " | " + cell("victim_sensor", "error_m", false) +
            " | ";
    md += "\n";
  }
  const nlohmann::ordered_json totals = Totals(result);
  md += "\n| sensor | victims found | of them in view | false reports | median range | median error | median error to the head |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|\n";
  auto total_row = [&](const std::string& label, const nlohmann::ordered_json& t) {
    md += "| " + label + " | " + std::to_string(t["found"].get<int>()) + " of " +
          std::to_string(t["total"].get<int>()) + " | " + std::to_string(t["found_in_view"].get<int>()) +
          " of " + std::to_string(t["in_view"].get<int>()) + " | " +
          std::to_string(t["false_reports"].get<int>()) + " | " +
          Fixed(t["median_range_m"].get<double>(), 1) + " m | " +
          Fixed(t["median_error_m"].get<double>(), 2) + " m | " +
          Fixed(t["median_point_error_m"].get<double>(), 2) + " m |\n";
  };
  if (vision) total_row("vision", totals["vision"]["victims"]);
  if (vs) total_row("VictimSensor", totals["victim_sensor"]["victims"]);
  if (vision && !result["vision"]["range_sources"].empty()) {
    md += "\nVision's range sources (tracks placed by **" + result["range_source"].get<std::string>() +
          "**, poses from **" + result["pose_source"].get<std::string>() +
          "**): per sighting of a found object, its ground range by each source against the "
          "true one (camera to the victim's head, the chair's or plant's centre).\n\n";
    md += "| class | source | sightings | median error | median absolute error |\n";
    md += "|---|---|---:|---:|---:|\n";
    for (const auto& [family, sources] : result["vision"]["range_sources"].items()) {
      for (const auto& [source, e] : sources.items()) {
        const int n = e["sightings"].get<int>();
        md += "| " + family + " | " + source + " | " + std::to_string(n) + " | ";
        if (n == 0) {
          md += "— | — |\n";
          continue;
        }
        md += Fixed(e["median_error_m"].get<double>(), 2) + " m | ";
        md += Fixed(e["median_abs_error_m"].get<double>(), 2) + " m |\n";
      }
    }
    if (result["vision"]["size_gated"].get<long>() > 0) {
      md += "\nThe size gate dropped " + std::to_string(result["vision"]["size_gated"].get<long>()) +
            " detections whose width range disagreed with the depth image.\n";
    }
    if (result["vision"].value("height_gated", 0L) > 0) {
      md += "\nThe height gate dropped " + std::to_string(result["vision"]["height_gated"].get<long>()) +
            " detections at heights their class is not found at.\n";
    }
  }
  return md;
}

std::string ObjectMapping::ComparisonCsv(const nlohmann::ordered_json& result) {
  std::vector<std::string> sensors;
  for (const char* sensor : {"vision", "victim_sensor"}) {
    if (result.contains(sensor)) sensors.push_back(sensor);
  }
  std::string csv = "victim,in_view_frames";
  for (const std::string& s : sensors) {
    for (const char* f : {"found", "confirmed_t", "robot", "range_m", "error_m"}) csv += "," + s + "_" + f;
  }
  csv += "\n";
  for (const auto& row : result["comparison"]) {
    csv += row["victim"].get<std::string>() + "," + std::to_string(row.value("in_view_frames", 0L));
    for (const std::string& s : sensors) {
      const auto& e = row[s];
      const bool found = e["found"].get<bool>();
      if (!found) {
        csv += ",false,,,,";
        continue;
      }
      for (const std::string& field :
           {std::string("true"), Fixed(e["confirmed_t"].get<double>(), 3),
            e["robot"].get<std::string>(), Fixed(e["range_m"].get<double>(), 3),
            Fixed(e["error_m"].get<double>(), 3)}) {
        csv += ',';
        csv += field;
      }
    }
    csv += "\n";
  }
  return csv;
}

nlohmann::ordered_json ObjectMapping::ComparisonJson(const nlohmann::ordered_json& result) {
  return {{"match_radius_m", result["match_radius_m"]},
          {"victims", result["comparison"]},
          {"totals", Totals(result)}};
}

}  // namespace mjr::run
