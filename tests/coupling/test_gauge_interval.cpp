// output.gauge_interval through the command line (docs/case-format.md, "output"): gauges.csv
// gets a row at every multiple of the interval, landed on as the snapshots are, while
// particles.h5 and probes.csv keep the snapshot times; in still water every row reads the
// still-water level; and a run killed after a checkpoint and restarted writes the
// uninterrupted run's gauges.csv, byte for byte.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <string>

#include "coupling/csv_table.h"
#include "coupling/scene.h"
#include "tests/coupling/case_test_support.h"

namespace isphbs {
namespace {

namespace fs = std::filesystem;

// A still tank of a few hundred particles, 0.3 m deep, a gauge mid-tank and a probe on the
// floor: 0.2 s is about a hundred steps, well under a second.
constexpr double kDx = 0.05, kDepth = 0.3, kEnd = 0.2, kOutputInterval = 0.05, kGaugeInterval = 0.01;
const std::string kStillTank = R"(name: gauge_pacing
time: {end: 0.2, output_interval: 0.05, dt_max: 2.0e-3}
fluid:
  dx: 0.05
  blocks:
    - box: {min: [0.0, 0.0], max: [1.0, 0.3]}
walls:
  - polyline: [[0.0, 0.6], [0.0, 0.0], [1.0, 0.0], [1.0, 0.6]]
gauges:
  - {name: centre, x: 0.5}
probes:
  - {name: floor, point: [0.5, 0.0]}
output:
  gauge_interval: 0.01
)";

class GaugeIntervalRun : public ::testing::Test {
 protected:
  /// `isphbs run` of the still tank into dir_/name with `set` appended.
  fs::path run(const std::string& name, const std::string& set = "") const {
    const fs::path out = dir_ / name;
    const case_test::CliResult r = isphbs("run " + case_file_.string() + " --quiet --out " + out.string() + " " + set);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
  case_test::CliResult isphbs(const std::string& args) const {
    return case_test::run_isphbs(args + " --threads 1", dir_);
  }

  case_test::TempDir scratch_;
  const fs::path& dir_ = scratch_.path();
  const fs::path case_file_ = scratch_.write("still_tank.yaml", kStillTank);
};

std::size_t snapshot_count(const fs::path& h5) {
  H5::FileAccPropList access;
  access.setFileLocking(false, true);
  const H5::H5File file(h5.string(), H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, access);
  return file.openGroup("/snapshots").getNumObjs();
}

TEST_F(GaugeIntervalRun, GaugesAreWrittenEveryIntervalAndSnapshotsAndProbesAtTheirOwnTimes) {
  const fs::path out = run("paced");
  const CsvColumns gauges = read_csv_columns(out / "gauges.csv");
  const std::vector<double>& t = gauges.column("time");
  // A row at 0 and at each multiple of the interval up to the end.
  const double rows_expected = kEnd / kGaugeInterval + 1.0;
  EXPECT_LE(std::abs(static_cast<double>(t.size()) - rows_expected), 1.0) << t.size() << " rows";
  ASSERT_GE(t.size(), 2u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_NEAR(t.back(), kEnd, 1e-9);
  for (std::size_t k = 1; k < t.size(); ++k) {
    EXPECT_GE(t[k] - t[k - 1], kGaugeInterval * (1.0 - 1e-9)) << "rows " << k - 1 << " and " << k;
    EXPECT_NEAR(t[k], static_cast<double>(k) * kGaugeInterval, 1e-9) << "row " << k << " is not at a multiple";
  }
  // The snapshots and the other tables keep time.output_interval: 0, 0.05, ..., 0.2.
  const std::size_t snapshots = static_cast<std::size_t>(std::lround(kEnd / kOutputInterval)) + 1;
  EXPECT_EQ(snapshot_count(out / "particles.h5"), snapshots);
  EXPECT_EQ(read_csv_columns(out / "probes.csv").rows(), snapshots);
  // Still water stays at its level, which the gauge reads as η = 0: on a lattice the
  // reading is the top row + dx/2 to within 0.02 dx (test_run_measures.cpp), and a still
  // tank settles by a small fraction of dx. Half a spacing, the lattice's own resolution of
  // where the surface is, is the most a still surface may seem to move.
  for (std::size_t k = 0; k < t.size(); ++k)
    EXPECT_NEAR(gauges.column("centre")[k], 0.0, 0.5 * kDx) << "t = " << t[k] << " s, depth " << kDepth << " m";
}

TEST_F(GaugeIntervalRun, WithoutTheKeyGaugesKeepTheSnapshotTimes) {
  const fs::path out = run("unpaced", "--set 'output={}'");
  const std::size_t snapshots = static_cast<std::size_t>(std::lround(kEnd / kOutputInterval)) + 1;
  EXPECT_EQ(read_csv_columns(out / "gauges.csv").rows(), snapshots);
  EXPECT_EQ(snapshot_count(out / "particles.h5"), snapshots);
}

TEST_F(GaugeIntervalRun, AKilledAndRestartedRunWritesTheUninterruptedGaugesCsv) {
  // Gauges every 0.02 s, checkpoints at the snapshots of 0.05 and 0.1 s: the checkpoint of
  // 0.05 s falls between two gauge times, so the restart must take the next one (0.06 s)
  // from the checkpoint rather than from the snapshots.
  const std::string set = "--set output.gauge_interval=0.02 --set output.checkpoint_interval=0.05";
  const fs::path full = run("uninterrupted", set);
  const fs::path dir = dir_ / "killed";
  // About 0.09 s after 45 steps: after the checkpoint of 0.05 s, with gauge rows after it.
  const case_test::CliResult killed =
      isphbs("run " + case_file_.string() + " --quiet --out " + dir.string() + " " + set + " --kill-after-steps 45");
  EXPECT_TRUE(killed.exit_code == -1 || killed.exit_code == 128 + SIGKILL) << "exit code " << killed.exit_code;
  ASSERT_TRUE(fs::exists(dir / "checkpoint.h5"));
  ASSERT_FALSE(fs::exists(dir / "summary.json"));
  const std::vector<double> before = read_csv_columns(dir / "gauges.csv").column("time");
  ASSERT_GT(before.back(), 0.055) << "the kill should leave gauge rows after the checkpoint of 0.05 s";
  ASSERT_LT(before.back(), 0.1) << "the kill should come before the checkpoint of 0.1 s";

  const case_test::CliResult restarted = isphbs("run --restart " + dir.string() + " --quiet");
  ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
  for (const char* table : {"gauges.csv", "probes.csv"})
    EXPECT_EQ(case_test::read_text(dir / table), case_test::read_text(full / table)) << table << " is not byte-identical";
}

TEST(GaugeIntervalScene, GaugeTimesJustOffTheSnapshotsAndGaugeTimesWithoutGaugesAreWarnedAbout) {
  const auto warnings_with = [](const std::vector<std::string>& set) {
    return build_scene(load_case_from_string(kStillTank, "case.yaml", set)).warnings;
  };
  EXPECT_TRUE(warnings_with({}).empty());  // 0.01 s divides 0.05 s
  // 0.0499 s lands 1e-4 s before the snapshot of 0.05 s, a twentieth of dt_max.
  const std::vector<std::string> sliver = warnings_with({"output.gauge_interval=0.0499"});
  ASSERT_EQ(sliver.size(), 1u);
  EXPECT_NE(sliver[0].find("output.gauge_interval: the steps land on every snapshot and every gauge time, and "
                           "t = 0.0499 s and t = 0.05 s are 0.0001 s apart, less than dt_max/10"),
            std::string::npos)
      << sliver[0];
  const std::vector<std::string> none = warnings_with({"gauges=[]"});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0], "output.gauge_interval: the case has no gauges, so it paces nothing");
}

}  // namespace
}  // namespace isphbs
