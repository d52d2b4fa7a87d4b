// Unit tests of the SPH smoothing kernels (fluid/kernel.h, docs/method.md §2).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "fluid/kernel.h"

namespace isphbs {
namespace {

const std::vector<Kernel::Type> kTypes = {Kernel::Type::wendland_c2, Kernel::Type::cubic_spline};

/// ∫W dA by the 2D midpoint rule on an n×n Cartesian grid covering [−2h, 2h]².
double integrate_2d(const Kernel& k, int n) {
  const double s = k.support(), d = 2.0 * s / n;
  double sum = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double x = -s + (a + 0.5) * d, y = -s + (b + 0.5) * d;
      sum += k.value(std::hypot(x, y));
    }
  return sum * d * d;
}

TEST(Kernel, BothKernelsIntegrateToOneOverThePlane) {
  // Midpoint rule with 1600² points, cell side h/400. For a compactly supported C² function
  // the O(d²) term of the midpoint rule is (d²/24)∫∇²W dA = 0, so only higher-order terms
  // from the derivative jumps remain (observed |error| ≤ 3e-13). The bound 1e-6 asked for
  // is thus met with a wide margin and still rejects any wrong normalisation constant or a
  // 1D/3D constant (those are off by more than 1e-2).
  for (Kernel::Type t : kTypes)
    for (double h : {0.013, 1.0, 7.5}) {
      const Kernel k(t, h);
      EXPECT_NEAR(integrate_2d(k, 1600), 1.0, 1e-6) << "type " << int(t) << " h " << h;
    }
}

TEST(Kernel, BothKernelsVanishAtAndBeyondTwoH) {
  for (Kernel::Type t : kTypes) {
    const double h = 0.013;
    const Kernel k(t, h);
    for (double q : {2.0, std::nextafter(2.0, 3.0), 2.0 + 1e-9, 2.5, 3.0, 100.0}) {
      EXPECT_EQ(k.value(q * h), 0.0) << "q " << q;
      EXPECT_EQ(k.derivative(q * h), 0.0) << "q " << q;
    }
    // … and are positive and decreasing just inside the support (not identically zero).
    EXPECT_GT(k.value(1.999 * h), 0.0);
    EXPECT_LT(k.derivative(1.999 * h), 0.0);
    EXPECT_DOUBLE_EQ(k.support(), 2.0 * h);
  }
}

TEST(Kernel, BothKernelsArePositiveAndMonotoneInsideTheSupport) {
  for (Kernel::Type t : kTypes) {
    const Kernel k(t, 1.0);
    double prev = k.value(0.0);
    EXPECT_GT(prev, 0.0);
    EXPECT_EQ(k.derivative(0.0), 0.0);  // smooth peak: dW/dr = 0 at r = 0
    for (int s = 1; s < 2000; ++s) {
      const double v = k.value(s * 1e-3);
      EXPECT_GT(v, 0.0);
      EXPECT_LT(v, prev);
      prev = v;
    }
  }
}

TEST(Kernel, DerivativeMatchesCentralDifferenceOfValue) {
  // Central difference with step δ = 1e-5 h: truncation error δ²|W'''|/6 ≈ 1e-10 |W'|max
  // (W''' ~ W'/h² up to an O(10) factor) and round-off ε|W|/δ ≈ 2e-11·h|W'|max; both are
  // far below the bound 1e-7·max|W'| used here. The cubic spline's W''' jumps at q = 1,
  // which only adds O(δ²) there. A wrong coefficient or power in derivative() would show
  // an error of order max|W'| itself.
  for (Kernel::Type t : kTypes)
    for (double h : {0.013, 1.0}) {
      const Kernel k(t, h);
      double max_d = 0.0;
      for (int s = 1; s < 200; ++s) max_d = std::max(max_d, std::abs(k.derivative(s * 0.01 * h)));
      const double delta = 1e-5 * h;
      for (int s = 1; s < 200; ++s) {
        const double r = s * 0.01 * h + 0.0037 * h;  // off the q = 1 and q = 2 break points
        if (r + delta >= 2.0 * h) continue;
        const double fd = (k.value(r + delta) - k.value(r - delta)) / (2.0 * delta);
        EXPECT_NEAR(k.derivative(r), fd, 1e-7 * max_d) << "type " << int(t) << " h " << h << " r/h " << r / h;
      }
    }
}

TEST(Kernel, LatticeSumOfWdx2IsNearOneAtHOverDx1p3) {
  // Σⱼ W(|rᵢⱼ|) dx² over a full square lattice (self included) is a quadrature of ∫W dA = 1.
  // It is not exact at finite h/dx; at h/dx = 1.3 the observed sums are 1.0105 (Wendland
  // C2) and 0.99995 (cubic spline). "Within a few %" is taken as 2 %, a bound tight enough
  // to catch a kernel normalised for the wrong dimension (off by ~30 %) or support.
  for (Kernel::Type t : kTypes) {
    const double dx = 0.01, h = 1.3 * dx;
    const Kernel k(t, h);
    double sum = 0.0;
    for (int a = -4; a <= 4; ++a)
      for (int b = -4; b <= 4; ++b) sum += k.value(dx * std::hypot(a, b)) * dx * dx;
    EXPECT_NEAR(sum, 1.0, 0.02) << "type " << int(t);
  }
}

TEST(Kernel, FromNameSelectsTheNamedKernel) {
  const double h = 0.02;
  const Kernel w = Kernel::from_name("wendland_c2", h);
  const Kernel c = Kernel::from_name("cubic_spline", h);
  EXPECT_DOUBLE_EQ(w.h(), h);
  EXPECT_DOUBLE_EQ(c.h(), h);
  for (double q : {0.0, 0.3, 1.2, 1.9}) {
    EXPECT_EQ(w.value(q * h), WendlandC2::value(q * h, h));
    EXPECT_EQ(c.value(q * h), CubicSpline::value(q * h, h));
    EXPECT_EQ(w.derivative(q * h), WendlandC2::derivative(q * h, h));
    EXPECT_EQ(c.derivative(q * h), CubicSpline::derivative(q * h, h));
  }
  // The two kernels differ, so the selection is observable.
  EXPECT_NE(w.value(0.5 * h), c.value(0.5 * h));
}

TEST(Kernel, CachedConstantsAndTheCombinedEvaluationGiveTheSameBitsAsThePureFunctions) {
  // Kernel keeps its normalisation constants and value_and_derivative shares q: both are
  // optimisations, so every result must equal the pure functions exactly, up to and past 2h.
  for (double h : {0.013, 0.0065, 0.026, 0.00474825}) {
    const Kernel w(Kernel::Type::wendland_c2, h), c(Kernel::Type::cubic_spline, h);
    for (int k = 0; k <= 2200; ++k) {
      const double r = 2.2 * h * k / 2200.0;
      EXPECT_EQ(w.value(r), WendlandC2::value(r, h)) << r;
      EXPECT_EQ(w.derivative(r), WendlandC2::derivative(r, h)) << r;
      EXPECT_EQ(c.value(r), CubicSpline::value(r, h)) << r;
      EXPECT_EQ(c.derivative(r), CubicSpline::derivative(r, h)) << r;
      double wv = -1.0, wd = -1.0, cv = -1.0, cd = -1.0;
      w.value_and_derivative(r, wv, wd);
      c.value_and_derivative(r, cv, cd);
      EXPECT_EQ(wv, w.value(r));
      EXPECT_EQ(wd, w.derivative(r));
      EXPECT_EQ(cv, c.value(r));
      EXPECT_EQ(cd, c.derivative(r));
    }
  }
}

TEST(Kernel, FromNameRefusesUnknownNames) {
  for (const char* name : {"", "gaussian", "quintic", "Wendland_C2", "wendland_c2 ", "cubic"})
    EXPECT_THROW(Kernel::from_name(name, 0.01), std::invalid_argument) << "'" << name << "'";
}

}  // namespace
}  // namespace isphbs
