#include "coupling/reference_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coupling/csv_table.h"

namespace isphbs {
namespace {

double interpolate(const std::vector<std::pair<double, double>>& s, double t) {
  const auto it = std::lower_bound(s.begin(), s.end(), t, [](const auto& p, double v) { return p.first < v; });
  if (it == s.begin()) return it->second;
  if (it == s.end()) return s.back().second;
  const auto& [t1, v1] = *it;
  const auto& [t0, v0] = *(it - 1);
  return t1 > t0 ? v0 + (v1 - v0) * (t - t0) / (t1 - t0) : v1;
}

}  // namespace

double mean_period(const std::vector<std::pair<double, double>>& s, double t_min) {
  double mean = 0.0;
  int n = 0;
  for (const auto& [t, v] : s)
    if (t >= t_min && std::isfinite(v)) { mean += v; ++n; }
  if (n < 3) return std::numeric_limits<double>::quiet_NaN();
  mean /= n;
  std::vector<double> crossings;  // up-crossings, linearly interpolated
  for (std::size_t k = 1; k < s.size(); ++k) {
    const auto& [t0, v0] = s[k - 1];
    const auto& [t1, v1] = s[k];
    if (t0 < t_min || !std::isfinite(v0) || !std::isfinite(v1)) continue;
    if (v0 < mean && v1 >= mean) crossings.push_back(t0 + (mean - v0) / (v1 - v0) * (t1 - t0));
  }
  if (crossings.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

double hydrostatic_error(const ParticleSet& ps, double density, double gravity, double still_level, double dx) {
  double y_floor = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.kind[i])) y_floor = std::min(y_floor, ps.position[i].y() - 0.5 * dx);
  const double rho_g = density * gravity, depth = still_level - y_floor;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Kind k = ps.kind[i];
    // Wall particles count where they are under water: they carry the load bodies feel.
    if (!(is_fluid(k) || (is_wall(k) && ps.position[i].y() < still_level - 0.5 * dx))) continue;
    const double ref = rho_g * std::max(0.0, still_level - ps.position[i].y());
    sum += (ps.pressure[i] - ref) * (ps.pressure[i] - ref);
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) / (rho_g * depth) : std::numeric_limits<double>::quiet_NaN();
}

ReferenceResult evaluate_reference(const ReferenceConfig& ref, const RecordedSeries& recorded,
                                   const ParticleSet& ps, double density, double gravity,
                                   double still_level, double dx) {
  ReferenceResult r;
  r.name = ref.name;
  r.quantity = ref.quantity;
  r.tolerance = ref.tolerance;
  if (ref.quantity == "hydrostatic") {
    r.error = hydrostatic_error(ps, density, gravity, still_level, dx);
    r.samples = 1;
  } else if (ref.quantity.starts_with("period.")) {
    const auto it = recorded.series.find("gauge." + ref.quantity.substr(7));
    const double period = it == recorded.series.end() ? std::numeric_limits<double>::quiet_NaN()
                                                      : mean_period(it->second, ref.t_min);
    r.error = ref.value ? std::abs(period - *ref.value) / *ref.value : std::numeric_limits<double>::quiet_NaN();
    r.samples = 1;
    r.note = "period " + std::to_string(period) + " s";
  } else {
    const auto it = recorded.series.find(ref.quantity);
    if (it == recorded.series.end() || it->second.empty() || !ref.file) {
      r.error = std::numeric_limits<double>::quiet_NaN();
      r.note = "no recorded series '" + ref.quantity + "'";
    } else {
      const CsvColumns table = read_csv_columns(*ref.file);
      const auto& t = table.column(ref.time_column);
      const auto& v = table.column(ref.value_column);
      const double t_end = it->second.back().first;
      double sum = 0.0;
      for (std::size_t k = 0; k < t.size(); ++k) {
        const double tk = t[k] * ref.time_scale, vk = v[k] * ref.value_scale;
        if (!std::isfinite(tk) || !std::isfinite(vk) || tk < ref.t_min || tk > ref.t_max || tk > t_end || vk == 0.0) continue;
        const double e = (interpolate(it->second, tk) - vk) / vk;
        sum += e * e;
        ++r.samples;
      }
      r.error = r.samples > 0 ? std::sqrt(sum / r.samples) : std::numeric_limits<double>::quiet_NaN();
      if (r.samples == 0) r.note = "no reference sample inside the simulated time";
    }
  }
  r.pass = std::isfinite(r.error) && (!r.tolerance || r.error <= *r.tolerance);
  return r;
}

}  // namespace isphbs
