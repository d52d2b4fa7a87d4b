#include "coupling/run_measures.h"

#include <cmath>
#include <limits>

#include "fluid/neighbour_search.h"

namespace isphbs {

BodyLoad pressure_load(const ParticleSet& ps, int index, const Vec2& centre) {
  BodyLoad load;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.body[i] != index || ps.kind[i] != Kind::body_wall) continue;
    const Vec2 f = -ps.pressure[i] * ps.area[i] * ps.normal[i];
    load.force += f;
    load.moment += cross(ps.position[i] - centre, f);
  }
  return load;
}

double surface_elevation(const ParticleSet& ps, double x, double dx, double still_level) {
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.kind[i]) && std::abs(ps.position[i].x() - x) < 1.5 * dx)
      top = std::max(top, ps.position[i].y());
  if (!std::isfinite(top)) return std::numeric_limits<double>::quiet_NaN();
  return top + 0.5 * dx - still_level;
}

double pressure_at(const ParticleSet& ps, const Vec2& point, const FluidParameters& fluid) {
  double sw = 0.0, swp = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (is_dummy(ps.kind[i])) continue;
    const double w = fluid.kernel.value((ps.position[i] - point).norm());
    sw += w;
    swp += w * ps.pressure[i];
  }
  return sw > 0.0 ? swp / sw : std::numeric_limits<double>::quiet_NaN();
}

double front_position(const ParticleSet& ps, double dx) {
  double y_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.kind[i])) y_min = std::min(y_min, ps.position[i].y());
  double front = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.kind[i]) && ps.position[i].y() < y_min + 1.5 * dx) front = std::max(front, ps.position[i].x());
  return front + 0.5 * dx;
}

double column_height(const ParticleSet& ps, double dx) {
  double x_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.kind[i])) x_min = std::min(x_min, ps.position[i].x());
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.kind[i]) && ps.position[i].x() < x_min + 1.5 * dx) top = std::max(top, ps.position[i].y());
  return top + 0.5 * dx;
}

double fluid_area(const ParticleSet& ps, const FluidParameters& fluid, double sigma0) {
  CellGrid grid;
  grid.build(ps.position, fluid.kernel.support());
  const double v = fluid.volume();
  double area = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!is_fluid(ps.kind[i])) continue;
    if (ps.free_surface[i]) { area += v; continue; }
    double sigma = 0.0;
    grid.for_each_near(ps.position[i], ps.position,
                       [&](std::size_t j) { sigma += v * fluid.kernel.value((ps.position[j] - ps.position[i]).norm()); });
    area += sigma > 0.0 ? v * sigma0 / sigma : v;
  }
  return area;
}

double fluid_energy(const ParticleSet& ps, const FluidParameters& fluid) {
  const double m = fluid.density * fluid.volume();
  double e = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.kind[i]))
      e += 0.5 * m * ps.velocity[i].squaredNorm() - m * fluid.gravity.dot(ps.position[i]);
  return e;
}

}  // namespace isphbs
