#pragma once
// Structure-of-arrays particle storage: one std::vector per field, all of length size().
// Field names double as HDF5 dataset names in particles.h5 (docs/case-format.md).
#include <cstdint>
#include <span>
#include <vector>

#include "fluid/vec2.h"

namespace isphbs {

/// Particle kinds, numbered as in the particles.h5 `kind` dataset (case-format contract).
enum class Kind : std::uint8_t { fluid = 0, wall = 1, dummy = 2, body_wall = 3, body_dummy = 4 };

inline bool is_wall(Kind k) { return k == Kind::wall || k == Kind::body_wall; }
inline bool is_dummy(Kind k) { return k == Kind::dummy || k == Kind::body_dummy; }
inline bool is_fluid(Kind k) { return k == Kind::fluid; }
/// A body's own particles (wall and dummy), the pairs of eq. (13b).
inline bool is_body(Kind k) { return k == Kind::body_wall || k == Kind::body_dummy; }
/// Wall particles carry PPE unknowns (Neumann rows); dummies do not (method.md §4).
inline bool is_solid(Kind k) { return !is_fluid(k); }

/// All particles of a scene. Wall and dummy particles live beside the fluid so that one
/// neighbour search serves every operator.
struct ParticleSet {
  std::vector<Vec2> position;
  std::vector<Vec2> velocity;
  std::vector<double> pressure;
  std::vector<Kind> kind;
  std::vector<int> body;            ///< body index, -1 if none
  std::vector<std::uint8_t> free_surface;
  std::vector<Vec2> pressure_gradient;  ///< ∇P of the last correction (fluid), Pa/m
  // Solid particles only (zero elsewhere):
  std::vector<Vec2> normal;         ///< unit normal pointing into the fluid
  std::vector<double> area;         ///< surface length ΔS of a wall particle (m per m span)
  std::vector<Vec2> acceleration;   ///< wall acceleration a_w entering the Neumann row
  std::vector<int> wall_of;         ///< dummy → index of the wall particle it extrapolates from
  std::vector<Vec2> local;          ///< body-frame position (body particles), for rigid motion
  std::vector<Vec2> local_normal;   ///< body-frame normal (body wall particles)
  /// Wall particles: the surface point the particle stands for, relative to it, as
  /// components (along n, along n⊥ = (−n_y, n_x)) of its own normal's frame, so that it
  /// turns with the normal (eq. 15c); zero when the particle is on the surface.
  std::vector<Vec2> surface_offset;

  std::size_t size() const { return position.size(); }

  /// Appends one particle with every field defaulted; returns its index.
  std::size_t add(Kind k, const Vec2& x);

  /// Reorders every field by `order` (new index i holds old index order[i]) and remaps
  /// the index-valued field wall_of, so that all arrays move together. An order that
  /// leaves particles out removes them (a dummy whose wall is removed gets wall_of = −1).
  void reorder(std::span<const std::size_t> order);

  std::size_t count(Kind k) const;

  /// The surface point wall particle i stands for (eq. 15c).
  Vec2 surface_point(std::size_t i) const {
    const Vec2 n = normal[i];
    return position[i] + surface_offset[i].x() * n + surface_offset[i].y() * Vec2(-n.y(), n.x());
  }
};

}  // namespace isphbs
