#pragma once
// A piston or flap paddle of `waves.maker` (docs/case-format.md, method.md §10) as a moving
// wall: the wall and dummy particles of a vertical polyline at the paddle's rest position,
// from one particle spacing above the floor (the tank floor runs under it) to above the
// crests, moved before every fluid step with PaddleMotion. The fluid step then reads their
// velocity and acceleration for the Neumann rows like those of a body wall (method.md §4).
//
// Particles keep their identity through ParticleSet::reorder only by index, so whoever
// reorders the particles tells the paddle (reindex).
#include <cstddef>
#include <span>
#include <vector>

#include "fluid/particles.h"
#include "fluid/wave_theory.h"

namespace isphbs {

class PaddleWall {
 public:
  /// Adds the paddle's particles to `particles`: the face at settings.x from
  /// still_water_level − depth + dx up to `top`, fluid on the +x side, `layers` dummy
  /// layers behind. A flap turns about its hinge; its part below the hinge stays put.
  /// Throws std::invalid_argument as PaddleMotion does.
  PaddleWall(const PaddleSettings& settings, ParticleSet& particles, double dx, int layers, double behind, double top);

  const PaddleMotion& motion() const { return motion_; }
  /// Number of particles (walls and dummies) the paddle moves or holds.
  std::size_t size() const { return index_.size(); }

  /// Puts the paddle where it is at t + dt: positions and velocities at t + dt, the
  /// step-mean acceleration (v(t + dt) − v(t))/dt (what the Neumann row of a wall that is
  /// at v(t + dt) − a dt at the start of the step expects, isph_step.cpp), and a flap's
  /// turned normals.
  void move(ParticleSet& particles, double t, double dt) const;

  /// After particles.reorder(order) of a set that had `old_size` particles.
  void reindex(std::span<const std::size_t> order, std::size_t old_size);

  /// The particle index of each paddle particle, in the order they were built: all the
  /// state a paddle carries (its motion is a function of time), for checkpoints.
  const std::vector<std::size_t>& particle_indices() const { return index_; }
  /// Restores particle_indices() of a paddle of the same case; throws std::invalid_argument
  /// for another count or an index not below `particle_count`.
  void restore_indices(const std::vector<std::size_t>& indices, std::size_t particle_count);

 private:
  PaddleMotion motion_;
  PaddleType type_;
  Vec2 hinge_;
  std::vector<std::size_t> index_;
  std::vector<Vec2> rest_, rest_normal_;
  std::vector<unsigned char> moves_;  ///< 0: below a flap's hinge, held
};

}  // namespace isphbs
