// Bodies in waves (issue #4), the long runs: label `long` as well as `regression`, so that
// `ctest -L regression` (or `ctest --preset long`) runs them and the default test command
// does not (each takes 15-40 minutes on 2 threads; docs/validation.md has the numbers).
//  - Ren et al. (2015): the free box in the piston flume against the experiment's heave and
//    roll half-ranges and its surge drift, and the same box in the shorter flume of the
//    relaxation-zone variant;
//  - the moored box in steep waves: runs to its end with lines that never push and a
//    bounded surge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/regression/regression_support.h"

namespace isphbs::regression {
namespace {

using nlohmann::json;

/// Half-range (max − min)/2 and mean of q over consecutive whole windows [t0 + iT, t0 + (i+1)T]
/// that hold at least 8 samples, as cases/ren2015_floating_box/analyse_motion.py computes them.
struct PerPeriod {
  std::vector<double> half_range, mean;
};
PerPeriod per_period(const std::vector<double>& t, const std::vector<double>& q, double t0, double period) {
  PerPeriod p;
  for (double a = t0; a + period <= t.back() + 1e-9; a += period) {
    double lo = 1e300, hi = -1e300, sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < a - 1e-9 || t[i] > a + period + 1e-9) continue;
      lo = std::min(lo, q[i]);
      hi = std::max(hi, q[i]);
      sum += q[i];
      ++n;
    }
    if (n < 8) continue;
    p.half_range.push_back(0.5 * (hi - lo));
    p.mean.push_back(sum / n);
  }
  return p;
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? std::nan("") : s / static_cast<double>(v.size());
}

/// Mean change of consecutive window means: the drift per period.
double drift_of(const std::vector<double>& window_means) {
  std::vector<double> d;
  for (std::size_t i = 1; i < window_means.size(); ++i) d.push_back(window_means[i] - window_means[i - 1]);
  return mean_of(d);
}

/// The bounds for the Ren box against the experiment, from a run's bodies.csv: per
/// wave period T = 1.2 s, the run's windows from t0 to its end (at least `windows` of them)
/// against the experiment's five, which tile its record (1.81-8.88 s; its time origin is not
/// the run's, so phases are not compared): heave half-range within 15 %, roll within 25 %,
/// surge drift in +x, and every motion and load finite. Prints the figures under `label`.
void expect_ren_experiments_motions(const std::string& run_name, double t0, std::size_t windows, const char* label,
                                    double wall_time) {
  const BodySeries run = read_body_series(run_dir(run_name) / "bodies.csv", "box");
  const BodySeries exp = read_body_series(
      fs::path(ISPHBS_SOURCE_DIR) / "cases/ren2015_floating_box/reference/ren2015_floating_box_motion.csv", "");
  ASSERT_GT(exp.rows(), 100u);
  constexpr double kPeriod = 1.2, kDegree = 180.0 / 3.141592653589793;
  std::vector<double> roll_deg;
  for (double a : run["angle"]) roll_deg.push_back(a * kDegree);
  const PerPeriod heave = per_period(run["time"], run["y"], t0, kPeriod);
  const PerPeriod roll = per_period(run["time"], roll_deg, t0, kPeriod);
  const PerPeriod surge = per_period(run["time"], run["x"], t0, kPeriod);
  const double t_exp = exp["time"].front();
  const PerPeriod heave_exp = per_period(exp["time"], exp["heave"], t_exp, kPeriod);
  const PerPeriod roll_exp = per_period(exp["time"], exp["roll_deg"], t_exp, kPeriod);
  ASSERT_GE(heave.half_range.size(), windows) << "the run must cover " << windows << " periods after t0 = " << t0;
  ASSERT_EQ(heave_exp.half_range.size(), 5u);
  const double h = mean_of(heave.half_range), h_exp = mean_of(heave_exp.half_range);
  const double r = mean_of(roll.half_range), r_exp = mean_of(roll_exp.half_range);
  EXPECT_NEAR(h / h_exp, 1.0, 0.15) << "heave half-range " << h << " m, experiment " << h_exp << " m";
  EXPECT_NEAR(r / r_exp, 1.0, 0.25) << "roll half-range " << r << " deg, experiment " << r_exp << " deg";
  const double drift = drift_of(surge.mean);
  EXPECT_GT(drift, 0.0) << "the box must drift in the wave direction (+x)";
  for (const char* c : {"x", "y", "angle", "fx", "fy", "mz"})
    for (double v : run[c]) ASSERT_TRUE(std::isfinite(v)) << c;
  std::printf("%s: heave half-range %.4f m (experiment %.4f, %+.1f %%), roll %.2f deg (%.2f, %+.1f %%), "
              "surge drift %.4f m per period; wall time %.1f s\n",
              label, h, h_exp, 100.0 * (h / h_exp - 1.0), r, r_exp, 100.0 * (r / r_exp - 1.0), drift, wall_time);
}

TEST(RenFloatingBox, HeaveAndRollHalfRangesMatchTheExperimentAndTheBoxDriftsWithTheWaves) {
  // Issue #4: "Ren 2015 at dx = 10 mm: heave and roll half-ranges within 15 % and 25 % of
  // the experiment, surge drift in the wave direction" — the case as shipped (dx = 0.01 m,
  // 9 s; about 35 min on 2 threads). Not at dx = 0.02, although it is 7x cheaper: there the
  // motion depends on the step sequence beyond these bounds (output every 0.1 s: heave
  // −6.8 %, roll −17.6 %; every 0.05 s, the shipped interval: −15.1 %, +27.2 %, the two
  // parting from t ≈ 5 s; docs/validation.md). The run's windows start at t0 = 4.0 s, when
  // the ramped train (ramp 1.2 s) has passed the box, x/c_g + ramp + T with x = 1.8 m from
  // the paddle and c_g = 1.121 m/s (linear, kd = 1.298). Measured (1 thread, the same
  // case, session 10): heave −2.6 %, roll −14.3 %, drift 0.144 m per period; this test on
  // the session-18 code, 2 threads: −5.3 %, −12.3 %, 0.161 m. What this holds is the
  // issue's 10 mm figure, not a converged one: at 10 mm the fluid leaves the hull at the
  // water line and slams back, which raises the roll; at 5 mm it keeps the contact and the
  // roll is −34 % (docs/validation.md, Session 18).
  const json s = run_case("cases/ren2015_floating_box/ren2015_floating_box.yaml", "ren2015_dx10", "--threads 2");
  ASSERT_FALSE(s.is_discarded());
  ASSERT_EQ(s["status"], "ok");
  expect_ren_experiments_motions("ren2015_dx10", 4.0, 4, "Ren 2015, dx = 0.01", s.value("wall_time_s", 0.0));
}

TEST(RenRelaxationVariant, RunsItsNineSecondsAndKeepsTheExperimentsHeaveAndRoll) {
  // Issue #4: "a relaxation-zone variant on a shorter domain giving the same motions within
  // 5 % at lower cost" — cases/ren2015_floating_box/ren2015_relaxation.yaml as shipped
  // (dx = 0.01 m, 6.54 m of flume, 9 s; about 34 min on 2 threads). Before the blend faded
  // out at the inlet's outer end (method.md eq. 39b) this run blew up at 5.86 s from the
  // jump there; it must now run to its end. The 5 % against the piston case is not asserted
  // here: a step 3.8 % shorter moves the roll of either case alone by 10-15 % at this dx,
  // so one pair of runs cannot show it (docs/validation.md, Ren et al., session 21; the
  // heave came within 2.2 % in all four pairings). What is held is what the piston case's
  // test holds, the bounds against the experiment: heave within 15 %, roll within
  // 25 %, drift in the wave direction, over the windows from t0 = 2.94 s (x = 0.6 m from
  // the inlet's inner edge: x/c_g + ramp + T, as analyse_motion.py). Measured: heave
  // −5.8 %, roll −2.2 %, drift 0.145 m per period (as shipped, 1 and 2 threads alike);
  // with time.dt_max 0.98 ms −4.7 %, −11.0 %, 0.129 m.
  const json s = run_case("cases/ren2015_floating_box/ren2015_relaxation.yaml", "ren2015_relaxation_dx10",
                          "--threads 2");
  ASSERT_FALSE(s.is_discarded());
  ASSERT_EQ(s["status"], "ok");
  ASSERT_NEAR(s.value("simulated_time", 0.0), 9.0, 1e-9);
  expect_ren_experiments_motions("ren2015_relaxation_dx10", 2.94, 5, "Ren 2015 relaxation variant, dx = 0.01",
                                 s.value("wall_time_s", 0.0));
}

TEST(MooredBoxInSteepWaves, RunsToTheEndWithLinesThatPullWhenTautAndNeverPushWhenSlack) {
  // Issue #4: "A moored box in steep waves (H = 0.15 m, T = 1.6 s, d = 0.45 m) runs to the
  // end with lines that never push, bounded surge, no NaN." cases/moored_box_waves, as
  // shipped (dx = 0.02 m, 16 s: ten periods, eight after the ramp). The two lumped lines
  // (L = 0.45 m, EA = 2.9e3 N/m) hang slack at rest (chord 0.403 m) and go taut in the
  // waves. From each output's box pose, the chord c from fairlead to anchor:
  //  - taut, c > 1.01 L: the line must pull at least as the elastic bar its chord implies,
  //    T ≥ 0.95 EA (c/L − 1). A curved line is longer than its chord, so its strain is at
  //    least the chord's; its weight and drag (below 1 N/m) are under 3.5 % of the 29 N/m
  //    of a 1 % strain. Measured: T / (EA (c/L − 1)) = 0.995-1.064 (axial damping above 1).
  //  - slack, c < 0.95 L: no push and no pull beyond the line's own weight and motion:
  //    T < 5 w L = 1.1 N/m, w = 0.49 N/m the submerged weight (the static catenary holds
  //    0.20 N/m; measured peak 0.78 N/m), against taut peaks of 170-240 N/m.
  //  - bounded surge: the mean x over each period after the ramp within a quarter box width
  //    (0.1 m) of the start (measured within 0.04 m).
  const json s = run_case("cases/moored_box_waves/moored_box_waves.yaml", "moored_box_waves", "--threads 2");
  ASSERT_FALSE(s.is_discarded());
  ASSERT_EQ(s["status"], "ok");
  ASSERT_NEAR(s.value("simulated_time", 0.0), 16.0, 1e-9);
  const BodySeries box = read_body_series(run_dir("moored_box_waves") / "bodies.csv", "box");
  ASSERT_GT(box.rows(), 300u);
  for (const char* c : {"x", "y", "angle", "vx", "vy", "omega", "fx", "fy", "mz"})
    for (double v : box[c]) ASSERT_TRUE(std::isfinite(v)) << c;
  constexpr double kL = 0.45, kEA = 2.9e3, kX0 = 2.5;
  const double w = (0.0607 - 1000.0 * 3.141592653589793 * 3.656e-3 * 3.656e-3 / 4.0) * 9.81;
  struct Line {
    const char* name;
    double fairlead_x, anchor_x;  // body frame; world (anchor on the floor)
  };
  for (const Line& line : {Line{"upwave", -0.2, 2.1}, Line{"downwave", 0.2, 2.9}}) {
    const LineSeries t = read_line_series(run_dir("moored_box_waves") / "moorings.csv", line.name);
    ASSERT_EQ(t.time.size(), box.rows()) << line.name;
    int taut = 0, slack = 0;
    double peak = 0.0, worst_taut = 1e300, worst_slack = 0.0;
    for (std::size_t r = 0; r < box.rows(); ++r) {
      ASSERT_NEAR(t.time[r], box["time"][r], 1e-9);
      ASSERT_TRUE(std::isfinite(t.fairlead[r]) && t.fairlead[r] >= 0.0) << line.name << " at t = " << t.time[r];
      const double a = box["angle"][r];
      const double px = box["x"][r] + line.fairlead_x * std::cos(a) + 0.1 * std::sin(a);
      const double py = box["y"][r] + line.fairlead_x * std::sin(a) - 0.1 * std::cos(a);
      const double chord = std::hypot(px - line.anchor_x, py);
      peak = std::max(peak, t.fairlead[r]);
      if (chord > 1.01 * kL) {
        ++taut;
        const double ratio = t.fairlead[r] / (kEA * (chord / kL - 1.0));
        worst_taut = std::min(worst_taut, ratio);
        EXPECT_GE(ratio, 0.95) << line.name << " taut at t = " << t.time[r] << " s pulls too little";
      } else if (chord < 0.95 * kL) {
        ++slack;
        worst_slack = std::max(worst_slack, t.fairlead[r]);
        EXPECT_LT(t.fairlead[r], 5.0 * w * kL) << line.name << " slack at t = " << t.time[r] << " s";
      }
    }
    EXPECT_GT(taut, 10) << line.name << " never went taut: the waves did not load the moorings";
    EXPECT_GT(slack, 10) << line.name << " never went slack";
    std::printf("%s: %d taut rows (T / EA strain >= %.3f), %d slack rows (T <= %.3f N/m), peak %.1f N/m\n",
                line.name, taut, worst_taut, slack, worst_slack, peak);
  }
  const PerPeriod surge = per_period(box["time"], box["x"], 3.2 + 1.6, 1.6);
  ASSERT_GE(surge.mean.size(), 6u);
  for (double m : surge.mean) EXPECT_NEAR(m, kX0, 0.1) << "period-mean surge";
  std::printf("moored box: period-mean x %.4f-%.4f m; wall time %.1f s\n",
              *std::min_element(surge.mean.begin(), surge.mean.end()),
              *std::max_element(surge.mean.begin(), surge.mean.end()), s.value("wall_time_s", 0.0));
}

}  // namespace
}  // namespace isphbs::regression
