// The schedule of an output written every `interval` of simulated time (output_schedule.h):
// its times are the multiples of the interval, cut at the run's end; a step that lands on
// one to rounding has reached it; after it, or after a run's end between two of them, the
// next multiple follows, none skipped.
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

}  // namespace
}  // namespace isphbs
