#include "fluid/sfdi.h"

#include <cmath>

namespace isphbs {

SfdiMoment invert_sfdi_moment(const Mat2& m) {
  // Eigenvalues of a symmetric 2×2 matrix in closed form: trace/2 ± sqrt(((a−d)/2)² + b²).
  const double half_trace = 0.5 * (m(0, 0) + m(1, 1));
  const double radius = std::hypot(0.5 * (m(0, 0) - m(1, 1)), m(0, 1));
  const double lmax = half_trace + radius, lmin = half_trace - radius;
  SfdiMoment out;
  if (!(lmax > 0.0) || lmin < sfdi_min_eigen_ratio * lmax) return out;
  const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  out.inverse << m(1, 1) / det, -m(0, 1) / det, -m(1, 0) / det, m(0, 0) / det;
  out.singular = false;
  return out;
}

}  // namespace isphbs
