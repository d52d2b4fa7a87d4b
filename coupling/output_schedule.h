#pragma once
// When a run writes an output that comes every `interval` of simulated time (the snapshots
// and tables, time.output_interval; gauges.csv, output.gauge_interval when given;
// docs/case-format.md): at the times k × interval,
// k = 1, 2, …, and at the run's end. The time loop (coupled_run.cpp) shortens the steps
// before each such time so that one step lands on it, and writes the output at that step.
// Checkpoints (output.checkpoint_interval) use the same times without landing on them: one
// is written at the first snapshot step at or after each.
// The schedule is pure: the index k of the next time is the run's state (RunState), which a
// checkpoint stores, so that a restarted run keeps the schedule of the run it continues.
#include <algorithm>
#include <cmath>
#include <optional>

namespace isphbs {

struct OutputSchedule {
  double interval = 0.0;  ///< s of simulated time between outputs

  /// k × interval.
  double time_of(long k) const { return static_cast<double>(k) * interval; }

  /// Where the steps land next for this output: output time `next`, or the run's end if sooner.
  double target(long next, double t_end) const { return std::min(time_of(next), t_end); }

  /// Whether the step that ended at t has reached that target. The steps land on it, but t
  /// is a sum of steps and may fall short of it by rounding.
  bool reached(double t, long next, double t_end) const { return t >= target(next, t_end) - slack(); }

  /// The index of the first output time after an output written at t: t is a landed-on
  /// time (to rounding) or the run's end, which a restart may extend past the next time.
  long next_after(double t) const { return static_cast<long>(std::floor((t + slack()) / interval)) + 1; }

  /// How far short of a target a step that landed on it may fall.
  double slack() const { return 1e-9 * interval; }
};

/// Two output times of different schedules that the steps land on, `gap` apart.
struct ScheduleGap {
  double gap = 0.0;
  double earlier = 0.0, later = 0.0;  ///< s
};

/// The closest pair of times of `a` and `b` up to t_end that are not the same time: the
/// shortest step the time loop takes to land on both. Absent when every time of the sparser
/// schedule is one of the other's (a multiple of the denser interval).
std::optional<ScheduleGap> closest_times(const OutputSchedule& a, const OutputSchedule& b, double t_end);

}  // namespace isphbs
