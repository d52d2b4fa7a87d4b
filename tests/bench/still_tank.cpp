#include "tests/bench/still_tank.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "coupling/case_reader.h"
#include "coupling/scene.h"
#include "fluid/fluid_fill.h"
#include "fluid/neighbour_search.h"
#include "fluid/polyline.h"
#include "fluid/wall_particles.h"

namespace isphbs::bench {

FluidParameters still_water_parameters(double dx, const std::filesystem::path& case_file) {
  const std::filesystem::path file =
      case_file.empty() ? std::filesystem::path(ISPHBS_SOURCE_DIR) / "cases/still_water/still_water.yaml" : case_file;
  char set_dx[64];
  std::snprintf(set_dx, sizeof set_dx, "fluid.dx=%.17g", dx);
  const LoadedCase loaded = load_case(file, {set_dx});
  FluidParameters p = fluid_parameters(loaded.config);
  return p;
}

std::string StillTank::describe() const {
  std::ostringstream s;
  s << "still tank L = " << length << " m, H = " << depth << " m (" << columns << " x " << rows
    << "), particles: " << fluid << " fluid, " << wall << " wall, " << dummy << " dummy, " << total() << " total";
  return s.str();
}

StillTank make_still_tank(std::size_t target_fluid, const FluidParameters& p, bool seed_walls) {
  const double dx = p.dx;
  StillTank t;
  t.rows = std::max(2, static_cast<int>(std::lround(std::sqrt(static_cast<double>(target_fluid) / 2.5))));
  t.columns = static_cast<int>(std::lround(2.5 * t.rows));
  t.depth = t.rows * dx;
  t.length = t.columns * dx;
  const double H = t.depth, L = t.length;

  ParticleSet& ps = t.particles;
  const std::vector<Vec2> wall = {{0.0, H + 0.2}, {0.0, 0.0}, {L, 0.0}, {L, H + 0.2}};
  add_wall_particles(ps, WallSpec{wall, false}, dx, dummy_layers_for(p.kernel.support(), dx));
  std::vector<Vec2> fluid = fill_box({0.0, 0.0}, {L, H}, dx, std::nullopt);
  clip(fluid, [&](const Vec2& x) { return signed_distance(x, wall, false); }, wall_clearance_fraction * dx);
  const double rho_g = p.density * p.gravity.norm();
  for (const Vec2& x : fluid) {
    const std::size_t i = ps.add(Kind::fluid, x);
    ps.pressure[i] = rho_g * std::max(0.0, H - x.y());
    ps.pressure_gradient[i] = p.density * p.gravity;
  }
  if (seed_walls)
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (is_solid(ps.kind[i])) ps.pressure[i] = rho_g * std::max(0.0, H - ps.position[i].y());

  CellGrid grid;
  grid.build(ps.position, p.kernel.support());
  const std::vector<std::size_t> order(grid.cell_order().begin(), grid.cell_order().end());
  ps.reorder(order);

  t.fluid = ps.count(Kind::fluid);
  t.wall = ps.count(Kind::wall);
  t.dummy = ps.count(Kind::dummy);
  return t;
}

}  // namespace isphbs::bench
