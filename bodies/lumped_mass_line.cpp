// Lumped-mass mooring line; see lumped_mass_line.h and method.md eqs. (27)–(30).
#include "bodies/lumped_mass_line.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace isphbs {

LumpedMassLine::LumpedMassLine(const LumpedLineProperties& properties,
                               const MooringEnvironment& environment, const Vec2& anchor,
                               const Vec2& fairlead)
    : properties_(properties), environment_(environment) {
  const LumpedLineProperties& p = properties;
  if (!(p.length > 0.0) || !(p.mass_per_length > 0.0) || !(p.EA > 0.0) || p.segments < 1 ||
      !std::isfinite(p.EA))
    throw std::invalid_argument(
        "lumped line: length, mass_per_length, EA (finite) and segments must be positive");
  if (!(p.diameter >= 0.0) || !(p.axial_damping >= 0.0) || !(p.cdn >= 0.0) ||
      !(p.cdt >= 0.0) || !(p.can >= 0.0))
    throw std::invalid_argument(
        "lumped line: diameter, axial damping and the drag and added-mass coefficients "
        "must be ≥ 0");
  if (p.seabed && fairlead.y() < anchor.y()) {
    // The seabed is the horizontal floor through the anchor (eq. 30): a fairlead beneath
    // it would drag its half node through the floor's spring from the first substep.
    std::ostringstream message;
    message << "lumped line: the fairlead (y = " << fairlead.y()
            << ") lies below the seabed, which is at the anchor's height (y = " << anchor.y()
            << "); a line hanging below its anchor needs seabed: false";
    throw std::invalid_argument(message.str());
  }
  const int n = p.segments;
  segment_length_ = p.length / n;
  const double l0 = segment_length_, m = p.mass_per_length;
  weight_ = submerged_weight(m, p.diameter, environment);
  seabed_stiffness_ = p.EA / (4.0 * l0 * l0);
  seabed_damping_ = 2.0 * std::sqrt(seabed_stiffness_ * m);
  seabed_level_ = anchor.y();

  const double node_mass = m * l0;
  const double omega = std::sqrt((4.0 * p.EA / l0 + seabed_stiffness_ * l0) / node_mass);
  const double zeta =
      (4.0 * p.axial_damping / l0 + seabed_damping_ * l0) / (2.0 * node_mass * omega);
  stable_step_ = 0.5 * (2.0 / omega) * (std::sqrt(1.0 + zeta * zeta) - zeta);

  position_.resize(static_cast<std::size_t>(n) + 1);
  velocity_.assign(position_.size(), Vec2::Zero());
  for (int i = 0; i <= n; ++i)
    position_[static_cast<std::size_t>(i)] = anchor + (fairlead - anchor) * (double(i) / n);

  std::vector<Vec2> force(position_.size());
  tensions_.anchor = loads(force);
  tensions_.fairlead = force.back().norm();
}

int LumpedMassLine::subcycles_for(double h) const {
  return std::max(1, static_cast<int>(std::ceil(h / stable_step_)));
}

Vec2 LumpedMassLine::tangent(int i) const {
  const int n = properties_.segments;
  const Vec2 chord = position_[static_cast<std::size_t>(std::min(i + 1, n))] -
                     position_[static_cast<std::size_t>(std::max(i - 1, 0))];
  const double length = chord.norm();
  return length > 0.0 ? Vec2(chord / length) : Vec2(Vec2::UnitX());
}

double LumpedMassLine::loads(std::vector<Vec2>& force) const {
  const LumpedLineProperties& p = properties_;
  const int n = p.segments;
  const double l0 = segment_length_, rho = environment_.water_density, d = p.diameter;
  const double g = environment_.gravity.norm();
  const Vec2 down = g > 0.0 ? Vec2(environment_.gravity / g) : Vec2(Vec2::Zero());
  double first_tension = 0.0;

  for (int i = 0; i <= n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double share = (i == 0 || i == n) ? 0.5 * l0 : l0;  // line length the node stands for
    Vec2 f = weight_ * share * down;  // eq. (27)
    // Eq. (29): Morison drag of still water on the node's share of line.
    const Vec2 q = tangent(i);
    const Vec2 v = velocity_[k];
    const Vec2 v_t = v.dot(q) * q, v_n = v - v_t;
    f -= 0.5 * rho * p.cdn * d * share * v_n.norm() * v_n;
    f -= 0.5 * rho * p.cdt * std::numbers::pi * d * share * v_t.norm() * v_t;
    f -= relaxation_damping_ * share * v;  // zero except in settle()
    // Eq. (30): frictionless seabed, a stiff damped spring that only pushes up.
    if (p.seabed && position_[k].y() < seabed_level_) {
      const double push = share * (seabed_stiffness_ * (seabed_level_ - position_[k].y()) -
                                   seabed_damping_ * v.y());
      f.y() += std::max(push, 0.0);
    }
    force[k] = f;
  }
  // Eq. (28b): tension-only Kelvin–Voigt segments.
  for (int j = 0; j < n; ++j) {
    const auto a = static_cast<std::size_t>(j), b = a + 1;
    const Vec2 chord = position_[b] - position_[a];
    const double length = chord.norm();
    const double strain = length / l0 - 1.0;
    double tension = 0.0;
    if (strain > 0.0) {
      const Vec2 q = chord / length;
      const double strain_rate = q.dot(velocity_[b] - velocity_[a]) / l0;
      tension = std::max(p.EA * strain + p.axial_damping * strain_rate, 0.0);
      force[a] += tension * q;
      force[b] -= tension * q;
    }
    if (j == 0) first_tension = tension;
  }
  return first_tension;
}

Vec2 LumpedMassLine::solve_mass(int i, const Vec2& f) const {
  // M = α I + β (I − q qᵀ), so M⁻¹ = q qᵀ/α + (I − q qᵀ)/(α + β).
  const double l0 = segment_length_, d = properties_.diameter;
  const double alpha = properties_.mass_per_length * l0;
  const double beta = properties_.can * environment_.water_density * 0.25 * std::numbers::pi *
                      d * d * l0;
  const Vec2 q = tangent(i);
  const Vec2 f_t = f.dot(q) * q;
  return f_t / alpha + (f - f_t) / (alpha + beta);
}

Vec2 LumpedMassLine::pull(double h, const Vec2& position, const Vec2& velocity) {
  const int n = properties_.segments;
  const int cycles = subcycles_for(h);
  const double dt = h / cycles;
  std::vector<Vec2> force(position_.size());
  Vec2 fairlead_load = Vec2::Zero();
  double anchor_tension = 0.0;
  for (int c = 0; c < cycles; ++c) {
    position_.back() = position + velocity * (c * dt);
    velocity_.back() = velocity;
    anchor_tension += loads(force);
    fairlead_load += force.back();  // node N's net load is what it passes to the body
    // Symplectic Euler: all velocities from the loads of one state, then all positions.
    for (int i = 1; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      velocity_[k] += dt * solve_mass(i, force[k]);
    }
    for (int i = 1; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      position_[k] += dt * velocity_[k];
    }
  }
  position_.back() = position + velocity * h;
  velocity_.back() = velocity;
  fairlead_load /= cycles;
  tensions_ = {fairlead_load.norm(), anchor_tension / cycles};
  return fairlead_load;
}

void LumpedMassLine::settle(const Vec2& fairlead, double duration, double h) {
  const LumpedLineProperties& p = properties_;
  const double added = p.can * environment_.water_density * 0.25 * std::numbers::pi *
                       p.diameter * p.diameter;
  relaxation_damping_ =
      2.0 * (p.mass_per_length + added) * std::sqrt(environment_.gravity.norm() / p.length);
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / h)));
  for (int k = 0; k < steps; ++k) pull(h, fairlead, Vec2::Zero());
  relaxation_damping_ = 0.0;
  std::fill(velocity_.begin(), velocity_.end(), Vec2::Zero());
}

SavedState LumpedMassLine::save() const {
  SavedState state;
  state.values.reserve(4 * position_.size() + 2);
  for (std::size_t k = 0; k < position_.size(); ++k)
    state.values.insert(state.values.end(), {position_[k].x(), position_[k].y(),
                                             velocity_[k].x(), velocity_[k].y()});
  state.values.insert(state.values.end(), {tensions_.fairlead, tensions_.anchor});
  return state;
}

void LumpedMassLine::restore(const SavedState& state) {
  require_state_size(state, 4 * position_.size() + 2, "lumped line");
  const double* in = state.values.data();
  for (std::size_t k = 0; k < position_.size(); ++k, in += 4) {
    position_[k] = {in[0], in[1]};
    velocity_[k] = {in[2], in[3]};
  }
  tensions_ = {in[0], in[1]};
}

}  // namespace isphbs
