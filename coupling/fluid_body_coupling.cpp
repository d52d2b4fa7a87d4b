#include "coupling/fluid_body_coupling.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <Eigen/LU>

#include "coupling/added_mass.h"
#include "coupling/body_outline.h"
#include "coupling/run_measures.h"

namespace isphbs {
namespace {

/// Explicit-divergence watch: a step-to-step change of q̈ that flips sign and grows by at
/// least this factor, this many steps in a row, and exceeds this fraction of its scale, is
/// the added-mass instability (a physical oscillation does not grow geometrically at the
/// step frequency).
constexpr double divergence_growth = 1.3;
constexpr int divergence_run = 4;
constexpr double divergence_floor = 0.05;
/// Relative residual of a re-solve for the pressure change of a changed q̈: the change is a
/// correction to a converged field, needed to a part in 10⁴ of itself.
constexpr double change_tolerance = 1e-4;
/// A body acceleration beyond this many times its scale (|g|) is a blow-up in any scheme.
constexpr double acceleration_blow_up = 100.0;

}  // namespace

FluidBodyCoupling::FluidBodyCoupling(const CouplingConfig& config, Scene& scene)
    : config_(config), scene_(scene), bodies_(scene.bodies, scene.world.get(), scene.fluid.gravity) {
  loads_.resize(scene.bodies.size());
  for (std::size_t b = 0; b < scene.bodies.size(); ++b)
    loads_[b] = pressure_load(scene.particles, static_cast<int>(b), scene.bodies[b].initial.position);
  last_acceleration_ = bodies_.accelerations();
  last_change_ = Eigen::VectorXd::Zero(bodies_.dofs());
}

CouplingState FluidBodyCoupling::state() const {
  return CouplingState{loads_, added_mass_, steps_, added_mass_age_, added_mass_pose_,
                       last_acceleration_, last_change_, growing_oscillation_, warned_added_mass_};
}

void FluidBodyCoupling::restore(const CouplingState& s) {
  const Eigen::Index n = bodies_.dofs();
  const bool fits = s.loads.size() == loads_.size() && s.last_acceleration.size() == n && s.last_change.size() == n &&
                    (s.added_mass.size() == 0 || (s.added_mass.rows() == n && s.added_mass.cols() == n)) &&
                    (s.added_mass_pose.empty() || s.added_mass_pose.size() == bodies_.free_bodies().size());
  if (!fits)
    throw std::invalid_argument("coupling state: saved for " + std::to_string(s.loads.size()) + " bodies and " +
                                std::to_string(s.last_acceleration.size()) + " dofs, this scene has " +
                                std::to_string(loads_.size()) + " and " + std::to_string(n));
  loads_ = s.loads;
  added_mass_ = s.added_mass;
  steps_ = s.steps;
  added_mass_age_ = s.added_mass_age;
  added_mass_pose_ = s.added_mass_pose;
  last_acceleration_ = s.last_acceleration;
  last_change_ = s.last_change;
  growing_oscillation_ = s.growing_oscillation;
  warned_added_mass_ = s.warned_added_mass;
}

std::string FluidBodyCoupling::scheme() const {
  if (scene_.bodies.empty()) return "none";
  return config_.scheme == "explicit" ? "explicit" : "implicit/" + config_.relaxation;
}

void FluidBodyCoupling::move_walls(ParticleSet& ps) const {
  for (std::size_t b = 0; b < scene_.bodies.size(); ++b)
    move_body_particles(ps, static_cast<int>(b), scene_.bodies[b].model->kinematics());
}

std::vector<BodyKinematics> FluidBodyCoupling::poses() const {
  std::vector<BodyKinematics> pose;
  for (const auto& b : scene_.bodies) pose.push_back(b.model->kinematics());
  return pose;
}

void FluidBodyCoupling::resolve_for(IsphStep& fluid, ParticleSet& ps, const Eigen::VectorXd& a,
                                    const std::vector<BodyKinematics>& pose, StepReport& r,
                                    CouplingReport& report) const {
  for (std::size_t k = 0; k < bodies_.free_bodies().size(); ++k) {
    const int b = bodies_.free_bodies()[k];
    const auto i = static_cast<Eigen::Index>(3 * k);
    set_body_particle_acceleration(ps, b, pose[static_cast<std::size_t>(b)], Vec2(a[i], a[i + 1]), a[i + 2]);
  }
  const SolveReport s = fluid.resolve_pressure(ps, change_tolerance);
  report.ppe_iterations += s.iterations;
  ++report.extra_solves;
  if (!s.converged) r.solve.converged = false;
}

void FluidBodyCoupling::read_loads(const IsphStep& fluid, const ParticleSet& ps) {
  // Eq. (21): pressure and viscous traction over the body's wall particles.
  fluid.body_wall_traction(ps, traction_);
  for (std::size_t b = 0; b < scene_.bodies.size(); ++b) {
    const Vec2 centre = scene_.bodies[b].model->kinematics().position;
    const BodyLoad p = pressure_load(ps, static_cast<int>(b), centre);
    const BodyLoad v = viscous_load(ps, traction_, static_cast<int>(b), centre);
    loads_[b] = BodyLoad{p.force + v.force, p.moment + v.moment};
  }
}

void FluidBodyCoupling::advance_bodies_explicit(double t, double dt) {
  bodies_.save();
  bodies_.advance(t, dt, loads_);
}

bool FluidBodyCoupling::within_tolerance(const Eigen::VectorXd& residual, const Eigen::VectorXd& a) const {
  const Eigen::VectorXd& scale = bodies_.acceleration_scale();
  for (Eigen::Index j = 0; j < residual.size(); ++j)
    if (!(std::abs(residual[j]) <= config_.tolerance * (std::abs(a[j]) + scale[j]))) return false;
  return true;
}

int FluidBodyCoupling::solve_body_accelerations(double t, double dt, const Eigen::VectorXd& f_hat,
                                                const Eigen::VectorXd& a_hat, bool& converged) {
  // R(a) = B(f̂ − M_a (a − â)) − a = 0. The body map B is affine in a load held over the
  // step (exactly so for free bodies; springs and joints make it nearly so), B(f) ≈ b₀ + D f,
  // so R′ = −(I + D M_a) and Newton converges in one update for free bodies. D is
  // differenced column by column with probes of the body's own weight (eq. 41).
  const Eigen::Index n = bodies_.dofs();
  std::vector<BodyLoad> loads = loads_;
  auto evaluate = [&](const Eigen::VectorXd& f) {
    bodies_.unstack(f, loads);
    return bodies_.advance(t, dt, loads);
  };
  const Eigen::VectorXd b0 = evaluate(f_hat);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Identity(n, n);
  if (added_mass_.size() > 0) {
    Eigen::MatrixXd d(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      Eigen::VectorXd f = f_hat;
      const double probe = bodies_.load_scale()[j];
      f[j] += probe;
      d.col(j) = (evaluate(f) - b0) / probe;
    }
    jacobian += d * added_mass_;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(jacobian);
  const auto load_at = [&](const Eigen::VectorXd& a) -> Eigen::VectorXd {
    return added_mass_.size() > 0 ? Eigen::VectorXd(f_hat - added_mass_ * (a - a_hat)) : f_hat;
  };
  Eigen::VectorXd a = a_hat, residual = b0 - a_hat;
  int updates = 0;
  converged = false;
  while (updates < config_.max_iterations) {
    a += lu.solve(residual);
    ++updates;
    residual = evaluate(load_at(a)) - a;
    if (within_tolerance(residual, a)) {
      converged = true;
      break;
    }
    if (!residual.allFinite()) break;
  }
  bodies_.unstack(load_at(a), loads_);
  return updates;
}

void FluidBodyCoupling::update_added_mass(IsphStep& fluid, const ParticleSet& ps, CouplingReport& report) {
  // M_a depends on the wetted geometry only: re-form it every `added_mass_interval`
  // steps, and sooner when a body has moved by more than dx/2 since.
  bool due = added_mass_.size() == 0 || added_mass_age_ >= config_.added_mass_interval;
  for (std::size_t k = 0; k < bodies_.free_bodies().size() && !due; ++k) {
    const Vec2 now = scene_.bodies[static_cast<std::size_t>(bodies_.free_bodies()[k])].model->kinematics().position;
    due = (now - added_mass_pose_[k]).norm() > 0.5 * scene_.fluid.dx;
  }
  if (!due) { ++added_mass_age_; return; }
  const AddedMassReport am = added_mass_operator(fluid, ps, bodies_, scene_.bodies);
  report.ppe_iterations += am.iterations;
  report.extra_solves += static_cast<int>(bodies_.dofs());
  if (!am.converged || !am.matrix.allFinite()) { ++added_mass_age_; return; }  // keep the last good one
  added_mass_ = am.matrix;
  added_mass_age_ = 1;
  added_mass_pose_.clear();
  for (int b : bodies_.free_bodies())
    added_mass_pose_.push_back(scene_.bodies[static_cast<std::size_t>(b)].model->kinematics().position);
}

std::string FluidBodyCoupling::watch_explicit_divergence() {
  const Eigen::VectorXd a = bodies_.accelerations();
  const Eigen::VectorXd change = a - last_acceleration_;
  const Eigen::VectorXd& scale = bodies_.acceleration_scale();
  std::ostringstream why;
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    if (std::abs(a[j]) > acceleration_blow_up * scale[j] || !std::isfinite(a[j])) {
      why << "body '" << scene_.bodies[static_cast<std::size_t>(bodies_.free_bodies()[static_cast<std::size_t>(j / 3)])].name
          << "' acceleration " << a[j] << " exceeds " << acceleration_blow_up << " times its scale";
      break;
    }
  }
  const double now = change.cwiseQuotient(scale).lpNorm<Eigen::Infinity>();
  const double before = last_change_.cwiseQuotient(scale).lpNorm<Eigen::Infinity>();
  const bool flips = change.dot(last_change_) < 0.0;
  if (flips && now > divergence_growth * before && now > divergence_floor) ++growing_oscillation_;
  else growing_oscillation_ = 0;
  if (why.str().empty() && growing_oscillation_ >= divergence_run)
    why << "the body accelerations alternate in sign and grow by more than " << divergence_growth
        << "x per step (" << divergence_run << " steps in a row)";
  last_acceleration_ = a;
  last_change_ = change;
  if (why.str().empty()) return {};
  if (config_.scheme == "explicit")
    return "explicit coupling diverges: " + why.str() +
           " - the added-mass instability of a body light against the fluid it moves (method.md §6); "
           "use coupling.scheme: implicit";
  return why.str();
}

StepReport FluidBodyCoupling::advance(IsphStep& fluid, ParticleSet& ps, double t, double dt, CouplingReport& report) {
  report = CouplingReport{};
  ++steps_;
  if (scene_.bodies.empty()) return fluid.advance(ps, dt);

  if (config_.scheme == "explicit") {
    // Staggered (method.md §6): the loads of t move the bodies to t + Δt.
    advance_bodies_explicit(t, dt);
    move_walls(ps);
    StepReport r = fluid.begin_step(ps, dt);
    if (steps_ == 1 && bodies_.dofs() > 0) {
      // Once, for the log: the added mass says whether the scheme can be stable at all.
      update_added_mass(fluid, ps, report);
      for (Eigen::Index j = 0; j < bodies_.dofs() && !warned_added_mass_; ++j) {
        const MassProperties m =
            scene_.bodies[static_cast<std::size_t>(bodies_.free_bodies()[static_cast<std::size_t>(j / 3)])].model->mass_properties();
        const double own = j % 3 == 2 ? m.inertia : m.mass;
        if (added_mass_(j, j) > own) {
          std::ostringstream w;
          w << "coupling.scheme: explicit with body added mass " << added_mass_(j, j) << " > its own " << own
            << " (dof " << j % 3 << "): the staggered scheme is expected to diverge; use implicit";
          scene_.warnings.push_back(w.str());
          warned_added_mass_ = true;
        }
      }
    }
    read_loads(fluid, ps);
    fluid.finish_step(ps, r);
    report.instability = watch_explicit_divergence();
    return r;
  }

  if (config_.relaxation == "added_mass") {
    // Predictor: last step's loads carried over with their added-mass part implicit, so
    // that even the walls' first guess of q̈ is stable for light bodies.
    bodies_.save();
    const Eigen::VectorXd a_n = bodies_.accelerations();
    bool predictor_converged = true;
    solve_body_accelerations(t, dt, bodies_.stack(loads_), a_n, predictor_converged);
    move_walls(ps);
    const std::vector<BodyKinematics> pose = poses();
    const Eigen::VectorXd a_pred = bodies_.accelerations();
    StepReport r = fluid.begin_step(ps, dt);
    update_added_mass(fluid, ps, report);
    read_loads(fluid, ps);
    // Corrector: the loads of this PPE, with the added mass of the change from the walls'
    // guess (eq. 41).
    bool converged = true;
    report.iterations = solve_body_accelerations(t, dt, bodies_.stack(loads_), a_pred, converged);
    report.converged = converged;
    // The fluid must move with the bodies' accelerations, not with the walls' guess: a
    // projection with the guessed a_w leaves fluid beside the wall moving at the guess, which
    // the next step reads as an impact. One warm-started re-solve for the accepted q̈.
    const Eigen::VectorXd a = bodies_.accelerations();
    if (!within_tolerance(a - a_pred, a)) resolve_for(fluid, ps, a, pose, r, report);
    fluid.finish_step(ps, r);
    report.instability = watch_explicit_divergence();
    return r;
  }

  // Fixed-point sub-iterations with constant or Aitken relaxation (eq. 42): each iterate
  // re-solves the PPE for the relaxed body accelerations, walls held at the predicted pose.
  advance_bodies_explicit(t, dt);
  move_walls(ps);
  const std::vector<BodyKinematics> pose = poses();
  StepReport r = fluid.begin_step(ps, dt);
  Eigen::VectorXd a = bodies_.accelerations(), last_residual;
  double omega = config_.relaxation_factor;
  report.converged = false;
  for (report.iterations = 1;; ++report.iterations) {
    read_loads(fluid, ps);
    const Eigen::VectorXd response = bodies_.advance(t, dt, loads_);
    const Eigen::VectorXd residual = response - a;
    if (within_tolerance(residual, a)) { report.converged = true; break; }
    if (report.iterations >= config_.max_iterations || !residual.allFinite()) break;
    if (config_.relaxation == "aitken" && last_residual.size() > 0) {
      const Eigen::VectorXd dr = residual - last_residual;
      const double dr2 = dr.squaredNorm();
      if (dr2 > 0.0) omega = -omega * last_residual.dot(dr) / dr2;
    }
    last_residual = residual;
    a += omega * residual;
    resolve_for(fluid, ps, a, pose, r, report);
  }
  fluid.finish_step(ps, r);
  report.instability = watch_explicit_divergence();
  return r;
}

}  // namespace isphbs
