// Scoring tracks against true objects, on hand-made tracks with known answers.

#include "mapping/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mjr::mapping {
namespace {

Sighting Seen(const std::string& cls, double t, const std::string& robot, Eigen::Vector2d camera,
              Eigen::Vector2d point) {
  Sighting s;
  s.cls = cls;
  s.t_s = t;
  s.robot = robot;
  s.camera_W = camera;
  const Eigen::Vector2d d = point - camera;
  s.bearing_W_rad = std::atan2(d.y(), d.x());
  s.ground_range_m = d.norm();
  return s;
}

TEST(ScoringTest, MatchesConfirmedTracksNearestFirstAndCountsTheRest) {
  Tracker tracker;
  // Track 1: a head seen three times at (5.3, 0) by r1, then r2 (confirmed by r2's sighting
  // at t = 2 from (1, 0), 4 m from the victim at (5, 0)).
  tracker.Add(Seen("face_frontal", 1, "r1", {0, 0}, {5.3, 0}));
  tracker.Add(Seen("face_left", 1.5, "r1", {0.5, 0}, {5.3, 0}));
  tracker.Add(Seen("face_frontal", 2, "r2", {1, 0}, {5.3, 0}));
  // Track 2: three sightings at (12, 8), far from any victim: a false report.
  for (int i = 0; i < 3; ++i) tracker.Add(Seen("face_frontal", 3 + i, "r1", {8, 8}, {12, 8}));
  // Track 3: a chair seen three times at (5, 0.5): another family, matches no victim.
  for (int i = 0; i < 3; ++i) tracker.Add(Seen("chair", 4 + i, "r1", {0, 0.5}, {5, 0.5}));
  // Track 4: a head seen once near the second victim: rejected, so that victim is missed.
  tracker.Add(Seen("face_frontal", 6, "r1", {0, 5}, {3, 5}));
  ASSERT_EQ(tracker.tracks().size(), 4u);

  const std::vector<TrueObject> truth = {{"victim:1", "face_frontal", {5, 0}, {}},
                                         {"victim:2", "face_frontal", {3, 5.2}, {}},
                                         {"chair:1", "chair", {5, 0.6}, {}}};
  const ScoreResult r = Score(tracker, truth);
  ASSERT_EQ(r.objects.size(), 3u);
  EXPECT_TRUE(r.objects[0].found);
  EXPECT_EQ(r.objects[0].track, 1);
  EXPECT_NEAR(r.objects[0].error_m, 0.3, 1e-6);
  EXPECT_EQ(r.objects[0].confirmed_t_s, 2);
  EXPECT_EQ(r.objects[0].confirmed_robot, "r2");
  EXPECT_NEAR(r.objects[0].confirmed_range_m, 4.0, 1e-9);
  EXPECT_FALSE(r.objects[1].found);
  EXPECT_TRUE(r.objects[2].found);
  EXPECT_NEAR(r.objects[2].error_m, 0.1, 1e-6);
  EXPECT_EQ(r.false_tracks, std::vector<int>{2});
  EXPECT_EQ(r.rejected, 1);
  // A smaller radius: the head 0.3 m off no longer counts and becomes a false report.
  const ScoreResult tight = Score(tracker, truth, 0.2);
  EXPECT_FALSE(tight.objects[0].found);
  EXPECT_EQ(tight.false_tracks, (std::vector<int>{1, 2}));
  EXPECT_THROW(Score(tracker, truth, 0), std::invalid_argument);
}

TEST(ScoringTest, DistancesAreToTheNearestPart) {
  Tracker tracker;
  for (int i = 0; i < 3; ++i) tracker.Add(Seen("victim_sensor", i, "r1", {0, 0}, {4, 1}));
  // A lying victim: head at (4, -1), chest at (4, 0.5), feet at (4, 2): the track at (4, 1)
  // is 2 m from the head but 0.5 m from the chest.
  TrueObject v{"victim:1", "victim_sensor", {4, -1}, {{4, -1}, {4, 0.5}, {4, 2}}};
  EXPECT_NEAR(v.DistanceTo({4, 1}), 0.5, 1e-12);
  const ScoreResult r = Score(tracker, {v}, 0.6);
  EXPECT_TRUE(r.objects[0].found);
  EXPECT_NEAR(r.objects[0].error_m, 0.5, 1e-9);
  // The confirming camera at (0, 0) is sqrt(16.25) m from the chest, its nearest part.
  EXPECT_NEAR(r.objects[0].confirmed_range_m, std::sqrt(16.25), 1e-9);
}

TEST(ScoringTest, OneTrackFindsOneObjectOnly) {
  Tracker tracker;
  for (int i = 0; i < 3; ++i) tracker.Add(Seen("hand", i, "r1", {0, 0}, {4, 0}));
  // Two hands 0.4 and 0.5 m from the one track: the nearer is found, the other missed.
  const ScoreResult r =
      Score(tracker, {{"a", "hand", {4.5, 0}, {}}, {"b", "hand", {4, 0.4}, {}}});
  EXPECT_FALSE(r.objects[0].found);
  EXPECT_TRUE(r.objects[1].found);
  EXPECT_TRUE(r.false_tracks.empty());
}

TEST(ScoringTest, ASecondTrackOnAFoundObjectIsADuplicateNotAFalseReport) {
  Tracker tracker;
  for (int i = 0; i < 3; ++i) tracker.Add(Seen("victim_sensor", i, "r1", {0, 0}, {4, 0}));
  for (int i = 0; i < 3; ++i) tracker.Add(Seen("victim_sensor", i, "r1", {0, 0}, {4, 1.5}));
  for (int i = 0; i < 3; ++i) tracker.Add(Seen("victim_sensor", i, "r1", {0, 0}, {4, 6}));
  ASSERT_EQ(tracker.tracks().size(), 3u);
  const ScoreResult r = Score(tracker, {{"v", "victim_sensor", {4, 0.2}, {}}});
  EXPECT_EQ(r.objects[0].track, 1);
  EXPECT_EQ(r.duplicate_tracks, std::vector<int>{2});  // 1.3 m from the victim
  EXPECT_EQ(r.false_tracks, std::vector<int>{3});      // 5.8 m from it
}

}  // namespace
}  // namespace mjr::mapping
