// Floating bodies against hydrostatics (issue #3): analytic references, not stored runs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sys/wait.h>

#include "regression_support.h"

namespace isphbs::regression {
namespace {

using nlohmann::json;

double mean_over(const BodySeries& s, const std::string& column, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t r = 0; r < s.rows(); ++r)
    if (s["time"][r] >= t0 && s["time"][r] <= t1) { sum += s[column][r]; ++n; }
  EXPECT_GT(n, 0);
  return n > 0 ? sum / n : NAN;
}

/// A fixed 0.3 × 0.2 m box at its draft T = 0.1 m, heeled 5°: a wall-sided body has
/// GZ = sin θ (GM + BM tan²θ / 2), GM = T/2 + B²/(12T) − H/2 = 0.025 m, so
/// M = −ρ g B T GZ = −0.6488 N·m/m and the buoyancy is ρ g B T = 294.3 N/m exactly.
/// The moment is 2 % of the buoyancy times the half-width: it is the difference of the
/// two sides' pressure moments, and the particle quadrature of a pressure that is linear
/// below the water line and zero above it is off by O(ρ g dx² B) at the two water lines
/// (≈ 3 % of M at dx = 0.01). Time mean over 0.1–0.3 s (the free surface beside the hull
/// flickers between particle layers): moment within 5 %, buoyancy within 0.5 % (issue
/// #3), horizontal force within 0.5 % of the buoyancy.
void expect_heeled_box_hydrostatics(const std::string& run_name, const std::string& settings) {
  const json s = run_case("cases/tilted_box_moment/tilted_box_moment.yaml", run_name, "--threads 2" + settings);
  ASSERT_EQ(s["status"], "ok");
  const BodySeries b = read_body_series(run_dir(run_name) / "bodies.csv", "box");
  const double theta = 5.0 * std::numbers::pi / 180.0, tt = 0.1, bb = 0.3;
  const double bm = bb * bb / (12.0 * tt), gm = tt / 2 + bm - 0.1;
  const double gz = std::sin(theta) * (gm + 0.5 * bm * std::tan(theta) * std::tan(theta));
  const double buoyancy = 1000.0 * 9.81 * bb * tt;
  const double moment = -buoyancy * gz;
  EXPECT_NEAR(mean_over(b, "mz", 0.1, 0.3), moment, 0.05 * std::abs(moment));
  EXPECT_NEAR(mean_over(b, "fy", 0.1, 0.3), buoyancy, 5e-3 * buoyancy);
  EXPECT_NEAR(mean_over(b, "fx", 0.1, 0.3), 0.0, 5e-3 * buoyancy);
}

TEST(Hydrostatics, HeeledBoxFeelsTheMetacentricRightingMoment) {
  expect_heeled_box_hydrostatics("tilted_box_moment", "");
}

TEST(Hydrostatics, HeeledBoxFeelsTheMetacentricRightingMomentWithWallsBehindTheSurface) {
  // The same references with the wall particles dx/2 inside the hull (method.md 15c): the
  // loads carry the wall pressure to the points of the hull it stands for (21b), and the
  // free-surface test sees the hull there (14); without the latter the fluid under the
  // heeled bottom read as free surface and the run blew up.
  expect_heeled_box_hydrostatics("tilted_box_moment_behind", " --set fluid.wall_layout=behind");
}

TEST(Hydrostatics, FreeBoxAtItsDraftStaysPutFor4s) {
  // Issue #3: a free 500 kg/m³ box placed at its draft stays within 0.2 dx in heave, 1° in
  // roll, and does not drift, for 4 s; its symmetric shape feels no moment (|M| below
  // 10⁻³ of buoyancy × half-width). dx = 0.02 keeps the run short; 0.2 dx = 4 mm.
  const double dx = 0.02;
  const json s = run_case("cases/floating_box_rest/floating_box_rest.yaml", "floating_box_4s",
                          "--threads 2 --set fluid.dx=0.02 --set time.end=4.0 --set time.output_interval=0.05");
  ASSERT_EQ(s["status"], "ok");
  const BodySeries b = read_body_series(run_dir("floating_box_4s") / "bodies.csv", "box");
  double heave = 0.0, roll = 0.0, drift = 0.0, moment = 0.0;
  for (std::size_t r = 0; r < b.rows(); ++r) {
    heave = std::max(heave, std::abs(b["y"][r] - 0.4));
    roll = std::max(roll, std::abs(b["angle"][r]));
    drift = std::max(drift, std::abs(b["x"][r] - 0.75));
    moment = std::max(moment, std::abs(b["mz"][r]));
  }
  EXPECT_LT(heave, 0.2 * dx);
  EXPECT_LT(roll, std::numbers::pi / 180.0);
  EXPECT_LT(drift, 0.2 * dx);
  EXPECT_LT(moment, 1e-3 * 294.3 * 0.15);
}

TEST(AddedMassInstability, ExplicitCouplingOfALightBoxStopsAndSaysWhy) {
  // Causin, Gerbeau & Nobile (2005): the staggered scheme diverges when the added mass
  // exceeds the body's own (here M_a/M ≈ 6 in heave). The run must stop within a few steps
  // with exit code 1 and a status naming the added-mass instability — never finish with
  // garbage — while the implicit scheme runs the same steps at the same Δt.
  const fs::path out = run_dir("light_box_explicit");
  fs::remove_all(out);
  const std::string cmd = std::string(ISPHBS_BINARY) + " run " + ISPHBS_SOURCE_DIR +
                          "/cases/light_box/light_box.yaml --quiet --threads 2 --set fluid.dx=0.02 --set time.end=0.1"
                          " --set coupling.scheme=explicit --out " + out.string();
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 1);
  std::ifstream f(out / "summary.json");
  const json s = json::parse(f, nullptr, false);
  ASSERT_FALSE(s.is_discarded());
  const std::string status = s["status"];
  EXPECT_NE(status.find("added-mass instability"), std::string::npos) << status;
  EXPECT_LT(s["simulated_time"].get<double>(), 0.02);
  const json implicit = run_case("cases/light_box/light_box.yaml", "light_box_implicit_0p1",
                                 "--threads 2 --set fluid.dx=0.02 --set time.end=0.1");
  EXPECT_EQ(implicit["status"], "ok");
  // Same Δt (up to the stretching that lands steps on output times, a few per cent).
  EXPECT_GE(implicit["dt_min"].get<double>(), 0.95 * s["dt_mean"].get<double>());
}

}  // namespace
}  // namespace isphbs::regression
