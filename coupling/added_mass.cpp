#include "coupling/added_mass.h"

#include "coupling/run_measures.h"

namespace isphbs {
namespace {

/// Relative residual of the unit-acceleration solves: M_a to about 0.01 % is far finer than
/// the discretisation error of the loads themselves (several per cent, see the tests), and
/// stability needs M_a only to tens of percent (a mismatch acts like a lagged added mass).
constexpr double response_tolerance = 1e-4;

}  // namespace

AddedMassReport added_mass_operator(IsphStep& fluid, const ParticleSet& ps, const BodySet& bodies,
                                    const std::vector<SceneBody>& scene_bodies) {
  const Eigen::Index n = bodies.dofs();
  const std::vector<int>& free = bodies.free_bodies();
  AddedMassReport out;
  out.matrix = Eigen::MatrixXd::Zero(n, n);
  std::vector<Vec2> unit(ps.size(), Vec2::Zero()), unit_gradient(ps.size(), Vec2::Zero());
  const double density = fluid.parameters().density;
  for (std::size_t k = 0; k < free.size(); ++k) {
    const int b = free[k];
    const Vec2 centre = scene_bodies[static_cast<std::size_t>(b)].model->kinematics().position;
    for (int dof = 0; dof < 3; ++dof) {
      // Unit acceleration of one dof: translation e_x, e_y, or rotation α = 1 (α × r), and
      // the imposed gradient's response to it, −ρ a (16), which carries the pressure
      // response to the surface (21b).
      for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.body[i] != b) { unit[i] = unit_gradient[i] = Vec2::Zero(); continue; }
        unit[i] = dof == 0 ? Vec2(1.0, 0.0) : dof == 1 ? Vec2(0.0, 1.0) : perp_times(1.0, ps.position[i] - centre);
        unit_gradient[i] = -density * unit[i];
      }
      SolveReport solve;
      const std::vector<double> response = fluid.acceleration_response(ps, unit, response_tolerance, solve);
      out.iterations += solve.iterations;
      out.converged = out.converged && solve.converged;
      const Eigen::Index column = static_cast<Eigen::Index>(3 * k) + dof;
      for (std::size_t m = 0; m < free.size(); ++m) {
        const Vec2 cm = scene_bodies[static_cast<std::size_t>(free[m])].model->kinematics().position;
        const BodyLoad l = pressure_load(ps, response, unit_gradient, free[m], cm);
        out.matrix.block<3, 1>(static_cast<Eigen::Index>(3 * m), column) << -l.force.x(), -l.force.y(), -l.moment;
      }
    }
  }
  return out;
}

void set_body_particle_acceleration(ParticleSet& ps, int index, const BodyKinematics& k, const Vec2& a, double alpha) {
  const double w = k.angular_velocity;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.body[i] != index) continue;
    const Vec2 arm = ps.position[i] - k.position;
    ps.acceleration[i] = a + perp_times(alpha, arm) - w * w * arm;
  }
}

}  // namespace isphbs
