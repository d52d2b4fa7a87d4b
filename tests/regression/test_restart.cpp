// Checkpoint and restart (issue #6; docs/user-guide.md, "Checkpoint and restart"): a run
// killed with SIGKILL and restarted with `isphbs run --restart DIR` writes what the same
// run writes uninterrupted — bodies.csv and every other table byte for byte, the particle
// snapshots value for value, summary.json field for field but for wall-clock times.
//
// The kills are the hidden test option --kill-after-steps N: the process sends itself
// SIGKILL once step N is done (its outputs and any checkpoint of that step written), so
// nothing is flushed or destroyed, as with kill -9 from outside, but at a step the test
// chooses: one with outputs written after the last checkpoint, which the restart must drop.
// Kills at random moments, mid-step and mid-write included, are tests/restart/
// kill_restart.py's (docs/validation.md has its measurements). Both runs use 2 threads.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/regression/regression_support.h"

namespace isphbs::regression {
namespace {

using nlohmann::json;

const std::string kThreads = "--threads 2";
// The heave decay at the coupled suite's resolution: ~310 steps to 0.3 s, outputs every
// 0.02 s, a checkpoint every third output (0.06, 0.12, 0.18, ...).
const std::string kHeave = "cases/heave_decay/heave_decay.yaml";
const std::string kHeaveSettings =
    "--set fluid.dx=0.02 --set time.output_interval=0.02 --set output.checkpoint_interval=0.06";
// Two hinged pontoons on a lumped chain and a spring, a prescribed body, a piston paddle, an
// absorber, a gauge and probes: 220 steps to 0.4 s, a checkpoint every 0.1 s.
const std::string kEverything = "tests/restart/everything_with_state.yaml";

/// `isphbs run ARGS --quiet`, expected to be killed by the SIGKILL it sends itself.
void run_killed(const std::string& args) {
  const std::string cmd = std::string(ISPHBS_BINARY) + " run " + args + " --quiet " + kThreads;
  const int status = std::system(cmd.c_str());
  // The shell either is replaced by isphbs (signalled) or reports the signal as 128 + 9.
  const bool killed = (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ||
                      (WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGKILL);
  EXPECT_TRUE(killed) << cmd << " ended with status " << status;
}

/// `isphbs run --restart DIR`; returns its summary.json.
json restart(const fs::path& dir, const std::string& extra = "") {
  const std::string cmd = std::string(ISPHBS_BINARY) + " run --restart " + dir.string() + " --quiet " + kThreads + " " + extra;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream f(dir / "summary.json");
  return json::parse(f, nullptr, false);
}

/// Time of the last row of a table.
double last_time(const fs::path& csv) {
  std::istringstream lines(read_text(csv));
  std::string line, last;
  while (std::getline(lines, line))
    if (!line.empty()) last = line;
  return std::stod(last.substr(0, last.find(',')));
}

/// summary.json of an uninterrupted and a restarted run: the same but for what the wall
/// clock and the process's resident memory measure (neither is state of the simulation).
void expect_same_summary(json a, json b) {
  ASSERT_FALSE(a.is_discarded());
  ASSERT_FALSE(b.is_discarded());
  for (const char* clock : {"wall_time_s", "us_per_particle_step", "phase_seconds", "ppe_share", "memory"}) {
    EXPECT_TRUE(b.contains(clock)) << clock;
    a.erase(clock);
    b.erase(clock);
  }
  EXPECT_EQ(a.dump(2), b.dump(2));
}

/// Every dataset of every snapshot byte for byte, and the same snapshot groups.
void expect_same_snapshots(const fs::path& a_file, const fs::path& b_file) {
  H5::FileAccPropList access;
  access.setFileLocking(false, true);
  const H5::H5File a(a_file.string(), H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, access);
  const H5::H5File b(b_file.string(), H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, access);
  const H5::Group sa = a.openGroup("/snapshots"), sb = b.openGroup("/snapshots");
  ASSERT_EQ(sa.getNumObjs(), sb.getNumObjs());
  ASSERT_GT(sa.getNumObjs(), 2u);
  for (hsize_t k = 0; k < sa.getNumObjs(); ++k) {
    const std::string name = sa.getObjnameByIdx(k);
    ASSERT_EQ(name, sb.getObjnameByIdx(k));
    const H5::Group ga = sa.openGroup(name), gb = sb.openGroup(name);
    double ta = 0.0, tb = 1.0;
    ga.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &ta);
    gb.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &tb);
    EXPECT_EQ(ta, tb) << name;
    ASSERT_EQ(ga.getNumObjs(), gb.getNumObjs()) << name;
    for (hsize_t d = 0; d < ga.getNumObjs(); ++d) {
      const std::string field = ga.getObjnameByIdx(d);
      const H5::DataSet da = ga.openDataSet(field), db = gb.openDataSet(field);
      const std::size_t bytes = da.getStorageSize();
      ASSERT_EQ(bytes, db.getStorageSize()) << name << "/" << field;
      std::vector<char> va(bytes), vb(bytes);
      da.read(va.data(), da.getDataType());
      db.read(vb.data(), db.getDataType());
      EXPECT_TRUE(va == vb) << name << "/" << field << " differs";
    }
  }
}

/// The uninterrupted heave decay to 0.3 s, run once per test process for the tests that
/// compare with it. ctest gives every test its own process, so two of them write this one
/// directory: tests/regression/CMakeLists.txt locks them against running at once.
const fs::path& uninterrupted_heave() {
  static const fs::path dir = [] {
    const json s = run_case(kHeave, "restart_heave_uninterrupted", kThreads + " " + kHeaveSettings + " --set time.end=0.3");
    EXPECT_EQ(s["status"], "ok");
    return run_dir("restart_heave_uninterrupted");
  }();
  return dir;
}

TEST(Restart, AHeaveDecayKilledAndRestartedWritesTheUninterruptedBodiesCsv) {
  const fs::path full = uninterrupted_heave();
  const fs::path dir = run_dir("restart_heave_killed");
  fs::remove_all(dir);
  // Step 230 is at t ≈ 0.225 s: the checkpoint is the one of 0.18 s, and the rows of 0.2 and
  // 0.22 s, written after it, must be dropped and written again.
  run_killed(std::string(ISPHBS_SOURCE_DIR) + "/" + kHeave + " --out " + dir.string() + " " + kHeaveSettings +
             " --set time.end=0.3 --kill-after-steps 230");
  ASSERT_TRUE(fs::exists(dir / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  EXPECT_GT(last_time(dir / "bodies.csv"), 0.19) << "the kill should leave rows after the checkpoint of 0.18 s";
  EXPECT_LT(last_time(dir / "bodies.csv"), 0.3);

  const json s = restart(dir);
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(read_text(dir / "bodies.csv"), read_text(full / "bodies.csv")) << "bodies.csv is not byte-identical";
  expect_same_summary(nlohmann::json::parse(read_text(full / "summary.json")), s);
  EXPECT_EQ(read_text(dir / "particles.xdmf"), read_text(full / "particles.xdmf"));
  expect_same_snapshots(full / "particles.h5", dir / "particles.h5");
}

TEST(Restart, EveryPartThatCarriesStateContinuesBitForBitThroughTwoKills) {
  const std::string file = std::string(ISPHBS_SOURCE_DIR) + "/" + kEverything;
  const json s = run_case(kEverything, "restart_everything_uninterrupted", kThreads);
  ASSERT_EQ(s["status"], "ok");
  const fs::path full = run_dir("restart_everything_uninterrupted");
  const fs::path dir = run_dir("restart_everything_killed");
  fs::remove_all(dir);
  // Killed after step 130 (t ≈ 0.24 s, checkpoint 0.2 s), restarted and killed again after
  // step 200 (checkpoint 0.3 s), restarted to the end; reorders every 50 steps in between.
  run_killed(file + " --out " + dir.string() + " --kill-after-steps 130");
  run_killed("--restart " + dir.string() + " --kill-after-steps 200");
  const json r = restart(dir);
  EXPECT_EQ(r["status"], "ok");
  for (const char* table : {"bodies.csv", "moorings.csv", "gauges.csv", "probes.csv"})
    EXPECT_EQ(read_text(dir / table), read_text(full / table)) << table << " is not byte-identical";
  expect_same_summary(s, r);
  expect_same_snapshots(full / "particles.h5", dir / "particles.h5");
}

TEST(Restart, AFinishedRunExtendedToALaterEndIsTheLongerRun) {
  const fs::path full = uninterrupted_heave();
  const json shorter = run_case(kHeave, "restart_heave_extended", kThreads + " " + kHeaveSettings + " --set time.end=0.2");
  ASSERT_EQ(shorter["status"], "ok");
  const fs::path dir = run_dir("restart_heave_extended");
  const json s = restart(dir, "--set time.end=0.3");
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(read_text(dir / "bodies.csv"), read_text(full / "bodies.csv")) << "bodies.csv is not byte-identical";
  expect_same_summary(nlohmann::json::parse(read_text(full / "summary.json")), s);
}

}  // namespace
}  // namespace isphbs::regression
