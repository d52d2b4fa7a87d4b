// Regression tests for the defects the reliability work of issue #6 found (docs/validation.md,
// "Reliability"), by the mutation test of the shipped cases, by probing every key with
// extreme --set values and by reading the scene builder: inputs that hung `isphbs check`,
// were refused by an exception that named no key and no line, or were accepted and then
// failed the run. Each must now be refused quickly with a CaseError at its key path and line.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "coupling/case_reader.h"
#include "coupling/scene.h"
#include "tests/coupling/case_test_support.h"

namespace isphbs {
namespace {

using namespace case_test;

// A 1 m x 0.4 m tank, walls to y = 0.6 (line 8).
const std::string kTank = R"(name: t
time: {end: 0.1}
fluid:
  dx: 0.02
  blocks:
    - box: {min: [0, 0], max: [1, 0.4]}
walls:
  - polyline: [[0, 0.6], [0, 0], [1, 0], [1, 0.6]]
)";

// A piston flume 3 m long; the maker is line 10.
const std::string kFlume = R"(name: f
time: {end: 0.1}
fluid:
  dx: 0.02
  blocks:
    - box: {min: [-0.2, 0], max: [3, 0.4]}
walls:
  - polyline: [[-0.2, 0.8], [-0.2, 0], [3, 0], [3, 0.8]]
waves:
  maker: {type: piston, x: 0.0, height: 0.06, period: 1.2, depth: 0.4, ramp: 1.2}
)";

/// Passes when reading `yaml` with `set` and building its scene fails with a CaseError at
/// `key_path`, line `line` (0: none, for a value given by --set), naming `text` — and
/// does so within a second (these inputs used to hang or fill the memory).
::testing::AssertionResult refused_quickly(const std::string& yaml, const std::vector<std::string>& set,
                                           const std::string& key_path, int line, const std::string& text) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const LoadedCase loaded = load_case_from_string(yaml, "case.yaml", set);
    build_scene(loaded);
  } catch (const CaseError& e) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string what = e.what();
    const std::string where = line > 0 ? "case.yaml:" + std::to_string(line) + ":" : "case.yaml: ";
    if (e.key_path != key_path || e.line != line || what.rfind(where, 0) != 0 ||
        what.find(key_path + ": ") == std::string::npos || what.find(text) == std::string::npos)
      return ::testing::AssertionFailure() << "wrong error: " << what;
    if (seconds > 1.0) return ::testing::AssertionFailure() << "refused, but after " << seconds << " s: " << what;
    return ::testing::AssertionSuccess() << what;
  }
  return ::testing::AssertionFailure() << "the scene was built";
}

// ---- a dx far too fine filled the memory (dx = 1e-9: `isphbs check` of still_water had
// not finished after 60 s, making wall particles by the billion), and so did absurd extents.

TEST(CaseRobustness, DxFarTooFineIsRefusedBeforeAnyParticleIsMade) {
  EXPECT_TRUE(refused_quickly(kTank, {"fluid.dx=1e-9"}, "fluid.dx", 4,
                              "dx = 1e-09 m would give about 4e+17 particles (4e+17 of them from fluid.blocks.0), "
                              "more than the 2e+07 a scene may hold"));
}
TEST(CaseRobustness, AnAbsurdlyLongWallIsRefusedNamingIt) {
  std::string yaml = kTank;
  yaml.replace(yaml.find("[1, 0.6]]"), 9, "[1, 1e9]]");  // as far as a point may lie
  EXPECT_TRUE(refused_quickly(yaml, {}, "fluid.dx", 4, "of them from walls.0"));
}
TEST(CaseRobustness, ALargeButPossibleSceneIsStillBuilt) {
  // 1 m x 0.4 m at dx = 2 mm: 1e5 fluid particles, far below the limit.
  const LoadedCase loaded = load_case_from_string(kTank, "case.yaml", {"fluid.dx=0.002"});
  EXPECT_LT(estimated_particles(loaded.config).total, 2e5);
  EXPECT_GT(build_scene(loaded).particles.size(), 1e5);
}
TEST(CaseRobustness, TheEstimateBoundsWhatIsBuilt) {
  for (const char* dx : {"fluid.dx=0.01", "fluid.dx=0.02", "fluid.dx=0.05"}) {
    const LoadedCase loaded = load_case_from_string(kFlume, "case.yaml", {dx});
    const double estimate = estimated_particles(loaded.config).total;
    const double built = static_cast<double>(build_scene(loaded).particles.size());
    EXPECT_GE(estimate, built) << dx;
    EXPECT_LT(estimate, 2.0 * built) << dx;
  }
}

// ---- found reading the scene builder: the floor search below a wave maker marched in
// steps of dx/8 over ten depths (4e11 steps for a depth of 1e8 m at dx = 0.02).

TEST(CaseRobustness, RelaxationMakerOfAHugeDepthIsRefusedQuickly) {
  std::string yaml = kFlume;
  yaml.replace(yaml.find("type: piston, x: 0.0,"), 21, "type: relaxation, from: 0.5, to: 2.0,");
  EXPECT_TRUE(refused_quickly(yaml, {"waves.maker.depth=1e8"}, "waves.maker.depth", 10,
                              "puts the floor at y = -1e+08"));
}

// ---- found probing keys with --set: exceptions of the wave theory and the wall builder
// escaped as plain messages with no key path and no line.

TEST(CaseRobustness, WaveMakerWithoutGravityIsRefusedAtGravity) {
  EXPECT_TRUE(refused_quickly(kFlume + "  absorber: {from: 2.0, to: 3.0}\n", {"fluid.gravity=[0, 0]"}, "fluid.gravity",
                              0, "a wave maker needs gravity, but |gravity| = 0"));
  // Too weak to be told from zero: its norm underflows.
  EXPECT_TRUE(refused_quickly(kFlume, {"fluid.gravity=[0, -1e-300]"}, "fluid.gravity", 0, "needs gravity"));
}
TEST(CaseRobustness, WavePeriodWithNoComputableWaveIsRefusedAtThePeriod) {
  std::string yaml = kFlume;
  yaml.replace(yaml.find("period: 1.2"), 11, "period: 1e-300");
  EXPECT_TRUE(refused_quickly(yaml, {}, "waves.maker.period", 10, "no wave of period 1e-300 s in depth 0.4 m"));
  yaml.replace(yaml.find("period: 1e-300"), 14, "period: 1e300");
  EXPECT_TRUE(refused_quickly(yaml, {}, "waves.maker.period", 10, "can be computed"));
}
TEST(CaseRobustness, WallFoldingBackOnItselfIsRefusedAtThePolyline) {
  std::string yaml = kTank;
  yaml.replace(yaml.find("[1, 0.6]]"), 9, "[0.5, 0]]");
  EXPECT_TRUE(refused_quickly(yaml, {}, "walls.0.polyline", 8,
                              "polyline segments 1 and 2 fold back onto each other at [1, 0]"));
}
TEST(CaseRobustness, WallPointsTooCloseForADistanceAreRefused) {
  EXPECT_TRUE(refused_quickly(kTank, {"walls.0.polyline=[[0, 0], [1e-300, 0]]"}, "walls.0.polyline", 0,
                              "points 0 and 1 coincide at [0, 0] (a zero-length segment)"));
}
TEST(CaseRobustness, BodyPolygonWithVerticesTooCloseForADistanceIsRefused) {
  // Vertices 3 and 4 are 1e-300 apart: they differ, but their distance underflows to 0.
  EXPECT_TRUE(refused_quickly(kTank + "bodies:\n  - {name: b, mass: 1, inertia: 1, position: [0.5, 0.3],\n"
                                      "     shape: {polygon: [[-0.1, -0.1], [0.1, -0.1], [0.1, 0.1], [1e-300, 0.1], [0, 0.1], "
                                      "[-0.1, 0.1]]}}\n",
                              {}, "bodies.0.shape.polygon", 11, "vertices 3 and 4 coincide"));
}

// ---- found by the mutation test (overlapping blocks, a body at 1e308) and by probing
// (pressure_floor): accepted, then the run failed.

TEST(CaseRobustness, OverlappingFluidBlocksAreRefused) {
  // A block given twice put two particles on every spot: the PPE failed at step 2.
  EXPECT_TRUE(refused_quickly(kTank, {"fluid.blocks=[{box: {min: [0, 0], max: [1, 0.4]}}, "
                                                      "{box: {min: [0.5, 0.2], max: [0.8, 0.3]}}]"},
                              "fluid.blocks.1", 5,
                              "overlaps fluid.blocks.0 (75 of its particles lie inside it): blocks must not overlap"));
  // Blocks that only touch are one body of water.
  const LoadedCase touching = load_case_from_string(
      kTank, "case.yaml",
      {"fluid.blocks=[{box: {min: [0, 0], max: [0.5, 0.4]}}, {box: {min: [0.5, 0], max: [1, 0.4]}}, "
       "{polygon: [[0, 0.4], [1, 0.4], [0.5, 0.5]]}]"});
  EXPECT_NO_THROW(build_scene(touching));
}
TEST(CaseRobustness, PointsBeyondAnyTankAreRefused) {
  // A body at x = 1e308 was "inside" the tank: its distance to the walls overflowed to +inf.
  EXPECT_TRUE(refused(kTank + "bodies:\n  - {name: b, shape: {box: {width: 0.2, height: 0.1}}, density: 500,\n"
                              "     position: [1e308, 0.3]}\n",
                      "bodies.0.position.0", 11, "must be in [-1e+09, 1e+09], got 1e308"));
  // The places given as one number have the same bound.
  EXPECT_TRUE(refused(kTank + "gauges: [{name: g, x: -1e10}]\n", "gauges.0.x", 9, "must be in [-1e+09, 1e+09]"));
  EXPECT_TRUE(refused(kTank, "fluid.still_water_level", 0, "must be in [-1e+09, 1e+09], got 1e308",
                      {"fluid.still_water_level=1e308"}));
}

TEST(CaseRobustness, APositivePressureFloorIsRefused) {
  // It raised every fluid pressure above the walls' and the first step blew the fluid apart.
  EXPECT_TRUE(refused(kTank, "fluid.pressure_floor", 0, "must be <= 0, got 1e300", {"fluid.pressure_floor=1e300"}));
}

// ---- found by the mutation test: an empty case file was "cannot be read".

TEST(CaseRobustness, EmptyCaseFileIsEmptyNotUnreadable) {
  TempDir dir;
  const fs::path file = dir.write("case.yaml", "");
  try {
    load_case(file, {});
    FAIL() << "an empty file was accepted";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.message, "the case file is empty") << e.what();
  }
}

// ---- limits found missing in the audit: runs that could never finish, a lumped line
// of 2e9 segments (as many nodes allocated).

TEST(CaseRobustness, MillionsOfSnapshotsAreRefused) {
  EXPECT_TRUE(refused_quickly(kTank, {"time.output_interval=1e-300"}, "time.output_interval", 0,
                              "end / output_interval = 1e+299 snapshots, more than 1e+06"));
}
TEST(CaseRobustness, TensOfMillionsOfGaugeRowsAreRefused) {
  EXPECT_TRUE(refused_quickly(kTank, {"output.gauge_interval=1e-300"}, "output.gauge_interval", 0,
                              "end / gauge_interval = 1e+299 rows of gauges.csv, more than 1e+07"));
}
TEST(CaseRobustness, ATimeStepTooSmallToAdvanceTheClockIsRefused) {
  EXPECT_TRUE(refused_quickly(kTank, {"time.dt_max=1e-20"}, "time.dt_max", 0, "steps at least, more than 1e+12"));
}
TEST(CaseRobustness, LumpedLineOfMillionsOfSegmentsIsRefusedByTheSchema) {
  EXPECT_TRUE(refused(kTank + "bodies:\n  - {name: b, shape: {box: {width: 0.2, height: 0.1}}, density: 500, "
                              "position: [0.5, 0.4]}\n"
                              "moorings:\n  - {name: m, type: lumped, body: b, fairlead: [0, 0], anchor: [0.5, 0], "
                              "length: 0.5, EA: 1e4, mass_per_length: 0.1, segments: 2000000000}\n",
                      "moorings.0.segments", 12, "must be in [1, 10000], got 2000000000"));
}

}  // namespace
}  // namespace isphbs
