#pragma once
// Mass and polar moment of inertia of a body per metre of span, from its shape in the
// body frame, whose origin is the centre of mass (docs/case-format.md, `bodies:`).
#include "coupling/body_model.h"
#include "coupling/case_config.h"

namespace isphbs {

/// Area A = ∫ dA and polar second moment J = ∫ |r|² dA of a shape about the body-frame
/// origin, plus its centroid (the origin for box and circle).
struct ShapeMoments {
  double area = 0.0;             ///< m² per metre span
  double polar_moment = 0.0;     ///< m⁴, about the body-frame origin
  Vec2 centroid = Vec2::Zero();  ///< body frame
};

/// Box w × h: A = w h, J = A (w² + h²)/12. Circle r: A = π r², J = π r⁴/2.
/// Polygon (counter-clockwise): shoelace sums over edges (pᵢ, pᵢ₊₁) with cᵢ = pᵢ × pᵢ₊₁:
///   A = ½ Σ cᵢ,   J = (1/12) Σ cᵢ (pᵢ·pᵢ + pᵢ·pᵢ₊₁ + pᵢ₊₁·pᵢ₊₁),
///   centroid = (1/(6A)) Σ cᵢ (pᵢ + pᵢ₊₁).
/// Throws std::invalid_argument (prefixed by `where`) for non-positive sizes, fewer than
/// three vertices or a clockwise / degenerate polygon.
ShapeMoments shape_moments(const BodyShape& shape, const std::string& where = "shape");

/// mass = given mass, or density · A; inertia = given inertia, or mass · J / A about the
/// centre of mass (a uniform body). Deriving the inertia assumes a uniform body, whose centre
/// of mass is the centroid, so a polygon whose centroid is off the origin (by more than 0.1 %
/// of √A) is then an error; so are density and mass both or neither given.
/// Messages name config.key_path.
MassProperties mass_properties_of(const BodyConfig& config);

}  // namespace isphbs
