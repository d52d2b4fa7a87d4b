#pragma once
// Regular water waves over a flat bed and the paddles that make them (docs/method.md §10,
// eqs. 31–38).
//
// Coordinates: x along the flume, z up from the still-water level (z = 0 at rest, z = −d
// on the bed). The solver's y is z + still_water_level.
//
// References: Dean & Dalrymple (1991) Water Wave Mechanics for Engineers and Scientists,
// ch. 3–4 (Airy), 6 (Biesel wavemaker theory), 11 (Stokes second order); Fenton & McKee
// (1990) Coastal Eng. 14 (initial guess for the dispersion relation); Miche (1944) (breaking
// limit); Madsen (1971) J. Geophys. Res. 76(43) (second-order piston correction).
#include <string>

#include "fluid/vec2.h"

namespace isphbs {

/// ω² = g k tanh(kd) solved for k (eq. 31): Newton on kd from Fenton & McKee's explicit
/// approximation. Throws std::invalid_argument unless ω, depth and g are positive and finite.
double solve_dispersion(double omega, double depth, double gravity = 9.81);

/// The order of the free-surface expansion: Airy (eq. 32) or Stokes second order (eq. 33).
enum class WaveTheory { linear, stokes2 };

/// Miche's steepness limit of a progressive wave: H/L ≤ 0.142 tanh kd (eq. 34a).
inline constexpr double miche_coefficient = 0.142;
/// Stokes second order is used while a₂/a₁ ≤ 1/4 (eq. 34b): beyond that the cos 2θ term
/// puts a secondary crest in the trough (∂²η/∂θ² changes sign at θ = π), and a wave that
/// far from sinusoidal is outside linear theory as well. In shallow water the bound reads
/// Ur = HL²/d³ ≤ 8π²/3 ≈ 26, the one quoted for Madsen's correction (eq. 37); elsewhere
/// a₂/a₁ is the stricter of the two.
inline constexpr double stokes2_max_harmonic_ratio = 0.25;

/// What the theory says about the wave it is asked for (eq. 34).
struct WaveValidity {
  double steepness = 0.0;             ///< H/L
  double breaking_steepness = 0.0;    ///< Miche limit 0.142 tanh kd
  double ursell = 0.0;                ///< H L²/d³
  double second_harmonic_ratio = 0.0; ///< a₂/a₁ of eq. (33), whatever the chosen theory
  bool breaking = false;              ///< H/L above the Miche limit
  bool valid = true;                  ///< not breaking, and a₂/a₁ ≤ 1/4 (either theory)
  std::string diagnosis;              ///< one line: the numbers above and the verdict
};

/// A regular progressive wave η = a cos θ + …, θ = kx − ωt + φ₀, height H = 2a, period T,
/// in still-water depth d, travelling towards +x. Second-order quantities assume zero mean
/// Eulerian velocity below the trough (Stokes' first definition of celerity): the wave then
/// carries a mass flux a²ω/(2 tanh kd) per unit width, which a closed flume returns as a
/// current that this theory does not contain.
///
/// Every field takes a ramp factor r ∈ [0, 1] (eq. 38): the first-order part is scaled by
/// r, the second-order (bound) part by r², as it is quadratic in the local amplitude.
class RegularWave {
 public:
  /// Throws std::invalid_argument unless height, period, depth and gravity are positive.
  RegularWave(double height, double period, double depth, WaveTheory theory = WaveTheory::linear,
              double gravity = 9.81, double phase = 0.0);

  double height() const { return height_; }
  double amplitude() const { return 0.5 * height_; }
  double period() const { return period_; }
  double depth() const { return depth_; }
  double gravity() const { return gravity_; }
  WaveTheory theory() const { return theory_; }
  double angular_frequency() const { return omega_; }
  double wavenumber() const { return k_; }
  double wavelength() const;
  double celerity() const { return omega_ / k_; }

  /// θ = kx − ωt + φ₀.
  double phase(double x, double t) const { return k_ * x - omega_ * t + phase_; }
  /// Amplitude a₂ = (k a²/4) coth kd (3 coth² kd − 1) of the cos 2θ term of η, eq. (33a);
  /// reported for either theory (it is what linear theory leaves out).
  double second_harmonic_amplitude() const;

  /// Free-surface elevation η above the still-water level, eqs. (32a), (33a).
  double elevation(double x, double t, double ramp = 1.0) const;
  /// Velocity (u, w) at height z above the still-water level, eqs. (32b), (33b). Above the
  /// surface the analytic continuation is returned (the caller decides whether to use it).
  Vec2 velocity(double x, double z, double t, double ramp = 1.0) const;
  /// p + ρgz: pressure minus the hydrostatic part about the still-water level, eqs. (32c),
  /// (33c); the total pressure is −ρgz + this.
  double dynamic_pressure(double x, double z, double t, double density, double ramp = 1.0) const;

  /// Q = a²ω / (2 tanh kd): the volume flux per unit width of the Stokes drift (leading
  /// order in ka, the same for both theories), eq. (40b).
  double mass_transport() const;

  /// Breaking and order-of-theory checks of eq. (34).
  WaveValidity validity() const;

 private:
  double height_, period_, depth_, gravity_, phase_;
  WaveTheory theory_;
  double omega_, k_;
};

/// Biesel's transfer function H/S of a piston paddle of stroke S (eq. 35):
/// H/S = 2(cosh 2kd − 1)/(sinh 2kd + 2kd), written as 2 tanh kd/(1 + 2kd/sinh 2kd) so that
/// it stays finite for any kd > 0 (→ kd in shallow water, → 2 in deep water).
double piston_height_to_stroke(double kd);

/// Biesel's H/S of a flap hinged at height l above the bed, S the stroke at the still-water
/// level (eq. 36); hinge_ratio = l/d ∈ [0, 1). For l = 0:
/// H/S = 4 sinh kd (sinh kd + (1 − cosh kd)/(kd))/(sinh 2kd + 2kd) (→ kd/2, → 2).
double flap_height_to_stroke(double kd, double hinge_ratio = 0.0);

/// Madsen's (1971) second-order piston correction (eq. 37): the amplitude e₂ of the extra
/// paddle motion e₂ sin 2ωt, added to (S/2) sin ωt, that cancels the free second harmonic a
/// sinusoidal piston radiates: e₂ = H²/(32d) (3 cosh kd/sinh³ kd − 2/m₁), m₁ = H/S.
double madsen_second_order_amplitude(double height, double kd, double depth);

/// A function of time with its first two derivatives.
struct TimeJet {
  double value = 0.0, rate = 0.0, curvature = 0.0;
};

/// The start-up ramp r(t) of eq. (38): ½(1 − cos(πt/T_r)) over 0 ≤ t ≤ T_r, 0 before,
/// 1 after; T_r ≤ 0 means no ramp (r ≡ 1). Half-cosine rather than tanh: it reaches exactly
/// 1, so the wave after the ramp is the theory's, and it starts with zero slope.
TimeJet half_cosine_ramp(double t, double duration);

enum class PaddleType { piston, flap };

/// What a paddle is asked to make (the `waves.maker` block of a piston or flap case).
struct PaddleSettings {
  PaddleType type = PaddleType::piston;
  double height = 0.0;      ///< target wave height H, m
  double period = 0.0;      ///< T, s
  double depth = 0.0;       ///< still-water depth at the paddle, m
  bool second_order = false;///< add Madsen's correction (piston only)
  double ramp = 0.0;        ///< T_r of eq. (38), s
  double hinge_height = 0.0;///< flap: hinge height l above the bed, m (case key hinge_depth)
  double x = 0.0;           ///< rest position of the paddle face, m
  double still_water_level = 0.0;  ///< y of the still-water surface, m
  double gravity = 9.81;    ///< |g|, m/s²
};

/// Where a paddle is at time t. Piston: `stroke_position` is the face's offset from rest.
/// Flap: `stroke_position` is where the paddle crosses the still-water level and `angle` the
/// rigid rotation about the hinge, counter-clockwise about +z as everywhere in the project —
/// a stroke towards +x (into the fluid) is a negative angle.
struct PaddleState {
  double stroke_position = 0.0, velocity = 0.0, acceleration = 0.0;  ///< m, m/s, m/s²
  double angle = 0.0, angular_velocity = 0.0, angular_acceleration = 0.0;  ///< rad, rad/s, rad/s²
};

/// Position, velocity and acceleration of one point carried by the paddle.
struct PointKinematics {
  Vec2 position = Vec2::Zero(), velocity = Vec2::Zero(), acceleration = Vec2::Zero();
};

/// The paddle motion that makes a wave of height H and period T (eqs. 35–38), fluid on the
/// +x side: X(t) = r(t)(S/2) sin ωt + r(t)² e₂ sin 2ωt at the still-water level. A flap
/// turns by atan(X/(d − l)) about its hinge (x, still_water_level − d + l).
class PaddleMotion {
 public:
  /// Throws std::invalid_argument for a non-positive H, T or d, a hinge outside [0, d), or
  /// second order on a flap (Schäffer 1996 flap theory is not built).
  explicit PaddleMotion(const PaddleSettings& settings);

  /// Stroke S (full excursion, twice the amplitude) of the first-order motion, m.
  double stroke() const { return stroke_; }
  /// H/S of eq. (35) or (36).
  double height_to_stroke() const { return height_ / stroke_; }
  /// e₂ of eq. (37), 0 without the correction.
  double second_order_amplitude() const { return e2_; }
  /// Where the hinge is (flap); the rest position on the still-water level for a piston.
  Vec2 hinge() const;
  /// The wave the paddle makes far from it (evanescent modes gone): Airy, or Stokes second
  /// order when corrected, θ = k(x − x_paddle) − ωt: a crest at the paddle when it moves
  /// forward fastest (the progressive mode's u is in phase with η).
  const RegularWave& wave() const { return wave_; }
  /// Madsen's own validity bound Ur = HL²/d³ < 8π²/3, plus eq. (34) for the wave.
  WaveValidity validity() const;

  PaddleState at(double t) const;
  /// Kinematics at time t of the paddle point that is at `rest` when the paddle is at rest.
  PointKinematics point(const Vec2& rest, double t) const;

 private:
  PaddleSettings settings_;
  double height_, omega_, stroke_, e2_ = 0.0;
  RegularWave wave_;
};

}  // namespace isphbs
