#include "mapping/scoring.h"

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace mjr::mapping {

double TrueObject::DistanceTo(const Eigen::Vector2d& p) const {
  if (parts.empty()) return (p - p_W).norm();
  double best = (p - parts.front()).norm();
  for (const Eigen::Vector2d& q : parts) best = std::min(best, (p - q).norm());
  return best;
}

ScoreResult Score(const Tracker& tracker, const std::vector<TrueObject>& truth,
                  double match_radius_m) {
  if (!(match_radius_m > 0)) throw std::invalid_argument("score: match radius must be > 0");
  const std::vector<Track>& tracks = tracker.tracks();
  // Every (distance, object, track) pair within the radius, nearest first; ties by object
  // then track index, so the result does not depend on anything but the inputs.
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t o = 0; o < truth.size(); ++o) {
    for (size_t t = 0; t < tracks.size(); ++t) {
      if (!tracks[t].confirmed || tracks[t].family != truth[o].family) continue;
      const double d = truth[o].DistanceTo(tracks[t].p_W);
      if (d <= match_radius_m) pairs.emplace_back(d, o, t);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  ScoreResult r;
  r.objects.resize(truth.size());
  for (size_t o = 0; o < truth.size(); ++o) {
    r.objects[o].name = truth[o].name;
    r.objects[o].family = truth[o].family;
  }
  std::vector<bool> used(tracks.size(), false);
  for (const auto& [d, o, t] : pairs) {
    ObjectScore& s = r.objects[o];
    if (s.found || used[t]) continue;
    used[t] = true;
    const Track& track = tracks[t];
    s.found = true;
    s.track = track.id;
    s.error_m = d;
    s.confirmed_t_s = track.confirmed_t_s;
    const Sighting& c = track.sightings.at(track.confirmed_by);
    s.confirmed_robot = c.robot;
    s.confirmed_range_m = truth[o].DistanceTo(c.camera_W);
  }
  for (size_t t = 0; t < tracks.size(); ++t) {
    if (!tracks[t].confirmed) {
      ++r.rejected;
    } else if (!used[t]) {
      bool near = false;
      for (const TrueObject& o : truth) {
        near = near || (o.family == tracks[t].family && o.DistanceTo(tracks[t].p_W) <= match_radius_m);
      }
      (near ? r.duplicate_tracks : r.false_tracks).push_back(tracks[t].id);
    }
  }
  return r;
}

}  // namespace mjr::mapping
