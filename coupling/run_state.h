#pragma once
// What the coupled time loop (coupled_run.cpp) carries from one step to the next besides
// the scene, the coupling and the fluid step: simulated time, the output, gauge and
// checkpoint schedules, the time-step limits of the last step, the statistics and extremes that go into
// summary.json, and the series its references are measured on. A checkpoint stores it
// whole (checkpoint.h), so that a restarted run continues as if it had never stopped.
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "coupling/reference_error.h"
#include "fluid/vec2.h"

namespace isphbs {

/// Per-step counts and extremes for summary.json.
struct StepStats {
  long steps = 0;
  long ppe_iterations = 0;
  int ppe_iterations_max = 0;
  int ppe_failures = 0;
  int direct_fallbacks = 0;
  double dt_min = std::numeric_limits<double>::infinity(), dt_sum = 0.0;
  long lost = 0;
  std::map<std::string, long> limit_count;  ///< steps per active Δt limit (eq. 22)
};

/// A body's displacement and rotation range about its initial pose.
struct BodyExtremes {
  Vec2 min_disp = Vec2::Zero(), max_disp = Vec2::Zero();
  double min_rot = 0.0, max_rot = 0.0;
};

/// The coupling's cost summed over steps (summary.json `coupling`).
struct CouplingTotals {
  long iterations = 0, unconverged = 0, extra_solves = 0, ppe_iterations = 0;
};

struct RunState {
  double t = 0.0;
  long next_output = 1;      ///< index of the next output time, next_output × output_interval
  long next_gauge = 1;       ///< with output.gauge_interval: of the next gauge time, × gauge_interval
  long next_checkpoint = 1;  ///< index of the next checkpoint time, × checkpoint_interval
  /// |u|max and |Δu/Δt|max of the last step: the CFL and acceleration limits of the next Δt.
  double max_speed = 0.0, max_accel = 0.0;
  StepStats stats;
  std::vector<BodyExtremes> extremes;  ///< per scene body
  CouplingTotals coupling;
  int last_coupling_iterations = 1;  ///< of the last step, written to bodies.csv
  /// The initial fluid area, energy and particle count: volume drift, energy and the lost
  /// fraction are measured against them.
  double area0 = 0.0, energy0 = 0.0;
  std::size_t fluid0 = 0;
  RecordedSeries recorded;
  /// Wall-clock seconds spent by the sessions before this one (a restarted run's summary
  /// counts them; the time between the last checkpoint and a kill is lost).
  double wall_seconds_before = 0.0;
  /// Wall-clock seconds spent writing checkpoints (summary.json phase_seconds.checkpoints).
  double checkpoint_seconds = 0.0;
};

}  // namespace isphbs
