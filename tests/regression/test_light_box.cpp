// The light box (issue #3): a box of 150 kg/m³ (body/fluid density 0.15) released 2 cm
// below its draft must settle at its draft with implicit coupling
// (cases/light_box/light_box_absorbed.yaml: dx = 5 mm, absorbers at both ends of a 2.5 m
// tank). Labels `regression` and `long`: 75-100 minutes on 2 threads (docs/validation.md,
// "Light box with absorbers").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "tests/regression/regression_support.h"

namespace isphbs::regression {
namespace {

using nlohmann::json;

// Where the box must come to rest, from hydrostatics and the particle count alone: the box
// (width W, height H) floats with the draft d = (ρ_b/ρ) H, displacing W d of water; the
// N fluid particles of area dx² fill the tank of length L to (N dx² + W d)/L (the fill is
// clipped around the box at its release draft, so the level is not the case's 0.4 m); the
// centre sits H/2 − d above that level.
double rest_height(long fluid_particles) {
  constexpr double dx = 0.005, tank = 2.5, width = 0.3, height = 0.2, density_ratio = 0.15;
  const double draft = density_ratio * height;
  const double level = (fluid_particles * dx * dx + width * draft) / tank;
  return level - draft + 0.5 * height;
}

// "Settles at its draft" with the free box's bounds (Hydrostatics.FreeBoxAtItsDraftStaysPutFor4s):
// over the last 1.5 s of the run (6.5–8 s, 7–8.5 heave periods of about 0.95 s after the
// release) the centre stays within 0.2 dx of the rest height, i.e. the 20 mm (4 dx) release
// offset has decayed to below 5 % of itself, and the roll never exceeds 1° over the whole run.
// Measured (docs/validation.md): the heave decays irregularly, the tank's residual waves
// beating with it: extremes −1.56, +0.67, −1.19, +0.26, −0.47 mm at 3.15–5.45 s, so a run to
// 5.5 s with the window 4.5–5.5 s failed (1.19 mm, 0.24 dx, at 4.5 s); the roll peaks at
// 0.06°. The run to 8 s passes (session 13): 0.48 mm (0.096 dx) over 6.5–8 s, roll at most
// 0.062°, decaying after 4.1 s.
// "Without shrinking Δt" (the stability clause): every step is limited by the
// case's dt_max and by nothing else (not the CFL, not the body-acceleration limit), and the
// landing on output times (coupled_run.cpp: a gap r > Δt cut into ⌈r/Δt⌉ equal steps, each
// above Δt r/(r + Δt) > Δt/2) takes no step below half of it.
TEST(LightBoxWithAbsorbers, SettlesAtItsDraftWithImplicitCoupling) {
  const json s = run_case("cases/light_box/light_box_absorbed.yaml", "light_box_absorbed", "--threads 2");
  ASSERT_EQ(s["status"], "ok");
  EXPECT_NEAR(s["simulated_time"].get<double>(), 8.0, 1e-9);
  EXPECT_EQ(s["coupling_scheme_used"].get<std::string>().rfind("implicit", 0), 0u) << s["coupling_scheme_used"];
  const double dx = 0.005;
  const double rest = rest_height(s["particles"]["fluid"].get<long>());

  const json& limits = s["dt_limits"];
  EXPECT_EQ(limits.size(), 1u) << limits.dump();
  EXPECT_TRUE(limits.contains("dt_max")) << limits.dump();
  EXPECT_GT(s["dt_min"].get<double>(), 0.5e-3);

  const BodySeries b = read_body_series(run_dir("light_box_absorbed") / "bodies.csv", "box");
  ASSERT_GT(b.rows(), 100u);
  double heave_late = 0.0, roll = 0.0;
  std::size_t late_rows = 0;
  for (std::size_t r = 0; r < b.rows(); ++r) {
    roll = std::max(roll, std::abs(b["angle"][r]));
    if (b["time"][r] < 6.5 - 1e-9) continue;
    heave_late = std::max(heave_late, std::abs(b["y"][r] - rest));
    ++late_rows;
  }
  EXPECT_GE(late_rows, 30u);
  EXPECT_LT(heave_late, 0.2 * dx) << "rest height " << rest << " m";
  EXPECT_LT(roll, std::numbers::pi / 180.0);
}

}  // namespace
}  // namespace isphbs::regression
