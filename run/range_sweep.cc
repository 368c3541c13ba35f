#include "run/range_sweep.h"

#include <mujoco/mujoco.h>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "common/check.h"
#include "common/option_error.h"
#include "common/random.h"
#include "common/yaml_reader.h"
#include "scenes/mjcf.h"
#include "scenes/victim.h"
#include "scenes/world.h"
#include "sim/camera.h"
#include "sim/egl_context.h"
#include "sim/labels.h"
#include "sim/model.h"
#include "sim/mujoco_error.h"
#include "sim/ray_cast.h"
#include "sim/renderer.h"
#include "sim/sensor.h"

namespace mjr::run {
namespace {

constexpr double kDeg = M_PI / 180.0;
// The sweep's victim and camera, by name in the model.
constexpr char kVictimId[] = "sweep";
constexpr char kVictimBody[] = "victim:sweep";
constexpr char kHeadFrameBody[] = "victim_sweep_head_frame";
constexpr char kCameraBody[] = "range_sweep_camera";
constexpr char kCameraName[] = "range_sweep_eye";
// Floor clearance, metres: around the victim's footprint centre when choosing its spot (a
// lying victim is up to 1.95 m long), and around each camera stop.
constexpr double kVictimClearance_m = 1.0;
constexpr double kCameraClearance_m = 0.2;
// How far the head can lie from the footprint centre (a lying victim), metres: the spot
// search asks for this much more free floor than the farthest stop.
constexpr double kHeadReach_m = 1.0;
// Spot candidates: a grid of this pitch, headings in this many equal steps.
constexpr double kSpotPitch_m = 0.5;
constexpr int kSpotHeadings = 24;
constexpr size_t kSpotTries = 40;  // best spots tried before giving up on a world
// Where a face direction is steeper than this from the horizontal (a victim lying on its
// back or front), the victim's facing is taken along its body instead (head to pelvis).
constexpr double kSteepFace = 60 * kDeg;

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) {
    if (!out.empty()) out += ", ";
    out += s;
  }
  return out;
}

std::vector<std::string> WorldNames() {
  std::vector<std::string> names;
  for (const scenes::WorldInfo& w : scenes::ListWorlds()) names.push_back(w.name);
  return names;
}

const std::vector<std::string>& LightingNames() {
  static const std::vector<std::string> kNames = {"template", "sun", "lamps", "emergency"};
  return kNames;
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// An angle in degrees brought into (-180, 180].
double WrapDeg(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180) a -= 360;
  if (a <= -180) a += 360;
  return a;
}

double Round(double v, double step) { return std::round(v / step) * step; }

// ---- Config --------------------------------------------------------------------------

// A list of names from `known`, none repeated.
std::vector<std::string> NameList(const YamlReader& r, const YAML::Node& n, const std::string& key,
                                  const std::vector<std::string>& known) {
  const std::vector<std::string> names = r.Strings(n, key);
  for (size_t i = 0; i < names.size(); ++i) {
    r.Require(Contains(known, names[i]), n[i], key + ": unknown name (known: " + Join(known) + ")");
    for (size_t j = 0; j < i; ++j) r.Require(names[j] != names[i], n[i], key + ": repeated");
  }
  return names;
}

RangeSweepConfig ParseRoot(const YamlReader& r, const YAML::Node& root) {
  const YamlMap m = r.Map(root, "range sweep",
                          {"description", "seed", "worlds", "lightings", "postures", "approach_deg",
                           "distances", "resolutions", "victim", "camera", "vision",
                           "victim_sensor"});
  RangeSweepConfig c;
  c.file = r.file();
  if (m.Has("description")) r.String(m["description"], "description");
  if (m.Has("seed")) c.seed = r.Uint64(m["seed"], "seed");
  if (m.Has("worlds")) c.worlds = NameList(r, m["worlds"], "worlds", WorldNames());
  if (m.Has("lightings")) c.lightings = NameList(r, m["lightings"], "lightings", LightingNames());
  if (m.Has("postures"))
    c.postures = NameList(r, m["postures"], "postures", scenes::VictimPostures());
  if (m.Has("approach_deg")) {
    const YAML::Node n = m["approach_deg"];
    r.Require(n.IsSequence() && n.size() > 0, n, "approach_deg must be a non-empty list of degrees");
    c.approach_deg.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      const double a = r.DoubleIn(n[i], -180, 180, "approach_deg");
      for (double b : c.approach_deg) r.Require(a != b, n[i], "approach_deg: repeated");
      c.approach_deg.push_back(a);
    }
  }
  if (m.Has("distances")) {
    const YamlMap dm = r.Map(m["distances"], "distances", {"from_m", "to_m", "step_m"});
    SweepDistances& d = c.distances;
    d.from_m = dm.Double("from_m", d.from_m);
    d.to_m = dm.Double("to_m", d.to_m);
    d.step_m = dm.Double("step_m", d.step_m);
    dm.Validate([&] { d.Validate(); });
  }
  if (m.Has("resolutions")) {
    const YAML::Node n = m["resolutions"];
    r.Require(n.IsSequence() && n.size() > 0, n,
              "resolutions must be a non-empty list of [width, height]");
    c.resolutions.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node e = n[i];
      r.Require(e.IsSequence() && e.size() == 2, e, "a resolution is [width, height] in pixels");
      SweepResolution s;
      s.width = static_cast<int>(r.IntIn(e[0], 16, 4096, "resolutions: width"));
      s.height = static_cast<int>(r.IntIn(e[1], 16, 4096, "resolutions: height"));
      for (const SweepResolution& p : c.resolutions) {
        r.Require(p.width != s.width || p.height != s.height, e, "resolutions: repeated");
      }
      c.resolutions.push_back(s);
    }
  }
  if (m.Has("victim")) {
    const YamlMap vm = r.Map(m["victim"], "victim", {"height_m"});
    c.victim_height_m = vm.Double("height_m", c.victim_height_m, 1.5, 1.95);
  }
  if (m.Has("camera")) {
    const YamlMap cm = r.Map(m["camera"], "camera", {"height_m", "hfov_deg", "shadows", "exposure"});
    c.camera_height_m = cm.Double("height_m", c.camera_height_m, 0.1, 3);
    c.camera_hfov_deg = cm.Double("hfov_deg", c.camera_hfov_deg, 1, 169);
    c.shadows = cm.Bool("shadows", c.shadows);
    if (cm.Has("exposure"))
      c.exposure = sensor::ExposureOptions::FromYaml(r, cm["exposure"], "camera.exposure");
  }
  if (m.Has("vision")) {
    const YAML::Node n = m["vision"];
    if (n.IsMap() && n["every_n"].IsDefined()) {
      r.Fail(n["every_n"], "every_n does not apply to a range sweep (every stop is examined)");
    }
    c.vision = sensor::VisionOptions::FromYaml(r, n);
    if (!n.IsMap() || !n["cascades"].IsDefined()) c.vision.cascades = RangeSweepConfig::DefaultVision().cascades;
  }
  if (m.Has("victim_sensor"))
    c.victim_sensor = sensor::VictimSensorOptions::FromYaml(r, m["victim_sensor"]);
  m.Validate([&] { c.Validate(); });
  return c;
}

// ---- The victim's spot ---------------------------------------------------------------

// Free floor around points of a floor plan: metres from a point to the nearest occupied
// cell (or the edge of the grid), conservative by half a cell.
class Clearance {
 public:
  explicit Clearance(const scenes::FloorPlan& f) : f_(f) {
    cv::Mat free(f.ny + 2, f.nx + 2, CV_8UC1, cv::Scalar(0));
    for (int j = 0; j < f.ny; ++j) {
      for (int i = 0; i < f.nx; ++i) free.at<uint8_t>(j + 1, i + 1) = f.Occupied(i, j) ? 0 : 255;
    }
    cv::distanceTransform(free, dist_, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  }
  double At(double x, double y) const {
    const int i = static_cast<int>(std::floor((x - f_.x0) / f_.cell_m));
    const int j = static_cast<int>(std::floor((y - f_.y0) / f_.cell_m));
    if (i < 0 || j < 0 || i >= f_.nx || j >= f_.ny) return 0;
    return std::max(0.0, (dist_.at<float>(j + 1, i + 1) - 0.5) * f_.cell_m);
  }

 private:
  const scenes::FloorPlan& f_;
  cv::Mat dist_;  // CV_32FC1, cells
};

// A place for the victim and the heading of its approach line.
struct Spot {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
  double heading_rad = 0;
  double clear_m = 0;  // free floor along the heading, capped at the reach asked for
};

// Spots on free floor, the longest clear approach first (ties in scan order: x, then y,
// then heading), one per grid point (its best heading).
std::vector<Spot> RankSpots(const scenes::FloorPlan& floor, double reach_m) {
  const Clearance clearance(floor);
  std::vector<Spot> spots;
  const double x1 = floor.x0 + floor.nx * floor.cell_m, y1 = floor.y0 + floor.ny * floor.cell_m;
  const double step = floor.cell_m;
  for (double x = floor.x0 + kSpotPitch_m; x < x1; x += kSpotPitch_m) {
    for (double y = floor.y0 + kSpotPitch_m; y < y1; y += kSpotPitch_m) {
      if (clearance.At(x, y) < kVictimClearance_m) continue;
      Spot best;
      best.p_W = Eigen::Vector2d(x, y);
      best.clear_m = -1;
      for (int k = 0; k < kSpotHeadings; ++k) {
        const double h = 2 * M_PI * k / kSpotHeadings;
        const Eigen::Vector2d u(std::cos(h), std::sin(h));
        double t = 0;
        while (t < reach_m) {
          const Eigen::Vector2d q = best.p_W + (t + step) * u;
          if (clearance.At(q.x(), q.y()) < kCameraClearance_m) break;
          t += step;
        }
        t = std::min(t, reach_m);
        if (t > best.clear_m + 1e-9) {
          best.clear_m = t;
          best.heading_rad = h;
        }
      }
      spots.push_back(best);
    }
  }
  std::stable_sort(spots.begin(), spots.end(),
                   [](const Spot& a, const Spot& b) { return a.clear_m > b.clear_m + 1e-9; });
  return spots;
}

// ---- One job -------------------------------------------------------------------------

// Loading models and building GPU contexts touch MuJoCo's global state: one at a time.
std::mutex& MujocoMutex() {
  static std::mutex m;
  return m;
}

// The victim's facing in W, radians: the horizontal direction its face looks, or, where the
// face looks steeply up or down (lying on the back or front), from the head to the pelvis.
double FacingRad(const mjModel* m, const mjData* d, const LabelIndex& index, int victim) {
  const int head = mj_name2id(m, mjOBJ_BODY, kHeadFrameBody);
  MJR_CHECK(head >= 0);
  const mjtNum* R = d->xmat + 9 * head;
  const Eigen::Vector3d face(R[0], R[3], R[6]);  // +x of the head frame
  if (std::abs(std::asin(std::clamp(face.z(), -1.0, 1.0))) < kSteepFace) {
    return std::atan2(face.y(), face.x());
  }
  for (const LabelIndex::Part& p : index.parts()) {
    if (p.instance != victim || p.name != "pelvis" || p.geoms.empty()) continue;
    const mjtNum* g = d->geom_xpos + 3 * p.geoms[0];
    const mjtNum* h = d->xpos + 3 * head;
    return std::atan2(g[1] - h[1], g[0] - h[0]);
  }
  MJR_CHECK(false && "the victim has no pelvis");
  return 0;
}

// The instance index of the sweep's victim; checks it is the model's only victim and that
// no false-alarm volume exists, so that every part a VictimSensor reports is the victim's.
int SoleVictim(const LabelIndex& index, const std::string& world) {
  int victim = -1, victims = 0;
  for (size_t i = 0; i < index.instances().size(); ++i) {
    const LabelIndex::Instance& inst = index.instances()[i];
    if (inst.cls == "victim") ++victims;
    if (inst.name == kVictimBody) victim = static_cast<int>(i);
    if (inst.cls == "false_alarm") {
      throw std::invalid_argument("world '" + world + "': false-alarm volume '" + inst.name +
                                  "' (the sweep needs a scene whose only victim is its own)");
    }
  }
  if (victim < 0 || victims != 1) {
    throw std::invalid_argument("world '" + world + "': " + std::to_string(victims) +
                                " victims (the sweep needs exactly its own)");
  }
  return victim;
}

// A world with the job's victim placed, and the model loaded.
struct JobScene {
  scenes::BuiltScene scene;
  MjModelPtr model;
  MjDataPtr data;
  SweepPlacement placement;
};

scenes::WorldOptions WorldOptionsFor(const SweepJob& job) {
  scenes::WorldOptions o;
  o.victims = 0;
  if (job.lighting != "template") o.lighting = job.lighting;
  return o;
}

scenes::FixedObject VictimAt(const RangeSweepConfig& c, const SweepJob& job, const Spot& s,
                             double yaw_deg) {
  scenes::FixedObject v;
  v.kind = "victim";
  v.variant = job.posture;
  v.id = kVictimId;
  v.p_W = Eigen::Vector3d(s.p_W.x(), s.p_W.y(), 0);
  v.yaw_deg = yaw_deg;
  v.params["height_m"] = c.victim_height_m;
  return v;
}

MjModelPtr Load(const scenes::MjcfDocument& doc, const std::string& name) {
  std::lock_guard<std::mutex> lock(MujocoMutex());
  return scenes::LoadDocument(doc, name);
}

// Builds the job's world: the victim on the spot with the longest free approach line of
// the world without it, turned so that the line leaves it at the job's angle from its
// facing, and the sweep camera (a mocap body) added.
JobScene BuildJobScene(const RangeSweepConfig& c, const SweepJob& job) {
  const std::string name = "range sweep job " + std::to_string(job.index) + " (" + job.world + ")";
  const scenes::WorldOptions base = WorldOptionsFor(job);
  const scenes::BuiltScene empty = scenes::BuildWorld(job.world, c.seed, base);
  const std::vector<Spot> spots = RankSpots(empty.floor, c.distances.from_m + kHeadReach_m);
  for (size_t k = 0; k < spots.size() && k < kSpotTries; ++k) {
    const Spot& s = spots[k];
    scenes::WorldOptions o = base;
    // Unturned first, to learn where this posture faces.
    o.fixed = {VictimAt(c, job, s, 0)};
    double facing0_deg = 0;
    try {
      const scenes::BuiltScene upright = scenes::BuildWorld(job.world, c.seed, o);
      const MjModelPtr m = Load(upright.doc, name);
      const MjDataPtr d = MakeData(m.get());
      mj_kinematics(m.get(), d.get());
      const LabelIndex index = LabelIndex::Build(m.get(), false);
      facing0_deg = FacingRad(m.get(), d.get(), index, SoleVictim(index, job.world)) / kDeg;
    } catch (const scenes::WorldError&) {
      continue;  // does not fit here
    }
    // Then turned: facing + approach = the line's heading.
    const double yaw_deg = WrapDeg(s.heading_rad / kDeg - job.approach_deg - facing0_deg);
    o.fixed = {VictimAt(c, job, s, yaw_deg)};
    JobScene js;
    try {
      js.scene = scenes::BuildWorld(job.world, c.seed, o);
    } catch (const scenes::WorldError&) {
      continue;
    }
    scenes::Body camera;
    camera.name = kCameraBody;
    camera.mocap = true;
    camera.pos = Eigen::Vector3d(s.p_W.x(), s.p_W.y(), c.camera_height_m);
    scenes::Camera eye;
    eye.name = kCameraName;
    eye.fovy_deg = VerticalFovFromHorizontal(c.camera_hfov_deg, c.resolutions[0].width,
                                             c.resolutions[0].height);
    camera.cameras.push_back(eye);
    js.scene.doc.worldbody.children.push_back(std::move(camera));
    js.model = Load(js.scene.doc, name);
    js.data = MakeData(js.model.get());
    mj_kinematics(js.model.get(), js.data.get());

    SweepPlacement& p = js.placement;
    p.p_WV = Eigen::Vector3d(s.p_W.x(), s.p_W.y(), 0);
    p.victim_yaw_deg = yaw_deg;
    const int head = mj_name2id(js.model.get(), mjOBJ_BODY, kHeadFrameBody);
    MJR_CHECK(head >= 0);
    p.p_WH = Eigen::Vector3d(js.data->xpos[3 * head], js.data->xpos[3 * head + 1],
                             js.data->xpos[3 * head + 2]);
    p.approach_heading_deg = WrapDeg(s.heading_rad / kDeg);
    const LabelIndex index = LabelIndex::Build(js.model.get(), false);
    p.facing_deg =
        WrapDeg(FacingRad(js.model.get(), js.data.get(), index, SoleVictim(index, job.world)) /
                kDeg);
    p.clear_m = s.clear_m;
    p.lighting = js.scene.lighting;
    return js;
  }
  throw scenes::WorldError("world '" + job.world + "' (seed " + std::to_string(c.seed) +
                           "): no free spot takes a " + job.posture + " victim");
}

// What one job measured.
struct JobOutput {
  SweepPlacement placement;
  std::vector<SweepRow> rows;
  std::vector<std::vector<FrameTiming>> frames;  // per resolution
};

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Runs one job. Needs a current OpenGL context. `step` is called after each stop.
JobOutput RunJob(const RangeSweepConfig& c, const SweepJob& job,
                 const std::vector<double>& distances, const sensor::VisionDetector& vision,
                 const std::function<void()>& step) {
  JobScene js = BuildJobScene(c, job);
  const mjModel* m = js.model.get();
  mjData* d = js.data.get();
  const SweepPlacement& place = js.placement;
  const LabelIndex index = LabelIndex::Build(m, false);
  const int victim = SoleVictim(index, job.world);
  const int camera = mj_name2id(m, mjOBJ_CAMERA, kCameraName);
  const int mocap = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, kCameraBody)];
  MJR_CHECK(camera >= 0 && mocap >= 0);
  const Eigen::Vector2d u(std::cos(place.approach_heading_deg * kDeg),
                          std::sin(place.approach_heading_deg * kDeg));
  // The victim's own footprint, where a stop above it is allowed.
  scenes::Aabb victim_box;
  for (const scenes::PlacedObject& o : js.scene.objects) {
    if (o.body == kVictimBody) victim_box = o.bounds_W;
  }

  // Sensors: one renderer per resolution, labels of the victim's head only, the
  // VictimSensor on the sweep camera with a noise stream of this job.
  std::vector<std::unique_ptr<Renderer>> renderers;
  for (const SweepResolution& r : c.resolutions) {
    RendererOptions ro;
    ro.width = r.width;
    ro.height = r.height;
    ro.shadows = c.shadows;
    std::lock_guard<std::mutex> lock(MujocoMutex());
    renderers.push_back(std::make_unique<Renderer>(m, ro));
  }
  LabelOptions lo;
  lo.wanted = [](const std::string& cls, const std::string* part) {
    return cls == "victim" && part && *part == "head";
  };
  const Labeller labeller(m, lo);
  // Noise streams are named by what the job is, not by its place in the grid, so that a
  // cell measures the same in any config that holds it.
  std::string key = job.world;
  for (const std::string& part : {job.lighting, job.posture, std::to_string(job.approach_deg)}) {
    key += '/';
    key += part;
  }
  sensor::VictimSensor victim_sensor(m, camera, {}, "range_sweep", c.victim_sensor,
                                     Rng::Derive(c.seed, "range_sweep/victim_sensor/" + key));

  JobOutput out;
  out.placement = place;
  out.frames.resize(c.resolutions.size());
  for (size_t k = 0; k < distances.size(); ++k) {
    SweepRow row;
    row.job = job.index;
    row.distance_m = distances[k];
    // The camera on the approach line, at its height, looking at the head centre.
    const Eigen::Vector2d xy = place.p_WH.head<2>() + distances[k] * u;
    const Eigen::Vector3d p_WC(xy.x(), xy.y(), c.camera_height_m);
    const Eigen::Vector3d to_head = place.p_WH - p_WC;
    const double yaw_deg = std::atan2(to_head.y(), to_head.x()) / kDeg;
    const double pitch_deg = std::atan2(to_head.z(), to_head.head<2>().norm()) / kDeg;
    const Eigen::Isometry3d X_WC = FreeCameraPose(p_WC, yaw_deg, pitch_deg);
    // MuJoCo's camera frame: x right, y up, looking along -z.
    Eigen::Matrix3d R_WGl;
    R_WGl << X_WC.linear().col(0), -X_WC.linear().col(1), -X_WC.linear().col(2);
    const Eigen::Quaterniond q(R_WGl);
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap + i] = p_WC[i];
    d->mocap_quat[4 * mocap + 0] = q.w();
    d->mocap_quat[4 * mocap + 1] = q.x();
    d->mocap_quat[4 * mocap + 2] = q.y();
    d->mocap_quat[4 * mocap + 3] = q.z();
    mj_kinematics(m, d);
    mj_camlight(m, d);

    // In view: standing room for the camera, and the victim first on the line of sight.
    const bool over_victim = xy.x() >= victim_box.lo.x() && xy.x() <= victim_box.hi.x() &&
                             xy.y() >= victim_box.lo.y() && xy.y() <= victim_box.hi.y();
    bool in_view = over_victim || js.scene.floor.IsFree(xy.x(), xy.y(), kCameraClearance_m);
    if (in_view) {
      const Eigen::Vector3d dir = to_head.normalized();
      const RayHit hit = CastRay(m, d, p_WC.data(), dir.data(), to_head.norm() + 0.5, {});
      in_view = hit.geom >= 0 && index.geom_instance(hit.geom) == victim;
    }
    row.in_view = in_view;
    if (in_view) {
      for (size_t ri = 0; ri < c.resolutions.size(); ++ri) {
        const SweepResolution& res = c.resolutions[ri];
        CameraSpec spec;
        spec.name = kCameraName;
        spec.fovy_deg = VerticalFovFromHorizontal(c.camera_hfov_deg, res.width, res.height);
        auto t0 = std::chrono::steady_clock::now();
        Frame frame = renderers[ri]->Render(d, spec, kRenderRgb);
        const Labeller::IdRegion region = labeller.RegionForIds(d, frame);
        renderers[ri]->RenderGeomIds(&frame, region.roi, region.max_depth_m);
        const FrameLabels labels = labeller.Label(d, frame, *renderers[ri]);
        FrameTiming timing;
        timing.distance_m = distances[k];
        timing.render_ms = MsSince(t0);
        PixelBox head;
        for (const ObjectLabel& o : labels.objects) {
          if (o.name == kVictimBody && o.part && *o.part == "head") head = o.bbox_full;
        }
        // The camera's exposure (its own noise draws per stop and resolution), then the
        // cascades as the vision sensor runs them (with its skin check when it has one).
        cv::Mat exposed = frame.rgb.clone();
        Rng exposure_rng =
            Rng::Derive(c.seed, "range_sweep/exposure/" + key, k * c.resolutions.size() + ri);
        sensor::ApplyExposure(exposed, c.exposure, exposure_rng);
        t0 = std::chrono::steady_clock::now();
        const std::vector<sensor::VisionDetection> found = vision.DetectFrame(exposed);
        timing.detect_ms = MsSince(t0);
        out.frames[ri].push_back(timing);
        SweepVisionCell cell;
        cell.detections = static_cast<int>(found.size());
        cell.head_w_px = head.w;
        cell.head_h_px = head.h;
        // Detected: some detection's centre lies in the head's amodal box.
        for (const sensor::VisionDetection& f : found) {
          const double cx = f.box.x + 0.5 * f.box.width, cy = f.box.y + 0.5 * f.box.height;
          if (!head.empty() && cx >= head.x && cx < head.x + head.w && cy >= head.y &&
              cy < head.y + head.h) {
            cell.detected = true;
          }
        }
        row.vision.push_back(cell);
      }
      // One full VictimSensor cycle from this pose.
      const double period = c.victim_sensor.phase_period_s;
      for (int phase = 0; phase < 4; ++phase) victim_sensor.ScanPhase(m, d, phase, phase * period);
      const sensor::VictimReport report = victim_sensor.FinishCycle(3 * period);
      row.victim_sensor_parts = static_cast<int>(report.parts.size());
      row.victim_sensor_detected = !report.parts.empty();
    }
    out.rows.push_back(std::move(row));
    if (step) step();
  }
  return out;
}

}  // namespace

// ---- Config API ----------------------------------------------------------------------

void SweepDistances::Validate() const {
  RequireWithin("to_m", to_m, 1e-3, 1000);
  if (!(std::isfinite(from_m) && from_m > to_m && from_m <= 1000)) {
    throw OptionError("from_m", std::to_string(from_m),
                      "must be above to_m (" + std::to_string(to_m) + ") and at most 1000");
  }
  if (!(std::isfinite(step_m) && step_m > 0)) {
    throw OptionError("step_m", std::to_string(step_m), "must be > 0");
  }
  if ((from_m - to_m) / step_m > 10000) {
    throw OptionError("step_m", std::to_string(step_m), "gives more than 10000 stops");
  }
}

std::vector<double> SweepDistances::Values() const {
  std::vector<double> out;
  for (long k = 0;; ++k) {
    const double v = from_m - static_cast<double>(k) * step_m;
    if (v < to_m - 1e-6) break;
    out.push_back(Round(v, 1e-6));
  }
  return out;
}

std::string SweepResolution::Label() const {
  return std::to_string(width) + "x" + std::to_string(height);
}

sensor::VisionOptions RangeSweepConfig::DefaultVision() {
  sensor::VisionOptions o;
  std::vector<sensor::VisionCascade> faces;
  for (const sensor::VisionCascade& c : o.cascades) {
    if (c.cls.rfind("face_", 0) == 0) faces.push_back(c);
  }
  o.cascades = std::move(faces);
  return o;
}

void RangeSweepConfig::Validate() const {
  auto names = [](const std::string& field, const std::vector<std::string>& v,
                  const std::vector<std::string>& known) {
    if (v.empty()) throw OptionError(field, "[]", "must name at least one");
    std::set<std::string> seen;
    for (const std::string& s : v) {
      if (!Contains(known, s)) throw OptionError(field, s, "is unknown (known: " + Join(known) + ")");
      if (!seen.insert(s).second) throw OptionError(field, s, "is repeated");
    }
  };
  names("worlds", worlds, WorldNames());
  names("lightings", lightings, LightingNames());
  names("postures", postures, scenes::VictimPostures());
  if (approach_deg.empty()) throw OptionError("approach_deg", "[]", "must hold at least one angle");
  for (double a : approach_deg) RequireWithin("approach_deg", a, -180, 180);
  try {
    distances.Validate();
  } catch (const OptionError& e) {
    throw OptionError("distances", e.what(), "must be valid");
  }
  if (resolutions.empty()) throw OptionError("resolutions", "[]", "must hold at least one size");
  for (const SweepResolution& r : resolutions) {
    if (r.width < 16 || r.width > 4096 || r.height < 16 || r.height > 4096)
      throw OptionError("resolutions", r.Label(), "must be within [16, 4096] pixels each way");
  }
  RequireWithin("victim_height_m", victim_height_m, 1.5, 1.95);
  RequireWithin("camera_height_m", camera_height_m, 0.1, 3);
  RequireWithin("camera_hfov_deg", camera_hfov_deg, 1, 169);
  exposure.Validate();
  vision.Validate();
  victim_sensor.Validate();
}

size_t RangeSweepConfig::JobCount() const {
  return worlds.size() * lightings.size() * postures.size() * approach_deg.size();
}

RangeSweepConfig LoadRangeSweepConfig(const std::filesystem::path& file) {
  const YamlReader r(file.string());
  return ParseRoot(r, r.Load("range sweep config"));
}

RangeSweepConfig ParseRangeSweepConfig(const std::string& yaml_text, const std::string& file) {
  const YamlReader r(file);
  return ParseRoot(r, r.Parse(yaml_text));
}

std::vector<SweepJob> SweepJobs(const RangeSweepConfig& config) {
  std::vector<SweepJob> jobs;
  for (const std::string& w : config.worlds) {
    for (const std::string& l : config.lightings) {
      for (const std::string& p : config.postures) {
        for (double a : config.approach_deg) {
          SweepJob j;
          j.index = jobs.size();
          j.world = w;
          j.lighting = l;
          j.posture = p;
          j.approach_deg = a;
          jobs.push_back(std::move(j));
        }
      }
    }
  }
  return jobs;
}

std::vector<std::string> SweepSensorNames(const RangeSweepConfig& config) {
  std::vector<std::string> out;
  for (const SweepResolution& r : config.resolutions) out.push_back("vision_" + r.Label());
  out.push_back("victim_sensor");
  return out;
}

// ---- The sweep -----------------------------------------------------------------------

RangeSweepResult RunRangeSweep(const RangeSweepConfig& config, int workers,
                               const std::function<void(size_t, size_t)>& progress) {
  config.Validate();
  if (workers < 1 || workers > 64) {
    throw std::invalid_argument("workers (" + std::to_string(workers) + ") must be in [1, 64]");
  }
  const auto t0 = std::chrono::steady_clock::now();
  InstallMujocoErrorHandlers();
  RangeSweepResult result;
  result.config = config;
  result.jobs = SweepJobs(config);
  const std::vector<double> distances = config.distances.Values();
  // The cascades, loaded once; DetectFrame is const and serves every worker.
  const sensor::VisionDetector vision(config.vision);

  const size_t total = result.jobs.size() * distances.size();
  std::vector<JobOutput> outputs(result.jobs.size());
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mu;  // guards done, error, renderer and the progress callback
  size_t done = 0;
  std::exception_ptr error;
  std::string renderer;
  const int n = static_cast<int>(std::min<size_t>(workers, result.jobs.size()));
  // Each worker keeps its EGL context until all have finished rendering: destroying one
  // terminates the display the others share.
  std::barrier finished(n);
  auto work = [&]() {
    std::unique_ptr<EglContext> egl;
    try {
      {
        std::lock_guard<std::mutex> lock(mu);
        egl = EglContext::Create();
        if (renderer.empty()) renderer = egl->description();
      }
      for (;;) {
        const size_t i = next.fetch_add(1);
        if (i >= result.jobs.size() || failed.load()) break;
        outputs[i] = RunJob(config, result.jobs[i], distances, vision, [&] {
          std::lock_guard<std::mutex> lock(mu);
          ++done;
          if (progress) progress(done, total);
        });
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
      failed.store(true);
    }
    finished.arrive_and_wait();
    std::lock_guard<std::mutex> lock(mu);
    egl.reset();
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < n; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  // Gather in job order.
  RangeSweepTimings& timings = result.timings;
  timings.frames.resize(config.resolutions.size());
  for (JobOutput& o : outputs) {
    result.placements.push_back(o.placement);
    for (SweepRow& r : o.rows) result.rows.push_back(std::move(r));
    for (size_t ri = 0; ri < config.resolutions.size(); ++ri) {
      timings.frames[ri].insert(timings.frames[ri].end(), o.frames[ri].begin(),
                                o.frames[ri].end());
    }
  }
  timings.workers = n;
  timings.renderer = renderer;
  timings.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::vector<DetectionCurve> DetectionCurves(const RangeSweepResult& result) {
  const std::vector<double> distances = result.config.distances.Values();
  const std::vector<std::string> names = SweepSensorNames(result.config);
  const size_t nres = result.config.resolutions.size();
  std::vector<DetectionCurve> curves(names.size());
  for (size_t s = 0; s < names.size(); ++s) {
    DetectionCurve& c = curves[s];
    c.sensor = names[s];
    c.distance_m = distances;
    c.in_view.assign(distances.size(), 0);
    c.detected.assign(distances.size(), 0);
  }
  for (const SweepRow& r : result.rows) {
    if (!r.in_view) continue;
    const size_t k = static_cast<size_t>(std::find(distances.begin(), distances.end(),
                                                   r.distance_m) - distances.begin());
    MJR_CHECK(k < distances.size());
    for (size_t s = 0; s < names.size(); ++s) {
      const bool hit = s < nres ? r.vision[s].detected : r.victim_sensor_detected;
      ++curves[s].in_view[k];
      if (hit) ++curves[s].detected[k];
    }
  }
  for (DetectionCurve& c : curves) {
    for (size_t k = 0; k < distances.size(); ++k) {
      if (c.in_view[k] == 0) {
        c.p.push_back(std::nullopt);
        continue;
      }
      const double p = static_cast<double>(c.detected[k]) / c.in_view[k];
      c.p.push_back(p);
      if (p >= 0.5 && (!c.max_range_m || distances[k] > *c.max_range_m))
        c.max_range_m = distances[k];
    }
  }
  return curves;
}

}  // namespace mjr::run
