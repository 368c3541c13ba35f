#pragma once
// Tracks of detected objects (the dissertation's sections 6.5 and 6.6, generalised): each
// located detection either updates the nearest track of its class within a gate or starts
// a new one; a track is confirmed after detections in k frames (default 3, as the
// dissertation's "three or more consecutive detections"; several cascades firing on one
// head in one frame are one detection of it); its position is the weighted least-squares
// point of all its sightings, from every pose and robot: each sighting constrains the
// point across its ray (bearing, sd = range * bearing_sigma) and along it (range, sd =
// range * range_sigma), so bearings from different poses triangulate and a single pose
// falls back to its ranges. An optional hit ratio keeps false objects out: the owner
// counts, for each track, the frames that showed its place (views) and those that detected
// it (hits); a track whose hits fall below min_hit_ratio of its views, once it has
// min_views, is not (or no longer) confirmed. A real face is detected in most frames that
// show it; a tyre that looked like one from one spot is not.
// Deterministic: tracks are numbered in order of creation and
// ties in gating go to the lower id.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mjr::mapping {

/// One located detection.
struct Sighting {
  std::string cls;     ///< class, e.g. "face_frontal"
  double t_s = 0;      ///< simulation time of the frame
  std::string robot;   ///< robot whose camera saw it
  Eigen::Vector2d camera_W = Eigen::Vector2d::Zero();  ///< camera centre, world plane, m
  double bearing_W_rad = 0;  ///< world heading of the ray to the object
  double ground_range_m = 0; ///< horizontal range along the ray, m (> 0)
  double score = 0;          ///< detector confidence, for keeping the best sighting
  /// The sighting's own point: camera_W + ground_range_m * (cos, sin)(bearing).
  Eigen::Vector2d Point() const;
};

struct TrackerOptions {
  /// A sighting joins a track of its class when its point is within
  /// max(gate_m, gate_sigmas * its range sd) of the track's position.
  double gate_m = 1.0;
  double gate_sigmas = 2.0;
  int confirm_after = 3;         ///< sightings that confirm a track, >= 1
  double range_sigma = 0.12;     ///< range sd as a share of the range (stadiometry)
  double bearing_sigma_rad = 0.01;  ///< bearing sd (box-centre jitter), radians
  /// > 0: a track with at least min_views views is confirmed only while hits / views is at
  /// least this; 0 = off (CountView is then bookkeeping only).
  double min_hit_ratio = 0;
  int min_views = 10;  ///< >= 1
  /// Classes that gate together (a face seen frontal, then in profile, is one head);
  /// each inner list is one family; classes not listed are their own.
  std::vector<std::vector<std::string>> families = {
      {"face_frontal", "face_left", "face_right", "face_lying"}};

  /// Throws std::invalid_argument naming the bad field.
  void Validate() const;
};

struct Track {
  int id = 0;                ///< 1, 2, ... in order of creation
  std::string family;        ///< the first class of its family (or its class)
  std::vector<Sighting> sightings;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  ///< least-squares position
  bool confirmed = false;     ///< now: frames >= k and the hit ratio holds
  double confirmed_t_s = -1;  ///< when it was first confirmed, -1 = never
  size_t confirmed_by = 0;    ///< the latest sighting then (the confirming one)
  int frames = 0;             ///< distinct frames (robot, time) among its sightings
  long views = 0, hits = 0;   ///< see CountView
  /// Information matrix and vector of the least-squares point (sums over its sightings).
  Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
  Eigen::Vector2d info_b = Eigen::Vector2d::Zero();
  /// Sighting with the highest score (first of equals).
  size_t best = 0;
  /// Distinct robots, and the largest angle between its sightings' rays, radians (how well
  /// the bearings triangulate).
  int robots() const;
  double baseline_angle_rad() const;
};

/// Weighted least-squares point of `sightings` (at least one), as TrackerOptions describes.
Eigen::Vector2d Triangulate(const std::vector<Sighting>& sightings, const TrackerOptions& options);

class Tracker {
 public:
  /// Throws std::invalid_argument for bad options.
  explicit Tracker(TrackerOptions options = {});

  /// Adds a sighting (ground_range_m > 0, finite); returns the id of the track it joined.
  int Add(const Sighting& s);
  /// Counts one frame that showed track `id`'s place (a view), and whether that frame
  /// detected it (a hit; a hit counts as a view too), then re-judges its confirmation at
  /// time `t_s`. Throws std::out_of_range for an unknown id.
  void CountView(int id, bool hit, double t_s);

  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackerOptions& options() const { return options_; }
  /// The family a class gates in.
  std::string FamilyOf(const std::string& cls) const;

 private:
  /// Sets `t.confirmed` from its frames and hit ratio; records the first time at `t_s`.
  void Judge(Track& t, double t_s) const;

  TrackerOptions options_;
  std::vector<Track> tracks_;
};

}  // namespace mjr::mapping
