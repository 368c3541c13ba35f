#include "mapping/tracker.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace mjr::mapping {

Eigen::Vector2d Sighting::Point() const {
  return camera_W + ground_range_m * Eigen::Vector2d(std::cos(bearing_W_rad), std::sin(bearing_W_rad));
}

void TrackerOptions::Validate() const {
  auto bad = [](const std::string& field, double v, const std::string& rule) {
    throw std::invalid_argument("tracker: " + field + " (" + std::to_string(v) + ") " + rule);
  };
  if (!(gate_m > 0) || !std::isfinite(gate_m)) bad("gate_m", gate_m, "must be > 0");
  if (!(gate_sigmas >= 0) || !std::isfinite(gate_sigmas)) bad("gate_sigmas", gate_sigmas, "must be >= 0");
  if (confirm_after < 1) bad("confirm_after", confirm_after, "must be >= 1");
  if (!(range_sigma > 0) || !std::isfinite(range_sigma)) bad("range_sigma", range_sigma, "must be > 0");
  if (!(bearing_sigma_rad > 0) || !std::isfinite(bearing_sigma_rad))
    bad("bearing_sigma_rad", bearing_sigma_rad, "must be > 0");
  if (!(min_hit_ratio >= 0 && min_hit_ratio <= 1)) bad("min_hit_ratio", min_hit_ratio, "must be in [0, 1]");
  if (min_views < 1) bad("min_views", min_views, "must be >= 1");
  std::set<std::string> seen;
  for (const auto& f : families) {
    if (f.empty()) throw std::invalid_argument("tracker: an empty class family");
    for (const std::string& c : f) {
      if (!seen.insert(c).second)
        throw std::invalid_argument("tracker: class '" + c + "' is in two families");
    }
  }
}

int Track::robots() const {
  std::set<std::string> r;
  for (const Sighting& s : sightings) r.insert(s.robot);
  return static_cast<int>(r.size());
}

double Track::baseline_angle_rad() const {
  double widest = 0;
  for (size_t i = 0; i < sightings.size(); ++i) {
    for (size_t j = i + 1; j < sightings.size(); ++j) {
      double d = std::remainder(sightings[i].bearing_W_rad - sightings[j].bearing_W_rad, 2 * M_PI);
      widest = std::max(widest, std::abs(d));
    }
  }
  return widest;
}

namespace {

// One sighting's terms of the normal equations A p = b.
void AddTerms(const Sighting& s, const TrackerOptions& o, Eigen::Matrix2d& A, Eigen::Vector2d& b) {
  const Eigen::Vector2d u(std::cos(s.bearing_W_rad), std::sin(s.bearing_W_rad));
  const Eigen::Vector2d n(-u.y(), u.x());
  const double r = s.ground_range_m;
  const double w_across = 1.0 / std::pow(r * o.bearing_sigma_rad, 2);
  const double w_along = 1.0 / std::pow(r * o.range_sigma, 2);
  // Across the ray: n . (p - c) = 0; along it: u . (p - c) = r.
  A += w_across * n * n.transpose() + w_along * u * u.transpose();
  b += w_across * n * n.dot(s.camera_W) + w_along * u * (u.dot(s.camera_W) + r);
}

}  // namespace

Eigen::Vector2d Triangulate(const std::vector<Sighting>& sightings, const TrackerOptions& o) {
  if (sightings.empty()) throw std::invalid_argument("triangulate: no sightings");
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (const Sighting& s : sightings) {
    if (!(s.ground_range_m > 0) || !std::isfinite(s.ground_range_m))
      throw std::invalid_argument("triangulate: a sighting's range must be positive");
    AddTerms(s, o, A, b);
  }
  return A.ldlt().solve(b);
}

Tracker::Tracker(TrackerOptions options) : options_(std::move(options)) { options_.Validate(); }

std::string Tracker::FamilyOf(const std::string& cls) const {
  for (const auto& f : options_.families) {
    if (std::find(f.begin(), f.end(), cls) != f.end()) return f.front();
  }
  return cls;
}

int Tracker::Add(const Sighting& s) {
  if (!(s.ground_range_m > 0) || !std::isfinite(s.ground_range_m) ||
      !std::isfinite(s.bearing_W_rad) || !s.camera_W.allFinite()) {
    throw std::invalid_argument("tracker: a sighting needs a finite pose and a positive range");
  }
  const std::string family = FamilyOf(s.cls);
  const Eigen::Vector2d p = s.Point();
  const double gate =
      std::max(options_.gate_m, options_.gate_sigmas * options_.range_sigma * s.ground_range_m);
  Track* best = nullptr;
  double best_d = 0;
  for (Track& t : tracks_) {
    if (t.family != family) continue;
    const double d = (t.p_W - p).norm();
    if (d <= gate && (!best || d < best_d)) {
      best = &t;
      best_d = d;
    }
  }
  if (!best) {
    Track t;
    t.id = static_cast<int>(tracks_.size()) + 1;
    t.family = family;
    tracks_.push_back(std::move(t));
    best = &tracks_.back();
  }
  // A new frame unless an earlier sighting of this track came from the same robot at the
  // same time (sightings arrive in time order to within a report's phases, under a second,
  // so only the latest second is searched).
  bool new_frame = true;
  for (auto it = best->sightings.rbegin();
       it != best->sightings.rend() && std::abs(it->t_s - s.t_s) <= 1.0; ++it)
    new_frame = new_frame && !(it->t_s == s.t_s && it->robot == s.robot);
  best->frames += new_frame;
  best->sightings.push_back(s);
  // The normal equations grow by this sighting's terms (summed in the order Triangulate
  // sums them, so the point is the same to the bit).
  AddTerms(s, options_, best->info, best->info_b);
  if (s.score > best->sightings[best->best].score) best->best = best->sightings.size() - 1;
  best->p_W = best->info.ldlt().solve(best->info_b);
  Judge(*best, s.t_s);
  return best->id;
}

void Tracker::CountView(int id, bool hit, double t_s) {
  Track& t = tracks_.at(static_cast<size_t>(id - 1));
  ++t.views;
  t.hits += hit;
  Judge(t, t_s);
}

void Tracker::Judge(Track& t, double t_s) const {
  const bool ratio_holds = options_.min_hit_ratio <= 0 || t.views < options_.min_views ||
                           static_cast<double>(t.hits) >= options_.min_hit_ratio * static_cast<double>(t.views);
  t.confirmed = t.frames >= options_.confirm_after && ratio_holds;
  if (t.confirmed && t.confirmed_t_s < 0) {
    t.confirmed_t_s = t_s;
    t.confirmed_by = t.sightings.size() - 1;
  }
}

}  // namespace mjr::mapping
