#pragma once
// Solid boundaries as particles (docs/method.md §4): wall particles on the surface with
// normals and surface lengths, and dummy layers behind them that complete the kernel
// support of nearby fluid. Works for any polyline: straight runs, slopes, steps, and
// convex and concave corners alike.
#include <span>
#include <vector>

#include "fluid/particles.h"

namespace isphbs {

struct WallSpec {
  std::span<const Vec2> vertices;  ///< fluid to the left of the direction of travel
  bool closed = false;             ///< closed loop (a body outline, traversed clockwise)
  Kind wall_kind = Kind::wall;
  Kind dummy_kind = Kind::dummy;
  int body = -1;
  /// Distance of the particles behind the polyline, which is the surface they stand for
  /// (method.md eq. 15c): the wall line is the polyline moved this far against its normals,
  /// while the surface lengths ΔS stay those of the polyline itself.
  double behind = 0.0;
};

/// The polyline moved `behind` against its left normals: each segment parallel to itself,
/// the vertices where neighbouring segments meet, the ends of an open polyline moved along
/// their segment's normal and extended by `behind`. Throws when a segment would vanish or
/// turn round (a feature thinner than 2·behind).
std::vector<Vec2> offset_behind(std::span<const Vec2> polyline, bool closed, double behind);

/// Number of dummy layers so that a fluid particle dx/2 off the wall has a full support.
int dummy_layers_for(double support, double dx);

/// Appends the wall and dummy particles of one polyline; returns the number added.
std::size_t add_wall_particles(ParticleSet& particles, const WallSpec& wall, double dx, int layers);

}  // namespace isphbs
