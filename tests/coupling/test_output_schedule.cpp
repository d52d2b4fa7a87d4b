// The schedule of an output written every `interval` of simulated time (output_schedule.h):
// its times are the multiples of the interval, cut at the run's end; a step that lands on
// one to rounding has reached it; after it, or after a run's end between two of them, the
// next multiple follows, none skipped; and of two schedules, the closest pair of times is
// found by brute force over the sparser one.
#include <gtest/gtest.h>

#include "coupling/output_schedule.h"

namespace isphbs {
namespace {

TEST(OutputSchedule, TimesAreTheMultiplesOfTheIntervalCutAtTheEnd) {
  const OutputSchedule every{0.01};
  EXPECT_DOUBLE_EQ(every.time_of(3), 0.03);
  EXPECT_DOUBLE_EQ(every.target(3, 1.0), 0.03);
  EXPECT_DOUBLE_EQ(every.target(3, 0.025), 0.025);  // the end comes first
}

TEST(OutputSchedule, AStepThatLandsOnATimeToRoundingHasReachedIt) {
  const OutputSchedule every{0.01};
  // 0.1 + 0.2 != 0.3 in binary: a sum of steps falls short of the time it lands on.
  double t = 0.0;
  for (int k = 0; k < 10; ++k) t += 0.003;
  EXPECT_NE(t, 0.03);
  EXPECT_TRUE(every.reached(t, 3, 1.0));
  EXPECT_FALSE(every.reached(0.0299, 3, 1.0));  // a step short of it has not
  EXPECT_TRUE(every.reached(0.025, 3, 0.025));  // the end, sooner than the time, is reached
}

TEST(OutputSchedule, AfterAnOutputAtALandedTimeTheNextMultipleFollows) {
  const OutputSchedule every{0.01};
  EXPECT_EQ(every.next_after(0.0), 1);
  EXPECT_EQ(every.next_after(0.03), 4);
  EXPECT_EQ(every.next_after(0.03 - 1e-12), 4);  // short of it by rounding
  EXPECT_EQ(every.next_after(0.03 + 1e-12), 4);  // past it by rounding
}

TEST(OutputSchedule, AfterARunEndBetweenTwoTimesTheNextOneIsNotSkipped) {
  // A run that ended at 0.106 s and is extended by --restart writes 0.11 s next, not 0.12 s.
  const OutputSchedule every{0.01};
  EXPECT_EQ(every.next_after(0.106), 11);
  EXPECT_EQ(every.next_after(0.104), 11);
}

TEST(OutputSchedule, TheClosestTimesOfTwoSchedulesAreTheShortestStepThatLandsOnBoth) {
  const OutputSchedule snapshots{0.1};
  // Gauges every 0.01 s: every snapshot is a gauge time, no step is shorter than 0.01 s.
  EXPECT_FALSE(closest_times(snapshots, OutputSchedule{0.01}, 1.0));
  EXPECT_FALSE(closest_times(OutputSchedule{0.01}, snapshots, 1.0));  // either order
  // Every 0.03 s: 0.09 and 0.1 s (or 0.2 and 0.21 s, ...), 0.01 s apart, are the closest;
  // 0.3 s is both.
  const auto thirds = closest_times(snapshots, OutputSchedule{0.03}, 1.0);
  ASSERT_TRUE(thirds);
  EXPECT_NEAR(thirds->gap, 0.01, 1e-12);
  EXPECT_NEAR(thirds->later - thirds->earlier, thirds->gap, 1e-15);
  // Every 0.0333 s: 0.0999 s lands 1e-4 s before the snapshot of 0.1 s.
  const auto near_thirds = closest_times(snapshots, OutputSchedule{0.0333}, 1.0);
  ASSERT_TRUE(near_thirds);
  EXPECT_NEAR(near_thirds->gap, 1e-4, 1e-12);
  EXPECT_NEAR(near_thirds->earlier, 0.0999, 1e-12);
  // Times after the end do not count: up to 0.05 s there is no snapshot to be near.
  EXPECT_FALSE(closest_times(snapshots, OutputSchedule{0.0333}, 0.05));
}

}  // namespace
}  // namespace isphbs
