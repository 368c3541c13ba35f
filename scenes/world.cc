#include "scenes/world.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/file_io.h"
#include "scenes/false_alarm.h"
#include "scenes/scenario.h"
#include "scenes/surface_textures.h"
#include "scenes/worlds_internal.h"

#ifndef MJRESCUE_SOURCE_DIR
#define MJRESCUE_SOURCE_DIR "."
#endif

namespace mjr::scenes {
namespace internal {

// ---- Templates ------------------------------------------------------------------------

WorldTemplate LoadWorldTemplate(const std::filesystem::path& file) {
  std::string why;
  const std::optional<std::string> text = TryReadFile(file, &why);
  if (!text) throw WorldError(file.string() + ": cannot read world template (" + why + ")");
  const YamlReader r = YamlReader::Throwing<WorldError>(file.string());
  const YAML::Node root = r.Parse(*text);
  r.CheckMap(
      root,
      {"name", "split", "description", "layout", "variants", "size_m", "lighting", "time_of_day_h",
       "floor", "walls", "victims", "chairs", "plants", "clutter", "clutter_kinds", "postures"},
      {"name", "split", "description", "layout", "variants", "size_m", "lighting", "floor", "walls",
       "victims", "chairs", "plants", "clutter", "clutter_kinds"},
      "world template");
  WorldTemplate t;
  t.file = file.string();
  t.name = r.String(root["name"]);
  if (t.name != file.stem().string())
    r.Fail(root["name"], "name must match the file name '" + file.stem().string() + "'");
  t.split = r.String(root["split"]);
  if (t.split != "train" && t.split != "test")
    r.Fail(root["split"], "split must be 'train' or 'test'");
  t.description = r.String(root["description"]);
  t.layout = r.String(root["layout"]);
  if (!Layouts().count(t.layout)) r.Fail(root["layout"], "unknown layout");
  t.variants = r.Strings(root["variants"]);
  const YAML::Node size = root["size_m"];
  r.CheckMap(size, {"x", "y", "z"}, {"x", "y", "z"}, "size_m");
  auto range = [&](const YAML::Node& n, double lo, double hi) {
    auto [a, b] = r.Range(n);
    if (a < lo || b > hi) r.Fail(n, "range must lie in [" + Num(lo) + ", " + Num(hi) + "]");
    return Range{a, b};
  };
  auto irange = [&](const YAML::Node& n) {
    auto [a, b] = r.Range(n);
    if (a < 0 || b > 200 || a != std::floor(a) || b != std::floor(b))
      r.Fail(n, "count range must be integers in [0, 200]");
    return IntRange{static_cast<int>(a), static_cast<int>(b)};
  };
  t.size_x = range(size["x"], 6, 60);
  t.size_y = range(size["y"], 6, 60);
  t.height = range(size["z"], 2.2, 15);
  t.lighting = r.Strings(root["lighting"]);
  for (size_t i = 0; i < t.lighting.size(); ++i) {
    const auto& l = t.lighting[i];
    if (l != "sun" && l != "lamps" && l != "emergency")
      r.Fail(root["lighting"][i], "lighting must be sun, lamps or emergency");
  }
  if (root["time_of_day_h"]) t.time_of_day_h = range(root["time_of_day_h"], 5, 19);
  t.floor = r.Strings(root["floor"]);
  t.walls = r.Strings(root["walls"]);
  const auto surfaces = SurfaceKinds();
  for (const char* key : {"floor", "walls"}) {
    const std::vector<std::string>& list = std::string(key) == "floor" ? t.floor : t.walls;
    for (size_t i = 0; i < list.size(); ++i) {
      if (std::find(surfaces.begin(), surfaces.end(), list[i]) == surfaces.end()) {
        r.Fail(root[key][i], "unknown surface kind");
      }
    }
  }
  t.victims = irange(root["victims"]);
  t.chairs = irange(root["chairs"]);
  t.plants = irange(root["plants"]);
  t.clutter = irange(root["clutter"]);
  t.clutter_kinds = r.Strings(root["clutter_kinds"]);
  const auto kinds = AssetKinds();
  for (size_t i = 0; i < t.clutter_kinds.size(); ++i) {
    if (std::find(kinds.begin(), kinds.end(), t.clutter_kinds[i]) == kinds.end()) {
      r.Fail(root["clutter_kinds"][i], "unknown asset kind");
    }
  }
  if (root["postures"]) {
    t.postures = r.Strings(root["postures"]);
    const auto postures = AssetVariants("victim");
    for (size_t i = 0; i < t.postures.size(); ++i) {
      if (std::find(postures.begin(), postures.end(), t.postures[i]) == postures.end()) {
        r.Fail(root["postures"][i], "unknown victim posture");
      }
    }
  }
  return t;
}

const std::map<std::string, LayoutFn>& Layouts() {
  static const std::map<std::string, LayoutFn> layouts = {
      {"office", LayoutOffice},       {"house", LayoutHouse},     {"hall", LayoutHall},
      {"warehouse", LayoutWarehouse}, {"carpark", LayoutCarPark}, {"street", LayoutStreet},
      {"rubble", LayoutRubble},       {"park", LayoutPark},
  };
  return layouts;
}

// ---- Site builder ---------------------------------------------------------------------

SiteBuilder::SiteBuilder(const WorldTemplate& t, uint64_t seed, const WorldOptions& options)
    : tmpl_(t),
      options_(options),
      seed_(seed),
      placer_(Aabb{}, 0.02),
      layout_rng_(Rng::Derive(seed, "world/layout")),
      object_rng_(Rng::Derive(seed, "world/objects")),
      surface_rng_(Rng::Derive(seed, "world/surfaces")),
      light_rng_(Rng::Derive(seed, "world/lights")) {
  scene_.world = t.name;
  scene_.split = t.split;
  scene_.seed = seed;
  sx_ = t.size_x.Draw(layout_rng_);
  sy_ = t.size_y.Draw(layout_rng_);
  height_ = t.height.Draw(layout_rng_);
  // Round sizes to centimetres so the XML stays tidy.
  sx_ = std::round(sx_ * 100) / 100;
  sy_ = std::round(sy_ * 100) / 100;
  height_ = std::round(height_ * 100) / 100;
  const std::string drawn_variant = layout_rng_.Pick(t.variants);
  if (options.layout) {
    if (std::find(t.variants.begin(), t.variants.end(), *options.layout) == t.variants.end()) {
      std::string list;
      for (const auto& v : t.variants) list += (list.empty() ? "" : ", ") + v;
      throw WorldError("world '" + t.name + "': unknown layout '" + *options.layout +
                       "' (known: " + list + ")");
    }
    scene_.layout = *options.layout;
  } else {
    scene_.layout = drawn_variant;
  }
  const std::string drawn_light = layout_rng_.Pick(t.lighting);
  scene_.lighting = options.lighting ? *options.lighting : drawn_light;
  const int v = t.victims.Draw(layout_rng_), c = t.chairs.Draw(layout_rng_),
            p = t.plants.Draw(layout_rng_), k = t.clutter.Draw(layout_rng_);
  victims_ = options.victims.value_or(v);
  chairs_ = options.chairs.value_or(c);
  plants_ = options.plants.value_or(p);
  clutter_ = options.clutter.value_or(k);
  Aabb site;
  site.lo = Eigen::Vector3d(-sx_ / 2, -sy_ / 2, 0);
  site.hi = Eigen::Vector3d(sx_ / 2, sy_ / 2, height_);
  scene_.site_W = site;
  placer_ = Placer(site, 0.02);
  MjcfDocument& d = scene_.doc;
  d.model_name = "mjrescue_" + t.name;
  d.fovy_deg = 45;
}

std::string SiteBuilder::Surface(const std::string& kind) {
  return MakeSurfaceMaterial(doc(), kind, surface_rng_);
}

std::string SiteBuilder::SurfaceFrom(const std::vector<std::string>& kinds) {
  return Surface(surface_rng_.Pick(kinds));
}

std::string SiteBuilder::Colour(const std::string& name, const Eigen::Vector4d& rgba,
                                double specular) {
  const std::string mat = "world_" + name;
  if (!doc().HasMaterial(mat)) {
    Material m;
    m.name = mat;
    m.rgba = rgba;
    m.specular = specular;
    m.shininess = 0.2;
    doc().materials.push_back(m);
  }
  return mat;
}

void SiteBuilder::Ground(const std::string& material, double margin_m) {
  Geom g;
  g.name = "floor";
  g.type = "plane";
  g.size = {sx_ / 2 + margin_m, sy_ / 2 + margin_m, 0.1};
  g.material = material;
  doc().worldbody.geoms.push_back(g);
}

void SiteBuilder::Patch(const std::string& name, const Aabb& xy, const std::string& material,
                        double lift_m) {
  // A finite plane (planes take shadows without acne, unlike thin boxes); no collisions.
  Geom g;
  g.name = name + "_" + std::to_string(static_count_++);
  g.type = "plane";
  const Eigen::Vector3d c = xy.centre(), s = xy.size();
  g.size = {s.x() / 2, s.y() / 2, 0.1};
  g.pos = Eigen::Vector3d(c.x(), c.y(), lift_m);
  g.material = material;
  g.contype = 0;
  g.conaffinity = 0;
  doc().worldbody.geoms.push_back(g);
}

void SiteBuilder::StaticBox(const std::string& name, const Aabb& box, const std::string& material) {
  // A textured box mesh, so that brick, tiles or concrete show on the vertical faces too
  // (MuJoCo projects 2d textures of primitive boxes along z, streaking their sides).
  Geom g = MakeSurfaceBox(doc(), material, box.size() / 2);
  g.name = name + "_" + std::to_string(static_count_++);
  g.pos = box.centre();
  doc().worldbody.geoms.push_back(g);
  placer_.AddObstacle(box);
  scene_.walls_W.push_back(box);
}

void SiteBuilder::StaticCylinder(const std::string& name, const Eigen::Vector2d& c, double r,
                                 double z0, double z1, const std::string& material) {
  Geom g;
  g.name = name + "_" + std::to_string(static_count_++);
  g.type = "cylinder";
  g.size = {r, (z1 - z0) / 2};
  g.pos = Eigen::Vector3d(c.x(), c.y(), (z0 + z1) / 2);
  g.material = material;
  doc().worldbody.geoms.push_back(g);
  Aabb box;
  box.lo = Eigen::Vector3d(c.x() - r, c.y() - r, z0);
  box.hi = Eigen::Vector3d(c.x() + r, c.y() + r, z1);
  placer_.AddObstacle(box);
  scene_.walls_W.push_back(box);
}

void SiteBuilder::AddFace(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                          const Eigen::Vector2d& n, double h) {
  if ((b - a).norm() < 0.4) return;
  faces_.push_back(WallFace{a, b, n, h});
}

namespace {

// Splits [lo, hi] along a wall into solid pieces around openings (sorted by centre).
struct Piece {
  double a, b, z0, z1;
};

std::vector<Piece> WallPieces(double lo, double hi, double h, const std::vector<Opening>& openings,
                              std::vector<bool>& kept) {
  std::vector<Piece> pieces;
  kept.assign(openings.size(), false);
  double cursor = lo;
  for (size_t i = 0; i < openings.size(); ++i) {
    const Opening& o = openings[i];
    const double a = o.centre - o.width / 2, b = o.centre + o.width / 2;
    if (a < cursor + 0.05 || b > hi - 0.05) continue;  // does not fit: no opening
    kept[i] = true;
    pieces.push_back({cursor, a, 0, h});
    if (o.bottom > 0.01) pieces.push_back({a, b, 0, o.bottom});
    if (o.top < h - 0.01) pieces.push_back({a, b, o.top, h});
    cursor = b;
  }
  pieces.push_back({cursor, hi, 0, h});
  return pieces;
}

}  // namespace

void SiteBuilder::WallX(const std::string& name, double x0, double x1, double y, double thickness,
                        double h, const std::string& material, std::vector<Opening> openings,
                        bool face_pos, bool face_neg) {
  Wall(0, name, x0, x1, y, thickness, h, material, std::move(openings), face_pos, face_neg);
}

void SiteBuilder::WallY(const std::string& name, double y0, double y1, double x, double thickness,
                        double h, const std::string& material, std::vector<Opening> openings,
                        bool face_pos, bool face_neg) {
  Wall(1, name, y0, y1, x, thickness, h, material, std::move(openings), face_pos, face_neg);
}

void SiteBuilder::Wall(int along, const std::string& name, double lo, double hi, double at,
                       double thickness, double h, const std::string& material,
                       std::vector<Opening> openings, bool face_pos, bool face_neg) {
  const int across = 1 - along;
  const double t = thickness / 2;
  // Door/window frames are thick along their own x: turn their x across the wall.
  const double filler_yaw = along == 0 ? M_PI / 2 : 0;
  std::sort(openings.begin(), openings.end(),
            [](const Opening& x, const Opening& y) { return x.centre < y.centre; });
  // Size openings with fillers to the filler's bounds.
  std::vector<std::optional<Body>> fillers(openings.size());
  for (size_t i = 0; i < openings.size(); ++i) {
    Opening& o = openings[i];
    if (o.filler_kind.empty()) continue;
    Body body = Make(o.filler_kind);
    body.Place(Eigen::Vector3d::Zero(), filler_yaw);
    const Aabb bb = body.Bounds(&doc());
    const double w = bb.size()[along] + 0.08, top = o.bottom + bb.size().z() + 0.05;
    if (top > h - 0.05 || bb.size()[across] > thickness + 0.2) continue;  // keep a plain gap
    o.width = w;
    o.top = top;
    fillers[i] = std::move(body);
  }
  std::vector<bool> kept;
  for (Piece p : WallPieces(lo, hi, h, openings, kept)) {
    if (p.b - p.a < 1e-3) continue;
    Aabb box;
    box.lo[along] = p.a;
    box.hi[along] = p.b;
    box.lo[across] = at - t;
    box.hi[across] = at + t;
    box.lo.z() = p.z0;
    box.hi.z() = p.z1;
    StaticBox(name, box, material);
    // Faces only for full-height pieces.
    if (p.z0 == 0 && p.z1 == h) {
      Eigen::Vector2d a, b, n = Eigen::Vector2d::Zero();
      a[along] = p.a;
      b[along] = p.b;
      n[across] = 1;
      a[across] = b[across] = at + t;
      if (face_pos) AddFace(a, b, n, h);
      a[across] = b[across] = at - t;
      if (face_neg) AddFace(a, b, -n, h);
    }
  }
  for (size_t i = 0; i < openings.size(); ++i) {
    if (kept[i] && openings[i].bottom <= 0.01) {
      doors_.push_back(DoorSpot{along, openings[i].centre, openings[i].width, at, thickness});
    }
  }
  // Fill the openings that were kept (WallPieces dropped the ones that do not fit).
  for (size_t i = 0; i < openings.size(); ++i) {
    if (!fillers[i] || !kept[i]) continue;
    const Opening& o = openings[i];
    Body body = std::move(*fillers[i]);
    const Aabb bb = body.Bounds(&doc());  // at the origin with filler_yaw
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    pos[along] = o.centre - bb.centre()[along];
    pos[across] = at - bb.centre()[across];
    pos.z() = o.bottom > 0 ? o.bottom + 0.025 - bb.lo.z() : -bb.lo.z();
    PlaceAt(std::move(body), o.filler_kind, pos, filler_yaw);
  }
}

void SiteBuilder::Ceiling(const std::string& material) {
  Geom g;
  g.name = "ceiling";
  g.type = "box";
  g.size = {sx_ / 2 + 0.3, sy_ / 2 + 0.3, 0.05};
  g.pos = Eigen::Vector3d(0, 0, height_ + 0.05);
  g.material = material;
  g.contype = 0;
  g.conaffinity = 0;
  doc().worldbody.geoms.push_back(g);
}

std::string SiteBuilder::NextId(const std::string& kind) {
  int& n = counters_[kind];
  for (;;) {
    const std::string id = std::to_string(++n);
    const std::string name = kind + ":" + id;
    bool taken = false;
    for (const auto& f : options_.fixed) taken = taken || (f.kind + ":" + f.id == name);
    if (!taken) return id;
  }
}

Body SiteBuilder::Make(const std::string& kind, const std::string& variant, AssetOptions options) {
  const int index = make_index_[kind]++;
  Rng rng = Rng::Derive(seed_, "world/asset/" + kind, static_cast<uint64_t>(index));
  options.variant = variant;
  return MakeAsset(doc(), kind, NextId(kind), rng, options);
}

void SiteBuilder::Record(Body body, const std::string& kind) {
  PlacedObject o;
  o.body = body.name;
  o.kind = kind;
  o.bounds_W = placer_.placed().back();
  scene_.objects.push_back(o);
  if (body.name.find(':') != std::string::npos) scene_.labelled_bodies.push_back(body.name);
  if (kind == "chair") ++chairs_placed;
  doc().worldbody.children.push_back(std::move(body));
}

bool SiteBuilder::PlaceAt(Body body, const std::string& kind, const Eigen::Vector3d& p_W,
                          double yaw_rad) {
  if (!placer_.TryPlace(body, doc(), p_W, yaw_rad)) return false;
  Record(std::move(body), kind);
  return true;
}

bool SiteBuilder::PlaceBodyIn(Body body, const std::string& kind, const Aabb& region, int attempts,
                              double yaw_lo, double yaw_hi) {
  if (!placer_.PlaceRandomly(body, doc(), region, object_rng_, attempts, yaw_lo, yaw_hi))
    return false;
  Record(std::move(body), kind);
  return true;
}

bool SiteBuilder::PlaceIn(const std::string& kind, const Aabb& region, int attempts,
                          const std::string& variant, AssetOptions options) {
  return PlaceBodyIn(Make(kind, variant, std::move(options)), kind, region, attempts);
}

bool SiteBuilder::PlaceAgainstWall(Body body, const std::string& kind, double z_m, int attempts,
                                   int face) {
  if (faces_.empty()) return false;
  const double g = placer_.gap() * 1.5;
  for (int k = 0; k < attempts; ++k) {
    const WallFace& f =
        face >= 0
            ? faces_[static_cast<size_t>(face)]
            : faces_[static_cast<size_t>(object_rng_.UniformInt(0, int64_t(faces_.size()) - 1))];
    const double t = object_rng_.Uniform();
    const Eigen::Vector2d p = f.a + t * (f.b - f.a);
    const double yaw = std::atan2(f.normal.y(), f.normal.x());
    body.Place(Eigen::Vector3d::Zero(), yaw);
    const Aabb bb = body.Bounds(&doc());
    // Hung objects (pictures, posters) need a wall at least as high as their top.
    if (z_m > 0 && f.height < z_m + bb.size().z()) continue;
    const int axis = std::abs(f.normal.x()) > 0.5 ? 0 : 1, other = 1 - axis;
    Eigen::Vector3d pos(0, 0, z_m);
    pos[axis] = f.normal[axis] > 0 ? p[axis] + g - bb.lo[axis] : p[axis] - g - bb.hi[axis];
    pos[other] = p[other] - bb.centre()[other];
    if (placer_.TryPlace(body, doc(), pos, yaw)) {
      Record(std::move(body), kind);
      return true;
    }
  }
  return false;
}

bool SiteBuilder::PlaceBeside(Body body, const std::string& kind, const Aabb& anchor,
                              const Eigen::Vector2d& dir, double extra_gap_m, bool face_anchor,
                              double jitter_m) {
  const int axis = std::abs(dir.x()) >= std::abs(dir.y()) ? 0 : 1, other = 1 - axis;
  const double s = dir[axis] >= 0 ? 1.0 : -1.0;
  const double yaw = face_anchor ? std::atan2(-s * (axis == 1), -s * (axis == 0))
                                 : object_rng_.Uniform(0, 2 * M_PI);
  body.Place(Eigen::Vector3d::Zero(), yaw);
  const Aabb bb = body.Bounds(&doc());
  const double g = placer_.gap() * 1.5 + extra_gap_m;
  Eigen::Vector3d pos(0, 0, 0);
  pos[axis] = s > 0 ? anchor.hi[axis] + g - bb.lo[axis] : anchor.lo[axis] - g - bb.hi[axis];
  pos[other] = anchor.centre()[other] - bb.centre()[other] +
               (jitter_m > 0 ? object_rng_.Uniform(-jitter_m, jitter_m) : 0);
  if (!placer_.TryPlace(body, doc(), pos, yaw)) return false;
  Record(std::move(body), kind);
  return true;
}

void SiteBuilder::Lights(const std::vector<Eigen::Vector2d>& lamp_xy) {
  MjcfDocument& d = doc();
  Rng& r = light_rng_;
  const std::string& kind = scene_.lighting;
  if (kind == "sun") {
    const double t = options_.time_of_day_h ? *options_.time_of_day_h : tmpl_.time_of_day_h.Draw(r);
    // Sun rises in the east (+x) at 6 h, is highest at noon, sets in the west at 18 h.
    const double az = M_PI * (t - 6.0) / 12.0 + r.Uniform(-0.3, 0.3);
    const double el =
        std::max(0.15, 1.15 * std::sin(M_PI * std::clamp((t - 5.5) / 13.0, 0.0, 1.0)));
    const Eigen::Vector3d to_sun(std::cos(el) * std::cos(az),
                                 std::cos(el) * std::sin(az) * 0.6 + 0.3, std::sin(el));
    const double warm = std::clamp(1.0 - el / 0.8, 0.0, 1.0);  // low sun is warmer
    Light sun;
    sun.name = "sun";
    sun.directional = true;
    sun.castshadow = true;
    sun.dir = -to_sun.normalized();
    sun.pos = to_sun.normalized() * 30.0;
    sun.diffuse =
        Eigen::Vector3d(0.85, 0.82 - 0.15 * warm, 0.75 - 0.35 * warm) * r.Uniform(0.75, 0.95);
    sun.specular = Eigen::Vector3d::Constant(0.2);
    sun.ambient = Eigen::Vector3d(0.28, 0.29, 0.32);
    d.worldbody.lights.push_back(sun);
    Light sky;
    sky.name = "sky";
    sky.directional = true;
    sky.dir = Eigen::Vector3d(-sun.dir.x(), -sun.dir.y(), -1.0).normalized();
    sky.pos = Eigen::Vector3d(0, 0, 30);
    sky.diffuse = Eigen::Vector3d(0.18, 0.2, 0.25);
    sky.specular = Eigen::Vector3d::Zero();
    d.worldbody.lights.push_back(sky);
    d.headlight_ambient = Eigen::Vector3d::Constant(0.05);
    d.headlight_diffuse = Eigen::Vector3d::Constant(0.1);
    Texture sky_tex;
    sky_tex.name = "skybox";
    sky_tex.type = "skybox";
    sky_tex.builtin = "gradient";
    sky_tex.rgb1 = Eigen::Vector3d(0.45, 0.6, 0.85);
    sky_tex.rgb2 = Eigen::Vector3d(0.9, 0.9, 0.95);
    sky_tex.width = 64;
    sky_tex.height = 64;
    d.textures.push_back(sky_tex);
    return;
  }
  const bool emergency = kind == "emergency";
  const size_t max_lamps = emergency ? 2 : 3;
  for (size_t i = 0; i < lamp_xy.size() && i < max_lamps; ++i) {
    Light l;
    l.name = "lamp_" + std::to_string(i);
    l.pos = Eigen::Vector3d(lamp_xy[i].x(), lamp_xy[i].y(), height_ - 0.1);
    l.dir = Eigen::Vector3d(r.Uniform(-0.15, 0.15), r.Uniform(-0.15, 0.15), -1).normalized();
    l.castshadow = i < 2;
    l.cutoff_deg = 75;
    if (emergency) {
      // Dim, coloured emergency lights: amber or red.
      const bool red = r.Bernoulli(0.4);
      l.diffuse = red ? Eigen::Vector3d(0.9, 0.25, 0.15) : Eigen::Vector3d(0.95, 0.6, 0.25);
      l.diffuse *= r.Uniform(0.6, 0.9);
      l.specular = Eigen::Vector3d::Constant(0.1);
      l.attenuation = Eigen::Vector3d(0.4, 0.12, 0.01);
      l.ambient = Eigen::Vector3d(0.04, 0.03, 0.02);
    } else {
      const double w = r.Uniform(0.85, 1.0);
      l.diffuse = Eigen::Vector3d(w, w * r.Uniform(0.92, 1.0), w * r.Uniform(0.8, 1.0)) * 0.75;
      l.specular = Eigen::Vector3d::Constant(0.2);
      l.attenuation = Eigen::Vector3d(1, 0.02, 0.0);
      l.ambient = Eigen::Vector3d::Constant(0.08);
    }
    d.worldbody.lights.push_back(l);
  }
  d.headlight_ambient = Eigen::Vector3d::Constant(emergency ? 0.08 : 0.2);
  d.headlight_diffuse = Eigen::Vector3d::Constant(emergency ? 0.15 : 0.3);
}

void SiteBuilder::PlaceFixedObjects() {
  Aabb site = scene_.site_W;
  for (size_t i = 0; i < options_.fixed.size(); ++i) {
    const FixedObject& f = options_.fixed[i];
    Rng rng = Rng::Derive(seed_, "world/fixed", i);
    AssetOptions ao;
    ao.variant = f.variant;
    ao.head_yaw_deg = f.head_yaw_deg;
    ao.head_pitch_deg = f.head_pitch_deg;
    ao.params = f.params;
    Body body;
    if (f.kind == "false_alarm") {
      // An invisible volume: placed as given, overlapping whatever it overlaps, and kept out
      // of the placer's bookkeeping and the labelled bodies.
      try {
        body = MakeFalseAlarm(f.id, ao);
      } catch (const std::invalid_argument& e) {
        throw WorldError((f.where.empty() ? std::string("object") : f.where) + ": " + e.what());
      }
      body.Place(f.p_W, f.yaw_deg * M_PI / 180.0);
      PlacedObject o;
      o.body = body.name;
      o.kind = f.kind;
      o.bounds_W = body.Bounds(&doc());
      scene_.objects.push_back(o);
      doc().worldbody.children.push_back(std::move(body));
      continue;
    }
    try {
      body = MakeAsset(doc(), f.kind, f.id, rng, ao);
    } catch (const std::invalid_argument& e) {
      throw WorldError((f.where.empty() ? std::string("object") : f.where) + ": " + e.what());
    }
    const bool fits = placer_.ForcePlace(body, doc(), f.p_W, f.yaw_deg * M_PI / 180.0);
    if (!fits) {
      throw WorldError(
          (f.where.empty() ? std::string("object") : f.where) + ": object '" + f.kind + ":" + f.id +
          "' at (" + Num(f.p_W.x()) + ", " + Num(f.p_W.y()) + ", " + Num(f.p_W.z()) +
          ") intersects a wall or another object, or leaves the site [" + Num(site.lo.x()) + ", " +
          Num(site.hi.x()) + "] x [" + Num(site.lo.y()) + ", " + Num(site.hi.y()) + "]");
    }
    Record(std::move(body), f.kind);
  }
}

void SiteBuilder::ScatterVictims(int count, const Aabb& region) {
  for (int i = 0; i < count; ++i) {
    AssetOptions ao;
    ao.head_yaw_deg = object_rng_.Uniform(-60, 60);
    ao.head_pitch_deg = object_rng_.Uniform(-20, 20);
    const std::string posture = tmpl_.postures.empty() ? "" : object_rng_.Pick(tmpl_.postures);
    PlaceBodyIn(Make("victim", posture, ao), "victim", region, 80);
  }
}

bool SiteBuilder::PlaceByDoor(Body& body, const std::string& kind, int attempts) {
  if (doors_.empty()) return false;
  const double g = placer_.gap() * 1.5;
  for (int k = 0; k < attempts; ++k) {
    const DoorSpot& d =
        doors_[static_cast<size_t>(object_rng_.UniformInt(0, int64_t(doors_.size()) - 1))];
    const int along = d.along, across = 1 - along;
    const double side = object_rng_.Bernoulli(0.5) ? 1 : -1;   // which side of the doorway
    const double front = object_rng_.Bernoulli(0.5) ? 1 : -1;  // which face of the wall
    Eigen::Vector2d n = Eigen::Vector2d::Zero();
    n[across] = front;
    const double yaw = std::atan2(n.y(), n.x());
    body.Place(Eigen::Vector3d::Zero(), yaw);
    const Aabb bb = body.Bounds(&doc());
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    pos[along] = side > 0 ? d.centre + d.width / 2 + 0.1 - bb.lo[along]
                          : d.centre - d.width / 2 - 0.1 - bb.hi[along];
    pos[across] = front > 0 ? d.at + d.thickness / 2 + g - bb.lo[across]
                            : d.at - d.thickness / 2 - g - bb.hi[across];
    if (placer_.TryPlace(body, doc(), pos, yaw)) {
      Record(std::move(body), kind);
      return true;
    }
  }
  return false;
}

void SiteBuilder::PlantsByWalls(int count) {
  for (int i = 0; i < count; ++i) {
    Body plant = Make("plant");
    if (i % 2 == 0 && PlaceByDoor(plant, "plant", 12)) continue;
    if (!PlaceAgainstWall(plant, "plant", 0, 30))
      PlaceBodyIn(std::move(plant), "plant", Region(0.5), 30);
  }
}

void SiteBuilder::ScatterClutter(int count, const Aabb& region) {
  for (int i = 0; i < count; ++i) {
    const std::string& kind = object_rng_.Pick(tmpl_.clutter_kinds);
    if (kind == "picture" || kind == "poster") {
      if (faces_.empty()) continue;
      PlaceAgainstWall(Make(kind), kind, object_rng_.Uniform(0.9, 1.4), 20);
    } else if (kind == "shelf") {
      Body b = Make(kind);
      if (!PlaceAgainstWall(b, kind, 0, 20)) PlaceBodyIn(std::move(b), kind, region, 20);
    } else if (kind == "door" || kind == "window") {
      continue;  // only in wall openings
    } else {
      PlaceIn(kind, region, 30);
    }
  }
}

void SiteBuilder::ScatterChairs(int count, const Aabb& region) {
  for (int i = 0; i < count; ++i) PlaceIn("chair", region, 40);
}

Aabb SiteBuilder::Region(double margin_m) const {
  return Box(-sx_ / 2 + margin_m, sx_ / 2 - margin_m, -sy_ / 2 + margin_m, sy_ / 2 - margin_m);
}

Aabb SiteBuilder::Box(double x0, double x1, double y0, double y1) const {
  Aabb b;
  b.lo = Eigen::Vector3d(std::min(x0, x1), std::min(y0, y1), 0);
  b.hi = Eigen::Vector3d(std::max(x0, x1), std::max(y0, y1), height_);
  return b;
}

BuiltScene SiteBuilder::Finish() {
  std::vector<Aabb> boxes = scene_.walls_W;
  for (const auto& o : scene_.objects) boxes.push_back(o.bounds_W);
  scene_.floor = RasteriseFloor(scene_.site_W, boxes, 0.1);
  MjcfDocument& d = doc();
  const double diag = std::hypot(sx_, sy_);
  d.extent = std::round(diag * 50) / 100;  // half the diagonal, centimetres
  d.znear = 0.05 / *d.extent;
  d.zfar = (2.5 * std::max(sx_, sy_) + 40.0) / *d.extent;
  return std::move(scene_);
}

}  // namespace internal

// ---- Public API ---------------------------------------------------------------------------

bool FloorPlan::Occupied(int i, int j) const {
  if (i < 0 || j < 0 || i >= nx || j >= ny) return true;
  return occupied[static_cast<size_t>(j) * nx + i] != 0;
}

bool FloorPlan::IsFree(double x, double y, double clearance_m) const {
  if (nx <= 0 || ny <= 0) return false;
  const double r = std::max(0.0, clearance_m);
  if (x - r < x0 || y - r < y0 || x + r > x0 + nx * cell_m || y + r > y0 + ny * cell_m)
    return false;
  const int i0 = static_cast<int>(std::floor((x - r - x0) / cell_m)),
            i1 = static_cast<int>(std::floor((x + r - x0) / cell_m));
  const int j0 = static_cast<int>(std::floor((y - r - y0) / cell_m)),
            j1 = static_cast<int>(std::floor((y + r - y0) / cell_m));
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      // Nearest point of the cell to (x, y) must be farther than r for the cell to not matter.
      const double cx = std::clamp(x, x0 + i * cell_m, x0 + (i + 1) * cell_m);
      const double cy = std::clamp(y, y0 + j * cell_m, y0 + (j + 1) * cell_m);
      if (std::hypot(cx - x, cy - y) > r && r > 0) continue;
      if (Occupied(std::min(i, nx - 1), std::min(j, ny - 1))) return false;
    }
  }
  return true;
}

double FloorPlan::FreeFraction() const {
  if (occupied.empty()) return 0;
  size_t free = 0;
  for (uint8_t v : occupied) free += v == 0;
  return static_cast<double>(free) / occupied.size();
}

void WorldOptions::Validate() const {
  auto count = [](const char* what, const std::optional<int>& v) {
    if (v && (*v < 0 || *v > 200))
      throw WorldError(std::string(what) + " " + std::to_string(*v) + " must be in [0, 200]");
  };
  count("victims", victims);
  count("chairs", chairs);
  count("plants", plants);
  count("clutter", clutter);
  if (lighting && *lighting != "sun" && *lighting != "lamps" && *lighting != "emergency") {
    throw WorldError("lighting '" + *lighting + "' must be sun, lamps or emergency");
  }
  if (time_of_day_h && !(*time_of_day_h >= 5 && *time_of_day_h <= 19)) {
    throw WorldError("time_of_day_h " + Num(*time_of_day_h) + " must be in [5, 19]");
  }
}

std::filesystem::path WorldsDir() {
  if (const char* env = std::getenv("MJRESCUE_WORLDS_DIR"); env && *env) return env;
  return std::filesystem::path(MJRESCUE_SOURCE_DIR) / "scenes" / "worlds";
}

std::vector<WorldInfo> ListWorlds() {
  const auto dir = WorldsDir();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw WorldError(dir.string() + ": world template folder not found");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<WorldInfo> out;
  for (const auto& f : files) {
    const internal::WorldTemplate t = internal::LoadWorldTemplate(f);
    out.push_back({t.name, t.split, t.description});
  }
  return out;
}

BuiltScene BuildWorld(const std::string& name, uint64_t seed, const WorldOptions& options) {
  options.Validate();
  const auto file = WorldsDir() / (name + ".yaml");
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
  std::error_code ec;
  if (!plain || !std::filesystem::is_regular_file(file, ec)) {
    std::string list;
    for (const auto& w : ListWorlds()) list += (list.empty() ? "" : ", ") + w.name;
    throw WorldError("unknown world '" + name + "' (known: " + list + ")");
  }
  const internal::WorldTemplate t = internal::LoadWorldTemplate(file);
  internal::SiteBuilder b(t, seed, options);
  internal::Layouts().at(t.layout)(b);
  return b.Finish();
}

}  // namespace mjr::scenes
