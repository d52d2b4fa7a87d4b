// Shipped cases run end to end through the command line, each checked against its
// reference with the tolerance of the issue that asked for it (docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;

/// Runs `isphbs run` on a case (extra --set arguments appended) and returns its summary.
json run_case(const std::string& relative_case, const std::string& run_name, const std::string& extra = "") {
  const std::filesystem::path out = std::filesystem::path(ISPHBS_RUN_DIR) / run_name;
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(ISPHBS_BINARY) + " run " + ISPHBS_SOURCE_DIR + "/" + relative_case +
                          " --quiet --out " + out.string() + " " + extra;
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  std::ifstream f(out / "summary.json");
  EXPECT_TRUE(f.good()) << "no summary.json in " << out;
  json s = json::parse(f, nullptr, false);
  EXPECT_FALSE(s.is_discarded());
  return s;
}

const json& reference(const json& summary, const std::string& name) {
  for (const json& r : summary["references"])
    if (r["name"] == name) return r;
  static const json none;
  ADD_FAILURE() << "summary has no reference '" << name << "'";
  return none;
}

/// Still water after 3 s at d/dx = 40 (issue #2): pressure rms error < 1 % of ρgd — the
/// PPE rows are exact for the linear hydrostatic field, so what remains is the solver
/// tolerance plus the small motions the free surface allows; max |u| < 5·10⁻³ √(gd) — a
/// still tank must stay still; fluid-area drift < 0.5 %.
void expect_still(const json& s, double depth) {
  ASSERT_EQ(s["status"], "ok");
  const json& r = reference(s, "hydrostatic_pressure");
  EXPECT_LT(r["error"].get<double>(), 0.01);
  EXPECT_LT(s["fluid_max_speed"].get<double>(), 5.0e-3 * std::sqrt(9.81 * depth));
  EXPECT_LT(std::abs(s["volume_drift"].get<double>()), 5.0e-3);
  EXPECT_EQ(s["ppe_failures"].get<int>(), 0);
}

TEST(StillWater, FlatFloorStaysHydrostaticFor3s) {
  expect_still(run_case("cases/still_water/still_water.yaml", "still_water"), 0.4);
}

TEST(StillWater, SlopingFloorStaysHydrostaticFor3s) {
  expect_still(run_case("cases/still_water_slope/still_water_slope.yaml", "still_water_slope"), 0.4);
}

TEST(StillWater, SteppedFloorStaysHydrostaticFor3s) {
  expect_still(run_case("cases/still_water_step/still_water_step.yaml", "still_water_step"), 0.4);
}

/// Dam break at a/dx = 40 against the converged interFoam solution (references.md §3):
/// front within 5 % rms for t ≤ 0.12 s, column height within 3 % rms for t ≤ 0.4 s
/// (issue #2). Both solve the same equations; the air phase of interFoam and the
/// different front definitions (α = 0.5 vs the last particle + dx/2) account for a few
/// per cent at most.
TEST(DamBreak, FrontAndColumnFollowConvergedVof) {
  const json s = run_case("cases/dam_break/dam_break.yaml", "dam_break");
  ASSERT_EQ(s["status"], "ok");
  EXPECT_LT(reference(s, "front_vs_interfoam")["error"].get<double>(), 0.05);
  EXPECT_LT(reference(s, "column_vs_interfoam")["error"].get<double>(), 0.03);
}

/// Standing wave A = 0.02 m, kA = 0.063: the period of linear theory, within 1.5 %
/// (issue #2); the amplitude correction to the period is O((kA)²) ≈ 0.4 %.
TEST(StandingWave, PeriodMatchesLinearTheory) {
  const json s = run_case("cases/standing_wave/standing_wave.yaml", "standing_wave");
  ASSERT_EQ(s["status"], "ok");
  EXPECT_LT(reference(s, "period_vs_linear_theory")["error"].get<double>(), 0.015);
}

}  // namespace
