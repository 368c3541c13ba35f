// Indoor layouts: office floor, house, reactor hall, warehouse, underground car park.

#include <algorithm>
#include <cmath>

#include "scenes/worlds_internal.h"

namespace mjr::scenes::internal {
namespace {

constexpr double kOuterWall = 0.2;   // outer wall thickness, metres
constexpr double kInnerWall = 0.14;  // partition thickness, metres

// Four outer walls on the site boundary, faces inwards; windows on the walls listed.
void OuterWalls(SiteBuilder& b, const std::string& mat, bool windows_north, bool windows_south,
                std::vector<Opening> south_doors = {}) {
  const double hx = b.sx() / 2, hy = b.sy() / 2, h = b.height();
  auto windows = [&](double len, bool on) {
    std::vector<Opening> o;
    if (!on) return o;
    const int n = std::max(1, static_cast<int>(len / 4.0));
    for (int i = 0; i < n; ++i) {
      Opening w;
      w.centre = -len / 2 + (i + 0.5) * len / n;
      w.bottom = 0.9;
      w.filler_kind = "window";
      o.push_back(w);
    }
    return o;
  };
  b.WallX("wall", -hx - kOuterWall / 2, hx + kOuterWall / 2, hy + kOuterWall / 2, kOuterWall, h,
          mat, windows(2 * hx, windows_north), false, true);
  std::vector<Opening> south = windows(2 * hx, windows_south);
  for (auto& d : south_doors) south.push_back(d);
  // Doors replace windows they overlap.
  std::vector<Opening> kept;
  for (const auto& o : south) {
    bool clash = false;
    for (const auto& d : south_doors)
      clash = clash || (o.filler_kind == "window" && std::abs(o.centre - d.centre) < 1.6);
    if (!clash) kept.push_back(o);
  }
  b.WallX("wall", -hx - kOuterWall / 2, hx + kOuterWall / 2, -hy - kOuterWall / 2, kOuterWall, h,
          mat, kept, true, false);
  b.WallY("wall", -hy, hy, hx + kOuterWall / 2, kOuterWall, h, mat, {}, false, true);
  b.WallY("wall", -hy, hy, -hx - kOuterWall / 2, kOuterWall, h, mat, {}, true, false);
}

Opening Door(double centre, bool filler) {
  Opening o;
  o.centre = centre;
  o.width = 1.0;
  o.top = 2.1;
  if (filler) o.filler_kind = "door";
  return o;
}

// Front direction (+x of the body) of the last placed body, x-y.
Eigen::Vector2d LastFront(SiteBuilder& b) {
  const Body& body = b.doc().worldbody.children.back();
  const Eigen::Vector3d f = body.quat * Eigen::Vector3d::UnitX();
  return Eigen::Vector2d(f.x(), f.y());
}

// A desk against a wall with a chair in front of it, facing it. Returns chairs placed.
int DeskWithChair(SiteBuilder& b, int face, int chairs_left) {
  if (!b.PlaceAgainstWall(b.Make("desk"), "desk", 0, 12, face)) return 0;
  if (chairs_left <= 0) return 0;
  const Aabb desk = b.last_bounds();
  const Eigen::Vector2d front = LastFront(b);
  const std::string design = b.object_rng().Bernoulli(0.6) ? "office" : "";
  return b.PlaceBeside(b.Make("chair", design), "chair", desk, front,
                       b.object_rng().Uniform(0.0, 0.15), true, 0.2)
             ? 1
             : 0;
}

// A table in `region` with chairs on up to four sides. Returns chairs placed.
int TableWithChairs(SiteBuilder& b, const Aabb& region, int chairs_left,
                    const std::string& design = "") {
  if (!b.PlaceIn("table", region, 30)) return 0;
  const Aabb table = b.last_bounds();
  int placed = 0;
  const Eigen::Vector2d dirs[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  const int first = static_cast<int>(b.object_rng().UniformInt(0, 3));
  for (int k = 0; k < 4 && placed < chairs_left; ++k) {
    const Eigen::Vector2d& d = dirs[(first + k) % 4];
    placed += b.PlaceBeside(b.Make("chair", design), "chair", table, d,
                            b.object_rng().Uniform(0.0, 0.2), true, 0.15);
  }
  return placed;
}

// Lamp positions spread over the site on a coarse grid, at most `n`.
std::vector<Eigen::Vector2d> LampGrid(SiteBuilder& b, int n) {
  std::vector<Eigen::Vector2d> out;
  const int cols = std::min(n, 3);
  for (int i = 0; i < cols; ++i) {
    out.emplace_back(-b.sx() / 2 + (i + 0.5) * b.sx() / cols + b.layout_rng().Uniform(-0.5, 0.5),
                     b.layout_rng().Uniform(-0.2, 0.2) * b.sy());
  }
  return out;
}

}  // namespace

void LayoutOffice(SiteBuilder& b) {
  const double hx = b.sx() / 2, hy = b.sy() / 2, h = b.height();
  Rng& r = b.layout_rng();
  b.Ground(b.SurfaceFrom(b.tmpl().floor), 1.0);
  const std::string wall = b.SurfaceFrom(b.tmpl().walls);
  const std::string partition = b.Colour("partition", {0.82, 0.8, 0.74, 1});
  b.Ceiling(b.Colour("ceiling", {0.9, 0.9, 0.88, 1}));
  OuterWalls(b, wall, true, false, {Door(r.Uniform(-hx + 2, hx - 2), true)});
  int chairs_left = b.chairs();
  if (b.variant() == "cellular") {
    // A corridor along x, rooms on both sides.
    const double cw = r.Uniform(1.8, 2.4) / 2;
    std::vector<double> splits;
    for (double x = -hx + r.Uniform(3.5, 5.5); x < hx - 3; x += r.Uniform(3.5, 5.5))
      splits.push_back(x);
    std::vector<double> edges = {-hx};
    edges.insert(edges.end(), splits.begin(), splits.end());
    edges.push_back(hx);
    std::vector<Opening> north_doors, south_doors;
    for (size_t i = 0; i + 1 < edges.size(); ++i) {
      const double c = 0.5 * (edges[i] + edges[i + 1]);
      north_doors.push_back(Door(c + r.Uniform(-0.8, 0.8), r.Bernoulli(0.6)));
      south_doors.push_back(Door(c + r.Uniform(-0.8, 0.8), r.Bernoulli(0.6)));
    }
    b.WallX("partition", -hx, hx, cw, kInnerWall, h, partition, north_doors, true, true);
    b.WallX("partition", -hx, hx, -cw, kInnerWall, h, partition, south_doors, true, true);
    for (double x : splits) {
      b.WallY("partition", cw + kInnerWall / 2, hy, x, kInnerWall, h, partition, {}, true, true);
      b.WallY("partition", -hy, -cw - kInnerWall / 2, x, kInnerWall, h, partition, {}, true, true);
    }
    b.PlaceFixedObjects();
    // Desks with chairs against room walls (not corridor faces).
    std::vector<int> room_faces;
    for (size_t i = 0; i < b.faces().size(); ++i) {
      const WallFace& f = b.faces()[i];
      const double y = 0.5 * (f.a.y() + f.b.y());
      if (std::abs(y) > cw + 0.2 || std::abs(f.normal.x()) > 0.5)
        room_faces.push_back(static_cast<int>(i));
    }
    const int desks = std::max(2, static_cast<int>(std::ceil(b.chairs() * 0.7)));
    for (int i = 0; i < desks && !room_faces.empty(); ++i) {
      chairs_left -= DeskWithChair(b, b.object_rng().Pick(room_faces), chairs_left);
    }
  } else {
    // Open plan: desk clusters in the middle, desks along walls, a meeting table.
    b.PlaceFixedObjects();
    const int desks = std::max(2, static_cast<int>(std::ceil(b.chairs() * 0.5)));
    for (int i = 0; i < desks; ++i) chairs_left -= DeskWithChair(b, -1, chairs_left);
    chairs_left -= TableWithChairs(b, b.Region(2.0), std::min(chairs_left, 4), "");
    for (int i = 0; i < 2 && chairs_left > 0; ++i) {
      if (!b.PlaceIn("desk", b.Region(2.0), 30)) continue;
      const Aabb desk = b.last_bounds();
      chairs_left -=
          b.PlaceBeside(b.Make("chair", "office"), "chair", desk, LastFront(b), 0.05, true, 0.2);
    }
  }
  b.ScatterChairs(chairs_left, b.Region(0.3));
  b.PlantsByWalls(b.plants());
  b.ScatterClutter(b.clutter(), b.Region(0.3));
  b.ScatterVictims(b.victims(), b.Region(0.3));
  b.Lights(LampGrid(b, 3));
}

void LayoutHouse(SiteBuilder& b) {
  const double hx = b.sx() / 2, hy = b.sy() / 2, h = b.height();
  Rng& r = b.layout_rng();
  b.Ground(b.SurfaceFrom(b.tmpl().floor), 1.0);
  const std::string wall = b.SurfaceFrom(b.tmpl().walls);
  const std::string inner =
      b.Colour("inner_wall", {r.Uniform(0.75, 0.95), r.Uniform(0.7, 0.9), r.Uniform(0.6, 0.85), 1});
  b.Ceiling(b.Colour("ceiling", {0.92, 0.92, 0.9, 1}));
  OuterWalls(b, wall, true, true, {Door(r.Uniform(-hx + 1.5, hx - 1.5), true)});
  const double xc = r.Uniform(-0.2, 0.2) * b.sx(), yc = r.Uniform(-0.15, 0.15) * b.sy();
  std::vector<Aabb> rooms;
  if (b.variant() == "two_by_two") {
    b.WallX("inner", -hx, hx, yc, kInnerWall, h, inner,
            {Door(0.5 * (-hx + xc), r.Bernoulli(0.5)), Door(0.5 * (xc + hx), r.Bernoulli(0.5))},
            true, true);
    b.WallY("inner", yc + kInnerWall / 2, hy, xc, kInnerWall, h, inner,
            {Door(0.5 * (yc + hy), r.Bernoulli(0.5))}, true, true);
    b.WallY("inner", -hy, yc - kInnerWall / 2, xc + r.Uniform(-1, 1), kInnerWall, h, inner,
            {Door(0.5 * (-hy + yc), r.Bernoulli(0.5))}, true, true);
    rooms = {b.Box(-hx, xc, -hy, yc), b.Box(xc, hx, -hy, yc), b.Box(-hx, xc, yc, hy),
             b.Box(xc, hx, yc, hy)};
  } else {
    // One large living room on the left, two rooms on the right.
    b.WallY("inner", -hy, hy, xc, kInnerWall, h, inner,
            {Door(0.5 * (-hy + yc), r.Bernoulli(0.5)), Door(0.5 * (yc + hy), r.Bernoulli(0.5))},
            true, true);
    b.WallX("inner", xc + kInnerWall / 2, hx, yc, kInnerWall, h, inner,
            {Door(0.5 * (xc + hx), r.Bernoulli(0.5))}, true, true);
    rooms = {b.Box(-hx, xc, -hy, hy), b.Box(xc, hx, -hy, yc), b.Box(xc, hx, yc, hy)};
  }
  b.PlaceFixedObjects();
  int chairs_left = b.chairs();
  // Dining table with chairs in the first room, maybe a second table elsewhere.
  chairs_left -= TableWithChairs(b, GrownXY(rooms[0], -1.2), std::min(chairs_left, 4),
                                 r.Bernoulli(0.5) ? "wooden" : "");
  if (chairs_left > 0)
    chairs_left -= TableWithChairs(b, GrownXY(rooms[1], -1.2), std::min(chairs_left, 2), "");
  // A desk with a chair in a bedroom/study.
  if (chairs_left > 0) chairs_left -= DeskWithChair(b, -1, chairs_left);
  // Armchairs against walls.
  for (int i = 0; i < 2 && chairs_left > 0; ++i)
    chairs_left -= b.PlaceAgainstWall(b.Make("chair", "armchair"), "chair", 0, 12);
  b.ScatterChairs(chairs_left, b.Region(0.3));
  for (int i = 0; i < 2; ++i) b.PlaceAgainstWall(b.Make("shelf"), "shelf", 0, 10);
  b.PlantsByWalls(b.plants());
  b.ScatterClutter(b.clutter(), b.Region(0.3));
  b.ScatterVictims(b.victims(), b.Region(0.3));
  std::vector<Eigen::Vector2d> lamps;
  for (const Aabb& room : rooms) lamps.emplace_back(room.centre().x(), room.centre().y());
  b.Lights(lamps);
}

void LayoutHall(SiteBuilder& b) {
  const double hx = b.sx() / 2, hy = b.sy() / 2, h = b.height();
  Rng& r = b.layout_rng();
  b.Ground(b.SurfaceFrom(b.tmpl().floor), 1.0);
  const std::string wall = b.SurfaceFrom(b.tmpl().walls);
  const std::string steel = b.Colour("steel", {0.55, 0.58, 0.6, 1}, 0.6);
  const std::string paint =
      b.Colour("machine", {r.Uniform(0.2, 0.8), r.Uniform(0.3, 0.6), r.Uniform(0.1, 0.3), 1}, 0.4);
  b.Ceiling(b.Colour("roof", {0.45, 0.45, 0.48, 1}));
  Opening gate;
  gate.centre = r.Uniform(-hx / 2, hx / 2);
  gate.width = 4;
  gate.top = 4;
  OuterWalls(b, wall, false, false, {gate});
  // Pillars along the long walls.
  for (double x = -hx + 4; x < hx - 2; x += 6) {
    for (double s : {-1.0, 1.0}) {
      Aabb p;
      p.lo = Eigen::Vector3d(x - 0.25, s * hy - (s > 0 ? 0.5 : 0), 0);
      p.hi = Eigen::Vector3d(x + 0.25, s * hy + (s < 0 ? 0.5 : 0), h);
      b.StaticBox("pillar", p, steel);
    }
  }
  if (b.variant() == "reactor") {
    // Reactor vessel with a shield ring, and tanks along the north wall.
    const Eigen::Vector2d c(r.Uniform(-hx / 3, hx / 3), r.Uniform(-1, 1));
    const double rv = r.Uniform(2.0, 3.0);
    b.StaticCylinder("vessel", c, rv, 0, std::min(h - 1.0, r.Uniform(4, 6)), steel);
    b.StaticCylinder("shield", c, rv + 0.6, 0, 1.2, b.Colour("concrete", {0.6, 0.6, 0.58, 1}));
    for (double x = -hx + 3; x < hx - 3; x += r.Uniform(3.5, 5)) {
      const double rt = r.Uniform(0.7, 1.2);
      b.StaticCylinder("tank", {x, hy - 0.6 - rt}, rt, 0, r.Uniform(2.5, 4.5), paint);
    }
  } else {
    // Turbine hall: a row of long machine blocks down the middle.
    const double len = r.Uniform(4, 6);
    for (double x = -hx + 4; x + len < hx - 3; x += len + r.Uniform(2.5, 4)) {
      Aabb m;
      m.lo = Eigen::Vector3d(x, -1.3, 0);
      m.hi = Eigen::Vector3d(x + len, 1.3, r.Uniform(1.8, 3.0));
      b.StaticBox("turbine", m, paint);
    }
  }
  b.PlaceFixedObjects();
  // Control desks near the south-west corner.
  int chairs_left = b.chairs();
  for (int i = 0; i < 2 && chairs_left > 0; ++i) chairs_left -= DeskWithChair(b, -1, chairs_left);
  b.ScatterChairs(chairs_left, b.Region(0.5));
  // Barrel groups and boxes.
  for (int g = 0; g < 3; ++g) {
    const double x = r.Uniform(-hx + 2, hx - 2), y = r.Uniform(-hy + 2, hy - 2);
    for (int k = 0; k < 4; ++k) b.PlaceIn("barrel", b.Box(x - 1.2, x + 1.2, y - 1.2, y + 1.2), 10);
  }
  b.PlantsByWalls(b.plants());
  b.ScatterClutter(b.clutter(), b.Region(0.3));
  b.ScatterVictims(b.victims(), b.Region(0.3));
  b.Lights(LampGrid(b, 3));
}

void LayoutWarehouse(SiteBuilder& b) {
  const double hx = b.sx() / 2, hy = b.sy() / 2;
  Rng& r = b.layout_rng();
  b.Ground(b.SurfaceFrom(b.tmpl().floor), 1.0);
  const std::string wall = b.SurfaceFrom(b.tmpl().walls);
  b.Ceiling(b.Colour("roof", {0.5, 0.5, 0.52, 1}));
  Opening bay;
  bay.centre = r.Uniform(-hx / 2, hx / 2);
  bay.width = 3.5;
  bay.top = 3.5;
  OuterWalls(b, wall, false, false,
             {bay, Door(bay.centre + (r.Bernoulli(0.5) ? 3.5 : -3.5), true)});
  b.PlaceFixedObjects();
  if (b.variant() == "aisles") {
    // Rows of shelves along x with aisles between; each row a chain of shelves.
    const double aisle = r.Uniform(2.2, 3.0);
    for (double y = -hy + 3.5; y < hy - 2; y += aisle + 1.0) {
      Body first = b.Make("shelf");
      if (!b.PlaceAt(std::move(first), "shelf", Eigen::Vector3d(-hx + 3.5, y, 0), M_PI / 2))
        continue;
      for (int k = 0; k < 12; ++k) {
        const Aabb prev = b.last_bounds();
        if (prev.hi.x() > hx - 3.5) break;
        Body next = b.Make("shelf");
        if (!b.PlaceBeside(std::move(next), "shelf", prev, {1, 0}, 0.03, false)) break;
      }
    }
  } else {
    // Bulk storage: stacks of boxes and barrels in blocks.
    for (int g = 0; g < 6; ++g) {
      const double x = r.Uniform(-hx + 3, hx - 3), y = r.Uniform(-hy + 3, hy - 3);
      for (int k = 0; k < 5; ++k)
        b.PlaceIn(r.Bernoulli(0.6) ? "box" : "barrel", b.Box(x - 1.5, x + 1.5, y - 1.5, y + 1.5),
                  10);
    }
    for (int i = 0; i < 4; ++i) b.PlaceAgainstWall(b.Make("shelf"), "shelf", 0, 10);
  }
  int chairs_left = b.chairs();
  for (int i = 0; i < 2 && chairs_left > 0; ++i) chairs_left -= DeskWithChair(b, -1, chairs_left);
  b.ScatterChairs(chairs_left, b.Region(0.5));
  b.PlantsByWalls(b.plants());
  b.ScatterClutter(b.clutter(), b.Region(0.3));
  b.ScatterVictims(b.victims(), b.Region(0.3));
  b.Lights(LampGrid(b, 3));
}

void LayoutCarPark(SiteBuilder& b) {
  const double hx = b.sx() / 2, hy = b.sy() / 2, h = b.height();
  Rng& r = b.layout_rng();
  const std::string floor = b.SurfaceFrom(b.tmpl().floor);
  b.Ground(floor, 1.0);
  const std::string wall = b.SurfaceFrom(b.tmpl().walls);
  const std::string concrete = b.Colour("pillar", {0.62, 0.62, 0.6, 1});
  const std::string paint = b.Colour("marking", {0.85, 0.8, 0.3, 1});
  b.Ceiling(b.Colour("slab", {0.5, 0.5, 0.5, 1}));
  Opening ramp;
  ramp.centre = r.Uniform(-hx / 2, hx / 2);
  ramp.width = 4;
  ramp.top = h - 0.2;
  OuterWalls(b, wall, false, false, {ramp});
  // Bays: rows along the north and south walls and a double row in the middle; pillars
  // between groups of three bays.
  const double bay_w = 2.5, bay_d = 5.0;
  const double rows_y[4] = {hy - bay_d / 2, 0 + bay_d / 2 + 0.15, 0 - bay_d / 2 - 0.15,
                            -hy + bay_d / 2};
  const double yaws[4] = {-M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2};
  for (double x = -hx + 3 * bay_w; x < hx - 1; x += 3 * bay_w) {
    for (double y : {hy - bay_d - 0.4, bay_d + 0.4, -bay_d - 0.4, -hy + bay_d + 0.4}) {
      Aabb p;
      p.lo = Eigen::Vector3d(x - 0.2, y - 0.2, 0);
      p.hi = Eigen::Vector3d(x + 0.2, y + 0.2, h);
      b.StaticBox("pillar", p, concrete);
    }
  }
  // Lane marking between the rows.
  b.Patch("marking", b.Box(-hx + 1, hx - 1, -0.06, 0.06), paint, 0.002);
  b.PlaceFixedObjects();
  std::vector<Aabb> cars;
  for (int row = 0; row < 4; ++row) {
    for (double x = -hx + bay_w / 2 + 0.3; x < hx - bay_w / 2; x += bay_w) {
      if (!r.Bernoulli(0.55)) continue;
      const double yaw = yaws[row] + (r.Bernoulli(0.5) ? M_PI : 0) + r.Uniform(-0.05, 0.05);
      if (b.PlaceAt(b.Make("car"), "car", Eigen::Vector3d(x, rows_y[row] + r.Uniform(-0.3, 0.3), 0),
                    yaw)) {
        cars.push_back(b.last_bounds());
      }
    }
  }
  // Victims half hidden behind cars (lying next to them), the rest anywhere.
  int victims_left = b.victims();
  for (int i = 0; i < victims_left / 2 && !cars.empty(); ++i) {
    const Aabb& car =
        cars[static_cast<size_t>(b.object_rng().UniformInt(0, int64_t(cars.size()) - 1))];
    const Eigen::Vector2d dir =
        b.object_rng().Bernoulli(0.5) ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(-1, 0);
    AssetOptions ao;
    ao.head_yaw_deg = b.object_rng().Uniform(-40, 40);
    if (b.PlaceBeside(
            b.Make("victim", b.object_rng().Bernoulli(0.5) ? "lying_side" : "sitting", ao),
            "victim", car, dir, 0.02, false, 0.6)) {
      --victims_left;
    }
  }
  b.ScatterChairs(b.chairs(), b.Region(0.5));
  b.PlantsByWalls(b.plants());
  b.ScatterClutter(b.clutter(), b.Region(0.3));
  b.ScatterVictims(victims_left, b.Region(0.3));
  b.Lights({{-hx / 2, 0}, {hx / 2, 0}, {0, 0}});
}

}  // namespace mjr::scenes::internal
