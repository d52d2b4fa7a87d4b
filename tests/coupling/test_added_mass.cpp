// The added-mass operator (method.md §6, eq. 24) and the implicit coupling built on it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "case_test_support.h"
#include "coupling/added_mass.h"
#include "coupling/body_set.h"
#include "coupling/fluid_body_coupling.h"
#include "coupling/run_measures.h"
#include "coupling/scene.h"
#include "fluid/isph_step.h"

namespace isphbs {
namespace {

using case_test::TempDir;

/// A circle of radius R held at mid-depth in a tank large against it.
std::string submerged_circle(double dx, const char* model, const char* wall_layout = "surface") {
  return std::string(R"(name: circle
time: {end: 0.01, dt_max: 0.001}
fluid:
  wall_layout: )") + wall_layout + R"(
  dx: )" + std::to_string(dx) + R"(
  solver: {tolerance: 1.0e-9}
  blocks:
    - box: {min: [0.0, 0.0], max: [1.6, 1.2]}
walls:
  - polyline: [[0.0, 1.4], [0.0, 0.0], [1.6, 0.0], [1.6, 1.4]]
bodies:
  - {name: c, shape: {circle: {radius: 0.1}}, density: 500, position: [0.8, 0.6], model: )" +
         model + R"(}
coupling: {scheme: implicit, relaxation: added_mass}
)";
}

struct Measured {
  Eigen::MatrixXd added_mass;
  double mass = 0.0;
};

Measured measure_added_mass(double dx, const char* wall_layout) {
  TempDir dir;
  const LoadedCase loaded = load_case(dir.write("circle.yaml", submerged_circle(dx, "rigid", wall_layout)), {});
  Scene scene = build_scene(loaded);
  IsphStep fluid(scene.fluid);
  fluid.detect_free_surface(scene.particles);
  BodySet bodies(scene.bodies, scene.world.get(), scene.fluid.gravity);
  fluid.begin_step(scene.particles, 1e-3);
  const AddedMassReport am = added_mass_operator(fluid, scene.particles, bodies, scene.bodies);
  EXPECT_TRUE(am.converged);
  return {am.matrix, scene.bodies[0].model->mass_properties().mass};
}

/// Potential flow: a circular cylinder accelerating in unbounded fluid carries the added
/// mass ρπR² (Newman, Marine Hydrodynamics §4.13), the same in x and y, with no cross
/// terms and no rotational part. Here the nearest boundary is 3R away: the images of the
/// free surface (P = 0, lowers M_a) and of the floor and walls (Neumann, raise it) are 6R
/// and more away and nearly cancel (±(R/2d)² ≈ 1 % each). What is left is the discretised
/// boundary: measured M_a,yy/ρπR² = 1.20, 1.08, 1.06 at R/dx = 4, 8, 16, converging.
/// At R/dx = 8 the check is 12 % on the diagonal. The off-diagonal terms of a symmetric
/// body vanish up to the lattice (measured < 1 %, checked to 2 % of the diagonal). A circle
/// turning about its centre pushes no fluid: no added inertia beyond round-off of the
/// polygon (a 2 % share of ρπR²·R², the rotational scale).
void expect_displaced_mass_of_the_circle(const char* wall_layout) {
  const Measured m = measure_added_mass(0.0125, wall_layout);
  const double exact = 1000.0 * std::numbers::pi * 0.01;
  EXPECT_NEAR(m.added_mass(0, 0), exact, 0.12 * exact);
  EXPECT_NEAR(m.added_mass(1, 1), exact, 0.12 * exact);
  EXPECT_NEAR(m.added_mass(0, 1), 0.0, 0.02 * exact);
  EXPECT_NEAR(m.added_mass(1, 0), 0.0, 0.02 * exact);
  EXPECT_NEAR(m.added_mass(2, 2), 0.0, 0.02 * exact * 0.01);
}

TEST(AddedMass, SubmergedCircleHasTheDisplacedMassInBothDirections) { expect_displaced_mass_of_the_circle("surface"); }

TEST(AddedMass, WallsBehindTheSurfaceGiveTheDisplacedMassToo) {
  // With the wall particles dx/2 inside the circle (method.md 15c) the response is carried
  // to the outline along the imposed gradient's response −ρa (21b), so M_a is the
  // outline's, not that of the smaller circle of the wall line (ρπr² 12 % less at R/dx = 8).
  expect_displaced_mass_of_the_circle("behind");
}

TEST(AddedMass, ResponseIsTheLinearPartOfThePressure) {
  // Eq. (16) is affine in the wall acceleration: re-solving the PPE after a change Δa of a
  // body's acceleration must give P̃ + Δa·P₁ (P₁ the unit response), to the solver
  // tolerance (10⁻⁹ relative, times the condition of the sum: checked to 10⁻⁵ ρgd).
  TempDir dir;
  const LoadedCase loaded = load_case(dir.write("circle.yaml", submerged_circle(0.025, "rigid")), {});
  Scene scene = build_scene(loaded);
  ParticleSet& ps = scene.particles;
  IsphStep fluid(scene.fluid);
  fluid.detect_free_surface(ps);
  fluid.begin_step(ps, 1e-3);
  const std::vector<double> before(ps.pressure.begin(), ps.pressure.end());
  std::vector<Vec2> unit(ps.size(), Vec2::Zero());
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.body[i] == 0) unit[i] = Vec2(0.0, 1.0);
  SolveReport report;
  const std::vector<double> response = fluid.acceleration_response(ps, unit, 1e-10, report);
  ASSERT_TRUE(report.converged);
  const double da = 2.5;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.body[i] == 0) ps.acceleration[i] += Vec2(0.0, da);
  ASSERT_TRUE(fluid.resolve_pressure(ps, 1e-10).converged);
  const double scale = 1000.0 * 9.81 * 1.2;
  double worst = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == Kind::body_wall || (is_fluid(ps.kind[i]) && before[i] > 0.0 && ps.pressure[i] > 0.0))
      worst = std::max(worst, std::abs(ps.pressure[i] - (before[i] + da * response[i])));
  EXPECT_LT(worst, 1e-5 * scale);
  // And the response pushes back: accelerating the circle upward raises the pressure
  // above it relative to below, a downward load −M_a a (M_a > 0).
  std::vector<Vec2> unit_gradient(ps.size(), Vec2::Zero());
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.body[i] == 0) unit_gradient[i] = Vec2(0.0, -1000.0);  // −ρ a of (16)
  const BodyLoad l = pressure_load(ps, response, unit_gradient, 0, scene.bodies[0].model->kinematics().position);
  EXPECT_LT(l.force.y(), 0.0);
}

TEST(ImplicitCoupling, FirstStepOfALightBodyObeysTheAddedMassEquation) {
  // Released from rest, a body's first acceleration solves (M + M_a) a = F_b − M g with the
  // buoyancy F_b of the initial hydrostatic field: the Newton iteration in body space must
  // reach it (to coupling.tolerance, 10⁻⁶ of g) even at density 150 kg/m³ (M_a/M ≈ 3),
  // where the explicit scheme diverges.
  TempDir dir;
  std::string text = submerged_circle(0.025, "rigid");
  text.replace(text.find("density: 500"), 12, "density: 150");
  const LoadedCase loaded = load_case(dir.write("circle.yaml", text), {});
  Scene scene = build_scene(loaded);
  ParticleSet& ps = scene.particles;
  const BodyLoad initial = pressure_load(ps, 0, scene.bodies[0].initial.position);
  IsphStep fluid(scene.fluid);
  fluid.detect_free_surface(ps);
  FluidBodyCoupling coupling(loaded.config.coupling, scene);
  CouplingReport report;
  const StepReport r = coupling.advance(fluid, ps, 0.0, 1e-3, report);
  ASSERT_TRUE(r.solve.converged);
  EXPECT_TRUE(report.converged);
  const MassProperties m = scene.bodies[0].model->mass_properties();
  const Eigen::MatrixXd& ma = coupling.added_mass();
  ASSERT_EQ(ma.rows(), 3);
  const double expected = (initial.force.y() - m.mass * 9.81) / (m.mass + ma(1, 1));
  const double a = scene.bodies[0].model->kinematics().acceleration.y();
  // Within 2 %: the step's own pressure (not the initial field) sets the load, and it
  // differs from hydrostatic by the first step's projection of ∇·u*.
  EXPECT_NEAR(a, expected, 0.02 * std::abs(expected));
  EXPECT_GT(ma(1, 1), m.mass);  // the regime where the explicit scheme cannot work
}

}  // namespace
}  // namespace isphbs
