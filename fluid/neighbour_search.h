#pragma once
// Cell-linked-list neighbour search (counting sort into square cells of the search
// radius), producing compressed neighbour lists. The same cell order is offered to
// ParticleSet::reorder so that particles close in space sit close in memory.
#include <algorithm>
#include <span>
#include <vector>

#include "fluid/vec2.h"

namespace isphbs {

/// Neighbours of every particle, compressed-row: neighbours of i are
/// index[offset[i] .. offset[i+1]), sorted by index, i itself excluded.
struct NeighbourList {
  std::vector<int> offset;
  std::vector<int> index;
  std::span<const int> of(std::size_t i) const {
    return {index.data() + offset[i], static_cast<std::size_t>(offset[i + 1] - offset[i])};
  }
};

class CellGrid {
 public:
  /// Bins `positions` into cells of side `radius`.
  void build(std::span<const Vec2> positions, double radius);
  /// Particle indices in cell-major order (for reordering memory).
  std::span<const std::size_t> cell_order() const { return sorted_; }
  /// All pairs closer than the radius (strictly), as neighbour lists.
  void neighbours(std::span<const Vec2> positions, NeighbourList& out) const;
  /// Calls f(j) for every particle j within the radius of an arbitrary point.
  template <class F>
  void for_each_near(const Vec2& x, std::span<const Vec2> positions, F&& f) const;

  double radius() const { return radius_; }
  /// Bytes held by the grid's arrays (their capacities).
  std::size_t memory_bytes() const;

 private:
  int cell_x(double x) const;
  int cell_y(double y) const;

  /// Calls f(k) for every slot k of sorted_ within the radius of x, other than particle
  /// `self`: the cells of one grid row are contiguous in sorted_, so the 3 × 3 block around
  /// x is three runs of slots read from the cell-ordered copy of the positions.
  template <class F>
  void for_each_slot_near(const Vec2& x, std::size_t self, F&& f) const;

  double radius_ = 0.0;
  Vec2 origin_ = Vec2::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<int> cell_start_;       ///< size nx*ny + 1
  std::vector<std::size_t> sorted_;   ///< particle indices grouped by cell
  std::vector<Vec2> sorted_position_; ///< positions in the order of sorted_
  std::vector<int> cell_of_, fill_;   ///< work space of build(), kept across calls
  /// Per-thread lists of neighbours() before they are copied into place (work space).
  mutable std::vector<std::vector<int>> thread_index_;
};

template <class F>
void CellGrid::for_each_slot_near(const Vec2& x, std::size_t self, F&& f) const {
  const int cx = cell_x(x.x()), cy = cell_y(x.y());
  const double r2 = radius_ * radius_;
  const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, nx_ - 1);
  for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, ny_ - 1); ++iy) {
    const int end = cell_start_[static_cast<std::size_t>(iy * nx_ + x1 + 1)];
    for (int k = cell_start_[static_cast<std::size_t>(iy * nx_ + x0)]; k < end; ++k) {
      const auto ks = static_cast<std::size_t>(k);
      if ((sorted_position_[ks] - x).squaredNorm() < r2 && sorted_[ks] != self) f(ks);
    }
  }
}

template <class F>
void CellGrid::for_each_near(const Vec2& x, std::span<const Vec2> positions, F&& f) const {
  const int cx = cell_x(x.x()), cy = cell_y(x.y());
  const double r2 = radius_ * radius_;
  for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, ny_ - 1); ++iy)
    for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, nx_ - 1); ++ix) {
      const int c = iy * nx_ + ix;
      for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const std::size_t j = sorted_[static_cast<std::size_t>(k)];
        if ((positions[j] - x).squaredNorm() < r2) f(j);
      }
    }
}

/// Brute-force O(N²) reference, for tests.
NeighbourList brute_force_neighbours(std::span<const Vec2> positions, double radius);

}  // namespace isphbs
