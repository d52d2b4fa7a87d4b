#pragma once
// SPH smoothing kernels in 2D, support radius 2h (method.md §2).
// Pure functions of (r, h); the Kernel object only fixes which one and h.
#include <numbers>
#include <string>

namespace isphbs {

/// Wendland C2 (Wendland 1995): W = 7/(4π h²) (1 − q/2)⁴ (2q + 1), q = r/h ≤ 2.
struct WendlandC2 {
  static double value(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return 7.0 / (4.0 * std::numbers::pi * h * h) * t * t * t * t * (2.0 * q + 1.0);
  }
  /// dW/dr = 7/(4π h³) (−5q)(1 − q/2)³.
  static double derivative(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return 7.0 / (4.0 * std::numbers::pi * h * h * h) * (-5.0 * q) * t * t * t;
  }
};

/// Cubic B-spline (Monaghan & Lattanzio 1985), normalisation 10/(7π h²).
struct CubicSpline {
  static double value(double r, double h) {
    const double q = r / h, a = 10.0 / (7.0 * std::numbers::pi * h * h);
    if (q >= 2.0) return 0.0;
    if (q >= 1.0) { const double t = 2.0 - q; return a * 0.25 * t * t * t; }
    return a * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  }
  static double derivative(double r, double h) {
    const double q = r / h, a = 10.0 / (7.0 * std::numbers::pi * h * h * h);
    if (q >= 2.0) return 0.0;
    if (q >= 1.0) { const double t = 2.0 - q; return -a * 0.75 * t * t; }
    return a * (-3.0 * q + 2.25 * q * q);
  }
};

/// The kernel chosen by name in the case file, with its smoothing length.
/// value() and derivative() equal WendlandC2 / CubicSpline bit for bit: the normalisation
/// constants are computed once, by the same expressions, and multiplied in the same order.
class Kernel {
 public:
  enum class Type { wendland_c2, cubic_spline };
  Kernel(Type type, double h)
      : type_(type),
        h_(h),
        value_scale_(type == Type::wendland_c2 ? 7.0 / (4.0 * std::numbers::pi * h * h)
                                               : 10.0 / (7.0 * std::numbers::pi * h * h)),
        derivative_scale_(type == Type::wendland_c2 ? 7.0 / (4.0 * std::numbers::pi * h * h * h)
                                                    : 10.0 / (7.0 * std::numbers::pi * h * h * h)) {}
  /// Throws std::invalid_argument for an unknown name.
  static Kernel from_name(const std::string& name, double h);

  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double value(double r) const {
    const double q = r / h_;
    if (q >= 2.0) return 0.0;
    if (type_ == Type::wendland_c2) {
      const double t = 1.0 - 0.5 * q;
      return value_scale_ * t * t * t * t * (2.0 * q + 1.0);
    }
    return cubic_value(q);
  }
  double derivative(double r) const {
    const double q = r / h_;
    if (q >= 2.0) return 0.0;
    if (type_ == Type::wendland_c2) {
      const double t = 1.0 - 0.5 * q;
      return derivative_scale_ * (-5.0 * q) * t * t * t;
    }
    return cubic_derivative(q);
  }
  /// value(r) and derivative(r) at once (one division for q); the same bits as the two calls.
  void value_and_derivative(double r, double& w, double& dw) const {
    const double q = r / h_;
    if (q >= 2.0) {
      w = dw = 0.0;
      return;
    }
    if (type_ == Type::wendland_c2) {
      const double t = 1.0 - 0.5 * q;
      w = value_scale_ * t * t * t * t * (2.0 * q + 1.0);
      dw = derivative_scale_ * (-5.0 * q) * t * t * t;
      return;
    }
    w = cubic_value(q);
    dw = cubic_derivative(q);
  }

 private:
  double cubic_value(double q) const {
    if (q >= 1.0) { const double t = 2.0 - q; return value_scale_ * 0.25 * t * t * t; }
    return value_scale_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  }
  double cubic_derivative(double q) const {
    if (q >= 1.0) { const double t = 2.0 - q; return -derivative_scale_ * 0.75 * t * t; }
    return derivative_scale_ * (-3.0 * q + 2.25 * q * q);
  }

  Type type_;
  double h_;
  double value_scale_;       ///< 7/(4π h²) or 10/(7π h²)
  double derivative_scale_;  ///< 7/(4π h³) or 10/(7π h³)
};

}  // namespace isphbs
