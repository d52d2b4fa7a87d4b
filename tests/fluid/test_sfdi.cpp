// Unit tests of the SFDI gradient (fluid/sfdi.h) and of the SPH particle operators
// (fluid/sph_operators.h), docs/method.md §2–§4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include "fluid/fluid_fill.h"
#include "fluid/particles.h"
#include "fluid/polyline.h"
#include "fluid/ppe_assembly.h"
#include "fluid/sfdi.h"
#include "fluid/sph_operators.h"
#include "fluid/wall_particles.h"

namespace isphbs {
namespace {

constexpr double kDx = 0.01;
constexpr double kHOverDx = 1.3;

// Round-off bound for operators that are exact for linear fields: the fit solves a 2×2
// system whose condition number the guard keeps below 1/sfdi_min_eigen_ratio = 1e3, over
// ≤ ~40 neighbours with field values of O(100) and differences of O(1); the expected
// relative error is ~1e3 · 40 · 2.2e-16 ≈ 1e-11 in the worst case (observed ~1e-14).
constexpr double kRoundOff = 1e-10;

Kernel test_kernel(Kernel::Type t = Kernel::Type::wendland_c2) { return {t, kHOverDx * kDx}; }

/// A neighbourhood: point i at index 0, the candidate neighbours after it.
struct Patch {
  std::vector<Vec2> x;
  std::vector<int> nbrs;  ///< every index j ≠ 0 within the kernel support of x[0]
  std::vector<Kind> kind;
};

Patch make_patch(const Vec2& xi, const std::vector<Vec2>& candidates, double support,
                 const std::vector<Kind>& kinds = {}) {
  Patch p;
  p.x.push_back(xi);
  p.kind.push_back(Kind::fluid);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const double r = (candidates[k] - xi).norm();
    if (r <= 0.0 || r >= support) continue;
    p.x.push_back(candidates[k]);
    p.kind.push_back(kinds.empty() ? Kind::fluid : kinds[k]);
    p.nbrs.push_back(static_cast<int>(p.x.size()) - 1);
  }
  return p;
}

/// A lattice of spacing dx around `centre`, each point jittered by up to ±jitter·dx.
std::vector<Vec2> jittered_lattice(const Vec2& centre, double jitter, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<Vec2> pts;
  for (int a = -4; a <= 4; ++a)
    for (int b = -4; b <= 4; ++b)
      if (a != 0 || b != 0) pts.push_back(centre + kDx * Vec2(a + u(rng), b + u(rng)));
  return pts;
}

/// Relative error of the SFDI gradient of f = c + b·x at x[0] over the neighbours `use` accepts.
template <class Use>
double sfdi_linear_error(const Patch& p, const Kernel& k, Use&& use, const Vec2& b, double c, bool* singular = nullptr) {
  const SfdiMoment m = sfdi_moment(p.x[0], p.x, p.nbrs, k, use);
  if (singular) *singular = m.singular;
  const auto f = [&](int j) { return c + b.dot(p.x[static_cast<std::size_t>(j)]); };
  const Vec2 g = sfdi_gradient(p.x[0], f(0), m, p.x, p.nbrs, k, use, f);
  return (g - b).norm() / b.norm();
}

const auto kAll = [](int) { return true; };

TEST(Sfdi, GradientIsExactForLinearFieldsOnJitteredNeighbourhoods) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  for (Kernel::Type t : {Kernel::Type::wendland_c2, Kernel::Type::cubic_spline})
    for (int trial = 0; trial < 50; ++trial) {
      const Kernel k = test_kernel(t);
      const Vec2 xi(0.3 + u(rng) * 1e-3, 0.7 + u(rng) * 1e-3);
      const Patch p = make_patch(xi, jittered_lattice(xi, 0.35, rng), k.support());
      bool singular = true;
      const double err = sfdi_linear_error(p, k, kAll, Vec2(u(rng), u(rng)), u(rng), &singular);
      EXPECT_FALSE(singular);
      EXPECT_LT(err, kRoundOff) << "trial " << trial;
    }
}

TEST(Sfdi, GradientIsExactForLinearFieldsOnTruncatedSupports) {
  // (b) a half plane cut off half a spacing below i (a fluid particle beside a wall with no
  // wall particles counted), (c) only neighbours at or below i (a free-surface particle),
  // (d) a quarter plane (a corner). Jittered, random linear fields.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  const Kernel k = test_kernel();
  for (int trial = 0; trial < 30; ++trial) {
    const Vec2 xi(-0.2, 0.45);
    const auto pts = jittered_lattice(xi, 0.2, rng);
    std::vector<Vec2> half, below, quarter;
    for (const Vec2& q : pts) {
      if (q.y() > xi.y() - 0.5 * kDx) half.push_back(q);
      if (q.y() <= xi.y()) below.push_back(q);
      if (q.y() >= xi.y() && q.x() >= xi.x()) quarter.push_back(q);
    }
    for (const auto* set : {&half, &below, &quarter}) {
      const Patch p = make_patch(xi, *set, k.support());
      bool singular = true;
      EXPECT_LT(sfdi_linear_error(p, k, kAll, Vec2(u(rng), u(rng)), u(rng), &singular), kRoundOff);
      EXPECT_FALSE(singular);
    }
  }
}

/// Fluid filled above/beside a wall polyline with its wall and dummy particles.
ParticleSet wall_scene(const std::vector<Vec2>& wall, const Vec2& lo, const Vec2& hi) {
  ParticleSet ps;
  const Kernel k = test_kernel();
  add_wall_particles(ps, WallSpec{wall, false}, kDx, dummy_layers_for(k.support(), kDx));
  auto fluid = fill_box(lo, hi, kDx, std::nullopt);
  clip(fluid, [&](const Vec2& x) { return signed_distance(x, wall, false); }, wall_clearance_fraction * kDx);
  for (const Vec2& x : fluid) ps.add(Kind::fluid, x);
  return ps;
}

std::size_t nearest_of_kind(const ParticleSet& ps, const Vec2& x, Kind kind) {
  std::size_t best = 0;
  double d = 1e300;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == kind && (ps.position[i] - x).norm() < d) { d = (ps.position[i] - x).norm(); best = i; }
  return best;
}

TEST(Sfdi, GradientIsExactForLinearFieldsAtWallParticles) {
  // (d) A wall particle sees fluid on one side and wall particles along the line; its
  // dummies are excluded (sfdi_uses). Flat floor, concave tank corner, convex step edge.
  const std::vector<std::vector<Vec2>> walls = {
      {{-0.1, 0.0}, {0.1, 0.0}},                      // floor, fluid above
      {{0.0, 0.08}, {0.0, 0.0}, {0.1, 0.0}},          // concave corner, fluid in x, y > 0
      {{-0.1, 0.0}, {0.0, 0.0}, {0.0, -0.06}},        // convex edge: fluid above and right
      {{-0.1, 0.03}, {0.0, 0.0}, {0.1, 0.0}},         // slope meeting a floor
  };
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  const Kernel k = test_kernel();
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const ParticleSet ps = wall_scene(walls[w], {-0.1, -0.06}, {0.1, 0.08});
    // Test the wall particle at the vertex (0,0) and a plain one beside it.
    for (const Vec2& at : {Vec2(0.0, 0.0), Vec2(0.05, 0.0)}) {
      const std::size_t i = nearest_of_kind(ps, at, Kind::wall);
      std::vector<Vec2> cand;
      std::vector<Kind> kinds;
      for (std::size_t j = 0; j < ps.size(); ++j)
        if (j != i) { cand.push_back(ps.position[j]); kinds.push_back(ps.kind[j]); }
      const Patch p = make_patch(ps.position[i], cand, k.support(), kinds);
      const auto use = [&](int j) { return sfdi_uses(Kind::wall, p.kind[static_cast<std::size_t>(j)]); };
      int fluid = 0, wall = 0, dummy = 0;
      for (int j : p.nbrs) {
        const Kind kj = p.kind[static_cast<std::size_t>(j)];
        fluid += is_fluid(kj);
        wall += is_wall(kj);
        dummy += is_dummy(kj);
      }
      ASSERT_GT(fluid, 3);
      ASSERT_GT(wall, 1);
      ASSERT_GT(dummy, 0);  // there are dummies in range, and they are being excluded
      for (int trial = 0; trial < 10; ++trial) {
        bool singular = true;
        EXPECT_LT(sfdi_linear_error(p, k, use, Vec2(u(rng), u(rng)), u(rng), &singular), kRoundOff)
            << "wall " << w << " at " << at.transpose();
        EXPECT_FALSE(singular);
      }
    }
  }
}

TEST(Sfdi, CollinearNeighboursAreFlaggedSingularAndGiveNoGradient) {
  const Kernel k = test_kernel();
  const Vec2 xi(0.1, 0.2);
  for (const Vec2& dir : {Vec2(1.0, 0.0), Vec2(0.0, 1.0), Vec2(0.6, 0.8)}) {
    for (double off : {0.0, 1e-4 * kDx}) {  // exactly and nearly on a line through i
      std::vector<Vec2> line;
      const Vec2 perp(-dir.y(), dir.x());
      for (int a = -2; a <= 2; ++a)
        if (a != 0) line.push_back(xi + a * kDx * dir + (a % 2 ? off : -off) * perp);
      const Patch p = make_patch(xi, line, k.support());
      ASSERT_EQ(p.nbrs.size(), 4u);
      const SfdiMoment m = sfdi_moment(xi, p.x, p.nbrs, k, kAll);
      EXPECT_TRUE(m.singular) << "dir " << dir.transpose() << " off " << off;
      const auto f = [&](int j) { return 3.0 + p.x[static_cast<std::size_t>(j)].x(); };
      EXPECT_EQ(sfdi_gradient(xi, f(0), m, p.x, p.nbrs, k, kAll, f), Vec2::Zero());
    }
  }
  // No neighbour, one neighbour, or all excluded by the predicate: singular too.
  const Patch one = make_patch(xi, {xi + Vec2(kDx, 0.0)}, k.support());
  EXPECT_TRUE(sfdi_moment(xi, one.x, one.nbrs, k, kAll).singular);
  const Patch none = make_patch(xi, {}, k.support());
  EXPECT_TRUE(sfdi_moment(xi, none.x, none.nbrs, k, kAll).singular);
  std::mt19937_64 rng(4);
  const Patch full = make_patch(xi, jittered_lattice(xi, 0.2, rng), k.support());
  EXPECT_TRUE(sfdi_moment(xi, full.x, full.nbrs, k, [](int) { return false; }).singular);
  EXPECT_FALSE(sfdi_moment(xi, full.x, full.nbrs, k, kAll).singular);
  // Two independent directions are enough, and then the fit is exact.
  const Patch two = make_patch(xi, {xi + Vec2(kDx, 0.0), xi + Vec2(0.3 * kDx, 0.9 * kDx)}, k.support());
  bool singular = true;
  EXPECT_LT(sfdi_linear_error(two, k, kAll, Vec2(4.0, -7.0), 1.0, &singular), kRoundOff);
  EXPECT_FALSE(singular);
}

TEST(Sfdi, MomentGuardThresholdIsTheEigenvalueRatio) {
  // λmin/λmax just below and just above sfdi_min_eigen_ratio, in a rotated frame.
  const double c = std::cos(0.7), s = std::sin(0.7);
  Mat2 r;
  r << c, -s, s, c;
  for (double ratio : {0.9 * sfdi_min_eigen_ratio, 1.1 * sfdi_min_eigen_ratio, 0.5, 1.0}) {
    const Mat2 m = r * Vec2(2.0, 2.0 * ratio).asDiagonal() * r.transpose();
    const SfdiMoment inv = invert_sfdi_moment(m);
    EXPECT_EQ(inv.singular, ratio < sfdi_min_eigen_ratio) << "ratio " << ratio;
    // When accepted, the inverse is the inverse (relative error bounded by κ·ε ≈ 1e3·2e-16).
    if (!inv.singular) {
      EXPECT_LT((inv.inverse * m - Mat2::Identity()).norm(), 1e-12);
    }
  }
  EXPECT_TRUE(invert_sfdi_moment(Mat2::Zero()).singular);
  EXPECT_TRUE(invert_sfdi_moment(-Mat2::Identity()).singular);
}

/// Relative error of the corrected divergence of u = u0 + G x at x[0].
template <class Use>
double divergence_error(const Patch& p, const Kernel& k, Use&& use, const Mat2& G, const Vec2& u0, bool corrected) {
  const double volume = kDx * kDx;
  const Mat2 L = corrected ? kernel_gradient_correction(p.x[0], p.x, p.nbrs, k, volume, use) : Mat2::Identity();
  const double div = corrected_divergence(0, p.x, p.nbrs, k, volume, L, use,
                                          [&](std::size_t j) { return Vec2(u0 + G * p.x[j]); });
  return std::abs(div - G.trace()) / G.norm();
}

/// Smallest singular value of B = Σⱼ Vⱼ ∇ᵢWᵢⱼ ⊗ rⱼᵢ at x[0] (the matrix Lᵢ inverts, eq. 8c).
double correction_sigma_min(const Patch& p, const Kernel& k) {
  Mat2 b = Mat2::Zero();
  for (int j : p.nbrs) {
    const Vec2 rij = p.x[0] - p.x[static_cast<std::size_t>(j)];
    b -= kDx * kDx * kernel_gradient(rij, k) * rij.transpose();
  }
  return singular_values(b)(1);
}

TEST(SphOperators, CorrectedDivergenceIsExactForLinearVelocityWhereTheSupportResolvesBothDirections) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  const Kernel k = test_kernel();
  double worst_uncorrected_truncated = 0.0;
  int exact_truncated = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Vec2 xi(0.05, -0.3);
    const auto pts = jittered_lattice(xi, 0.3, rng);
    std::vector<Vec2> half, below;
    for (const Vec2& q : pts) {
      if (q.y() > xi.y() - 0.5 * kDx) half.push_back(q);
      if (q.y() <= xi.y()) below.push_back(q);
    }
    Mat2 G;
    G << u(rng), u(rng), u(rng), u(rng);
    const Vec2 u0(u(rng), u(rng));
    for (const std::vector<Vec2>* set : std::vector<const std::vector<Vec2>*>{&pts, &half, &below}) {
      const Patch p = make_patch(xi, *set, k.support());
      // Exact (same round-off reasoning as kRoundOff: L is the inverse of a sum whose
      // singular values are ≥ the floor) wherever B's smallest singular value reaches
      // gradient_correction_floor: always on the full jittered support (σmin ≥ 0.59 over
      // 2 000 draws), on most of the truncated ones. Below the floor the
      // correction is deliberately partial (eq. 8c; tested on its own below).
      if (correction_sigma_min(p, k) >= gradient_correction_floor) {
        EXPECT_LT(divergence_error(p, k, kAll, G, u0, true), kRoundOff) << "trial " << trial;
        exact_truncated += set != &pts;
      } else {
        EXPECT_NE(set, &pts) << "a full support fell below the floor, trial " << trial;
      }
      if (set != &pts) worst_uncorrected_truncated = std::max(worst_uncorrected_truncated, divergence_error(p, k, kAll, G, u0, false));
    }
  }
  // The truncated supports do exercise the exact branch, and without Lᵢ the plain SPH
  // divergence is O(1) wrong on them, so the test sees the correction at work.
  EXPECT_GT(exact_truncated, 20);
  EXPECT_GT(worst_uncorrected_truncated, 0.1);
}

TEST(SphOperators, GradientCorrectionInvertsAboveItsFloorAndIsBoundedBelowIt) {
  // B = R(a) diag(σ₁, σ₂) R(b)ᵀ: Lᵢ is B⁻¹ when σ₂ ≥ floor; below it, Lᵢ B is the identity
  // along the resolved right singular vector and σ₂/floor along the other, and ‖Lᵢ‖₂ ≤
  // 1/floor whatever σ₂ (eq. 8c). Round-off: 2×2 products of O(1) entries, 1e-12.
  const auto rot = [](double t) {
    Mat2 r;
    r << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
    return r;
  };
  const double f = gradient_correction_floor;
  for (const auto& [s1, s2] : std::vector<std::pair<double, double>>{
           {1.0, 0.5}, {0.9, 1.01 * f}, {1.0, 0.99 * f}, {0.8, 0.05}, {1.0, 0.0}, {0.5 * f, 0.1 * f}}) {
    const Mat2 ra = rot(0.3), rb = rot(-1.1);
    const Mat2 b = ra * Vec2(s1, s2).asDiagonal() * rb.transpose();
    const Mat2 l = invert_gradient_correction(b);
    const Mat2 lb = l * b;
    const Vec2 v1 = rb.col(0), v2 = rb.col(1);
    EXPECT_NEAR((lb * v1 - std::min(1.0, s1 / f) * v1).norm(), 0.0, 1e-12) << s1 << ", " << s2;
    EXPECT_NEAR((lb * v2 - std::min(1.0, s2 / f) * v2).norm(), 0.0, 1e-12) << s1 << ", " << s2;
    EXPECT_LE(singular_values(l)(0), 1.0 / f + 1e-12) << s1 << ", " << s2;
  }
  EXPECT_EQ(invert_gradient_correction(Mat2::Zero()), Mat2::Identity());
}

/// Square lattice x = (a dx, b dx), point i at the origin (index 0); keeps points with keep(a, b).
template <class Keep>
Patch lattice_patch(const Kernel& k, Keep&& keep) {
  std::vector<Vec2> pts;
  for (int a = -5; a <= 5; ++a)
    for (int b = -5; b <= 5; ++b)
      if ((a != 0 || b != 0) && keep(a, b)) pts.push_back(kDx * Vec2(a, b));
  return make_patch(Vec2::Zero(), pts, k.support());
}

TEST(SphOperators, GradientCorrectionIsExactOnALatticeFreeSurface) {
  // A particle of a flat free surface on the lattice (neighbours at and below its row):
  // σ(B) = 0.76 and 0.49, above the floor, so the surface of a still tank keeps the exact
  // correction; the lattice's full support reads 0.97.
  const Kernel k = test_kernel();
  const Patch surface = lattice_patch(k, [](int, int b) { return b <= 0; });
  EXPECT_GT(correction_sigma_min(surface, k), gradient_correction_floor);
  Mat2 G;
  G << 1.5, -2.0, 0.7, 3.0;
  EXPECT_LT(divergence_error(surface, k, kAll, G, Vec2(0.2, -0.1), true), kRoundOff);
}

TEST(SphOperators, PositionDivergenceIsTwoInFullSupportAndBelowThresholdAtAFreeSurface) {
  const double volume = kDx * kDx;
  for (Kernel::Type t : {Kernel::Type::wendland_c2, Kernel::Type::cubic_spline}) {
    const Kernel k = test_kernel(t);
    const Patch full = lattice_patch(k, [](int, int) { return true; });
    // Observed 1.948 (Wendland C2) and 2.021 (cubic spline) at h/dx = 1.3: the lattice
    // quadrature of ∫ r|W'| dA = 2 is off by ≤ 2.6 %. Bound: 0.06 (3 %).
    EXPECT_NEAR(position_divergence(0, full.x, full.nbrs, k, volume, kAll), 2.0, 0.06) << int(t);
    // Top row of a half lattice (nothing above i): observed 1.25–1.28, below the 1.5
    // threshold of method.md §3. The row beneath (observed 1.87–1.90) is not flagged.
    const Patch top = lattice_patch(k, [](int, int b) { return b <= 0; });
    EXPECT_LT(position_divergence(0, top.x, top.nbrs, k, volume, kAll), 1.5) << int(t);
    const Patch second = lattice_patch(k, [](int, int b) { return b <= 1; });
    EXPECT_GT(position_divergence(0, second.x, second.nbrs, k, volume, kAll), 1.5) << int(t);
  }
}

double lattice_laplacian(const Patch& p, const Kernel& k, double eta2, const std::function<double(const Vec2&)>& f) {
  double lap = 0.0;
  for (int j : p.nbrs) {
    const Vec2 xj = p.x[static_cast<std::size_t>(j)];
    lap += laplacian_weight(p.x[0] - xj, k, kDx * kDx, eta2) * (f(p.x[0]) - f(xj));
  }
  return lap;
}

TEST(SphOperators, ShaoLoLaplacianOfQuadraticIsFourOnAFullLattice) {
  for (Kernel::Type t : {Kernel::Type::wendland_c2, Kernel::Type::cubic_spline}) {
    const Kernel k = test_kernel(t);
    const double eta2 = 0.01 * k.h() * k.h();
    const Patch full = lattice_patch(k, [](int, int) { return true; });
    // ∇²(x² + y²) = 4. Observed at h/dx = 1.3, η = 0.1h: 3.851 (Wendland C2; 1.1 % from η,
    // 2.6 % lattice quadrature) and 3.999 (cubic spline). This is a fixed-h/dx consistency
    // error — it does not vanish as dx → 0 — so the bound is the observed 3.7 % plus
    // margin: 5 %. A wrong factor (e.g. 1 instead of 2 in aᵢⱼ) would give ~50 %.
    const double lap = lattice_laplacian(full, k, eta2, [](const Vec2& x) { return x.squaredNorm(); });
    EXPECT_NEAR(lap, 4.0, 0.2) << int(t);
    // Moving the centre (f = |x − c|², same Laplacian) changes nothing but round-off.
    const Vec2 c(0.37, -1.2);
    const double lap_c = lattice_laplacian(full, k, eta2, [&](const Vec2& x) { return (x - c).squaredNorm(); });
    EXPECT_NEAR(lap_c, lap, 1e-9 * lap);
  }
}

TEST(SphOperators, ShaoLoWeightIsSymmetricNonPositiveAndAnnihilatesLinearFieldsOnAFullLattice) {
  const Kernel k = test_kernel();
  const double eta2 = 0.01 * k.h() * k.h(), volume = kDx * kDx;
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int s = 0; s < 200; ++s) {
    const Vec2 r(u(rng) * kDx, u(rng) * kDx);
    EXPECT_EQ(laplacian_weight(r, k, volume, eta2), laplacian_weight(-r, k, volume, eta2));
    EXPECT_LE(laplacian_weight(r, k, volume, eta2), 0.0);
  }
  const Patch full = lattice_patch(k, [](int, int) { return true; });
  for (int trial = 0; trial < 10; ++trial) {
    const Vec2 b(u(rng) * 100.0, u(rng) * 100.0);
    const double c = u(rng);
    double scale = 0.0;  // Σ|aᵢⱼ (fᵢ − fⱼ)|: the size of the terms that must cancel
    for (int j : full.nbrs) {
      const Vec2 xj = full.x[static_cast<std::size_t>(j)];
      scale += std::abs(laplacian_weight(-xj, k, volume, eta2) * b.dot(xj));
    }
    const double lap = lattice_laplacian(full, k, eta2, [&](const Vec2& x) { return c + b.dot(x); });
    // Pairs ±rⱼ cancel exactly in exact arithmetic; round-off of a ~50-term sum: 1e-13 relative.
    EXPECT_LT(std::abs(lap), 1e-13 * scale) << "trial " << trial;
    EXPECT_GT(scale, 0.0);
  }
}

TEST(SphOperators, KernelGradientPointsAlongTheOffsetAndMatchesTheDerivative) {
  const Kernel k = test_kernel();
  const Vec2 rij(0.6 * kDx, -0.8 * kDx);  // |rᵢⱼ| = dx
  const Vec2 g = kernel_gradient(rij, k);
  EXPECT_NEAR(g.x(), k.derivative(kDx) * 0.6, 1e-12 * std::abs(k.derivative(kDx)));
  EXPECT_NEAR(g.y(), k.derivative(kDx) * -0.8, 1e-12 * std::abs(k.derivative(kDx)));
  EXPECT_EQ(kernel_gradient(Vec2::Zero(), k), Vec2::Zero());
}

}  // namespace
}  // namespace isphbs
