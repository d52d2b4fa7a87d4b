#include "fluid/particle_shifting.h"

namespace isphbs {

void matter_centres(const ParticleSet& ps, std::span<const Vec2> x, double offset, std::vector<Vec2>& centres) {
  const std::size_t n = ps.size();
  centres.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    centres[i] = x[i];
    if (is_fluid(ps.kind[i])) continue;
    const int w = is_dummy(ps.kind[i]) ? ps.wall_of[i] : static_cast<int>(i);
    if (w >= 0) centres[i] -= offset * ps.normal[static_cast<std::size_t>(w)];
  }
}

}  // namespace isphbs
