// Outdoor layouts: street with parked cars, collapsed building / rubble field, park or
// disaster site.

#include <algorithm>
#include <cmath>

#include "scenes/worlds_internal.h"

namespace mjr::scenes::internal {
namespace {

// Victims lying or sitting beside randomly chosen cars, partly hidden by them.
int VictimsBehindCars(SiteBuilder& b, const std::vector<Aabb>& cars, int count) {
  int placed = 0;
  for (int i = 0; i < count && !cars.empty(); ++i) {
    const Aabb& car =
        cars[static_cast<size_t>(b.object_rng().UniformInt(0, int64_t(cars.size()) - 1))];
    // Beside the long side facing away from the road centre, or at either end.
    const double sgn = car.centre().y() >= 0 ? 1 : -1;
    const Eigen::Vector2d dirs[3] = {{0, sgn}, {1, 0}, {-1, 0}};
    const Eigen::Vector2d dir = dirs[b.object_rng().UniformInt(0, 2)];
    AssetOptions ao;
    ao.head_yaw_deg = b.object_rng().Uniform(-50, 50);
    const std::string posture = b.object_rng().Pick(
        std::vector<std::string>{"lying_back", "lying_side", "sitting", "lying_front"});
    placed += b.PlaceBeside(b.Make("victim", posture, ao), "victim", car, dir, 0.02, false, 0.8);
  }
  return placed;
}

}  // namespace

void LayoutStreet(SiteBuilder& b) {
  const double hx = b.sx() / 2, hy = b.sy() / 2;
  Rng& r = b.layout_rng();
  b.Ground(b.Surface("asphalt"), 6.0);
  const double road = r.Uniform(3.0, 3.8);  // half width of the carriageway
  const double facade_h = r.Uniform(6, 9);
  const std::string pave = b.Surface("concrete");
  b.Patch("pavement", b.Box(-hx - 6, hx + 6, road, hy), pave, 0.003);
  b.Patch("pavement", b.Box(-hx - 6, hx + 6, -hy, -road), pave, 0.003);
  b.Patch("marking", b.Box(-hx - 6, hx + 6, -0.06, 0.06), b.Colour("marking", {0.9, 0.9, 0.85, 1}),
          0.002);
  // Facades on both sides with doors and windows; "crossing" leaves a side street gap.
  const bool crossing = b.variant() == "crossing";
  const double gap_c = r.Uniform(-hx / 3, hx / 3), gap_w = 7.0;
  for (double s : {-1.0, 1.0}) {
    const std::string mat = b.SurfaceFrom(b.tmpl().walls);
    std::vector<std::pair<double, double>> spans;
    if (crossing) {
      spans = {{-hx - 6, gap_c - gap_w / 2}, {gap_c + gap_w / 2, hx + 6}};
    } else {
      spans = {{-hx - 6, hx + 6}};
    }
    for (auto [x0, x1] : spans) {
      std::vector<Opening> openings;
      for (double x = x0 + r.Uniform(1.5, 3); x < x1 - 1.5; x += r.Uniform(2.5, 4.0)) {
        if (x < -hx + 0.8 || x > hx - 0.8) continue;
        Opening o;
        o.centre = x;
        if (r.Bernoulli(0.35)) {
          o.filler_kind = "door";
          o.bottom = 0;
        } else {
          o.filler_kind = "window";
          o.bottom = r.Uniform(0.8, 1.1);
        }
        openings.push_back(o);
      }
      b.WallX("facade", x0, x1, s * (hy + 0.15), 0.3, facade_h, mat, openings, s<0, s> 0);
    }
  }
  b.PlaceFixedObjects();
  // Parked cars along both kerbs.
  std::vector<Aabb> cars;
  for (double s : {-1.0, 1.0}) {
    for (double x = -hx + r.Uniform(1, 3); x < hx - 2.5; x += r.Uniform(4.8, 7.5)) {
      if (!r.Bernoulli(0.75)) continue;
      const double yaw = (s > 0 ? M_PI : 0) + r.Uniform(-0.06, 0.06);
      if (b.PlaceAt(b.Make("car"), "car", Eigen::Vector3d(x, s * (road - 1.1), 0), yaw))
        cars.push_back(b.last_bounds());
    }
  }
  // A car crashed across the road now and then.
  if (r.Bernoulli(0.4)) {
    if (b.PlaceIn("car", b.Box(-hx + 3, hx - 3, -road + 1.5, road - 1.5), 20))
      cars.push_back(b.last_bounds());
  }
  const Aabb north = b.Box(-hx + 0.3, hx - 0.3, road + 0.1, hy - 0.1),
             south = b.Box(-hx + 0.3, hx - 0.3, -hy + 0.1, -road - 0.1);
  // Cafe tables with plastic chairs on the pavement.
  int chairs_left = b.chairs();
  for (int t = 0; t < 3 && chairs_left > 0; ++t) {
    const Aabb& side = r.Bernoulli(0.5) ? north : south;
    if (!b.PlaceIn("table", side, 20)) continue;
    const Aabb table = b.last_bounds();
    for (double d : {1.0, -1.0}) {
      if (chairs_left <= 0) break;
      chairs_left -= b.PlaceBeside(b.Make("chair", r.Bernoulli(0.5) ? "plastic" : "folding"),
                                   "chair", table, {d, 0}, 0.05, true, 0.1);
    }
  }
  b.ScatterChairs(chairs_left, r.Bernoulli(0.5) ? north : south);
  // Plants by the facades (doors and walls), signs at the kerb.
  b.PlantsByWalls(b.plants());
  for (int i = 0; i < 2; ++i) b.PlaceIn("round_sign", r.Bernoulli(0.5) ? north : south, 20);
  const int behind = std::max(1, b.victims() / 2);
  const int hidden = VictimsBehindCars(b, cars, behind);
  b.ScatterClutter(b.clutter(), b.Region(0.3));
  b.ScatterVictims(b.victims() - hidden, b.Region(0.3));
  b.Lights({});
}

void LayoutRubble(SiteBuilder& b) {
  const double hx = b.sx() / 2, hy = b.sy() / 2;
  Rng& r = b.layout_rng();
  b.Ground(b.SurfaceFrom(b.tmpl().floor), 5.0);
  const std::string wall = b.SurfaceFrom(b.tmpl().walls);
  const std::string slab = b.Colour("slab", {0.55, 0.54, 0.5, 1});
  if (b.variant() == "collapsed_building") {
    // The stumps of a building's walls on a grid of rooms: broken pieces of varied height.
    const double cell = r.Uniform(4.5, 6.0);
    auto broken_wall = [&](int along, double lo, double hi, double at) {
      for (double a = lo; a < hi - 0.6;) {
        const double len = std::min(hi - a, r.Uniform(0.8, 3.5));
        if (r.Bernoulli(0.7)) {
          Aabb box;
          box.lo[along] = a;
          box.hi[along] = a + len;
          box.lo[1 - along] = at - 0.12;
          box.hi[1 - along] = at + 0.12;
          box.lo.z() = 0;
          box.hi.z() = r.Uniform(0.4, 2.6);
          b.StaticBox("ruin", box, wall);
        }
        a += len + r.Uniform(0.6, 1.6);
      }
    };
    for (double y = -hy + cell; y < hy - 1; y += cell) broken_wall(0, -hx + 0.5, hx - 0.5, y);
    for (double x = -hx + cell; x < hx - 1; x += cell) broken_wall(1, -hy + 0.5, hy - 0.5, x);
    // Fallen floor slabs lying flat.
    for (int i = 0; i < 4; ++i) {
      const double x = r.Uniform(-hx + 2, hx - 2), y = r.Uniform(-hy + 2, hy - 2);
      Aabb s;
      s.lo = Eigen::Vector3d(x - r.Uniform(0.8, 1.6), y - r.Uniform(0.6, 1.2), 0);
      s.hi = Eigen::Vector3d(s.lo.x() + r.Uniform(1.6, 3.2), s.lo.y() + r.Uniform(1.2, 2.4),
                             r.Uniform(0.15, 0.35));
      Placer probe = b.placer();
      if (probe.Fits(s)) b.StaticBox("slab", s, slab);
    }
  }
  b.PlaceFixedObjects();
  // Victims first (buried ones lie under their own rubble), then rubble piles and debris.
  b.ScatterVictims(b.victims(), b.Region(0.4));
  for (int i = 0; i < 8; ++i) b.PlaceIn("rubble", b.Region(0.5), 20);
  b.ScatterChairs(b.chairs(), b.Region(0.4));
  b.PlantsByWalls(b.plants());
  b.ScatterClutter(b.clutter(), b.Region(0.3));
  b.Lights({{-hx / 2, -hy / 2}, {hx / 2, hy / 2}});
}

void LayoutPark(SiteBuilder& b) {
  const double hx = b.sx() / 2, hy = b.sy() / 2;
  Rng& r = b.layout_rng();
  b.Ground(b.Surface("grass"), 8.0);
  const std::string gravel = b.Surface("gravel");
  // Paths crossing the park.
  const double px = r.Uniform(-hx / 3, hx / 3), py = r.Uniform(-hy / 3, hy / 3);
  b.Patch("path", b.Box(-hx - 8, hx + 8, py - 1.0, py + 1.0), gravel, 0.003);
  b.Patch("path", b.Box(px - 1.0, px + 1.0, -hy - 8, hy + 8), gravel, 0.004);
  const std::string stone = b.Colour("stone", {0.6, 0.58, 0.55, 1});
  // Low walls round a square, benches of stone.
  const double wx = r.Uniform(-hx + 5, hx - 8), wy = r.Uniform(-hy + 5, hy - 8);
  const double ww = r.Uniform(4, 6);
  b.WallX("low_wall", wx, wx + ww, wy, 0.3, r.Uniform(0.5, 0.9), stone, {}, true, true);
  b.WallY("low_wall", wy + 0.3, wy + ww, wx - 0.15, 0.3, r.Uniform(0.5, 0.9), stone, {}, true,
          true);
  b.PlaceFixedObjects();
  // Trees: large plants away from the paths.
  const int trees = static_cast<int>(r.UniformInt(5, 9));
  for (int i = 0; i < trees; ++i) {
    AssetOptions ao;
    ao.params["height_m"] = r.Uniform(1.6, 2.2);
    b.PlaceIn("plant", b.Region(0.5), 20, "", ao);
  }
  std::vector<Aabb> cars;
  if (b.variant() == "disaster_site") {
    // Wrecked cars, rubble and debris strewn about.
    for (int i = 0; i < 3; ++i) {
      if (b.PlaceIn("car", b.Region(1.0), 20)) cars.push_back(b.last_bounds());
    }
    for (int i = 0; i < 8; ++i)
      b.PlaceIn(r.Bernoulli(0.5) ? "rubble" : "debris", b.Region(0.5), 20);
  }
  // Picnic tables with chairs.
  int chairs_left = b.chairs();
  for (int t = 0; t < 2 && chairs_left > 0; ++t) {
    if (!b.PlaceIn("table", b.Region(2.0), 20)) continue;
    const Aabb table = b.last_bounds();
    for (double d : {1.0, -1.0}) {
      if (chairs_left <= 0) break;
      chairs_left -= b.PlaceBeside(b.Make("chair", r.Bernoulli(0.5) ? "folding" : "plastic"),
                                   "chair", table, {d, 0}, 0.05, true, 0.1);
    }
  }
  b.ScatterChairs(chairs_left, b.Region(0.5));
  b.PlantsByWalls(b.plants());
  const int hidden = VictimsBehindCars(b, cars, b.victims() / 3);
  b.ScatterClutter(b.clutter(), b.Region(0.3));
  b.ScatterVictims(b.victims() - hidden, b.Region(0.3));
  b.Lights({});
}

}  // namespace mjr::scenes::internal
