#include "training/dataset/sample_filters.h"

#include <gtest/gtest.h>

namespace mjr::training {
namespace {

ObjectLabel Head(double yaw) {
  ObjectLabel o;
  o.cls = "victim";
  o.name = "victim:1";
  o.part = "head";
  o.face_yaw_deg = yaw;
  o.bbox_visible = {10, 10, 30, 30};
  o.visible_fraction = 1.0;
  o.visible_pixels = 700;
  return o;
}

const ClassSpec& Spec(const char* name) { return ClassTable()[ClassIndex(name)]; }

TEST(SampleFiltersTest, YawBinsAndLying) {
  DatasetConfig cfg;
  auto member = [&](double yaw, const char* cls, double tilt) {
    return IsMemberOf(Head(yaw), Spec(cls), cfg.YawBin(cls), tilt);
  };
  EXPECT_TRUE(member(0, "face_frontal", 0));
  EXPECT_TRUE(member(20, "face_frontal", 0));
  EXPECT_FALSE(member(20.5, "face_frontal", 0));
  EXPECT_FALSE(member(0, "face_frontal", 60));  // lying heads are not frontal faces
  EXPECT_TRUE(member(90, "face_left", 10));     // positive yaw: nose towards image left
  EXPECT_FALSE(member(-90, "face_left", 10));
  EXPECT_TRUE(member(-90, "face_right", 10));
  EXPECT_FALSE(member(40, "face_left", 0));  // between the bins: no class
  EXPECT_FALSE(member(40, "face_frontal", 0));
  EXPECT_TRUE(member(40, "face_lying", 46));
  EXPECT_FALSE(member(40, "face_lying", 44));
  EXPECT_TRUE(member(175, "face_lying", 90));  // any yaw by default: the back of the head too
  // A bin narrows lying faces to those that show; a head with no yaw is then outside it.
  cfg.filters.yaw_bins["face_lying"] = {-90, 90};
  EXPECT_TRUE(member(90, "face_lying", 90));
  EXPECT_FALSE(member(90.5, "face_lying", 90));
  EXPECT_FALSE(member(-175, "face_lying", 90));
  EXPECT_FALSE(member(0, "face_lying", 45));
  ObjectLabel no_yaw = Head(0);
  no_yaw.face_yaw_deg.reset();
  EXPECT_FALSE(IsMemberOf(no_yaw, Spec("face_lying"), cfg.YawBin("face_lying"), 90));
  EXPECT_TRUE(IsMemberOf(no_yaw, Spec("face_lying"), {-180, 180}, 90));
  // Parts and instances.
  ObjectLabel hand = Head(0);
  hand.part = "hand_left";
  hand.face_yaw_deg.reset();
  EXPECT_TRUE(IsMemberOf(hand, Spec("hand"), {-180, 180}, 0));
  EXPECT_FALSE(IsMemberOf(hand, Spec("face_frontal"), {-20, 20}, 0));
  ObjectLabel victim = hand;
  victim.part.reset();
  EXPECT_TRUE(IsMemberOf(victim, Spec("victim"), {-180, 180}, 0));
  EXPECT_FALSE(IsMemberOf(victim, Spec("chair"), {-180, 180}, 0));
}

TEST(SampleFiltersTest, FiltersHoldAtTheirThresholds) {
  FilterOptions f;  // 20 px, 0.9 visible, 0 truncation
  Sample s;
  ObjectLabel o = Head(0);
  o.bbox_visible = {10, 10, 19, 40};
  EXPECT_EQ(ApplyFilters(o, Spec("face_frontal"), f, 400, 300, &s), FilterResult::kTooSmall);
  o.bbox_visible = {10, 10, 20, 40};
  EXPECT_EQ(ApplyFilters(o, Spec("face_frontal"), f, 400, 300, &s), FilterResult::kAccepted);
  EXPECT_EQ(s.training_box.w, 40);
  EXPECT_EQ(s.training_box.h, 40);
  o.visible_fraction = 0.89;
  EXPECT_EQ(ApplyFilters(o, Spec("face_frontal"), f, 400, 300, &s), FilterResult::kOccluded);
  o.visible_fraction = 0.9;
  o.truncation = 0.01;
  EXPECT_EQ(ApplyFilters(o, Spec("face_frontal"), f, 400, 300, &s), FilterResult::kTruncated);
  f.max_truncation = 0.2;
  EXPECT_EQ(ApplyFilters(o, Spec("face_frontal"), f, 400, 300, &s), FilterResult::kAccepted);
  // A chair box whose 2:3 training box cannot fit the image height.
  o.bbox_visible = {0, 0, 300, 250};
  EXPECT_EQ(ApplyFilters(o, Spec("chair"), f, 400, 300, &s), FilterResult::kNoTrainingBox);
}

}  // namespace
}  // namespace mjr::training
