// Checkpoints (coupling/checkpoint.h, checkpoint_file.h): what is captured reads back bit
// for bit, a scene restored from it steps exactly as the one it was taken from, and what
// is not a checkpoint of this scene is refused. The scene is tests/restart/
// everything_with_state.yaml: hinged pontoons, a lumped chain and a spring, a prescribed
// body, a piston paddle, an absorber.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "coupling/checkpoint.h"
#include "coupling/checkpoint_file.h"
#include "coupling/fluid_body_coupling.h"
#include "coupling/scene.h"
#include "fluid/isph_step.h"

namespace isphbs {
namespace {

namespace fs = std::filesystem;

const std::string kCase = std::string(ISPHBS_SOURCE_DIR) + "/tests/restart/everything_with_state.yaml";

/// A scene with its fluid step and coupling, as the time loop holds them.
struct LiveRun {
  LoadedCase loaded;
  Scene scene;
  IsphStep fluid;
  FluidBodyCoupling coupling;
  RunState state;

  explicit LiveRun(const std::string& file, const std::vector<std::string>& set = {})
      : loaded(load_case(file, set)), scene(build_scene(loaded)), fluid(scene.fluid),
        coupling(loaded.config.coupling, scene) {
    state.extremes.resize(scene.bodies.size());
  }
  LiveRun(const LiveRun&) = delete;  // the coupling holds the scene by reference

  /// `steps` steps of the loop's order (paddle, bodies and fluid) at a fixed Δt.
  void step(int steps) {
    const double dt = 1e-3;
    for (int k = 0; k < steps; ++k) {
      if (scene.paddle) scene.paddle->move(scene.particles, state.t, dt);
      CouplingReport report;
      coupling.advance(fluid, scene.particles, state.t, dt, report);
      state.t += dt;
      ++state.stats.steps;
      state.recorded.add("body.a.y", state.t, scene.bodies[0].model->kinematics().position.y());
    }
  }
};

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("isphbs_checkpoint_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

void expect_same_particles(const ParticleSet& a, const ParticleSet& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a.position == b.position);
  EXPECT_TRUE(a.velocity == b.velocity);
  EXPECT_TRUE(a.pressure == b.pressure);
  EXPECT_TRUE(a.kind == b.kind);
  EXPECT_TRUE(a.body == b.body);
  EXPECT_TRUE(a.free_surface == b.free_surface);
  EXPECT_TRUE(a.pressure_gradient == b.pressure_gradient);
  EXPECT_TRUE(a.normal == b.normal);
  EXPECT_TRUE(a.area == b.area);
  EXPECT_TRUE(a.acceleration == b.acceleration);
  EXPECT_TRUE(a.wall_of == b.wall_of);
  EXPECT_TRUE(a.local == b.local);
  EXPECT_TRUE(a.local_normal == b.local_normal);
}

TEST_F(CheckpointTest, WhatIsWrittenReadsBackBitForBit) {
  LiveRun run(kCase);
  run.step(4);
  run.state.stats.limit_count["cfl"] = 3;
  run.state.stats.dt_min = 1.0 / 3.0;
  run.state.extremes[1].max_rot = 1e-300;
  run.state.next_gauge = 7;
  const Checkpoint c = capture_checkpoint(run.loaded, run.scene, run.fluid, run.coupling, run.state);
  ASSERT_GT(c.coupling.added_mass.size(), 0);  // the implicit coupling has formed M_a
  ASSERT_GT(c.world_state.values.size(), 0u);
  ASSERT_TRUE(c.has_paddle);
  write_checkpoint(dir_ / "checkpoint.h5", c);
  EXPECT_FALSE(fs::exists(dir_ / "checkpoint.h5.tmp"));

  const Checkpoint r = read_checkpoint(dir_ / "checkpoint.h5");
  EXPECT_EQ(r.program_version, c.program_version);
  EXPECT_EQ(r.case_name, "everything_with_state");
  EXPECT_EQ(r.case_yaml, c.case_yaml);
  EXPECT_EQ(r.time_end, c.time_end);
  expect_same_particles(r.particles, c.particles);
  EXPECT_EQ(r.run.t, c.run.t);
  EXPECT_EQ(r.run.stats.steps, 4);
  EXPECT_EQ(r.run.next_gauge, 7);
  EXPECT_EQ(r.run.stats.dt_min, 1.0 / 3.0);
  EXPECT_EQ(r.run.stats.limit_count, c.run.stats.limit_count);
  EXPECT_EQ(r.run.extremes.size(), 3u);
  EXPECT_EQ(r.run.extremes[1].max_rot, 1e-300);
  EXPECT_EQ(r.run.recorded.series, c.run.recorded.series);
  EXPECT_EQ(r.fluid_times.ppe_solve, c.fluid_times.ppe_solve);
  EXPECT_EQ(r.body_names, (std::vector<std::string>{"a", "b", "post"}));
  ASSERT_EQ(r.body_states.size(), 3u);
  for (std::size_t b = 0; b < 3; ++b) EXPECT_EQ(r.body_states[b].values, c.body_states[b].values) << b;
  EXPECT_EQ(r.world_state.values, c.world_state.values);
  EXPECT_EQ(r.paddle_particles, c.paddle_particles);
  EXPECT_EQ(r.warnings, c.warnings);
  EXPECT_TRUE(r.coupling.added_mass == c.coupling.added_mass);
  EXPECT_EQ(r.coupling.added_mass_age, c.coupling.added_mass_age);
  EXPECT_EQ(r.coupling.steps, 4);
  EXPECT_TRUE(r.coupling.added_mass_pose == c.coupling.added_mass_pose);
  EXPECT_TRUE(r.coupling.last_acceleration == c.coupling.last_acceleration);
  EXPECT_TRUE(r.coupling.last_change == c.coupling.last_change);
  ASSERT_EQ(r.coupling.loads.size(), 3u);
  for (std::size_t b = 0; b < 3; ++b) {
    EXPECT_TRUE(r.coupling.loads[b].force == c.coupling.loads[b].force);
    EXPECT_EQ(r.coupling.loads[b].moment, c.coupling.loads[b].moment);
  }
}

TEST_F(CheckpointTest, ASceneRestoredFromACheckpointStepsExactlyAsTheOneItWasTakenFrom) {
  LiveRun original(kCase);
  original.step(6);
  write_checkpoint(dir_ / "checkpoint.h5",
                   capture_checkpoint(original.loaded, original.scene, original.fluid, original.coupling, original.state));
  original.step(5);

  LiveRun restarted(kCase);
  restore_checkpoint(read_checkpoint(dir_ / "checkpoint.h5"), restarted.scene, restarted.fluid, restarted.coupling,
                     restarted.state);
  restarted.step(5);
  expect_same_particles(restarted.scene.particles, original.scene.particles);
  for (std::size_t b = 0; b < original.scene.bodies.size(); ++b) {
    const BodyKinematics x = original.scene.bodies[b].model->kinematics(), y = restarted.scene.bodies[b].model->kinematics();
    EXPECT_TRUE(x.position == y.position && x.velocity == y.velocity && x.acceleration == y.acceleration) << b;
    EXPECT_EQ(x.angle, y.angle) << b;
    EXPECT_EQ(x.angular_velocity, y.angular_velocity) << b;
  }
  for (std::size_t m = 0; m < original.scene.moorings.size(); ++m) {
    EXPECT_EQ(original.scene.moorings[m]->tensions().fairlead, restarted.scene.moorings[m]->tensions().fairlead) << m;
    EXPECT_EQ(original.scene.moorings[m]->save().values, restarted.scene.moorings[m]->save().values) << m;
  }
  EXPECT_TRUE(original.coupling.added_mass() == restarted.coupling.added_mass());
}

TEST_F(CheckpointTest, ACheckpointOfAnotherSceneIsRefused) {
  LiveRun run(kCase);
  const Checkpoint c = capture_checkpoint(run.loaded, run.scene, run.fluid, run.coupling, run.state);
  LiveRun other(std::string(ISPHBS_SOURCE_DIR) + "/cases/heave_decay/heave_decay.yaml", {"fluid.dx=0.05"});
  EXPECT_THROW(restore_checkpoint(c, other.scene, other.fluid, other.coupling, other.state), std::invalid_argument);
  // The world's saved state of another layout (a line with one value fewer).
  Checkpoint fewer = c;
  fewer.world_state.values.pop_back();
  LiveRun same(kCase);
  EXPECT_THROW(restore_checkpoint(fewer, same.scene, same.fluid, same.coupling, same.state), std::invalid_argument);
  Checkpoint broken = c;
  broken.particles.wall_of.back() = static_cast<int>(broken.particles.size());
  EXPECT_THROW(restore_checkpoint(broken, same.scene, same.fluid, same.coupling, same.state), std::invalid_argument);
}

TEST_F(CheckpointTest, WhatIsNotACheckpointIsRefusedNamingTheFile) {
  const auto refused = [&](const fs::path& file, const std::string& text) -> ::testing::AssertionResult {
    try {
      read_checkpoint(file);
    } catch (const CheckpointError& e) {
      const std::string what = e.what();
      if (what.find(file.string()) == std::string::npos || what.find(text) == std::string::npos)
        return ::testing::AssertionFailure() << "wrong message: " << what;
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "read";
  };
  EXPECT_TRUE(refused(dir_ / "none.h5", "no such file"));
  std::ofstream(dir_ / "text.h5") << "not hdf5\n";
  EXPECT_TRUE(refused(dir_ / "text.h5", "not an HDF5 file"));
  { H5::H5File(((dir_ / "other.h5").string()), H5F_ACC_TRUNC); }
  EXPECT_TRUE(refused(dir_ / "other.h5", "not an isphbs checkpoint"));

  LiveRun run(kCase);
  write_checkpoint(dir_ / "checkpoint.h5", capture_checkpoint(run.loaded, run.scene, run.fluid, run.coupling, run.state));
  {
    H5::H5File file((dir_ / "checkpoint.h5").string(), H5F_ACC_RDWR);
    const std::int64_t future = 2;
    file.openAttribute("format_version").write(H5::PredType::NATIVE_INT64, &future);
    file.unlink("coupling");
  }
  EXPECT_TRUE(refused(dir_ / "checkpoint.h5", "format version 2"));
}

}  // namespace
}  // namespace isphbs
