#include "sim/labels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "sim/check.h"

namespace mjr {
namespace {

// ---------------------------------------------------------------- geometry sampling

std::vector<Eigen::Vector3d> UnitSpherePoints(int n_az, int n_el) {
  std::vector<Eigen::Vector3d> pts;
  pts.push_back({0, 0, 1});
  pts.push_back({0, 0, -1});
  for (int j = 1; j < n_el; ++j) {
    const double el = -M_PI / 2 + M_PI * j / n_el;
    for (int i = 0; i < n_az; ++i) {
      const double az = 2 * M_PI * i / n_az;
      pts.push_back({std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)});
    }
  }
  return pts;
}

std::vector<Eigen::Vector3d> SampleGeom(const mjModel* m, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  std::vector<Eigen::Vector3d> pts;
  static const std::vector<Eigen::Vector3d> kSphere = UnitSpherePoints(32, 16);
  switch (m->geom_type[g]) {
    case mjGEOM_PLANE:
      if (s[0] > 0 && s[1] > 0) {
        for (int sx : {-1, 1})
          for (int sy : {-1, 1}) pts.push_back({sx * s[0], sy * s[1], 0});
      }
      break;
    case mjGEOM_HFIELD: {
      const int h = m->geom_dataid[g];
      const mjtNum* hs = m->hfield_size + 4 * h;
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          for (double z : {-hs[3], hs[2]}) pts.push_back({sx * hs[0], sy * hs[1], z});
      break;
    }
    case mjGEOM_SPHERE:
      for (const auto& p : kSphere) pts.push_back(p * s[0]);
      break;
    case mjGEOM_ELLIPSOID:
      for (const auto& p : kSphere) pts.push_back({p.x() * s[0], p.y() * s[1], p.z() * s[2]});
      break;
    case mjGEOM_CAPSULE:
      for (const auto& p : kSphere) {
        pts.push_back(p * s[0] + Eigen::Vector3d(0, 0, p.z() >= 0 ? s[1] : -s[1]));
      }
      break;
    case mjGEOM_CYLINDER:
      for (int i = 0; i < 48; ++i) {
        const double az = 2 * M_PI * i / 48;
        for (double z : {-s[1], s[1]}) {
          pts.push_back({s[0] * std::cos(az), s[0] * std::sin(az), z});
        }
      }
      break;
    case mjGEOM_BOX:
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          for (int sz : {-1, 1}) pts.push_back({sx * s[0], sy * s[1], sz * s[2]});
      break;
    case mjGEOM_MESH: {
      const int id = m->geom_dataid[g];
      const int adr = m->mesh_vertadr[id], num = m->mesh_vertnum[id];
      pts.reserve(num);
      for (int v = adr; v < adr + num; ++v) {
        pts.push_back({m->mesh_vert[3 * v], m->mesh_vert[3 * v + 1], m->mesh_vert[3 * v + 2]});
      }
      break;
    }
    default:
      break;
  }
  return pts;
}

std::string PartNameOf(const char* geom_name) {
  if (!geom_name || !*geom_name) return "";
  std::string n(geom_name);
  const size_t slash = n.rfind('/');
  return slash == std::string::npos ? n : n.substr(slash + 1);
}

// ---------------------------------------------------------------- per-frame helpers

struct BoxAcc {
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max();
  int x1 = -1, y1 = -1;
  long count = 0;
  void Add(int x, int y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
    ++count;
  }
  PixelBox Box() const {
    if (count == 0) return {};
    return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  }
};

// Geometry of one unit (instance or part) in this frame.
struct Projected {
  bool any_in_front = false;
  bool all_in_front = true;
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;  // unclipped box, continuous px
  Eigen::Vector3d lo_W = Eigen::Vector3d::Constant(1e300), hi_W = Eigen::Vector3d::Constant(-1e300);
  bool has_points = false;
};

void ProjectGeoms(const mjModel* m, const mjData* d, const LabelIndex& index,
                  const std::vector<int>& geoms, const Eigen::Isometry3d& X_CW,
                  const CameraIntrinsics& k, Projected* out) {
  for (int g : geoms) {
    const Eigen::Vector3d p_WG(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    Eigen::Matrix3d R_WG;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_WG(r, c) = d->geom_xmat[9 * g + 3 * r + c];
    for (const Eigen::Vector3d& p_G : index.geom_points(g)) {
      const Eigen::Vector3d p_W = p_WG + R_WG * p_G;
      out->has_points = true;
      out->lo_W = out->lo_W.cwiseMin(p_W);
      out->hi_W = out->hi_W.cwiseMax(p_W);
      const Eigen::Vector3d p_C = X_CW * p_W;
      if (p_C.z() <= k.near_m) {
        out->all_in_front = false;
        continue;
      }
      out->any_in_front = true;
      const Eigen::Vector2d uv = k.Project(p_C);
      out->u0 = std::min(out->u0, uv.x());
      out->v0 = std::min(out->v0, uv.y());
      out->u1 = std::max(out->u1, uv.x());
      out->v1 = std::max(out->v1, uv.y());
    }
  }
}

// Projected box clipped to the image and grown by `margin` pixels, as integer pixel bounds
// [x0, x1] x [y0, y1]; false when it misses the image.
bool ClippedPixelBounds(const Projected& p, const CameraIntrinsics& k, int margin, int* x0,
                        int* y0, int* x1, int* y1) {
  if (!p.any_in_front) return false;
  if (!p.all_in_front) {  // crosses the camera plane: may cover anything
    *x0 = 0, *y0 = 0, *x1 = k.width - 1, *y1 = k.height - 1;
    return true;
  }
  *x0 = std::max(0, static_cast<int>(std::floor(p.u0)) - margin);
  *y0 = std::max(0, static_cast<int>(std::floor(p.v0)) - margin);
  *x1 = std::min(k.width - 1, static_cast<int>(std::floor(p.u1)) + margin);
  *y1 = std::min(k.height - 1, static_cast<int>(std::floor(p.v1)) + margin);
  return *x0 <= *x1 && *y0 <= *y1;
}

double Truncation(const Projected& p, const CameraIntrinsics& k) {
  if (!p.any_in_front) return 1.0;
  const double area = (p.u1 - p.u0) * (p.v1 - p.v0);
  if (area <= 0) return 0.0;
  const double iw = std::max(0.0, std::min(p.u1, double(k.width)) - std::max(p.u0, 0.0));
  const double ih = std::max(0.0, std::min(p.v1, double(k.height)) - std::max(p.v0, 0.0));
  return std::clamp(1.0 - iw * ih / area, 0.0, 1.0);
}

PoseRecord PoseOf(const mjtNum* pos, const mjtNum* mat9) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = mat9[3 * r + c];
  PoseRecord out;
  out.position = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  out.orientation = Eigen::Quaterniond(R).normalized();
  if (out.orientation.w() < 0) out.orientation.coeffs() *= -1;  // one sign for each rotation
  return out;
}

PoseRecord InCamera(const PoseRecord& X_W, const Eigen::Isometry3d& X_CW) {
  PoseRecord out;
  out.position = X_CW * X_W.position;
  out.orientation = (Eigen::Quaterniond(X_CW.linear()) * X_W.orientation).normalized();
  if (out.orientation.w() < 0) out.orientation.coeffs() *= -1;
  return out;
}

double FaceYawDeg(const Eigen::Vector3d& f_C, const Eigen::Vector3d& p_C) {
  // Basis around the line of sight: ez towards the head (projected on the camera's x-z
  // plane), ex = y_C cross ez (image right).
  Eigen::Vector3d ez(p_C.x(), 0, p_C.z());
  if (ez.norm() < 1e-9) ez = Eigen::Vector3d::UnitZ();
  ez.normalize();
  const Eigen::Vector3d ex(ez.z(), 0, -ez.x());
  return std::atan2(-f_C.dot(ex), -f_C.dot(ez)) * 180.0 / M_PI;
}

}  // namespace

// ---------------------------------------------------------------- LabelIndex

LabelIndex LabelIndex::Build(const mjModel* m, bool label_top_level_bodies) {
  LabelIndex idx;
  // Labelled bodies, by name or (optionally) as top-level bodies.
  std::vector<int> body_instance(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    const char* n = mj_id2name(m, mjOBJ_BODY, b);
    const std::string name = n ? n : "";
    const size_t colon = name.find(':');
    Instance inst;
    if (colon != std::string::npos && colon > 0 && colon + 1 < name.size()) {
      inst.cls = name.substr(0, colon);
      inst.id = name.substr(colon + 1);
    } else if (label_top_level_bodies && m->body_parentid[b] == 0) {
      inst.cls = "body";
      inst.id = name.empty() ? "body" + std::to_string(b) : name;
    } else {
      continue;
    }
    inst.body_id = b;
    inst.name = name.empty() ? inst.cls + ":" + inst.id : name;
    body_instance[b] = static_cast<int>(idx.instances_.size());
    idx.instances_.push_back(inst);
  }
  if (idx.instances_.size() > 65535) {
    throw std::invalid_argument("model has " + std::to_string(idx.instances_.size()) +
                                " labelled instances; instances.png holds at most 65535");
  }
  for (size_t i = 0; i < idx.instances_.size(); ++i) idx.instances_[i].instance_id = int(i) + 1;

  // Nearest labelled ancestor of every body (bodies are ordered parents first).
  std::vector<int> owner(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    owner[b] = body_instance[b] >= 0 ? body_instance[b] : owner[m->body_parentid[b]];
  }

  idx.geom_instance_.assign(m->ngeom, -1);
  idx.geom_part_.assign(m->ngeom, -1);
  idx.geom_points_.resize(m->ngeom);
  std::map<std::pair<int, std::string>, int> part_of;  // (instance, name) -> part index
  for (int g = 0; g < m->ngeom; ++g) {
    idx.geom_points_[g] = SampleGeom(m, g);
    const int inst = owner[m->geom_bodyid[g]];
    if (inst < 0) continue;
    idx.geom_instance_[g] = inst;
    idx.instances_[inst].geoms.push_back(g);
    const std::string part = PartNameOf(mj_id2name(m, mjOBJ_GEOM, g));
    if (part.empty()) continue;
    auto [it, inserted] = part_of.try_emplace({inst, part}, static_cast<int>(idx.parts_.size()));
    if (inserted) idx.parts_.push_back(Part{inst, part, {}});
    idx.parts_[it->second].geoms.push_back(g);
    idx.geom_part_[g] = it->second;
  }
  return idx;
}

// ---------------------------------------------------------------- Labeller

Labeller::Labeller(const mjModel* m, LabelOptions options)
    : model_(m), options_(options), index_(LabelIndex::Build(m, options.label_top_level_bodies)) {}

FrameLabels Labeller::Label(const mjData* d, const Frame& frame, Renderer& renderer) const {
  MJR_CHECK_MSG(!frame.geom_ids.empty(), "Label() needs a frame rendered with kRenderGeomIds");
  const mjModel* m = model_;
  const CameraIntrinsics& k = frame.intrinsics;
  const int W = k.width, H = k.height;
  const Eigen::Isometry3d X_CW = frame.X_WC.inverse();
  const auto& instances = index_.instances();
  const auto& parts = index_.parts();
  const int ni = static_cast<int>(instances.size()), np = static_cast<int>(parts.size());

  FrameLabels out;
  out.intrinsics = k;
  out.X_WC = frame.X_WC;
  out.instance_ids = cv::Mat::zeros(H, W, CV_16UC1);

  // Units: every part, plus per instance the geoms in no part ("rest"). An instance's
  // amodal mask is the union of its units' masks. Unit u < np is part u; np + i is the
  // rest of instance i.
  const int nu = np + ni;
  std::vector<std::vector<int>> unit_geoms(nu);
  std::vector<int> unit_instance(nu);
  for (int p = 0; p < np; ++p) {
    unit_geoms[p] = parts[p].geoms;
    unit_instance[p] = parts[p].instance;
  }
  for (int i = 0; i < ni; ++i) {
    unit_instance[np + i] = i;
    for (int g : instances[i].geoms) {
      if (index_.geom_part(g) < 0) unit_geoms[np + i].push_back(g);
    }
  }
  auto unit_of_geom = [&](int g) {
    const int p = index_.geom_part(g);
    return p >= 0 ? p : np + index_.geom_instance(g);
  };

  // Visible pixels from the occluded id image.
  std::vector<BoxAcc> vis_unit(nu), vis_inst(ni);
  for (int y = 0; y < H; ++y) {
    const int* row = frame.geom_ids.ptr<int>(y);
    uint16_t* inst_row = out.instance_ids.ptr<uint16_t>(y);
    for (int x = 0; x < W; ++x) {
      const int g = row[x];
      if (g < 0) continue;
      const int i = index_.geom_instance(g);
      if (i < 0) continue;
      inst_row[x] = static_cast<uint16_t>(instances[i].instance_id);
      vis_inst[i].Add(x, y);
      vis_unit[unit_of_geom(g)].Add(x, y);
    }
  }

  // Projection of every unit and instance.
  std::vector<Projected> proj_unit(nu), proj_inst(ni);
  for (int u = 0; u < nu; ++u) {
    if (!unit_geoms[u].empty()) ProjectGeoms(m, d, index_, unit_geoms[u], X_CW, k, &proj_unit[u]);
  }
  for (int i = 0; i < ni; ++i) ProjectGeoms(m, d, index_, instances[i].geoms, X_CW, k, &proj_inst[i]);

  // Which units need an amodal mask: those of instances that will be reported.
  std::vector<char> report_inst(ni, 0);
  for (int i = 0; i < ni; ++i) report_inst[i] = vis_inst[i].count > 0 || options_.include_hidden;
  struct Candidate {
    int unit, x0, y0, x1, y1;
  };
  std::vector<Candidate> cands;
  for (int u = 0; u < nu; ++u) {
    if (unit_geoms[u].empty() || !report_inst[unit_instance[u]]) continue;
    Candidate c{u, 0, 0, 0, 0};
    if (vis_unit[u].count > 0) {
      // The mask is known to lie in the image; bounds from projection, grown to be safe
      // against the sampled surface, and always covering the visible pixels.
      if (!ClippedPixelBounds(proj_unit[u], k, 3, &c.x0, &c.y0, &c.x1, &c.y1)) {
        c.x0 = 0, c.y0 = 0, c.x1 = W - 1, c.y1 = H - 1;
      }
      c.x0 = std::min(c.x0, vis_unit[u].x0);
      c.y0 = std::min(c.y0, vis_unit[u].y0);
      c.x1 = std::max(c.x1, vis_unit[u].x1);
      c.y1 = std::max(c.y1, vis_unit[u].y1);
    } else if (!ClippedPixelBounds(proj_unit[u], k, 3, &c.x0, &c.y0, &c.x1, &c.y1)) {
      continue;  // entirely outside the view
    }
    cands.push_back(c);
  }

  // Greedy batching: units whose bounds do not overlap share an isolated pass.
  std::vector<std::vector<int>> pass_units;
  std::vector<std::vector<Candidate>> pass_boxes;
  for (const Candidate& c : cands) {
    size_t p = 0;
    for (; p < pass_boxes.size(); ++p) {
      bool clash = false;
      for (const Candidate& o : pass_boxes[p]) {
        if (c.x0 <= o.x1 && o.x0 <= c.x1 && c.y0 <= o.y1 && o.y0 <= c.y1) {
          clash = true;
          break;
        }
      }
      if (!clash) break;
    }
    if (p == pass_boxes.size()) {
      pass_boxes.emplace_back();
      pass_units.emplace_back();
    }
    pass_boxes[p].push_back(c);
    pass_units[p].push_back(c.unit);
  }
  std::vector<std::vector<int>> subsets(pass_units.size());
  for (size_t p = 0; p < pass_units.size(); ++p) {
    for (int u : pass_units[p]) {
      subsets[p].insert(subsets[p].end(), unit_geoms[u].begin(), unit_geoms[u].end());
    }
  }
  const std::vector<cv::Mat> isolated = renderer.RenderIsolatedGeomIds(subsets);

  // Amodal masks: per unit from its pass (scanning only its bounds), per instance the union.
  std::vector<BoxAcc> full_unit(nu), full_inst(ni);
  std::vector<cv::Mat> inst_mask(ni);
  for (size_t p = 0; p < pass_boxes.size(); ++p) {
    for (const Candidate& c : pass_boxes[p]) {
      const int i = unit_instance[c.unit];
      if (inst_mask[i].empty()) inst_mask[i] = cv::Mat::zeros(H, W, CV_8UC1);
      for (int y = c.y0; y <= c.y1; ++y) {
        const int* row = isolated[p].ptr<int>(y);
        uint8_t* mrow = inst_mask[i].ptr<uint8_t>(y);
        for (int x = c.x0; x <= c.x1; ++x) {
          const int g = row[x];
          if (g < 0 || unit_of_geom(g) != c.unit) continue;
          full_unit[c.unit].Add(x, y);
          mrow[x] = 1;
        }
      }
    }
  }
  for (int i = 0; i < ni; ++i) {
    if (inst_mask[i].empty()) continue;
    for (int y = 0; y < H; ++y) {
      const uint8_t* mrow = inst_mask[i].ptr<uint8_t>(y);
      for (int x = 0; x < W; ++x) {
        if (mrow[x]) full_inst[i].Add(x, y);
      }
    }
  }

  // Assemble, instances by id, each followed by its parts by name.
  std::vector<std::vector<int>> parts_of(ni);
  for (int p = 0; p < np; ++p) parts_of[parts[p].instance].push_back(p);
  auto fill = [&](ObjectLabel& o, const BoxAcc& vis, const BoxAcc& full, const Projected& pr) {
    o.visible_pixels = vis.count;
    o.unoccluded_pixels = std::max(full.count, vis.count);
    o.bbox_visible = vis.Box();
    o.bbox_full = full.count > 0 ? full.Box() : vis.Box();
    o.visible_fraction = o.unoccluded_pixels > 0 ? double(vis.count) / o.unoccluded_pixels : 0.0;
    o.truncation = Truncation(pr, k);
    if (pr.has_points) {
      const Eigen::Vector3d centre_W = 0.5 * (pr.lo_W + pr.hi_W);
      o.distance_m = (centre_W - frame.X_WC.translation()).norm();
    }
  };
  for (int i = 0; i < ni; ++i) {
    if (!report_inst[i]) continue;
    const auto& inst = instances[i];
    ObjectLabel o;
    o.cls = inst.cls;
    o.instance_id = inst.instance_id;
    o.name = inst.name;
    fill(o, vis_inst[i], full_inst[i], proj_inst[i]);
    o.pose_world = PoseOf(d->xpos + 3 * inst.body_id, d->xmat + 9 * inst.body_id);
    o.pose_camera = InCamera(o.pose_world, X_CW);
    out.objects.push_back(o);

    std::sort(parts_of[i].begin(), parts_of[i].end(),
              [&](int a, int b) { return parts[a].name < parts[b].name; });
    for (int p : parts_of[i]) {
      if (vis_unit[p].count == 0 && !options_.include_hidden) continue;
      ObjectLabel q;
      q.cls = inst.cls;
      q.instance_id = inst.instance_id;
      q.name = inst.name;
      q.part = parts[p].name;
      fill(q, vis_unit[p], full_unit[p], proj_unit[p]);
      const int g0 = parts[p].geoms.front();
      q.pose_world = PoseOf(d->geom_xpos + 3 * g0, d->geom_xmat + 9 * g0);
      q.pose_camera = InCamera(q.pose_world, X_CW);
      if (parts[p].name == "head" && proj_unit[p].has_points) {
        const int b = m->geom_bodyid[g0];
        const Eigen::Vector3d f_W(d->xmat[9 * b + 0], d->xmat[9 * b + 3], d->xmat[9 * b + 6]);
        const Eigen::Vector3d centre_W = 0.5 * (proj_unit[p].lo_W + proj_unit[p].hi_W);
        q.face_yaw_deg = FaceYawDeg(X_CW.linear() * f_W, X_CW * centre_W);
      }
      out.objects.push_back(q);
    }
  }
  return out;
}

}  // namespace mjr
