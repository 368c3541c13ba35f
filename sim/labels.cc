#include "sim/labels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "common/check.h"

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
  double z1 = 0;  // farthest camera-frame depth of the sampled surface, metres
};

void ProjectGeoms(const mjModel* m, const mjData* d, const LabelIndex& index,
                  const std::vector<int>& geoms, const Eigen::Isometry3d& X_CW,
                  const CameraIntrinsics& k, Projected* out) {
  for (int g : geoms) {
    const Eigen::Vector3d p_WG(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                               d->geom_xpos[3 * g + 2]);
    Eigen::Matrix3d R_WG;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_WG(r, c) = d->geom_xmat[9 * g + 3 * r + c];
    for (const Eigen::Vector3d& p_G : index.geom_points(g)) {
      const Eigen::Vector3d p_W = p_WG + R_WG * p_G;
      out->has_points = true;
      out->lo_W = out->lo_W.cwiseMin(p_W);
      out->hi_W = out->hi_W.cwiseMax(p_W);
      const Eigen::Vector3d p_C = X_CW * p_W;
      out->z1 = std::max(out->z1, p_C.z());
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
bool ClippedPixelBounds(const Projected& p, const CameraIntrinsics& k, int margin, int* x0, int* y0,
                        int* x1, int* y1) {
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

// A geom's local bounding box seen from the camera: for ray tests and screen bounds.
struct GeomInCamera {
  Eigen::Matrix3d R_GC;                           // camera to geom frame rotation
  Eigen::Vector3d o_G = Eigen::Vector3d::Zero();  // camera centre in the geom frame
  Eigen::Vector3d lo, hi;                         // box in the geom frame, grown slightly
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;           // pixel bounds of the box (clipped)
  bool in_front = true;                           // every box corner beyond the near plane

  // Depth (camera z) at which the ray p = t * ray (ray.z() == 1) leaves the box, or
  // -infinity when it misses.
  double RayExitDepth(const Eigen::Vector3d& ray) const {
    const Eigen::Vector3d dir = R_GC * ray;
    double t0 = -1e300, t1 = 1e300;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(dir[a]) < 1e-15) {
        if (o_G[a] < lo[a] || o_G[a] > hi[a]) return -1e300;
        continue;
      }
      double ta = (lo[a] - o_G[a]) / dir[a], tb = (hi[a] - o_G[a]) / dir[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t0 <= t1 ? t1 : -1e300;
  }
};

GeomInCamera MakeGeomInCamera(const mjData* d, int g,
                              const std::pair<Eigen::Vector3d, Eigen::Vector3d>& box,
                              const Eigen::Isometry3d& X_CW, const CameraIntrinsics& k) {
  GeomInCamera out;
  Eigen::Matrix3d R_WG;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_WG(r, c) = d->geom_xmat[9 * g + 3 * r + c];
  const Eigen::Vector3d p_WG(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  const Eigen::Matrix3d R_CG = X_CW.linear() * R_WG;
  const Eigen::Vector3d p_CG = X_CW * p_WG;
  out.R_GC = R_CG.transpose();
  out.o_G = -(out.R_GC * p_CG);
  if ((box.first.array() > box.second.array()).any()) {  // no points (infinite plane)
    out.lo = box.first, out.hi = box.second;
    return out;
  }
  // Grow the box by 1/256 of a pixel at its far side: the rasteriser snaps vertices to
  // sub-pixel positions, so a drawn shape may reach that far beyond the exact one. (Rendered
  // primitives are otherwise inside their exact shape: MuJoCo's tessellations are inscribed.)
  double z_far = 0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c_G((i & 1) ? box.second.x() : box.first.x(),
                              (i & 2) ? box.second.y() : box.first.y(),
                              (i & 4) ? box.second.z() : box.first.z());
    z_far = std::max(z_far, (p_CG + R_CG * c_G).z());
  }
  const double eps = z_far / (256.0 * k.fy) + 1e-6;
  out.lo = box.first - Eigen::Vector3d::Constant(eps);
  out.hi = box.second + Eigen::Vector3d::Constant(eps);
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c_G((i & 1) ? out.hi.x() : out.lo.x(), (i & 2) ? out.hi.y() : out.lo.y(),
                              (i & 4) ? out.hi.z() : out.lo.z());
    const Eigen::Vector3d c_C = p_CG + R_CG * c_G;
    if (c_C.z() <= k.near_m) {
      out.in_front = false;
      continue;
    }
    const Eigen::Vector2d uv = k.Project(c_C);
    u0 = std::min(u0, uv.x()), v0 = std::min(v0, uv.y());
    u1 = std::max(u1, uv.x()), v1 = std::max(v1, uv.y());
  }
  if (!out.in_front) {
    out.x0 = 0, out.y0 = 0, out.x1 = k.width - 1, out.y1 = k.height - 1;
  } else {
    out.x0 = std::max(0, static_cast<int>(std::floor(u0)) - 1);
    out.y0 = std::max(0, static_cast<int>(std::floor(v0)) - 1);
    out.x1 = std::min(k.width - 1, static_cast<int>(std::floor(u1)) + 1);
    out.y1 = std::min(k.height - 1, static_cast<int>(std::floor(v1)) + 1);
  }
  return out;
}

// True when occluder `o` cannot hide any part of the item whose box corners (camera frame)
// are `corners`: one face plane of o's box (or o's plane) has the camera and every corner
// on its outer side, so a ray from the camera that reaches o never comes back out to the
// item. Corners may lie up to `tol` inside the plane (resting contact).
bool Separated(const GeomInCamera& o, bool is_plane, const std::vector<Eigen::Vector3d>& corners,
               double tol) {
  for (int a = 0; a < 3; ++a) {
    for (int side : {+1, -1}) {
      if (is_plane && !(a == 2 && side == +1)) continue;
      const double face = side > 0 ? (is_plane ? 0.0 : o.hi[a]) : o.lo[a];
      if ((o.o_G[a] - face) * side <= 0) continue;  // camera not outside this face
      bool all_out = true;
      for (const Eigen::Vector3d& p_C : corners) {
        const Eigen::Vector3d p_G = o.R_GC * p_C + o.o_G;
        if ((p_G[a] - face) * side < -tol) {
          all_out = false;
          break;
        }
      }
      if (all_out) return true;
    }
  }
  return false;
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
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    for (const auto& p : idx.geom_points_[g]) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    idx.geom_box_.emplace_back(lo, hi);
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
    : model_(m), options_(options), index_(LabelIndex::Build(m, options.label_top_level_bodies)) {
  for (const auto& inst : index_.instances()) {
    item_wanted_.push_back(!options_.wanted || options_.wanted(inst.cls, nullptr));
  }
  for (const auto& p : index_.parts()) {
    item_wanted_.push_back(!options_.wanted ||
                           options_.wanted(index_.instances()[p.instance].cls, &p.name));
  }
}

Labeller::IdRegion Labeller::RegionForIds(const mjData* d, const Frame& frame) const {
  const CameraIntrinsics& k = frame.intrinsics;
  const cv::Rect image(0, 0, k.width, k.height);
  const Eigen::Isometry3d X_CW = frame.X_WC.inverse();
  const int ni = static_cast<int>(index_.instances().size());
  IdRegion out;
  bool whole = false;
  for (size_t it = 0; it < item_wanted_.size(); ++it) {
    if (!item_wanted_[it]) continue;
    const auto& geoms =
        static_cast<int>(it) < ni ? index_.instances()[it].geoms : index_.parts()[it - ni].geoms;
    for (int g : geoms) {
      const auto& box = index_.geom_box(g);
      if ((box.first.array() > box.second.array()).any()) return {image, HUGE_VAL};  // unbounded
      // Corners behind the camera: all of them, the geom cannot show; some, it may
      // cover anything.
      Eigen::Matrix3d R_WG;
      for (int i = 0; i < 9; ++i) R_WG(i / 3, i % 3) = d->geom_xmat[9 * g + i];
      const Eigen::Vector3d p_WG(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                                 d->geom_xpos[3 * g + 2]);
      int in_front = 0;
      double z_max = 0;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c_G((i & 1) ? box.second.x() : box.first.x(),
                                  (i & 2) ? box.second.y() : box.first.y(),
                                  (i & 4) ? box.second.z() : box.first.z());
        const double z = (X_CW * (p_WG + R_WG * c_G)).z();
        in_front += z > k.near_m;
        z_max = std::max(z_max, z);
      }
      if (in_front == 0) continue;
      // The occlusion proof's conservative pixel bounds (grown box, one pixel margin).
      const GeomInCamera gc = MakeGeomInCamera(d, g, box, X_CW, k);
      if (in_front == 8 && (gc.x0 > gc.x1 || gc.y0 > gc.y1)) continue;  // off the image
      whole = whole || in_front < 8;  // crosses the camera plane: may cover anything
      const cv::Rect r =
          in_front < 8 ? image : cv::Rect(gc.x0, gc.y0, gc.x1 - gc.x0 + 1, gc.y1 - gc.y0 + 1);
      out.roi = out.roi.empty() ? r : (out.roi | r);
      // A margin for the renderer's float arithmetic.
      out.max_depth_m = std::max(out.max_depth_m, z_max * (1 + 1e-4) + 1e-3);
    }
  }
  out.roi &= image;
  if (whole) out.roi = image;
  return out;
}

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

  // Items: instances 0..ni-1, then parts ni..ni+np-1.
  const int nitems = ni + np;
  auto item_geoms = [&](int it) -> const std::vector<int>& {
    return it < ni ? instances[it].geoms : parts[it - ni].geoms;
  };
  auto item_owns = [&](int it, int g) {
    return it < ni ? index_.geom_instance(g) == it : index_.geom_part(g) == it - ni;
  };
  auto item_instance = [&](int it) { return it < ni ? it : parts[it - ni].instance; };

  // Visible pixels from the occluded id image.
  std::vector<BoxAcc> vis(nitems);
  for (int y = 0; y < H; ++y) {
    const int* row = frame.geom_ids.ptr<int>(y);
    uint16_t* inst_row = out.instance_ids.ptr<uint16_t>(y);
    for (int x = 0; x < W; ++x) {
      const int g = row[x];
      if (g < 0) continue;
      const int i = index_.geom_instance(g);
      if (i < 0) continue;
      inst_row[x] = static_cast<uint16_t>(instances[i].instance_id);
      vis[i].Add(x, y);
      const int p = index_.geom_part(g);
      if (p >= 0) vis[ni + p].Add(x, y);
    }
  }

  // Projection of every item: unclipped box, world bounds, depth range.
  std::vector<Projected> proj(nitems);
  std::vector<char> report(nitems, 0);
  for (int it = 0; it < nitems; ++it) {
    report[it] = item_wanted_[it] && (vis[it].count > 0 || options_.include_hidden);
    if (it >= ni)
      report[it] = report[it] && (vis[item_instance(it)].count > 0 || options_.include_hidden);
    if (report[it]) ProjectGeoms(m, d, index_, item_geoms(it), X_CW, k, &proj[it]);
  }

  // Amodal masks. An item is unoccluded, so that its amodal mask is its visible mask, when
  // no pixel of its image region shows a surface that hides part of it: for every pixel
  // showing something else, the pixel's ray must leave the item's geoms' bounding boxes
  // before reaching that surface. Only the other items get an isolated pass, rendered over
  // their region alone.
  // The id pass's own depth, so that ids and depths agree on every pixel.
  const bool have_depth = !frame.id_depth_m.empty();
  std::vector<GeomInCamera> gcam(m->ngeom);
  std::vector<char> gcam_done(m->ngeom, 0);
  auto geom_in_camera = [&](int g) -> const GeomInCamera& {
    if (!gcam_done[g]) {
      gcam[g] = MakeGeomInCamera(d, g, index_.geom_box(g), X_CW, k);
      gcam_done[g] = 1;
    }
    return gcam[g];
  };
  struct Pending {
    int item;
    cv::Rect roi;
  };
  std::vector<Pending> pending;
  for (int it = 0; it < nitems; ++it) {
    if (!report[it]) continue;
    int x0, y0, x1, y1;
    if (!ClippedPixelBounds(proj[it], k, 3, &x0, &y0, &x1, &y1)) {
      if (vis[it].count == 0) continue;  // outside the view: no pixels at all
      x0 = 0, y0 = 0, x1 = W - 1, y1 = H - 1;
    }
    if (vis[it].count > 0) {
      x0 = std::min(x0, vis[it].x0), y0 = std::min(y0, vis[it].y0);
      x1 = std::max(x1, vis[it].x1), y1 = std::max(y1, vis[it].y1);
    }
    bool occluded = !have_depth || !proj[it].all_in_front;
    const double far_z = proj[it].z1 * 1.01 + 0.01;
    std::vector<const GeomInCamera*> boxes;
    std::vector<Eigen::Vector3d> corners;  // the item's geom boxes, camera frame
    for (int g : item_geoms(it)) {
      const GeomInCamera& gc = geom_in_camera(g);
      if (!gc.in_front) occluded = true;
      if (gc.x0 > gc.x1) continue;
      boxes.push_back(&gc);
      const Eigen::Matrix3d R_CG = gc.R_GC.transpose();
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c_G((i & 1) ? gc.hi.x() : gc.lo.x(), (i & 2) ? gc.hi.y() : gc.lo.y(),
                                  (i & 4) ? gc.hi.z() : gc.lo.z());
        corners.push_back(R_CG * (c_G - gc.o_G));
      }
    }
    // Per occluder geom: 0 unknown, 1 cannot occlude this item, 2 might.
    std::vector<std::pair<int, char>> verdicts;
    auto might_occlude = [&](int g) {
      if (g < 0) return true;  // decoration: test its pixels by ray
      for (const auto& [og, v] : verdicts) {
        if (og == g) return v == 2;
      }
      const bool plane = m->geom_type[g] == mjGEOM_PLANE;
      const GeomInCamera& oc = geom_in_camera(g);
      const bool box_ok = plane || !(oc.lo.array() > oc.hi.array()).any();
      const bool sep = box_ok && Separated(oc, plane, corners, 1e-4);
      verdicts.emplace_back(g, sep ? 1 : 2);
      return !sep;
    };
    for (int y = y0; y <= y1 && !occluded; ++y) {
      const int* ids = frame.geom_ids.ptr<int>(y);
      const float* z = have_depth ? frame.id_depth_m.ptr<float>(y) : nullptr;
      for (int x = x0; x <= x1 && !occluded; ++x) {
        if (z[x] <= 0.0f || z[x] >= far_z) continue;  // background, or behind the item
        if (ids[x] >= 0 && item_owns(it, ids[x])) continue;
        if (!might_occlude(ids[x])) continue;
        const Eigen::Vector3d ray((x + 0.5 - k.cx) / k.fx, (y + 0.5 - k.cy) / k.fy, 1.0);
        for (const GeomInCamera* gc : boxes) {
          if (x < gc->x0 || x > gc->x1 || y < gc->y0 || y > gc->y1) continue;
          if (gc->RayExitDepth(ray) > z[x] * (1 + 1e-6)) {
            occluded = true;
            break;
          }
        }
      }
    }
    if (occluded) pending.push_back({it, cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1)});
  }

  // Batch items whose regions do not overlap when their joint region costs little more
  // than the regions alone (a pass's cost grows with its area).
  std::vector<std::vector<int>> batches;  // indices into pending
  std::vector<cv::Rect> batch_roi;
  std::vector<long> batch_area;
  for (int q = 0; q < static_cast<int>(pending.size()); ++q) {
    const cv::Rect& r = pending[q].roi;
    size_t b = 0;
    for (; b < batches.size(); ++b) {
      bool clash = false;
      for (int o : batches[b]) clash |= (pending[o].roi & r).area() > 0;
      if (!clash && (batch_roi[b] | r).area() <= 1.5 * (batch_area[b] + r.area()) + 4096) break;
    }
    if (b == batches.size()) {
      batches.emplace_back();
      batch_roi.push_back(r);
      batch_area.push_back(0);
    }
    batches[b].push_back(q);
    batch_roi[b] |= r;
    batch_area[b] += r.area();
  }
  std::vector<Renderer::IsolatedPass> passes(batches.size());
  for (size_t b = 0; b < batches.size(); ++b) {
    passes[b].roi = batch_roi[b];
    for (int q : batches[b]) {
      const auto& geoms = item_geoms(pending[q].item);
      passes[b].geoms.insert(passes[b].geoms.end(), geoms.begin(), geoms.end());
    }
  }
  const std::vector<cv::Mat> isolated = renderer.RenderIsolatedGeomIds(passes);
  out.isolated_passes = static_cast<int>(passes.size());
  for (const auto& p : passes) out.isolated_pixels += p.roi.area();
  std::vector<BoxAcc> full = vis;  // unoccluded items: amodal = visible
  for (size_t b = 0; b < batches.size(); ++b) {
    const cv::Rect& proi = passes[b].roi;
    for (int q : batches[b]) {
      const int it = pending[q].item;
      const cv::Rect& r = pending[q].roi;
      full[it] = BoxAcc();
      for (int y = r.y; y < r.y + r.height; ++y) {
        const int* row = isolated[b].ptr<int>(y - proi.y);
        for (int x = r.x; x < r.x + r.width; ++x) {
          const int g = row[x - proi.x];
          if (g >= 0 && item_owns(it, g)) full[it].Add(x, y);
        }
      }
    }
  }

  // Assemble, instances by id, each followed by its parts by name.
  std::vector<std::vector<int>> parts_of(ni);
  for (int p = 0; p < np; ++p) parts_of[parts[p].instance].push_back(p);
  auto fill = [&](ObjectLabel& o, int it) {
    const BoxAcc& v = vis[it];
    const Projected& pr = proj[it];
    o.visible_pixels = v.count;
    o.unoccluded_pixels = std::max(full[it].count, v.count);
    o.bbox_visible = v.Box();
    o.bbox_full = full[it].count > 0 ? full[it].Box() : v.Box();
    o.visible_fraction = o.unoccluded_pixels > 0 ? double(v.count) / o.unoccluded_pixels : 0.0;
    o.truncation = Truncation(pr, k);
    if (pr.has_points) {
      const Eigen::Vector3d centre_W = 0.5 * (pr.lo_W + pr.hi_W);
      o.distance_m = (centre_W - frame.X_WC.translation()).norm();
    }
  };
  for (int i = 0; i < ni; ++i) {
    const auto& inst = instances[i];
    if (report[i]) {
      ObjectLabel o;
      o.cls = inst.cls;
      o.instance_id = inst.instance_id;
      o.name = inst.name;
      fill(o, i);
      o.pose_world = PoseOf(d->xpos + 3 * inst.body_id, d->xmat + 9 * inst.body_id);
      o.pose_camera = InCamera(o.pose_world, X_CW);
      out.objects.push_back(o);
    }

    std::sort(parts_of[i].begin(), parts_of[i].end(),
              [&](int a, int b) { return parts[a].name < parts[b].name; });
    for (int p : parts_of[i]) {
      const int it = ni + p;
      if (!report[it]) continue;
      ObjectLabel q;
      q.cls = inst.cls;
      q.instance_id = inst.instance_id;
      q.name = inst.name;
      q.part = parts[p].name;
      fill(q, it);
      const int g0 = parts[p].geoms.front();
      q.pose_world = PoseOf(d->geom_xpos + 3 * g0, d->geom_xmat + 9 * g0);
      q.pose_camera = InCamera(q.pose_world, X_CW);
      if (parts[p].name == "head" && proj[it].has_points) {
        const int b = m->geom_bodyid[g0];
        const Eigen::Vector3d f_W(d->xmat[9 * b + 0], d->xmat[9 * b + 3], d->xmat[9 * b + 6]);
        const Eigen::Vector3d centre_W = 0.5 * (proj[it].lo_W + proj[it].hi_W);
        q.face_yaw_deg = FaceYawDeg(X_CW.linear() * f_W, X_CW * centre_W);
      }
      out.objects.push_back(q);
    }
  }
  return out;
}

}  // namespace mjr
