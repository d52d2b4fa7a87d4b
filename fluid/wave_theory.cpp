#include "fluid/wave_theory.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace isphbs {
namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

/// Depth profiles of eqs. (32)–(33) at height z, written with e^{−2kd} (numerator and
/// denominator multiplied by e^{−kd}) so that no cosh or sinh of a large argument is formed:
/// finite for every kd, algebraically exact.
struct DepthProfile {
  double cosh_over_sinh;  ///< cosh k(z + d)/sinh kd
  double sinh_over_sinh;  ///< sinh k(z + d)/sinh kd
  double cosh_over_cosh;  ///< cosh k(z + d)/cosh kd
};

DepthProfile depth_profile(double k, double depth, double z) {
  const double surface = std::exp(k * z), image = std::exp(-k * (z + 2.0 * depth));
  const double one_minus_q = -std::expm1(-2.0 * k * depth), one_plus_q = 1.0 + std::exp(-2.0 * k * depth);
  return {(surface + image) / one_minus_q, (surface - image) / one_minus_q, (surface + image) / one_plus_q};
}

/// 1/sinh² kd = 4e^{−2kd}/(1 − e^{−2kd})².
double inverse_sinh_squared(double kd) {
  const double one_minus_q = -std::expm1(-2.0 * kd);
  return 4.0 * std::exp(-2.0 * kd) / (one_minus_q * one_minus_q);
}

/// Product rule up to the second derivative.
TimeJet operator*(const TimeJet& a, const TimeJet& b) {
  return {a.value * b.value, a.rate * b.value + a.value * b.rate,
          a.curvature * b.value + 2.0 * a.rate * b.rate + a.value * b.curvature};
}
TimeJet operator+(const TimeJet& a, const TimeJet& b) {
  return {a.value + b.value, a.rate + b.rate, a.curvature + b.curvature};
}

/// A sin(nωt) with its derivatives.
TimeJet harmonic(double amplitude, double n_omega, double t) {
  const double s = std::sin(n_omega * t), c = std::cos(n_omega * t);
  return {amplitude * s, amplitude * n_omega * c, -amplitude * n_omega * n_omega * s};
}

std::string format(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v;
  return out.str();
}

/// Madsen's bound on his correction, eq. (37): HL²/d³ < 8π²/3.
constexpr double madsen_max_ursell = 8.0 * std::numbers::pi * std::numbers::pi / 3.0;

}  // namespace

double solve_dispersion(double omega, double depth, double gravity) {
  if (!positive_finite(omega) || !positive_finite(depth) || !positive_finite(gravity))
    throw std::invalid_argument("solve_dispersion: ω, depth and g must be positive and finite");
  // Eq. (31) in kd: F(x) = x tanh x − y = 0, y = ω²d/g. Fenton & McKee (1990):
  // x₀ = y coth(y^{3/4})^{2/3}, within 1.7 % for every y, so Newton converges in a few steps.
  const double y = omega * omega * depth / gravity;
  double x = y * std::pow(1.0 / std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double t = std::tanh(x);
    const double step = (x * t - y) / (t + x * (1.0 - t * t));  // F/F′, F′ = tanh x + x sech² x
    x -= step;
    if (std::abs(step) <= 4.0 * std::numeric_limits<double>::epsilon() * x) return x / depth;
  }
  throw std::runtime_error("solve_dispersion: Newton did not converge for ω²d/g = " + format(y));
}

RegularWave::RegularWave(double height, double period, double depth, WaveTheory theory, double gravity,
                         double phase)
    : height_(height), period_(period), depth_(depth), gravity_(gravity), phase_(phase), theory_(theory) {
  if (!positive_finite(height) || !positive_finite(period) || !positive_finite(depth) || !positive_finite(gravity))
    throw std::invalid_argument("RegularWave: height, period, depth and gravity must be positive");
  omega_ = 2.0 * std::numbers::pi / period;
  k_ = solve_dispersion(omega_, depth, gravity);
}

double RegularWave::wavelength() const { return 2.0 * std::numbers::pi / k_; }

double RegularWave::second_harmonic_amplitude() const {
  const double a = amplitude(), coth = 1.0 / std::tanh(k_ * depth_);
  return 0.25 * k_ * a * a * coth * (3.0 * coth * coth - 1.0);  // eq. (33a)
}

double RegularWave::elevation(double x, double t, double ramp) const {
  const double theta = phase(x, t);
  double eta = ramp * amplitude() * std::cos(theta);  // eq. (32a)
  if (theory_ == WaveTheory::stokes2) eta += ramp * ramp * second_harmonic_amplitude() * std::cos(2.0 * theta);
  return eta;
}

Vec2 RegularWave::velocity(double x, double z, double t, double ramp) const {
  const double theta = phase(x, t), a = amplitude();
  const DepthProfile f = depth_profile(k_, depth_, z);
  // Eq. (32b): u = aω cosh k(z+d)/sinh kd cos θ, w = aω sinh k(z+d)/sinh kd sin θ.
  Vec2 u = ramp * a * omega_ * Vec2(f.cosh_over_sinh * std::cos(theta), f.sinh_over_sinh * std::sin(theta));
  if (theory_ == WaveTheory::stokes2) {
    // Eq. (33b): (3/4) a²ωk (cosh, sinh) 2k(z+d)/sinh⁴ kd (cos, sin) 2θ, with
    // cosh 2s = cosh² s + sinh² s and sinh 2s = 2 sinh s cosh s.
    const double c2 = 0.75 * a * a * omega_ * k_ * inverse_sinh_squared(k_ * depth_);
    const double ch = f.cosh_over_sinh, sh = f.sinh_over_sinh;
    u += ramp * ramp * c2 * Vec2((ch * ch + sh * sh) * std::cos(2.0 * theta), 2.0 * ch * sh * std::sin(2.0 * theta));
  }
  return u;
}

double RegularWave::dynamic_pressure(double x, double z, double t, double density, double ramp) const {
  const double theta = phase(x, t), a = amplitude();
  const DepthProfile f = depth_profile(k_, depth_, z);
  double p = ramp * density * gravity_ * a * f.cosh_over_cosh * std::cos(theta);  // eq. (32c)
  if (theory_ == WaveTheory::stokes2) {
    // Eq. (33c), Bernoulli to second order with the constant that keeps the mean level at 0:
    // ρa²ω²/sinh²kd [¾ cosh 2k(z+d)/sinh²kd − ¼] cos 2θ − ρa²ω²/(4 sinh²kd)[cosh 2k(z+d) − 1].
    const double inv_sh2 = inverse_sinh_squared(k_ * depth_), ch = f.cosh_over_sinh, sh = f.sinh_over_sinh;
    const double rho_a2w2 = density * a * a * omega_ * omega_;
    p += ramp * ramp * rho_a2w2 *
         ((0.75 * (ch * ch + sh * sh) - 0.25) * inv_sh2 * std::cos(2.0 * theta) - 0.5 * sh * sh);
  }
  return p;
}

double RegularWave::mass_transport() const {
  const double a = amplitude();
  return a * a * omega_ / (2.0 * std::tanh(k_ * depth_));
}

WaveValidity RegularWave::validity() const {
  WaveValidity v;
  const double L = wavelength(), kd = k_ * depth_;
  v.steepness = height_ / L;
  v.breaking_steepness = miche_coefficient * std::tanh(kd);  // eq. (34a)
  v.ursell = height_ * L * L / (depth_ * depth_ * depth_);
  v.second_harmonic_ratio = second_harmonic_amplitude() / amplitude();
  v.breaking = v.steepness > v.breaking_steepness;
  const bool stokes2 = theory_ == WaveTheory::stokes2;
  // Eq. (34b). A wave beyond Stokes second order is beyond linear theory too.
  const bool too_nonlinear = v.second_harmonic_ratio > stokes2_max_harmonic_ratio;
  v.valid = !v.breaking && !too_nonlinear;

  std::string d = "H/L = " + format(v.steepness) + " (Miche limit 0.142 tanh kd = " +
                  format(v.breaking_steepness) + "), kd = " + format(kd) + ", Ursell HL²/d³ = " +
                  format(v.ursell) + ", a₂/a₁ = " + format(v.second_harmonic_ratio) + ": ";
  if (v.breaking)
    d += "the wave breaks (H/L above the Miche limit); no regular-wave theory holds";
  else if (too_nonlinear)
    d += "outside Stokes second order, and so outside linear theory (a₂/a₁ > 0.25 puts a secondary "
         "crest in the trough); use a higher-order (stream-function or cnoidal) theory";
  else if (stokes2)
    d += "Stokes second order valid (a₂/a₁ ≤ 0.25)";
  else
    d += "linear theory valid; it leaves out a second harmonic of " + format(100.0 * v.second_harmonic_ratio) +
         " % of the first";
  v.diagnosis = d;
  return v;
}

double piston_height_to_stroke(double kd) {
  // Eq. (35) divided through by 2 sinh kd cosh kd; 2kd/sinh 2kd → 0 without overflow.
  return 2.0 * std::tanh(kd) / (1.0 + 2.0 * kd / std::sinh(2.0 * kd));
}

double flap_height_to_stroke(double kd, double hinge_ratio) {
  // Eq. (36): H/S = 4 sinh kd [sinh kd − (cosh kd − cosh λkd)/(kd(1 − λ))]/(sinh 2kd + 2kd),
  // λ = l/d, divided through by 2 sinh kd cosh kd; cosh λkd/cosh kd in exponential form.
  const double lambda = hinge_ratio;
  const double cosh_ratio =
      std::exp((lambda - 1.0) * kd) * (1.0 + std::exp(-2.0 * lambda * kd)) / (1.0 + std::exp(-2.0 * kd));
  const double bracket = std::tanh(kd) - (1.0 - cosh_ratio) / (kd * (1.0 - lambda));
  return 2.0 * bracket / (1.0 + 2.0 * kd / std::sinh(2.0 * kd));
}

double madsen_second_order_amplitude(double height, double kd, double depth) {
  // Eq. (37), cosh kd/sinh³ kd = coth kd/sinh² kd.
  const double m1 = piston_height_to_stroke(kd);
  const double bound = 3.0 / std::tanh(kd) * inverse_sinh_squared(kd);
  return height * height / (32.0 * depth) * (bound - 2.0 / m1);
}

TimeJet half_cosine_ramp(double t, double duration) {
  if (duration <= 0.0 || t >= duration) return {1.0, 0.0, 0.0};
  if (t <= 0.0) return {0.0, 0.0, 0.0};
  const double w = std::numbers::pi / duration;  // eq. (38)
  return {0.5 * (1.0 - std::cos(w * t)), 0.5 * w * std::sin(w * t), 0.5 * w * w * std::cos(w * t)};
}

namespace {
RegularWave paddle_wave(const PaddleSettings& s) {
  if (!positive_finite(s.height) || !positive_finite(s.period) || !positive_finite(s.depth))
    throw std::invalid_argument("PaddleMotion: height, period and depth must be positive");
  const WaveTheory theory = s.second_order ? WaveTheory::stokes2 : WaveTheory::linear;
  const double k = solve_dispersion(2.0 * std::numbers::pi / s.period, s.depth, s.gravity);
  return RegularWave(s.height, s.period, s.depth, theory, s.gravity, -k * s.x);
}
}  // namespace

PaddleMotion::PaddleMotion(const PaddleSettings& settings)
    : settings_(settings), height_(settings.height), wave_(paddle_wave(settings)) {
  omega_ = wave_.angular_frequency();
  const double kd = wave_.wavenumber() * settings.depth;
  if (settings.type == PaddleType::flap) {
    if (!(settings.hinge_height >= 0.0 && settings.hinge_height < settings.depth))
      throw std::invalid_argument("PaddleMotion: a flap hinge must lie in [0, depth) above the bed, got " +
                                  format(settings.hinge_height));
    if (settings.second_order)
      throw std::invalid_argument(
          "PaddleMotion: second-order generation is built for the piston only (Madsen 1971); "
          "a flap needs Schäffer (1996), not built — use theory: linear or a piston");
    stroke_ = height_ / flap_height_to_stroke(kd, settings.hinge_height / settings.depth);
  } else {
    stroke_ = height_ / piston_height_to_stroke(kd);
    if (settings.second_order) e2_ = madsen_second_order_amplitude(height_, kd, settings.depth);
  }
}

Vec2 PaddleMotion::hinge() const {
  const double floor = settings_.still_water_level - settings_.depth;
  return settings_.type == PaddleType::flap ? Vec2(settings_.x, floor + settings_.hinge_height)
                                            : Vec2(settings_.x, settings_.still_water_level);
}

WaveValidity PaddleMotion::validity() const {
  WaveValidity v = wave_.validity();
  if (settings_.second_order && v.ursell >= madsen_max_ursell) {
    v.valid = false;
    v.diagnosis += "; Madsen's correction needs HL²/d³ < 8π²/3 = 26.3, got " + format(v.ursell);
  }
  return v;
}

PaddleState PaddleMotion::at(double t) const {
  // X(t) = r (S/2) sin ωt + r² e₂ sin 2ωt (eqs. 35, 37, 38).
  const TimeJet r = half_cosine_ramp(t, settings_.ramp);
  const TimeJet x = r * harmonic(0.5 * stroke_, omega_, t) + (r * r) * harmonic(e2_, 2.0 * omega_, t);
  PaddleState s{x.value, x.rate, x.curvature, 0.0, 0.0, 0.0};
  if (settings_.type == PaddleType::flap) {
    // φ = −atan(X/ℓ), ℓ = d − l: the paddle crosses the still-water level at X.
    const double arm = settings_.depth - settings_.hinge_height;
    const double u = x.value / arm, du = x.rate / arm, ddu = x.curvature / arm, q = 1.0 + u * u;
    s.angle = -std::atan(u);
    s.angular_velocity = -du / q;
    s.angular_acceleration = -(ddu / q - 2.0 * u * du * du / (q * q));
  }
  return s;
}

PointKinematics PaddleMotion::point(const Vec2& rest, double t) const {
  const PaddleState s = at(t);
  if (settings_.type == PaddleType::piston)
    return {rest + Vec2(s.stroke_position, 0.0), Vec2(s.velocity, 0.0), Vec2(s.acceleration, 0.0)};
  // Rigid rotation about the hinge: r = R(φ) r₀, v = φ̇ ẑ × r, a = φ̈ ẑ × r − φ̇² r.
  const Vec2 c = hinge(), r0 = rest - c;
  const double cs = std::cos(s.angle), sn = std::sin(s.angle);
  const Vec2 r(cs * r0.x() - sn * r0.y(), sn * r0.x() + cs * r0.y());
  return {c + r, perp_times(s.angular_velocity, r),
          perp_times(s.angular_acceleration, r) - s.angular_velocity * s.angular_velocity * r};
}

}  // namespace isphbs
