// Runs that blow up (issue #6): a deliberately unstable dam break and a body falling
// through the tank floor stop with exit code 1, a status in summary.json saying
// when (time, step) and why, the same line on stderr, and a particles.h5 whose last
// snapshot is the state at the stop, readable as any other.
#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "tests/read_text.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Outcome {
  int exit_code = -1;
  std::string stderr_text;
  json summary;
};

/// `isphbs run CASE --quiet --out RUN_DIR/NAME ARGS`, its exit code, stderr and summary.json.
Outcome run(const std::string& case_file, const std::string& name, const std::string& args) {
  const fs::path out = fs::path(ISPHBS_RUN_DIR) / name;
  fs::remove_all(out);
  fs::create_directories(out.parent_path());
  const fs::path err = out.string() + ".stderr";
  const std::string cmd = std::string(ISPHBS_BINARY) + " run " + case_file + " --quiet --threads 2 --out " +
                          out.string() + " " + args + " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  o.stderr_text = isphbs::test::read_text(err);
  std::ifstream s(out / "summary.json");
  EXPECT_TRUE(s.good()) << "no summary.json after " << cmd;
  o.summary = json::parse(s, nullptr, false);
  return o;
}

/// The last snapshot of DIR/particles.h5: its time and number of particles, all positions
/// read back (the file is closed cleanly at a blow-up, so any HDF5 reader opens it).
struct LastSnapshot {
  std::size_t snapshots = 0;
  double time = -1.0;
  std::size_t particles = 0;
};
LastSnapshot read_last_snapshot(const fs::path& dir) {
  H5::FileAccPropList access;
  H5Pset_file_locking(access.getId(), false, true);
  const H5::H5File file((dir / "particles.h5").string(), H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, access);
  const H5::Group snapshots = file.openGroup("/snapshots");
  LastSnapshot last;
  last.snapshots = snapshots.getNumObjs();
  const H5::Group group = snapshots.openGroup(snapshots.getObjnameByIdx(last.snapshots - 1));
  group.openAttribute("time").read(H5::PredType::NATIVE_DOUBLE, &last.time);
  const H5::DataSet position = group.openDataSet("position");
  hsize_t shape[2] = {0, 0};
  position.getSpace().getSimpleExtentDims(shape);
  std::vector<double> xy(shape[0] * shape[1]);
  position.read(xy.data(), H5::PredType::NATIVE_DOUBLE);
  last.particles = shape[0];
  return last;
}

std::size_t particle_count(const json& s) {
  return s["particles"]["fluid"].get<std::size_t>() + s["particles"]["wall"].get<std::size_t>() +
         s["particles"]["dummy"].get<std::size_t>();
}

/// The dam break at a Courant number of 1 and dt_max = 0.01 s (20 times the case's): the
/// first steps take dt_max while the column barely moves, then the collapsing front moves
/// more than h per step (t = 0.073 s, step 21 at the time of writing).
TEST(BlowUp, UnstableDamBreakStopsWithItsDiagnosisAndReadableOutput) {
  const Outcome o = run(std::string(ISPHBS_SOURCE_DIR) + "/cases/dam_break/dam_break.yaml", "blow_up_dam_break",
                        "--set time.cfl=1 --set time.dt_max=0.01 --set time.end=0.3 --set time.output_interval=0.05");
  EXPECT_EQ(o.exit_code, 1) << o.stderr_text;
  ASSERT_TRUE(o.summary.is_object());
  const std::string status = o.summary["status"];
  EXPECT_EQ(status.rfind("blow-up at t = ", 0), 0u) << status;
  const std::string step = "step " + std::to_string(o.summary["steps"].get<long>()) + ": ";
  EXPECT_NE(status.find(step), std::string::npos) << status << " (expected '" << step << "')";
  EXPECT_NE(status.find("particles move more than h in one step"), std::string::npos) << status;
  EXPECT_NE(o.stderr_text.find(status), std::string::npos) << o.stderr_text;
  const double t_stop = o.summary["simulated_time"];
  EXPECT_GT(t_stop, 0.0);
  EXPECT_LT(t_stop, 0.3);

  const LastSnapshot last = read_last_snapshot(fs::path(ISPHBS_RUN_DIR) / "blow_up_dam_break");
  EXPECT_GE(last.snapshots, 2u);  // t = 0 and the stop, at least
  EXPECT_NEAR(last.time, t_stop, 1e-12);
  EXPECT_EQ(last.particles, particle_count(o.summary));
}

/// A rigid box dropped in the dry half of a tank: nothing but the floor is below it, and the
/// coupling has no contact model, so it falls through. The run stops once its outline
/// crosses the floor, at t = sqrt(2 × 0.175 m / g) = 0.189 s, naming the body and the wall.
TEST(BlowUp, BodyFallingThroughTheFloorStopsTheRun) {
  const fs::path dir = fs::path(ISPHBS_RUN_DIR) / "blow_up_drop_case";
  fs::create_directories(dir);
  std::ofstream(dir / "drop.yaml") << R"(name: drop
time: {end: 0.5, output_interval: 0.05}
fluid:
  dx: 0.02
  blocks: [{box: {min: [0.0, 0.0], max: [0.2, 0.06]}}]
walls:
  - polyline: [[0.0, 0.6], [0.0, 0.0], [0.8, 0.0], [0.8, 0.6]]
bodies:
  - {name: box, shape: {box: {width: 0.2, height: 0.05}}, density: 500, position: [0.6, 0.2]}
)";
  const Outcome o = run((dir / "drop.yaml").string(), "blow_up_drop", "");
  EXPECT_EQ(o.exit_code, 1) << o.stderr_text;
  ASSERT_TRUE(o.summary.is_object());
  const std::string status = o.summary["status"];
  EXPECT_EQ(status.rfind("blow-up at t = ", 0), 0u) << status;
  EXPECT_NE(status.find("body 'box' penetrates walls.0"), std::string::npos) << status;
  const double t_stop = o.summary["simulated_time"];
  EXPECT_GT(t_stop, 0.185);
  EXPECT_LT(t_stop, 0.2);
  const LastSnapshot last = read_last_snapshot(fs::path(ISPHBS_RUN_DIR) / "blow_up_drop");
  EXPECT_NEAR(last.time, t_stop, 1e-12);
}

/// Gravity of 1e9 m/s² scatters the fluid over kilometres in the first step. That run used
/// to end with exit code 2 ("particle cloud too sparse for the cell grid", thrown while
/// summing up the fluid area) and no summary.json; found by the mutation test.
TEST(BlowUp, FluidScatteredBeyondAnyGridStillGetsItsSummary) {
  const Outcome o = run(std::string(ISPHBS_SOURCE_DIR) + "/cases/still_water/still_water.yaml", "blow_up_scattered",
                        "--set fluid.gravity=[0,-1e9] --set time.end=0.01");
  EXPECT_EQ(o.exit_code, 1) << o.stderr_text;
  ASSERT_TRUE(o.summary.is_object());
  const std::string status = o.summary["status"];
  EXPECT_EQ(status.rfind("blow-up at t = 0.002 s, step 1: particles move more than h", 0), 0u) << status;
  EXPECT_TRUE(o.summary["volume_drift"].is_null());  // no area to measure
  EXPECT_NEAR(read_last_snapshot(fs::path(ISPHBS_RUN_DIR) / "blow_up_scattered").time, 0.002, 1e-12);
}

/// A viscosity of 1e5 m²/s makes the explicit viscous limit 0.125 h²/ν = 2.1e-10 s, ten
/// million steps per dt_max: the run stops at once instead of crawling.
TEST(BlowUp, ATimeStepCollapsedByTheViscousLimitStopsTheRun) {
  const Outcome o = run(std::string(ISPHBS_SOURCE_DIR) + "/cases/still_water/still_water.yaml", "blow_up_viscous",
                        "--set fluid.viscosity=1e5 --set time.end=0.02");
  EXPECT_EQ(o.exit_code, 1) << o.stderr_text;
  ASSERT_TRUE(o.summary.is_object());
  const std::string status = o.summary["status"];
  EXPECT_EQ(status.rfind("blow-up at t = 2.1125e-10 s, step 1: the time step collapsed to 2.1125e-10 s "
                         "(viscous limit, dt_max 0.002 s): the viscosity is too high for this dx", 0),
            0u)
      << status;
}

}  // namespace
