#include "training/dataset/job_plan.h"

#include <gtest/gtest.h>

#include <set>

#include "training/dataset/classes.h"

namespace mjr::training {
namespace {

DatasetConfig TwoClasses() {
  DatasetConfig c;
  c.worlds = {"a", "b", "c"};
  c.classes = {{"chair", 5, 2}, {"face_frontal", 3, 0}};
  c.viewpoint.images_per_scene = 4;
  return c;
}

TEST(JobPlanTest, JobsAreNumberedClassByClassPositivesFirst) {
  const auto jobs = PlanJobs(TwoClasses());
  ASSERT_EQ(jobs.size(), 10u);  // 5 + 2 + 3
  EXPECT_TRUE(jobs[4].positive);
  EXPECT_FALSE(jobs[5].positive);
  EXPECT_EQ(jobs[7].class_index, ClassIndex("face_frontal"));
  // Batches of 4 cycle through the worlds: jobs 0-3 "a", 4-7 "b", 8-9 "c".
  EXPECT_EQ(jobs[3].world, "a");
  EXPECT_EQ(jobs[4].world, "b");
  EXPECT_EQ(jobs[9].batch, 2);
  EXPECT_EQ(jobs[9].world, "c");
  EXPECT_EQ(ImageName(42), "000042.png");
}

TEST(JobPlanTest, ShardsAreDisjointAndCoverEveryJob) {
  const auto jobs = PlanJobs(TwoClasses());
  for (int n = 1; n <= 4; ++n) {
    std::multiset<int> owned;
    for (int k = 1; k <= n; ++k) {
      const Shard s = Shard::Parse(std::to_string(k) + "/" + std::to_string(n));
      for (const Job& j : jobs) {
        if (s.Owns(j)) owned.insert(j.index);
      }
    }
    EXPECT_EQ(owned.size(), jobs.size());
    EXPECT_EQ(std::set<int>(owned.begin(), owned.end()).size(), jobs.size());
  }
  // Scene seeds depend on the batch only.
  EXPECT_EQ(SceneSeed(7, 2), SceneSeed(7, 2));
  EXPECT_NE(SceneSeed(7, 2), SceneSeed(7, 3));
}

TEST(JobPlanTest, BadShardTextIsRejected) {
  for (const char* bad : {"0/2", "3/2", "1/0", "1", "a/b", "1/2x"}) {
    EXPECT_THROW(Shard::Parse(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace mjr::training
