#pragma once
// Scoring tracks against ground truth: each true object is found when a confirmed track of
// its family lies within the match radius (the dissertation placed victims "within 2
// metres in most cases"); pairs are made greedily, nearest first, one track per object.
// Confirmed tracks left over are duplicates when they lie within the radius of an object
// of their family, false reports otherwise; unconfirmed ones are rejected candidates.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "mapping/tracker.h"

namespace mjr::mapping {

/// A true object, as the scene places it.
struct TrueObject {
  std::string name;    ///< e.g. "victim:3"
  std::string family;  ///< the track family it is found by, e.g. "face_frontal"
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< world plane, metres (a victim: its head)
  /// Where its parts are (a victim's part centres); empty = p_W alone. A track's distance
  /// to the object is to the nearest of them, so that a face near the head and a
  /// VictimSensor cluster near the chest score alike.
  std::vector<Eigen::Vector2d> parts;
  /// Distance from `p` to the nearest of parts (or to p_W).
  double DistanceTo(const Eigen::Vector2d& p) const;
};

struct ObjectScore {
  std::string name, family;
  bool found = false;
  int track = 0;                 ///< id of the matched track, 0 = none
  double confirmed_t_s = -1;     ///< time of the confirming sighting
  std::string confirmed_robot;   ///< robot of the confirming sighting
  double confirmed_range_m = 0;  ///< its camera's distance to the true object then
  double error_m = 0;            ///< final track position to the true position
};

struct ScoreResult {
  std::vector<ObjectScore> objects;  ///< in the order given
  /// Confirmed tracks that matched nothing and lie within the radius of no object of their
  /// family: false reports.
  std::vector<int> false_tracks;
  /// Confirmed tracks that matched nothing but lie within the radius of an object of their
  /// family another track found (a second cluster on one victim): neither found nor false.
  std::vector<int> duplicate_tracks;
  int rejected = 0;  ///< unconfirmed tracks
};

/// The default match radius, metres.
constexpr double kMatchRadiusM = 2.0;

/// Matches `tracker`'s tracks to `truth` within `match_radius_m` (> 0).
ScoreResult Score(const Tracker& tracker, const std::vector<TrueObject>& truth,
                  double match_radius_m = kMatchRadiusM);

}  // namespace mjr::mapping
