// The soak (issue #6): a moored box in regular waves for 100 wave periods at a coarse
// resolution (cases/soak_moored_box). Labels `regression` and `long`: 30-60 minutes on 2
// threads, so the default test command leaves it out (docs/validation.md, "Soak").
#include <gtest/gtest.h>

#include <cmath>

#include "tests/regression/regression_support.h"

namespace isphbs::regression {
namespace {

using nlohmann::json;

// What a user leaving a long run overnight needs of it:
//  - it reaches its end (status ok: no blow-up, no coupling divergence, no lost particles);
//  - the fluid area drifts by less than 0.5 % (the bound; measured +0.12 %);
//  - memory stays flat: the resident set at the end within 2 MiB of its value at the first
//    snapshot. Before HDF5's metadata was evicted on close it grew by about 35 kB per
//    snapshot, 7 MiB over this run's 240 (measured 39.8 -> 47.0 MB); what remains is
//    allocator slack and the neighbour lists' growth to the fullest step, +1.3 MiB measured
//    on 1 thread (in two steps before t = 71 s, flat after) and +1.5 MiB on 2 threads.
TEST(SoakMooredBox, HundredWavePeriodsWithoutBlowUpAreaDriftOrMemoryGrowth) {
  const json s = run_case("cases/soak_moored_box/soak_moored_box.yaml", "soak_moored_box", "--threads 2");
  ASSERT_EQ(s["status"], "ok");
  EXPECT_NEAR(s["simulated_time"].get<double>(), 120.0, 1e-9);
  EXPECT_EQ(s["particles_lost"].get<long>(), 0);
  EXPECT_LT(std::abs(s["volume_drift"].get<double>()), 5.0e-3);
  const json& m = s["memory"];
  EXPECT_GT(m["resident_mb_first_output"].get<double>(), 0.0);
  EXPECT_LT(m["resident_mb_end"].get<double>() - m["resident_mb_first_output"].get<double>(), 2.0);
}

}  // namespace
}  // namespace isphbs::regression
