#pragma once
// A prescribed motion read from a table (docs/case-format.md, `bodies: … motion: table:`):
// columns time, x, y, angle, or the bodies.csv of an earlier run as it is (columns
// time, body, x, y, angle, vx, vy, omega, …), whose rows are filtered by body name.
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/body_model.h"

namespace isphbs {

/// The columns of a motion table for one body; vx, vy, omega empty when not given.
struct MotionSeries {
  std::vector<double> time, x, y, angle;
  std::vector<double> vx, vy, omega;
};

/// Kinematics of one body sampled at strictly increasing times t₀ < … < tₙ₋₁.
///
/// Between samples every quantity is interpolated linearly: the pose (what the table
/// gives), and the velocity and acceleration known at the samples.
///  - Velocity: the table's vx, vy, omega when all three columns are present — a run's
///    own instantaneous velocities, more accurate than differencing poses that were written
///    only once per output interval — otherwise the derivative of the quadratic through
///    each sample and its two neighbours (the central difference, one-sided at the ends).
///  - Acceleration: the derivative, by the same three-point rule, of the sample velocities
///    when they were read, otherwise the second derivative of that quadratic of the poses.
/// Both rules are second order and exact for motions quadratic in t. With two samples the
/// three-point rule falls back to the secant and the second derivative to zero.
class MotionTable {
 public:
  /// Reads `path`; with a `body` column keeps the rows whose body is `body_name`.
  /// Throws std::runtime_error naming the file (and the line, where there is one) for an
  /// unreadable file, a ragged row, a missing column, a cell that is not a finite number,
  /// a body name absent from the table, fewer than two rows or a time that does not
  /// increase.
  static MotionTable read(const std::filesystem::path& path, const std::string& body_name);

  /// Throws std::runtime_error, naming `source`, for columns of unequal length, fewer than
  /// two samples or a time that does not increase.
  MotionTable(const MotionSeries& series, std::string source);

  /// Kinematics at t ∈ [t₀, tₙ₋₁] (a time outside by rounding only is clamped); throws
  /// std::runtime_error outside.
  BodyKinematics at(double t) const;

  double start_time() const { return time_.front(); }
  double end_time() const { return time_.back(); }

 private:
  std::vector<double> time_;
  std::vector<BodyKinematics> samples_;  // kinematics at each time_
  std::string source_;
};

}  // namespace isphbs
