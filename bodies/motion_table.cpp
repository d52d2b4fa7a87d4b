// Motion tables for prescribed bodies; see motion_table.h.
//
// The csv reading here is deliberately small and local: coupling/csv_table.cpp has the
// project's reader, but isphbs_bodies sits below isphbs_coupling in the link order and
// cannot call into it.
#include "bodies/motion_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

namespace isphbs {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

/// Cells of one csv line, trimmed; a cell may be double-quoted (holding commas), with ""
/// standing for a quote, as CsvTable writes text cells.
std::vector<std::string> cells_of(std::string_view line, const std::string& where) {
  std::vector<std::string> cells;
  std::string cell;
  bool in_quotes = false, was_quoted = false;
  auto close_cell = [&] {
    cells.push_back(was_quoted ? cell : std::string(trimmed(cell)));
    cell.clear();
    was_quoted = false;
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c != '"')
        cell += c;
      else if (i + 1 < line.size() && line[i + 1] == '"')
        cell += line[++i];
      else
        in_quotes = false;
    } else if (c == ',') {
      close_cell();
    } else if (was_quoted) {
      if (c != ' ' && c != '\t' && c != '\r') fail(where, "text after a closing quote");
    } else if (c == '"' && trimmed(cell).empty()) {
      in_quotes = was_quoted = true;
      cell.clear();
    } else {
      cell += c;
    }
  }
  if (in_quotes) fail(where, "unterminated quote");
  close_cell();
  return cells;
}

double finite_number(const std::string& cell, const std::string& where, const std::string& column) {
  std::string_view text = cell;
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    fail(where, "column " + column + ": '" + cell + "' is not a finite number");
  return value;
}

std::string joined(const auto& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

/// The nodes {j, j+1, j+2} of the three-point stencil for sample i (central inside,
/// shifted inwards at the ends).
std::size_t stencil_start(std::size_t i, std::size_t n) {
  return std::min(i == 0 ? 0 : i - 1, n - 3);
}

/// f'(tᵢ) from the derivative of the Lagrange quadratic through the stencil of i:
/// Lₖ'(s) = Σ_{m≠k} (s − τₘ) / Π_{m≠k} (τₖ − τₘ) with the product over the other two nodes.
std::vector<double> first_derivative(const std::vector<double>& t, const std::vector<double>& f) {
  const std::size_t n = t.size();
  if (n == 2) {
    const double secant = (f[1] - f[0]) / (t[1] - t[0]);
    return {secant, secant};
  }
  std::vector<double> derivative(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = stencil_start(i, n);
    const double s = t[i], t0 = t[j], t1 = t[j + 1], t2 = t[j + 2];
    derivative[i] = f[j] * ((s - t1) + (s - t2)) / ((t0 - t1) * (t0 - t2)) +
                    f[j + 1] * ((s - t0) + (s - t2)) / ((t1 - t0) * (t1 - t2)) +
                    f[j + 2] * ((s - t0) + (s - t1)) / ((t2 - t0) * (t2 - t1));
  }
  return derivative;
}

/// f''(tᵢ) = Σₖ 2 fₖ / Π_{m≠k} (τₖ − τₘ), the second derivative of the same quadratic.
std::vector<double> second_derivative(const std::vector<double>& t, const std::vector<double>& f) {
  const std::size_t n = t.size();
  std::vector<double> derivative(n, 0.0);
  if (n == 2) return derivative;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = stencil_start(i, n);
    const double t0 = t[j], t1 = t[j + 1], t2 = t[j + 2];
    derivative[i] = 2.0 * (f[j] / ((t0 - t1) * (t0 - t2)) + f[j + 1] / ((t1 - t0) * (t1 - t2)) +
                           f[j + 2] / ((t2 - t0) * (t2 - t1)));
  }
  return derivative;
}

}  // namespace

MotionTable MotionTable::read(const std::filesystem::path& path, const std::string& body_name) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) fail(file, "cannot open motion table");

  std::string line;
  int line_number = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++line_number;
    if (!trimmed(line).empty()) header = cells_of(line, file + ":" + std::to_string(line_number));
  }
  if (header.empty()) fail(file, "empty motion table, expected a header with time, x, y, angle");
  std::map<std::string, std::size_t, std::less<>> column_of;
  for (std::size_t c = 0; c < header.size(); ++c)
    if (!column_of.emplace(header[c], c).second)
      fail(file + ":" + std::to_string(line_number), "column " + header[c] + " appears twice");

  std::vector<std::string> missing;
  for (const char* name : {"time", "x", "y", "angle"})
    if (!column_of.contains(name)) missing.emplace_back(name);
  if (!missing.empty())
    fail(file, "missing column(s) " + joined(missing) + " (has: " + joined(header) + ")");
  const auto body_column = column_of.find("body");
  const bool has_velocities =
      column_of.contains("vx") && column_of.contains("vy") && column_of.contains("omega");

  MotionSeries series;
  std::set<std::string> other_bodies;
  int previous_line = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (trimmed(line).empty()) continue;
    const std::string where = file + ":" + std::to_string(line_number);
    const std::vector<std::string> cells = cells_of(line, where);
    if (cells.size() != header.size())
      fail(where, "expected " + std::to_string(header.size()) + " cells, got " +
                      std::to_string(cells.size()));
    if (body_column != column_of.end() && cells[body_column->second] != body_name) {
      other_bodies.insert(cells[body_column->second]);
      continue;
    }
    auto number = [&](const char* name) {
      return finite_number(cells[column_of.find(name)->second], where, name);
    };
    const double time = number("time");
    if (!series.time.empty() && !(time > series.time.back()))
      fail(where, "time " + cells[column_of.find("time")->second] + " does not increase (line " +
                      std::to_string(previous_line) + " has " + std::to_string(series.time.back()) +
                      ")");
    previous_line = line_number;
    series.time.push_back(time);
    series.x.push_back(number("x"));
    series.y.push_back(number("y"));
    series.angle.push_back(number("angle"));
    if (has_velocities) {
      series.vx.push_back(number("vx"));
      series.vy.push_back(number("vy"));
      series.omega.push_back(number("omega"));
    }
  }
  if (series.time.empty() && body_column != column_of.end())
    fail(file, "no rows for body '" + body_name + "' in column body (bodies present: " +
                   (other_bodies.empty() ? std::string("none") : joined(other_bodies)) + ")");
  return MotionTable(series,
                     file + (body_column != column_of.end() ? " (body " + body_name + ")" : ""));
}

MotionTable::MotionTable(const MotionSeries& series, std::string source)
    : time_(series.time), source_(std::move(source)) {
  const std::size_t n = time_.size();
  if (n < 2) fail(source_, "a motion table needs at least two rows, found " + std::to_string(n));
  if (series.x.size() != n || series.y.size() != n || series.angle.size() != n)
    fail(source_, "columns time, x, y, angle differ in length");
  const bool has_velocities = !series.vx.empty() || !series.vy.empty() || !series.omega.empty();
  if (has_velocities &&
      (series.vx.size() != n || series.vy.size() != n || series.omega.size() != n))
    fail(source_, "columns vx, vy, omega must be all given, as long as time, or none");
  for (std::size_t i = 1; i < n; ++i)
    if (!(time_[i] > time_[i - 1]))
      fail(source_, "time does not increase at row " + std::to_string(i + 1));

  const auto& t = time_;
  const std::vector<double> vx = has_velocities ? series.vx : first_derivative(t, series.x);
  const std::vector<double> vy = has_velocities ? series.vy : first_derivative(t, series.y);
  const std::vector<double> omega =
      has_velocities ? series.omega : first_derivative(t, series.angle);
  const std::vector<double> ax =
      has_velocities ? first_derivative(t, vx) : second_derivative(t, series.x);
  const std::vector<double> ay =
      has_velocities ? first_derivative(t, vy) : second_derivative(t, series.y);
  const std::vector<double> alpha =
      has_velocities ? first_derivative(t, omega) : second_derivative(t, series.angle);

  samples_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    BodyKinematics& k = samples_[i];
    k.position = {series.x[i], series.y[i]};
    k.angle = series.angle[i];
    k.velocity = {vx[i], vy[i]};
    k.angular_velocity = omega[i];
    k.acceleration = {ax[i], ay[i]};
    k.angular_acceleration = alpha[i];
  }
}

BodyKinematics MotionTable::at(double t) const {
  // Rounding slack: a substep end t + k·h may miss the last sample time by an ulp or so.
  const double slack = 1.0e-9 * (end_time() - start_time());
  if (!(t >= start_time() - slack && t <= end_time() + slack))
    fail(source_, "time " + std::to_string(t) + " s is outside the motion table [" +
                      std::to_string(start_time()) + ", " + std::to_string(end_time()) + "] s");
  t = std::clamp(t, start_time(), end_time());
  const std::size_t upper =
      static_cast<std::size_t>(std::upper_bound(time_.begin(), time_.end(), t) - time_.begin());
  const std::size_t i = std::min(upper == 0 ? 0 : upper - 1, time_.size() - 2);
  const double w = (t - time_[i]) / (time_[i + 1] - time_[i]);
  const BodyKinematics& a = samples_[i];
  const BodyKinematics& b = samples_[i + 1];
  BodyKinematics k;
  k.position = a.position + w * (b.position - a.position);
  k.angle = a.angle + w * (b.angle - a.angle);
  k.velocity = a.velocity + w * (b.velocity - a.velocity);
  k.angular_velocity = a.angular_velocity + w * (b.angular_velocity - a.angular_velocity);
  k.acceleration = a.acceleration + w * (b.acceleration - a.acceleration);
  k.angular_acceleration =
      a.angular_acceleration + w * (b.angular_acceleration - a.angular_acceleration);
  return k;
}

}  // namespace isphbs
