// Unit tests of regular-wave theory and paddle wavemakers (fluid/wave_theory.h,
// docs/method.md §10, eqs. 31–38).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "fluid/wave_theory.h"

namespace isphbs {
namespace {

constexpr double kG = 9.81;
constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Period of the wave of wavenumber k in depth d, from eq. (31) read forwards.
double period_for(double k, double d) { return 2.0 * kPi / std::sqrt(kG * k * std::tanh(k * d)); }

/// A wave of steepness ka = epsilon with kd = 1 (k = 1/m, d = 1 m): intermediate depth,
/// where neither the deep nor the shallow simplification hides an error.
RegularWave wave_of_steepness(double epsilon, WaveTheory theory) {
  return RegularWave(2.0 * epsilon, period_for(1.0, 1.0), 1.0, theory, kG);
}

// ---- dispersion relation, eq. (31) ----

TEST(Dispersion, ResidualIsRoundOffFromShallowToDeepWater) {
  // Newton stops when its step is below 4ε relative; evaluating g k tanh kd then carries a
  // few ε of rounding, so the relative residual is a few ε (observed ≤ 4e-16). 1e-14 ≈ 45ε.
  for (double y = 1e-6; y < 2e3; y *= 3.7)
    for (double d : {0.05, 0.4, 30.0}) {
      const double omega = std::sqrt(y * kG / d);
      const double k = solve_dispersion(omega, d, kG);
      EXPECT_NEAR(kG * k * std::tanh(k * d) / (omega * omega), 1.0, 1e-14) << "ω²d/g = " << y << ", d = " << d;
    }
}

TEST(Dispersion, DeepWaterLimitIsOmegaSquaredOverG) {
  // k/k₀ = coth kd: at kd ≈ 10 that is 1 + 2e^{−20} ≈ 1 + 4.1e-9 (bound 1e-8); at kd ≈ 40,
  // 2e^{−80} is below round-off, so k = ω²/g to 4ε.
  const double d = 1.0;
  for (const auto& [y, tol] : {std::pair{10.0, 1e-8}, std::pair{40.0, 4.0 * kEps}}) {
    const double omega = std::sqrt(y * kG / d), k0 = omega * omega / kG;
    EXPECT_NEAR(solve_dispersion(omega, d, kG) / k0, 1.0, tol) << "ω²d/g = " << y;
  }
}

TEST(Dispersion, ShallowWaterLimitIsOmegaOverRootGd) {
  // x tanh x = y inverts to x = √y (1 + y/6 + 11y²/360 + …), x = kd: the long-wave celerity
  // √(gd) plus its first dispersive correction. The bound y²/20 exceeds the 11/360 ≈ 0.031
  // coefficient of the next term.
  for (double y : {1e-2, 1e-3, 1e-4}) {
    const double d = 0.4, omega = std::sqrt(y * kG / d);
    const double x = solve_dispersion(omega, d, kG) * d;
    EXPECT_NEAR(x / std::sqrt(y), 1.0 + y / 6.0, y * y / 20.0) << "ω²d/g = " << y;
  }
}

TEST(Dispersion, RefusesNonPositiveInput) {
  EXPECT_THROW(solve_dispersion(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(solve_dispersion(1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(solve_dispersion(1.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(Dispersion, ReproducesTheRen2015FlumeNumbers) {
  // references.md §4: d = 0.4 m, H = 0.10 m, T = 1.2 s → L = 1.936 m, kd = 1.298,
  // H/S₀ = 1.240, S₀ = 0.0807 m, each quoted to its last digit (bounds: half a unit).
  const RegularWave w(0.10, 1.2, 0.4, WaveTheory::linear, kG);
  EXPECT_NEAR(w.wavelength(), 1.936, 5e-4);
  EXPECT_NEAR(w.wavenumber() * 0.4, 1.298, 5e-4);
  const double h_over_s = piston_height_to_stroke(w.wavenumber() * 0.4);
  EXPECT_NEAR(h_over_s, 1.240, 5e-4);
  EXPECT_NEAR(0.10 / h_over_s, 0.0807, 5e-5);
}

// ---- Airy and Stokes second-order fields, eqs. (32)–(33) ----

TEST(WaveFields, VelocityIsDivergenceFreeAndIrrotational) {
  // Central differences with step δ = 10⁻⁴/k: truncation (nkδ)²/6 ≤ 7e-9 of nk|uₙ| for the
  // harmonic n ≤ 2, round-off ε/(kδ) ≈ 2e-12; both far below the bound 1e-6 k|u_crest|,
  // |u_crest| = u(θ = 0, z = 0) = U₁ + U₂ (at kd = 0.3 the Stokes U₂ exceeds U₁).
  for (WaveTheory theory : {WaveTheory::linear, WaveTheory::stokes2})
    for (double kd : {0.3, 1.0, 3.0}) {
      const double d = 0.5, k = kd / d;
      const RegularWave w(0.2 / k, period_for(k, d), d, theory, kG);  // ka = 0.1
      const double delta = 1e-4 / k, t = 0.37 * w.period();
      const double scale = k * w.velocity(0.0, 0.0, 0.0).x();
      for (double x = 0.0; x < w.wavelength(); x += w.wavelength() / 7.0)
        for (double z = -d; z <= 0.0; z += d / 5.0) {
          const Vec2 ux = (w.velocity(x + delta, z, t) - w.velocity(x - delta, z, t)) / (2.0 * delta);
          const Vec2 uz = (w.velocity(x, z + delta, t) - w.velocity(x, z - delta, t)) / (2.0 * delta);
          EXPECT_NEAR(ux.x() + uz.y(), 0.0, 1e-6 * scale) << "divergence, kd " << kd << " x " << x << " z " << z;
          EXPECT_NEAR(uz.x() - ux.y(), 0.0, 1e-6 * scale) << "vorticity, kd " << kd << " x " << x << " z " << z;
        }
    }
}

TEST(WaveFields, BedIsImpermeable) {
  // w(z = −d) = 0 exactly in both theories (sinh 0); round-off of the exponential form only.
  for (WaveTheory theory : {WaveTheory::linear, WaveTheory::stokes2}) {
    const RegularWave w(0.1, 1.2, 0.4, theory, kG);
    for (double x = 0.0; x < 2.0; x += 0.13)
      EXPECT_NEAR(w.velocity(x, -0.4, 0.3).y(), 0.0, 1e-15 * w.amplitude() * w.angular_frequency());
  }
}

/// Largest residuals over one wavelength of the exact free-surface conditions at z = η:
/// kinematic η_t + u η_x − w = 0 (over aω) and dynamic p = 0 (over ρ g a).
struct SurfaceResiduals {
  double kinematic = 0.0, dynamic = 0.0;
};

SurfaceResiduals surface_residuals(const RegularWave& w) {
  // η_t, η_x by central differences, step 10⁻⁵ of a period / wavelength: truncation ~1e-10,
  // round-off ~2e-11 of aω — far below the residuals measured (≥ 1e-6 of aω here).
  const double rho = 1000.0, t = 0.21 * w.period();
  const double dt = 1e-5 / w.angular_frequency(), dx = 1e-5 / w.wavenumber();
  SurfaceResiduals r;
  for (int n = 0; n < 64; ++n) {
    const double x = n * w.wavelength() / 64.0, eta = w.elevation(x, t);
    const double eta_t = (w.elevation(x, t + dt) - w.elevation(x, t - dt)) / (2.0 * dt);
    const double eta_x = (w.elevation(x + dx, t) - w.elevation(x - dx, t)) / (2.0 * dx);
    const Vec2 u = w.velocity(x, eta, t);
    const double p = -rho * kG * eta + w.dynamic_pressure(x, eta, t, rho);
    r.kinematic = std::max(r.kinematic, std::abs(eta_t + u.x() * eta_x - u.y()) / (w.amplitude() * w.angular_frequency()));
    r.dynamic = std::max(r.dynamic, std::abs(p) / (rho * kG * w.amplitude()));
  }
  return r;
}

TEST(WaveFields, SurfaceConditionsHoldToTheOrderOfTheTheory) {
  // A theory of order n leaves residuals O((ka)^{n+1}) in the exact surface conditions, i.e.
  // O((ka)^n) relative to the wave. Halving ka must divide the relative residual by 2ⁿ:
  // measured order log₂(ratio) ≈ 1 (Airy) and 2 (Stokes 2). The next-order term shifts the
  // measured value by O(ka) ≈ 0.01–0.03 at kd = 1; bound ±0.1.
  for (const auto& [theory, order] : {std::pair{WaveTheory::linear, 1.0}, std::pair{WaveTheory::stokes2, 2.0}}) {
    const SurfaceResiduals coarse = surface_residuals(wave_of_steepness(0.02, theory));
    const SurfaceResiduals fine = surface_residuals(wave_of_steepness(0.01, theory));
    EXPECT_NEAR(std::log2(coarse.kinematic / fine.kinematic), order, 0.1) << "kinematic, order " << order;
    EXPECT_NEAR(std::log2(coarse.dynamic / fine.dynamic), order, 0.1) << "dynamic, order " << order;
  }
  // … and at equal steepness Stokes 2 is the closer one, by about a factor ka.
  const SurfaceResiduals airy = surface_residuals(wave_of_steepness(0.01, WaveTheory::linear));
  const SurfaceResiduals stokes = surface_residuals(wave_of_steepness(0.01, WaveTheory::stokes2));
  EXPECT_LT(stokes.kinematic, 0.1 * airy.kinematic);
  EXPECT_LT(stokes.dynamic, 0.1 * airy.dynamic);
}

/// Largest residual over a grid of the Euler equations ∂u/∂t + (u·∇)u = −∇p/ρ − g ẑ, over
/// g k a, with p = −ρgz + dynamic_pressure.
double momentum_residual(const RegularWave& w) {
  const double rho = 1000.0, d = w.depth(), t = 0.63 * w.period();
  const double dt = 1e-5 / w.angular_frequency(), h = 1e-5 / w.wavenumber();
  const auto p = [&](double x, double z) { return -rho * kG * z + w.dynamic_pressure(x, z, t, rho); };
  double worst = 0.0;
  for (double x = 0.0; x < w.wavelength(); x += w.wavelength() / 9.0)
    for (double z = -d; z <= 0.0; z += d / 6.0) {
      const Vec2 u = w.velocity(x, z, t);
      const Vec2 u_t = (w.velocity(x, z, t + dt) - w.velocity(x, z, t - dt)) / (2.0 * dt);
      const Vec2 u_x = (w.velocity(x + h, z, t) - w.velocity(x - h, z, t)) / (2.0 * h);
      const Vec2 u_z = (w.velocity(x, z + h, t) - w.velocity(x, z - h, t)) / (2.0 * h);
      const Vec2 grad_p((p(x + h, z) - p(x - h, z)) / (2.0 * h), (p(x, z + h) - p(x, z - h)) / (2.0 * h));
      const Vec2 residual = u_t + u.x() * u_x + u.y() * u_z + grad_p / rho + Vec2(0.0, kG);
      worst = std::max(worst, residual.norm() / (kG * w.wavenumber() * w.amplitude()));
    }
  return worst;
}

TEST(WaveFields, PressureAndVelocitySatisfyEulerToTheOrderOfTheTheory) {
  // Same order argument as the surface test: Airy drops (u·∇)u (relative residual O(ka)),
  // Stokes 2 keeps it and drops only third-order terms (O((ka)²)). The finite differences
  // (step 10⁻⁵ m) differentiate ρgz ~ 10⁴ Pa: round-off ε·10⁴/(ρ·10⁻⁵) ≈ 2e-10 m/s², 1e-9
  // of g k a, far below the Stokes residual (~(ka)² ≈ 4e-4 of it), so the order reads cleanly.
  for (const auto& [theory, order] : {std::pair{WaveTheory::linear, 1.0}, std::pair{WaveTheory::stokes2, 2.0}}) {
    const double coarse = momentum_residual(wave_of_steepness(0.04, theory));
    const double fine = momentum_residual(wave_of_steepness(0.02, theory));
    EXPECT_NEAR(std::log2(coarse / fine), order, 0.15) << "order " << order;
  }
}

TEST(WaveFields, SecondHarmonicMatchesTheTextbookClosedForm) {
  // Dean & Dalrymple's form (πH²/(8L)) cosh kd (2 + cosh 2kd)/sinh³ kd is algebraically the
  // same as (ka²/4) coth kd (3coth²kd − 1); they differ by round-off (bound 1e-13 relative).
  for (double kd : {0.3, 1.0, 1.298, 3.0}) {
    const double d = 0.4, k = kd / d;
    const RegularWave w(0.05, period_for(k, d), d, WaveTheory::stokes2, kG);
    const double H = w.height(), L = w.wavelength();
    const double textbook = kPi * H * H / (8.0 * L) * std::cosh(kd) * (2.0 + std::cosh(2.0 * kd)) / std::pow(std::sinh(kd), 3);
    EXPECT_NEAR(w.second_harmonic_amplitude() / textbook, 1.0, 1e-13) << "kd " << kd;
    // η is a₁ cos θ + a₂ cos 2θ: at the crest (θ = 0) a₁ + a₂, at the trough (θ = π) −a₁ + a₂.
    const double x_crest = -w.phase(0.0, 0.0) / k;
    EXPECT_NEAR(w.elevation(x_crest, 0.0), w.amplitude() + textbook, 1e-14);
    EXPECT_NEAR(w.elevation(x_crest + 0.5 * L, 0.0), -w.amplitude() + textbook, 1e-14);
  }
  // Deep water: a₂ → k a²/2 (coth → 1 up to 2e^{−2kd} ≈ 4e-9 at kd = 10; bound 1e-7).
  const RegularWave deep(0.05, period_for(10.0 / 0.4, 0.4), 0.4, WaveTheory::stokes2, kG);
  EXPECT_NEAR(deep.second_harmonic_amplitude() / (0.5 * deep.wavenumber() * std::pow(deep.amplitude(), 2)), 1.0, 1e-7);
}

TEST(WaveFields, RampScalesFirstOrderByRAndSecondOrderByRSquared) {
  const RegularWave w(0.1, 1.2, 0.4, WaveTheory::stokes2, kG);
  const double x = 0.3, t = 0.7, r = 0.37, theta = w.phase(x, t);
  EXPECT_NEAR(w.elevation(x, t, r),
              r * w.amplitude() * std::cos(theta) + r * r * w.second_harmonic_amplitude() * std::cos(2.0 * theta), 1e-16);
  EXPECT_EQ(w.elevation(x, t, 0.0), 0.0);
  EXPECT_EQ(w.velocity(x, -0.1, t, 0.0), Vec2::Zero());
  EXPECT_EQ(w.dynamic_pressure(x, -0.1, t, 1000.0, 0.0), 0.0);
}

// ---- validity, eq. (34) ----

TEST(WaveValidity, Ren2015WaveIsAValidStokesSecondOrderWave) {
  // H/L = 0.0517 against Miche 0.142 tanh 1.298 = 0.122; a₂/a₁ = 0.143 ≤ 0.25.
  const WaveValidity v = RegularWave(0.10, 1.2, 0.4, WaveTheory::stokes2, kG).validity();
  EXPECT_TRUE(v.valid) << v.diagnosis;
  EXPECT_FALSE(v.breaking);
  EXPECT_NEAR(v.steepness, 0.10 / 1.9362, 1e-4);
  EXPECT_NEAR(v.breaking_steepness, 0.142 * std::tanh(1.298), 1e-4);
  EXPECT_NEAR(v.ursell, 5.858, 1e-3);
  EXPECT_NEAR(v.second_harmonic_ratio, 0.1434, 1e-4);
  EXPECT_NE(v.diagnosis.find("Stokes second order valid"), std::string::npos) << v.diagnosis;
}

TEST(WaveValidity, SteepWaveIsReportedBreaking) {
  // T = 0.8 s in 0.4 m: kd ≈ 2.55, L ≈ 0.99 m, Miche H_max ≈ 0.138 m; H = 0.15 m breaks.
  const WaveValidity v = RegularWave(0.15, 0.8, 0.4, WaveTheory::linear, kG).validity();
  EXPECT_TRUE(v.breaking);
  EXPECT_FALSE(v.valid);
  EXPECT_NE(v.diagnosis.find("breaks"), std::string::npos) << v.diagnosis;
}

TEST(WaveValidity, LongWaveInShallowWaterIsOutsideStokesSecondOrder) {
  // T = 4 s in 0.4 m (kd ≈ 0.32), H = 0.06 m: not breaking (H/L ≈ 0.008 vs Miche ≈ 0.044)
  // but a₂/a₁ ≈ 0.58 > 0.25 (Ur ≈ 57): the cos 2θ term would make a second crest in the
  // trough. A cnoidal wave, outside both theories built here.
  const RegularWave w(0.06, 4.0, 0.4, WaveTheory::stokes2, kG);
  const WaveValidity v = w.validity();
  EXPECT_FALSE(v.breaking);
  EXPECT_GT(v.second_harmonic_ratio, 0.25);
  EXPECT_FALSE(v.valid);
  EXPECT_NE(v.diagnosis.find("outside Stokes second order"), std::string::npos) << v.diagnosis;
  EXPECT_FALSE(RegularWave(0.06, 4.0, 0.4, WaveTheory::linear, kG).validity().valid);
  // A gentler wave there is fine for linear theory, which is told what it leaves out.
  const WaveValidity lin = RegularWave(0.01, 4.0, 0.4, WaveTheory::linear, kG).validity();
  EXPECT_TRUE(lin.valid) << lin.diagnosis;
  EXPECT_NEAR(lin.second_harmonic_ratio, 0.579 / 6.0, 1e-3);  // a₂/a₁ ∝ H
  EXPECT_NE(lin.diagnosis.find("leaves out a second harmonic"), std::string::npos) << lin.diagnosis;
}

// ---- Biesel transfer functions, eqs. (35)–(36) ----

TEST(Biesel, PistonEqualsTheTextbookFormAndItsLimits) {
  for (double kd : {0.3, 1.0, 3.0})  // the shared form 2(cosh 2kd − 1)/(sinh 2kd + 2kd); round-off only
    EXPECT_NEAR(piston_height_to_stroke(kd), 2.0 * (std::cosh(2.0 * kd) - 1.0) / (std::sinh(2.0 * kd) + 2.0 * kd), 1e-13);
  // Shallow water: H/S = kd (1 − (kd)⁴/45 + …), i.e. S/H → 1/(kd); bound (kd)⁴/40.
  for (double kd : {0.1, 0.03, 0.01})
    EXPECT_NEAR(piston_height_to_stroke(kd) / kd, 1.0, std::pow(kd, 4) / 40.0) << "kd " << kd;
  // Deep water: H/S → 2; 2kd/sinh 2kd = 3e-16 at kd = 20; kd = 400 overflows sinh, not us.
  EXPECT_NEAR(piston_height_to_stroke(20.0), 2.0, 4.0 * kEps);
  EXPECT_EQ(piston_height_to_stroke(400.0), 2.0);
}

TEST(Biesel, FlapHingedOnTheBedEqualsTheTextbookFormAndItsLimits) {
  for (double kd : {0.3, 1.0, 3.0}) {
    const double textbook = 4.0 * std::sinh(kd) * (std::sinh(kd) + (1.0 - std::cosh(kd)) / kd) /
                            (std::sinh(2.0 * kd) + 2.0 * kd);
    EXPECT_NEAR(flap_height_to_stroke(kd), textbook, 1e-13) << "kd " << kd;
  }
  // Shallow water: H/S = (kd/2)(1 + (kd)²/12 + …); bound (kd)²/10 on the relative deviation
  // from kd/2 (the coefficient measured is 1/12).
  for (double kd : {0.1, 0.03, 0.01})
    EXPECT_NEAR(flap_height_to_stroke(kd) / (0.5 * kd), 1.0, kd * kd / 10.0) << "kd " << kd;
  // Deep water: H/S = 2(1 − 1/kd) + 4e^{−kd}/kd + …, → 2 slowly (the flap moves less water
  // at depth than a piston). Bound 5e^{−kd}/kd plus round-off: 1e-9 at kd = 20.
  for (double kd : {20.0, 400.0})
    EXPECT_NEAR(flap_height_to_stroke(kd), 2.0 * (1.0 - 1.0 / kd), 5.0 * std::exp(-kd) / kd + 1e-14) << "kd " << kd;
}

/// Biesel's integral for any paddle profile f(s) (stroke fraction at height s above the bed):
/// H/S = 4 sinh kd/(sinh 2kd + 2kd) · k ∫₀^d f(s) cosh ks ds, by composite Simpson.
template <class Profile>
double biesel_by_quadrature(double k, double d, Profile f) {
  const int n = 2000;
  const double h = d / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double s = i * h, weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * f(s) * std::cosh(k * s);
  }
  return 4.0 * std::sinh(k * d) / (std::sinh(2.0 * k * d) + 2.0 * k * d) * k * sum * h / 3.0;
}

TEST(Biesel, FlapWithRaisedHingeMatchesTheBieselIntegral) {
  // The profile (s − l)/(d − l) above the hinge, 0 below, has a kink at s = l; l is put on a
  // Simpson node pair boundary so each panel is smooth: error ≈ h⁴ max|f⁗|/180 ≤ 1e-13.
  // Bound 1e-10. Also: the closed form with l = 0 is the piston-to-flap textbook case, and
  // raising the hinge lowers H/S monotonically, to 0 as the hinge reaches the surface.
  const double d = 0.4;
  for (double kd : {0.5, 1.298, 3.0}) {
    const double k = kd / d;
    double previous = std::numeric_limits<double>::infinity();
    for (double lambda : {0.0, 0.25, 0.5, 0.75, 0.999}) {
      const double l = lambda * d;
      const auto profile = [&](double s) { return s <= l ? 0.0 : (s - l) / (d - l); };
      const double closed = flap_height_to_stroke(kd, lambda);
      EXPECT_NEAR(closed, biesel_by_quadrature(k, d, profile), 1e-10) << "kd " << kd << " l/d " << lambda;
      EXPECT_LT(closed, previous);
      previous = closed;
    }
    EXPECT_LT(flap_height_to_stroke(kd, 0.999), 1e-2);
    EXPECT_NEAR(biesel_by_quadrature(k, d, [](double) { return 1.0; }), piston_height_to_stroke(kd), 1e-12);
  }
}

// ---- Madsen correction, eq. (37) ----

TEST(Madsen, SecondOrderAmplitudeIsThePublishedFormula) {
  // references.md §6: e₂ = H²/(32d)(3 cosh kd/sinh³ kd − 2/m₁), m₁ = H/S of eq. (35),
  // evaluated here in its printed form. Same formula, so round-off only (1e-12 relative).
  for (double kd : {0.5, 1.298, 2.0}) {
    const double H = 0.1, d = 0.4;
    const double m1 = 2.0 * (std::cosh(2.0 * kd) - 1.0) / (std::sinh(2.0 * kd) + 2.0 * kd);
    const double published = H * H / (32.0 * d) * (3.0 * std::cosh(kd) / std::pow(std::sinh(kd), 3) - 2.0 / m1);
    EXPECT_NEAR(madsen_second_order_amplitude(H, kd, d) / published, 1.0, 1e-12) << "kd " << kd;
  }
  // Ren et al. (2015) flume: e₂ = −0.3125 mm (against S/2 = 40.3 mm): the correction pulls
  // back at twice the frequency. Value of the formula by hand (independent arithmetic).
  EXPECT_NEAR(madsen_second_order_amplitude(0.1, 1.298012435862418, 0.4), -3.1249818639e-4, 1e-12);
}

TEST(Madsen, CorrectionGrowsLikeTheUrsellNumberInShallowWater) {
  // In shallow water 3cosh/sinh³ ≈ 3/(kd)³ dominates, so e₂/(S/2) → 3 Ur/(64π²), Ur = HL²/d³
  // (half the bound-harmonic ratio a₂/a₁ → 3Ur/(32π²)). The next term is −(2/3)(kd)²
  // relative, 0.67 % at kd = 0.1; bound 1 %.
  const double d = 0.4, kd = 0.1, k = kd / d, H = 0.002;
  const double L = 2.0 * kPi / k, ursell = H * L * L / (d * d * d);
  const double e1 = 0.5 * H / piston_height_to_stroke(kd);
  EXPECT_NEAR(madsen_second_order_amplitude(H, kd, d) / e1 / (3.0 * ursell / (64.0 * kPi * kPi)), 1.0, 0.01);
}

// ---- ramp and paddle motion, eq. (38) ----

TEST(Ramp, HalfCosineGoesFromZeroToOneWithZeroSlopeAtBothEnds) {
  const double Tr = 2.0;
  EXPECT_EQ(half_cosine_ramp(-1.0, Tr).value, 0.0);
  EXPECT_EQ(half_cosine_ramp(0.0, Tr).value, 0.0);
  EXPECT_NEAR(half_cosine_ramp(1.0, Tr).value, 0.5, 1e-15);
  EXPECT_EQ(half_cosine_ramp(Tr, Tr).value, 1.0);
  EXPECT_EQ(half_cosine_ramp(5.0, Tr).value, 1.0);
  // r′ = (π/2T_r) sin(πt/T_r) ≈ (π/2T_r)(πt/T_r): 1.2e-9 at 1e-9 s from either end.
  EXPECT_NEAR(half_cosine_ramp(1e-9, Tr).rate, 0.0, 2e-9);
  EXPECT_NEAR(half_cosine_ramp(Tr - 1e-9, Tr).rate, 0.0, 2e-9);
  EXPECT_EQ(half_cosine_ramp(-3.0, 0.0).value, 1.0);  // no ramp
  // Derivatives against central differences (step 1e-5 s: error (πδ/T_r)²/6 ≈ 4e-11 relative).
  for (double t : {0.3, 1.0, 1.7}) {
    const double dt = 1e-5;
    const TimeJet r = half_cosine_ramp(t, Tr);
    EXPECT_NEAR(r.rate, (half_cosine_ramp(t + dt, Tr).value - half_cosine_ramp(t - dt, Tr).value) / (2 * dt), 1e-9);
    EXPECT_NEAR(r.curvature, (half_cosine_ramp(t + dt, Tr).rate - half_cosine_ramp(t - dt, Tr).rate) / (2 * dt), 1e-9);
  }
}

PaddleSettings ren2015_piston(bool second_order) {
  PaddleSettings s;
  s.type = PaddleType::piston;
  s.height = 0.10;
  s.period = 1.2;
  s.depth = 0.4;
  s.second_order = second_order;
  s.ramp = 2.0;
  s.x = 0.2;
  s.still_water_level = 0.4;
  s.gravity = kG;
  return s;
}

TEST(Paddle, PistonFollowsBieselAndMadsenAfterTheRamp) {
  for (bool second_order : {false, true}) {
    const PaddleMotion m(ren2015_piston(second_order));
    EXPECT_NEAR(m.stroke(), 0.0806616, 1e-7);
    EXPECT_NEAR(m.second_order_amplitude(), second_order ? -3.1249818639e-4 : 0.0, 1e-12);
    const double w = 2.0 * kPi / 1.2;
    for (double t : {2.0, 2.37, 5.1, 9.99}) {  // ramp over: X = (S/2) sin ωt + e₂ sin 2ωt
      const PaddleState s = m.at(t);
      const double expected = 0.5 * m.stroke() * std::sin(w * t) + m.second_order_amplitude() * std::sin(2.0 * w * t);
      EXPECT_NEAR(s.stroke_position, expected, 1e-15);
      EXPECT_EQ(s.angle, 0.0);
    }
    EXPECT_EQ(m.at(-0.5).stroke_position, 0.0);
    EXPECT_EQ(m.at(0.0).velocity, 0.0);
    EXPECT_EQ(m.wave().theory(), second_order ? WaveTheory::stokes2 : WaveTheory::linear);
    EXPECT_TRUE(m.validity().valid) << m.validity().diagnosis;
  }
}

TEST(Paddle, VelocityAndAccelerationAreTheDerivativesOfTheMotion) {
  // Central differences of the analytic state, step δ = 1e-6 s: truncation (2ωδ)²/6 ≈ 2e-11
  // relative, round-off ε·|x|/δ ≤ 1e-10 m/s (positions ~0.4 m) against velocity and
  // acceleration scales Sω/2 ≈ 0.2 m/s, Sω²/2 ≈ 1.1 m/s²; bound 1e-6 of the scale. Times
  // avoid the ramp ends, where the ramp's curvature jumps.
  PaddleSettings flap = ren2015_piston(false);
  flap.type = PaddleType::flap;
  flap.hinge_height = 0.1;
  for (const PaddleSettings& s : {ren2015_piston(true), flap}) {
    const PaddleMotion m(s);
    const double w = 2.0 * kPi / s.period, scale_v = 0.5 * m.stroke() * w, scale_a = scale_v * w;
    const double arm = s.type == PaddleType::flap ? s.depth - s.hinge_height : 1.0;
    const double dt = 1e-6;
    for (double t : {0.3, 1.1, 1.9, 2.6, 7.3}) {
      const PaddleState a = m.at(t), before = m.at(t - dt), after = m.at(t + dt);
      EXPECT_NEAR(a.velocity, (after.stroke_position - before.stroke_position) / (2 * dt), 1e-6 * scale_v) << t;
      EXPECT_NEAR(a.acceleration, (after.velocity - before.velocity) / (2 * dt), 1e-6 * scale_a) << t;
      EXPECT_NEAR(a.angular_velocity, (after.angle - before.angle) / (2 * dt), 1e-6 * scale_v / arm) << t;
      EXPECT_NEAR(a.angular_acceleration, (after.angular_velocity - before.angular_velocity) / (2 * dt),
                  1e-6 * scale_a / arm) << t;
      // A paddle point's kinematics are the derivatives of its position too.
      const Vec2 rest(s.x, s.still_water_level - 0.05);
      const PointKinematics p = m.point(rest, t), pb = m.point(rest, t - dt), pa = m.point(rest, t + dt);
      EXPECT_NEAR((p.velocity - (pa.position - pb.position) / (2 * dt)).norm(), 0.0, 1e-6 * scale_v) << t;
      EXPECT_NEAR((p.acceleration - (pa.velocity - pb.velocity) / (2 * dt)).norm(), 0.0, 1e-6 * scale_a) << t;
    }
  }
}

TEST(Paddle, FlapTurnsAboutItsHingeAndCrossesTheStillWaterLevelAtTheStroke) {
  PaddleSettings s = ren2015_piston(false);
  s.type = PaddleType::flap;
  s.hinge_height = 0.1;
  const PaddleMotion m(s);
  EXPECT_NEAR(m.height_to_stroke(), flap_height_to_stroke(1.298012435862418, 0.25), 1e-12);
  EXPECT_EQ(m.hinge(), Vec2(0.2, 0.1));  // floor at y = 0, hinge 0.1 m above it
  for (double t : {2.3, 2.6, 3.05}) {
    const PaddleState st = m.at(t);
    // The rotated paddle line through the hinge meets y = still_water_level at x + X.
    const double arm = s.depth - s.hinge_height;
    EXPECT_NEAR(s.x + arm * std::tan(-st.angle), s.x + st.stroke_position, 1e-15);
    // A forward stroke (X > 0, into the fluid on +x) is a clockwise, negative angle.
    EXPECT_TRUE(st.stroke_position > 0.0 ? st.angle < 0.0 : st.angle >= 0.0) << t;
    // The hinge does not move; points keep their distance to it.
    const PointKinematics hinge = m.point(m.hinge(), t);
    EXPECT_NEAR((hinge.position - m.hinge()).norm(), 0.0, 1e-16);
    EXPECT_NEAR(hinge.velocity.norm(), 0.0, 1e-16);
    const Vec2 top(s.x, s.still_water_level + 0.1);
    EXPECT_NEAR((m.point(top, t).position - m.hinge()).norm(), (top - m.hinge()).norm(), 1e-15);
  }
}

TEST(Paddle, RefusesWhatIsNotBuiltOrNotPhysical) {
  PaddleSettings s = ren2015_piston(true);
  s.type = PaddleType::flap;
  EXPECT_THROW(PaddleMotion{s}, std::invalid_argument);  // second-order flap: Schäffer 1996, not built
  s.second_order = false;
  s.hinge_height = 0.4;  // hinge at the surface: no paddle below water
  EXPECT_THROW(PaddleMotion{s}, std::invalid_argument);
  s.hinge_height = -0.1;
  EXPECT_THROW(PaddleMotion{s}, std::invalid_argument);
  PaddleSettings p = ren2015_piston(false);
  p.height = 0.0;
  EXPECT_THROW(PaddleMotion{p}, std::invalid_argument);
}

TEST(Paddle, SecondOrderOutsideMadsensBoundIsReported) {
  // T = 4 s in 0.4 m, H = 0.06 m: Ur = HL²/d³ ≈ 57 > 8π²/3 ≈ 26.3.
  PaddleSettings s = ren2015_piston(true);
  s.height = 0.06;
  s.period = 4.0;
  const WaveValidity v = PaddleMotion(s).validity();
  EXPECT_GT(v.ursell, 8.0 * kPi * kPi / 3.0);
  EXPECT_FALSE(v.valid);
  EXPECT_NE(v.diagnosis.find("Madsen"), std::string::npos) << v.diagnosis;
}

}  // namespace
}  // namespace isphbs
