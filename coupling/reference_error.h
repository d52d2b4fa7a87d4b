#pragma once
// A run's own error against the reference data its case declares (`reference:` in
// docs/case-format.md): relative rms error of a time series, relative error of a period
// or the rms error of the hydrostatic pressure, written into summary.json.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coupling/case_config.h"
#include "fluid/particles.h"

namespace isphbs {

/// Time series recorded during a run, by quantity name (front, column_height,
/// gauge.<name>, probe.<name>, body.<name>.x|y|angle).
struct RecordedSeries {
  std::map<std::string, std::vector<std::pair<double, double>>> series;
  void add(const std::string& quantity, double t, double value) { series[quantity].emplace_back(t, value); }
};

struct ReferenceResult {
  std::string name, quantity;
  double error = 0.0;   ///< relative
  std::optional<double> tolerance;
  bool pass = true;
  int samples = 0;
  std::string note;     ///< why there is no error figure, if any
};

/// Mean period from the up-crossings of the series' mean, after `t_min`.
double mean_period(const std::vector<std::pair<double, double>>& s, double t_min);

/// rms(P − ρ g (h − y)) / (ρ g d) over fluid and wet wall particles, d the depth.
double hydrostatic_error(const ParticleSet& particles, double density, double gravity, double still_level, double dx);

ReferenceResult evaluate_reference(const ReferenceConfig& ref, const RecordedSeries& recorded,
                                   const ParticleSet& particles, double density, double gravity,
                                   double still_level, double dx);

}  // namespace isphbs
