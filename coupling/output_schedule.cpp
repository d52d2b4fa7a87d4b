#include "coupling/output_schedule.h"

namespace isphbs {

std::optional<ScheduleGap> closest_times(const OutputSchedule& a, const OutputSchedule& b, double t_end) {
  // A time of the sparser schedule splits the step between its two neighbours in the denser
  // one; the shorter part is the distance to the nearer neighbour. The checks bound both
  // counts (10^6 snapshots, 10^7 gauge rows), so the walk is short.
  const OutputSchedule& sparse = a.interval >= b.interval ? a : b;
  const OutputSchedule& dense = a.interval >= b.interval ? b : a;
  const double same = sparse.slack() + dense.slack();
  std::optional<ScheduleGap> closest;
  for (long k = 1; sparse.time_of(k) <= t_end; ++k) {
    const double t = sparse.time_of(k);
    const double below = dense.time_of(static_cast<long>(std::floor(t / dense.interval)));
    const double nearer = t - below <= below + dense.interval - t ? below : below + dense.interval;
    const double gap = std::abs(t - nearer);
    if (gap <= same || nearer > t_end) continue;  // one step lands on both, or the end comes first
    if (!closest || gap < closest->gap) closest = ScheduleGap{gap, std::min(t, nearer), std::max(t, nearer)};
  }
  return closest;
}

}  // namespace isphbs
