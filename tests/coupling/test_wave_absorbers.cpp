// Absorbing zones of `waves.absorber` (coupling/wave_absorbers.h): which tank end each zone
// absorbs toward, what the scene builds and says, and, in a sloshing tank, that a zone at
// the left end damps as the mirror image of one at the right and that zones at both ends
// drain the tank faster than one.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/case_reader.h"
#include "coupling/coupled_run.h"
#include "coupling/scene.h"
#include "tests/coupling/case_test_support.h"
#include "coupling/wave_absorbers.h"

namespace isphbs {
namespace {

// The case_test tank (lines 1-9), waves or bodies appended from line 10.
const std::string& kTank = case_test::kTank;

Scene scene_of(const std::string& yaml) { return build_scene(load_case_from_string(yaml, "case.yaml", {})); }

bool described(const Scene& scene, const std::string& text) {
  return std::any_of(scene.description.begin(), scene.description.end(),
                     [&](const std::string& line) { return line.find(text) != std::string::npos; });
}

bool warned(const Scene& scene, const std::string& text) {
  return std::any_of(scene.warnings.begin(), scene.warnings.end(),
                     [&](const std::string& line) { return line.find(text) != std::string::npos; });
}

// ---- orientation and scene ----

TEST(WaveAbsorbers, TankEndsAreTheWallsOrElseTheFluidBlocks) {
  const LoadedCase walled = load_case_from_string(kTank, "case.yaml", {});
  EXPECT_EQ(tank_ends(walled.config).left, -0.5);
  EXPECT_EQ(tank_ends(walled.config).right, 3.0);
  const LoadedCase open = load_case_from_string(
      "name: t\ntime: {end: 1}\nfluid:\n  dx: 0.04\n  blocks:\n    - box: {min: [0, 0], max: [1, 0.4]}\n"
      "    - polygon: [[1, 0], [2.5, 0], [1, 0.4]]\n",
      "case.yaml", {});
  EXPECT_EQ(tank_ends(open.config).left, 0.0);
  EXPECT_EQ(tank_ends(open.config).right, 2.5);
}

TEST(WaveAbsorbers, EachZoneAbsorbsTowardTheTankEndItIsNearer) {
  const Scene scene = scene_of(kTank + R"(waves:
  absorber:
    - {type: relaxation, from: -0.5, to: 0.5}
    - {type: relaxation, from: 2.0, to: 3.0}
)");
  ASSERT_EQ(scene.relaxation_zones.size(), 2u);
  const RelaxationZone &left = scene.relaxation_zones[0], &right = scene.relaxation_zones[1];
  EXPECT_FALSE(left.wave || right.wave);  // both toward still water
  // The weight reaches 0 (χ = 1) at the wall of each zone's own end.
  EXPECT_EQ(left.coordinate(-0.5), 1.0);
  EXPECT_EQ(left.coordinate(0.5), 0.0);
  EXPECT_EQ(right.coordinate(3.0), 1.0);
  EXPECT_EQ(right.coordinate(2.0), 0.0);
  EXPECT_TRUE(described(scene, "absorber 0: relaxation zone x in [-0.5, 0.5] m towards still water at y = 0.4, "
                               "absorbing toward the left end (still at x = -0.5, the tank end it is nearer)"));
  EXPECT_TRUE(described(scene, "absorber 1: relaxation zone x in [2, 3] m"));
  EXPECT_TRUE(described(scene, "absorbing toward the right end (still at x = 3, the tank end it is nearer)"));
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(WaveAbsorbers, TheSingleMapStillAbsorbsTowardTheRightEnd) {
  const Scene scene = scene_of(kTank + "waves:\n  absorber: {from: 2.0, to: 3.0}\n");
  ASSERT_EQ(scene.relaxation_zones.size(), 1u);
  EXPECT_EQ(scene.relaxation_zones[0].x_inner, 2.0);
  EXPECT_EQ(scene.relaxation_zones[0].x_outer, 3.0);
  EXPECT_TRUE(described(scene, "absorber: relaxation zone x in [2, 3] m towards still water"));
}

TEST(WaveAbsorbers, AZoneMidwayGoesRightAndAGivenEndOverridesTheNearerOneWithAWarning) {
  // [0.75, 1.75] lies 1.25 m from either wall: a tie goes to the right, as the one absorber always did.
  const Scene tie = scene_of(kTank + "waves:\n  absorber: [{from: 0.75, to: 1.75}]\n");
  EXPECT_EQ(tie.relaxation_zones[0].x_outer, 1.75);
  const Scene turned = scene_of(kTank + "waves:\n  absorber:\n    - {from: -0.5, to: 0.5, end: right}\n"
                                        "    - {from: 2.0, to: 3.0, end: right}\n");
  EXPECT_EQ(turned.relaxation_zones[0].x_outer, 0.5);
  EXPECT_TRUE(described(turned, "absorbing toward the right end (still at x = 0.5, as end: right)"));
  EXPECT_TRUE(warned(turned, "waves.absorber.0.end: the zone is nearer the left end of the tank, but end: right holds "
                             "the water still at x = 0.5"));
  EXPECT_EQ(turned.warnings.size(), 1u);  // the second zone's end is the one it is nearer
}

TEST(WaveAbsorbers, ShortZonesAreWarnedAboutByTheirEntry) {
  const Scene scene = scene_of(kTank + "waves:\n  maker: {type: piston, x: 0.0, height: 0.06, period: 1.2, depth: 0.4}\n"
                                       "  absorber:\n    - {from: 2.0, to: 3.0}\n");
  EXPECT_TRUE(warned(scene, "waves.absorber.0: the zone is "));
  EXPECT_TRUE(described(scene, "absorber 0: relaxation zone x in [2, 3] m"));
  EXPECT_TRUE(described(scene, "wavelengths long"));
}

// ---- a sloshing tank ----

// A closed 2 m tank, 0.5 m deep, with the standing wave eta = A cos(pi x), A = 0.04 m = dx:
// antinodes at both walls and the middle, T = 1.18 s (omega^2 = g k tanh(k d)). The case
// is symmetric about x = 1, so a zone over [0, 0.5] absorbing toward the left wall is the
// mirror image of one over [1.5, 2] absorbing toward the right wall.
const std::string kSloshingTank = R"(name: sloshing
time: {end: 2.4, cfl: 0.2, dt_max: 2.0e-3, output_interval: 0.02}
fluid:
  dx: 0.04
  solver: {method: bicgstab, preconditioner: jacobi, tolerance: 1.0e-6, max_iterations: 1000}
  still_water_level: 0.5
  blocks:
    - box: {min: [0.0, 0.0], max: [2.0, 0.5]}
      surface: {amplitude: 0.04, wavenumber: 3.14159265358979, phase: 0.0}
walls:
  - polyline: [[0.0, 0.9], [0.0, 0.0], [2.0, 0.0], [2.0, 0.9]]
output:
  fields: [velocity, kind]
)";

/// Mean kinetic energy of the fluid (J per metre of span) over the snapshots of each of the
/// two periods, [0, 1.2) and [1.2, 2.4] s: the mean over a period is half the wave energy left.
struct PeriodEnergies {
  double first = 0.0, second = 0.0;
};

PeriodEnergies sloshing_energies(const std::string& absorber, const std::string& name) {
  const LoadedCase loaded = load_case_from_string(kSloshingTank, "case.yaml", {"waves.absorber=" + absorber});
  const auto dir = std::filesystem::temp_directory_path() / ("isphbs_absorbers_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const RunOutcome outcome = run_case(loaded, build_scene(loaded), RunOptions{dir, true});
  EXPECT_TRUE(outcome.ok()) << outcome.status;
  const double mass = 1000.0 * 0.04 * 0.04;  // rho dx^2
  PeriodEnergies e;
  int first = 0, second = 0;
  const H5::H5File file((dir / "particles.h5").string(), H5F_ACC_RDONLY);
  const H5::Group snapshots = file.openGroup("/snapshots");
  for (hsize_t s = 0; s < snapshots.getNumObjs(); ++s) {
    const H5::Group snap = snapshots.openGroup(snapshots.getObjnameByIdx(s));
    double t = 0.0;
    snap.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &t);
    const H5::DataSet velocity = snap.openDataSet("velocity"), kind = snap.openDataSet("kind");
    const auto n = static_cast<std::size_t>(kind.getSpace().getSimpleExtentNpoints());
    std::vector<double> v(2 * n);
    std::vector<int> k(n);
    velocity.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    kind.read(k.data(), H5::PredType::NATIVE_INT);
    double kinetic = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (k[i] == 0) kinetic += 0.5 * mass * (v[2 * i] * v[2 * i] + v[2 * i + 1] * v[2 * i + 1]);
    if (t < 1.2) {
      e.first += kinetic;
      ++first;
    } else {
      e.second += kinetic;
      ++second;
    }
  }
  std::filesystem::remove_all(dir);
  EXPECT_EQ(first, 60);
  EXPECT_EQ(second, 61);
  e.first /= first;
  e.second /= second;
  return e;
}

TEST(AbsorbingTank, ALeftZoneDampsAsTheMirrorOfARightOneAndZonesAtBothEndsDampFaster) {
  // Four runs of 2.4 s, about 5 s each on one thread. Measured (2026-12, this build): mean
  // kinetic energy over the second period 1.561 J/m with the right zone, 1.561 with the
  // left one, 2.241 (+44 %) with the left zone turned the wrong way (end: right: its water
  // held still on the side facing the tank, its weight ramping toward the wall), 0.419 with
  // both zones; a closed tank without absorber keeps 3.86 J/m, 99 % of its first period.
  const PeriodEnergies right = sloshing_energies("{from: 1.5, to: 2.0}", "right");
  const PeriodEnergies left = sloshing_energies("[{from: 0.0, to: 0.5}]", "left");
  const PeriodEnergies turned = sloshing_energies("[{from: 0.0, to: 0.5, end: right}]", "turned");
  const PeriodEnergies both = sloshing_energies("[{from: 0.0, to: 0.5}, {from: 1.5, to: 2.0}]", "both");
  const auto energies = [&] {
    return "second-period energies (J/m): right " + std::to_string(right.second) + ", left " + std::to_string(left.second) +
           ", turned " + std::to_string(turned.second) + ", both " + std::to_string(both.second);
  };
  SCOPED_TRACE(energies());
  // The right zone drains the tank: 61 % of the first period's energy is left in the second.
  EXPECT_LT(right.second, 0.8 * right.first);
  // Mirror images differ only by the round-off of summing neighbours in another order
  // (bit-identical energies in this build); 5 % is far within the +44 % a zone oriented
  // the wrong way gives, which the third run shows this measure to see.
  EXPECT_NEAR(left.second / right.second, 1.0, 0.05);
  EXPECT_NEAR(left.first / right.first, 1.0, 0.05);
  EXPECT_GT(turned.second / right.second, 1.2);
  // Two zones drain the waves through both ends: measured 27 % of one zone's energy left in
  // the second period; a second zone that did nothing would leave 100 %.
  EXPECT_LT(both.second, 0.5 * right.second);
}

}  // namespace
}  // namespace isphbs
