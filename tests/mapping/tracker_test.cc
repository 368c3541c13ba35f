// Tracks: least-squares triangulation against hand-built geometry and seeded noise; gating
// by class family and distance; confirmation after k frames; the hit ratio.

#include "mapping/tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mjr::mapping {
namespace {

Sighting At(const std::string& cls, double t, Eigen::Vector2d camera, Eigen::Vector2d target,
            double range_scale = 1.0, double score = 1.0) {
  Sighting s;
  s.cls = cls;
  s.t_s = t;
  s.robot = "r1";
  s.camera_W = camera;
  const Eigen::Vector2d d = target - camera;
  s.bearing_W_rad = std::atan2(d.y(), d.x());
  s.ground_range_m = d.norm() * range_scale;
  s.score = score;
  return s;
}

TEST(TrackerTest, OneSightingIsItsOwnPoint) {
  const Sighting s = At("chair", 0, {1, 2}, {4, 6});  // 5 m away
  EXPECT_NEAR((s.Point() - Eigen::Vector2d(4, 6)).norm(), 0, 1e-12);
  EXPECT_NEAR((Triangulate({s}, {}) - Eigen::Vector2d(4, 6)).norm(), 0, 1e-9);
}

TEST(TrackerTest, BearingsFromTwoPosesOutweighWrongRanges) {
  // The object at (1, 1), seen from (0, 0) and (2, 0) at 45 and 135 degrees with both
  // ranges 40 % too long. Across a ray the sd is r * 0.01, along it r * 0.12: the rays
  // cross at (1, 1), and the ranges pull the point along each ray with 1/144 of the weight
  // that holds it on the other ray, so it moves by about 0.4 * 1.41 / 144 * sqrt 2 = 6 mm.
  const Sighting a = At("face_frontal", 0, {0, 0}, {1, 1}, 1.4);
  const Sighting b = At("face_frontal", 1, {2, 0}, {1, 1}, 1.4);
  const Eigen::Vector2d p = Triangulate({a, b}, {});
  EXPECT_LT((p - Eigen::Vector2d(1, 1)).norm(), 0.01) << p.transpose();
  // Each range alone would put it 0.57 m off.
  EXPECT_GT((a.Point() - Eigen::Vector2d(1, 1)).norm(), 0.5);
}

TEST(TrackerTest, NoisyBearingsFromManyPosesRecoverThePoint) {
  // Ten poses on an arc 3-6 m from (5, 5); bearings with N(0, 0.01 rad) noise, ranges with
  // N(0, 12 %): the least-squares point is within a few centimetres (the cross-ray sd of
  // one sighting is 3-6 cm; ten of them from spread directions average it down).
  std::mt19937_64 rng(42);
  std::normal_distribution<double> bearing_noise(0, 0.01), range_noise(0, 0.12);
  const Eigen::Vector2d target(5, 5);
  std::vector<Sighting> s;
  for (int i = 0; i < 10; ++i) {
    const double a = -0.8 + 0.16 * i, r = 3 + 0.3 * i;
    const Eigen::Vector2d cam = target - r * Eigen::Vector2d(std::cos(a), std::sin(a));
    Sighting x = At("hand", i, cam, target);
    x.bearing_W_rad += bearing_noise(rng);
    x.ground_range_m *= 1 + range_noise(rng);
    s.push_back(x);
  }
  EXPECT_LT((Triangulate(s, {}) - target).norm(), 0.05);
}

TEST(TrackerTest, GatesByFamilyAndDistanceAndConfirmsAfterK) {
  Tracker tracker;
  const Eigen::Vector2d head(5, 0), far_head(5, 3);
  // Three sightings of one head from a robot driving towards it, the second in profile.
  EXPECT_EQ(tracker.Add(At("face_frontal", 0.3, {0, 0}, head, 1.05)), 1);
  EXPECT_FALSE(tracker.tracks()[0].confirmed);
  EXPECT_EQ(tracker.Add(At("face_left", 0.6, {0.5, 0}, head, 0.95, 2.0)), 1);  // same family
  EXPECT_EQ(tracker.Add(At("chair", 0.6, {0.5, 0}, head)), 2);  // another class: its own
  EXPECT_EQ(tracker.Add(At("face_frontal", 0.9, {1, 0.2}, far_head)), 3);  // 3 m away: new
  EXPECT_EQ(tracker.Add(At("face_frontal", 1.2, {1, 0}, head, 1.02)), 1);
  const Track& t = tracker.tracks()[0];
  EXPECT_TRUE(t.confirmed);
  EXPECT_DOUBLE_EQ(t.confirmed_t_s, 1.2);  // the third sighting's time
  EXPECT_EQ(t.family, "face_frontal");
  EXPECT_EQ(t.sightings.size(), 3u);
  EXPECT_EQ(t.best, 1u);  // the profile sighting had the highest score
  EXPECT_EQ(t.robots(), 1);
  EXPECT_LT((t.p_W - head).norm(), 0.2);
  EXPECT_FALSE(tracker.tracks()[1].confirmed);
  EXPECT_FALSE(tracker.tracks()[2].confirmed);
  // The gate grows with the range: at 20 m a point 1.5 m off (within 2 * 12 % * 20 m)
  // still joins.
  Tracker distant;
  distant.Add(At("plant", 0, {0, 0}, {20, 0}));
  EXPECT_EQ(distant.Add(At("plant", 1, {0, 0}, {21.5, 0})), 1);
  EXPECT_EQ(distant.Add(At("plant", 2, {0, 0}, {30, 0})), 2);
}

TEST(TrackerTest, ConfirmsAfterKFramesNotKSightingsOfOneFrame) {
  // Three cascades fire on one head in one frame: one detection of it, not three.
  Tracker tracker;
  const Eigen::Vector2d head(4, 0);
  for (const char* cls : {"face_frontal", "face_left", "face_lying"})
    EXPECT_EQ(tracker.Add(At(cls, 0.3, {0, 0}, head)), 1);
  EXPECT_EQ(tracker.tracks()[0].frames, 1);
  EXPECT_FALSE(tracker.tracks()[0].confirmed);
  // The other robot's frame of the same instant is a second frame.
  Sighting other = At("face_frontal", 0.3, {0, 1}, head);
  other.robot = "r2";
  tracker.Add(other);
  EXPECT_EQ(tracker.tracks()[0].frames, 2);
  EXPECT_FALSE(tracker.tracks()[0].confirmed);
  tracker.Add(At("face_frontal", 0.6, {0.3, 0}, head));
  EXPECT_EQ(tracker.tracks()[0].frames, 3);
  EXPECT_TRUE(tracker.tracks()[0].confirmed);
  EXPECT_DOUBLE_EQ(tracker.tracks()[0].confirmed_t_s, 0.6);
  EXPECT_EQ(tracker.tracks()[0].confirmed_by, 4u);  // the fifth sighting confirmed it
  // The point is the batch least-squares point of all five sightings, to the bit.
  const Eigen::Vector2d batch = Triangulate(tracker.tracks()[0].sightings, tracker.options());
  EXPECT_EQ(tracker.tracks()[0].p_W, batch);
}

TEST(TrackerTest, HitRatioWithdrawsAndRestoresConfirmation) {
  TrackerOptions o;
  o.min_hit_ratio = 0.25;
  o.min_views = 10;
  Tracker tracker(o);
  const Eigen::Vector2d tyre(3, 0);
  double t = 0;
  for (int k = 0; k < 3; ++k) {  // three frames in a row see it: confirmed
    t += 0.3;
    const int id = tracker.Add(At("face_lying", t, {0, 0}, tyre));
    tracker.CountView(id, true, t);
  }
  const Track& track = tracker.tracks()[0];
  EXPECT_TRUE(track.confirmed);
  EXPECT_DOUBLE_EQ(track.confirmed_t_s, 0.9);
  // Then frames that show its place and miss it: 3 hits hold 25 % of up to 12 views.
  for (int k = 0; k < 9; ++k) tracker.CountView(1, false, t += 0.3);
  EXPECT_EQ(track.views, 12);
  EXPECT_TRUE(track.confirmed);
  tracker.CountView(1, false, t += 0.3);  // 3 of 13 < 25 %
  EXPECT_FALSE(track.confirmed);
  EXPECT_DOUBLE_EQ(track.confirmed_t_s, 0.9);  // the first confirmation is kept
  EXPECT_EQ(track.confirmed_by, 2u);
  // Seen again in one more frame: 4 of 14 >= 25 %.
  t += 0.3;
  tracker.Add(At("face_lying", t, {0, 0}, tyre));
  tracker.CountView(1, true, t);
  EXPECT_EQ(track.hits, 4);
  EXPECT_TRUE(track.confirmed);
  // Off (the default), views are bookkeeping only.
  Tracker plain;
  for (int k = 1; k <= 3; ++k) plain.Add(At("hand", 0.3 * k, {0, 0}, tyre));
  for (int k = 0; k < 50; ++k) plain.CountView(1, false, 1.0 + k);
  EXPECT_TRUE(plain.tracks()[0].confirmed);
  EXPECT_THROW(plain.CountView(2, true, 0), std::out_of_range);
}

TEST(TrackerTest, BadOptionsAndSightingsThrow) {
  TrackerOptions o;
  o.confirm_after = 0;
  EXPECT_THROW(Tracker{o}, std::invalid_argument);
  o = {};
  o.families = {{"face_frontal"}, {"face_frontal", "hand"}};
  EXPECT_THROW(Tracker{o}, std::invalid_argument);
  o = {};
  o.min_hit_ratio = 1.5;
  EXPECT_THROW(Tracker{o}, std::invalid_argument);
  o = {};
  o.min_views = 0;
  EXPECT_THROW(Tracker{o}, std::invalid_argument);
  Tracker t;
  Sighting s = At("hand", 0, {0, 0}, {1, 0});
  s.ground_range_m = 0;
  EXPECT_THROW(t.Add(s), std::invalid_argument);
  EXPECT_THROW(Triangulate({}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace mjr::mapping
