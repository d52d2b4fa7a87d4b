#include "coupling/run_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fluid/neighbour_search.h"

namespace isphbs {

BodyLoad pressure_load(const ParticleSet& ps, int index, const Vec2& centre) {
  return pressure_load(ps, ps.pressure, ps.pressure_gradient, index, centre);
}

BodyLoad pressure_load(const ParticleSet& ps, std::span<const double> pressure, std::span<const Vec2> wall_gradient,
                       int index, const Vec2& centre) {
  BodyLoad load;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.body[i] != index || ps.kind[i] != Kind::body_wall) continue;
    const Vec2 surface = ps.surface_point(i);  // eq. (21b)
    const double surface_pressure = pressure[i] + (surface - ps.position[i]).dot(wall_gradient[i]);
    const Vec2 f = -surface_pressure * ps.area[i] * ps.normal[i];
    load.force += f;
    load.moment += cross(surface - centre, f);
  }
  return load;
}

BodyLoad viscous_load(const ParticleSet& ps, std::span<const Vec2> traction, int index, const Vec2& centre) {
  BodyLoad load;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.body[i] != index || ps.kind[i] != Kind::body_wall) continue;
    const Vec2 f = ps.area[i] * traction[i];
    load.force += f;
    load.moment += cross(ps.position[i] - centre, f);
  }
  return load;
}

double surface_elevation(const ParticleSet& ps, double x, const FluidParameters& fluid, double still_level) {
  const double support = fluid.kernel.support(), v = fluid.volume();
  std::vector<Vec2> strip, solids;
  double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (std::abs(ps.position[i].x() - x) >= support) continue;
    if (is_solid(ps.kind[i])) {
      solids.push_back(ps.position[i]);
      continue;
    }
    strip.push_back(ps.position[i]);
    top = std::max(top, ps.position[i].y());
    bottom = std::min(bottom, ps.position[i].y());
  }
  if (strip.empty()) return std::numeric_limits<double>::quiet_NaN();
  // Beside a wall the fluid alone fills only part of the kernel: the wall and dummy
  // particles below the highest fluid particle complete it (those above are the dry wall,
  // which must not read as water).
  for (const Vec2& p : solids)
    if (p.y() <= top) strip.push_back(p);
  const double half = 0.5 * fluid.lattice_kernel_sum();
  const auto excess = [&](double y) {
    double sigma = 0.0;
    for (const Vec2& p : strip) sigma += v * fluid.kernel.value((p - Vec2(x, y)).norm());
    return sigma - half;
  };
  // Walk down from above the highest particle (σ = 0 there) in steps of dx/8 to the first
  // point inside, then bisect the crossing: the highest σ = σ₀/2 point of the line.
  const double step = fluid.dx / 8.0;
  double above = top + support;
  for (double y = above - step; y >= bottom - step; y -= step) {
    if (excess(y) >= 0.0) {
      double lo = y, hi = above;
      for (int k = 0; k < 30 && hi - lo > 1e-9 * fluid.dx; ++k) {
        const double mid = 0.5 * (lo + hi);
        (excess(mid) >= 0.0 ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi) - still_level;
    }
    above = y;
  }
  return std::numeric_limits<double>::quiet_NaN();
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

namespace {
/// The fluid's reach along `along` among the particles within 1.5 dx of its lowest extent
/// along `across`, plus dx/2: the front (along x, across y) and the column (along y, across x).
/// Only the contiguous band counts: walking the band in order along `along` from its start,
/// a gap wider than 2 dx (no fluid particle there) ends it, so a droplet of spray that
/// lands beside the wall above the column (seen in the dam break after t ≈ 0.27 s) or
/// ahead of the front is not taken for the column or the front — the interFoam reference
/// reads the crossing of α = 0.5 from the water body, which a lone droplet does not make.
double fluid_extent(const ParticleSet& ps, double dx, int along, int across, const Eigen::AlignedBox2d& tank) {
  const auto counts = [&](std::size_t i) {
    return is_fluid(ps.kind[i]) && (tank.isEmpty() || tank.contains(ps.position[i]));
  };
  double low = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (counts(i)) low = std::min(low, ps.position[i][across]);
  std::vector<double> band;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (counts(i) && ps.position[i][across] < low + 1.5 * dx) band.push_back(ps.position[i][along]);
  if (band.empty()) return -std::numeric_limits<double>::infinity();
  std::sort(band.begin(), band.end());
  double reach = band.front();
  for (double v : band) {
    if (v - reach > 2.0 * dx) break;
    reach = v;
  }
  return reach + 0.5 * dx;
}
}  // namespace

double front_position(const ParticleSet& ps, double dx, const Eigen::AlignedBox2d& tank) {
  return fluid_extent(ps, dx, 0, 1, tank);
}

double column_height(const ParticleSet& ps, double dx, const Eigen::AlignedBox2d& tank) {
  return fluid_extent(ps, dx, 1, 0, tank);
}

double fluid_area(const ParticleSet& ps, const FluidParameters& fluid, double sigma0) {
  CellGrid grid;
  try {
    grid.build(ps.position, fluid.kernel.support());
  } catch (const std::runtime_error&) {
    // Positions a blow-up left non-finite or scattered beyond any grid: no area to measure.
    return std::numeric_limits<double>::quiet_NaN();
  }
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
