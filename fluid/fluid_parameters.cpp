#include "fluid/fluid_parameters.h"

#include <cmath>

namespace isphbs {

double FluidParameters::laplacian_scale() const {
  // Σⱼ aⱼ (fᵢ − fⱼ) for f = |x|² about a lattice point, which ∇² f = 4 should give.
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx)) + 1;
  double sum = 0.0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b) {
      if (a == 0 && b == 0) continue;
      const double r = dx * std::hypot(a, b);
      const double w = 2.0 * volume() * r * kernel.derivative(r) / (r * r + eta2());
      sum -= w * r * r;
    }
  return sum / 4.0;
}

double FluidParameters::lattice_kernel_sum() const {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx)) + 1;
  double sum = 0.0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b) sum += volume() * kernel.value(dx * std::hypot(a, b));
  return sum;
}

}  // namespace isphbs
