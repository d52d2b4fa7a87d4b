#include "fluid/neighbour_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace isphbs {

int CellGrid::cell_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - origin_.x()) / radius_)), 0, nx_ - 1);
}
int CellGrid::cell_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - origin_.y()) / radius_)), 0, ny_ - 1);
}

void CellGrid::build(std::span<const Vec2> positions, double radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("neighbour search radius must be > 0");
  radius_ = radius;
  const std::size_t n = positions.size();
  Vec2 lo = Vec2::Constant(0.0), hi = Vec2::Constant(0.0);
  if (n > 0) {
    lo = hi = positions[0];
    for (const Vec2& x : positions) {
      if (!std::isfinite(x.x()) || !std::isfinite(x.y()))
        throw std::runtime_error("non-finite particle position in neighbour search");
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  }
  origin_ = lo;
  // Out-of-range particles are clamped into edge cells, so the grid size only bounds memory.
  nx_ = std::max(1, static_cast<int>(std::floor((hi.x() - lo.x()) / radius)) + 1);
  ny_ = std::max(1, static_cast<int>(std::floor((hi.y() - lo.y()) / radius)) + 1);
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  if (cells > 64 * (n + 1024)) throw std::runtime_error("particle cloud too sparse for the cell grid");

  // Counting sort: count, prefix-sum, scatter (stable, so equal cells keep index order).
  std::vector<int> cell_of(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = cell_y(positions[i].y()) * nx_ + cell_x(positions[i].x());
    ++cell_start_[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[static_cast<std::size_t>(fill[cell_of[i]]++)] = i;
}

void CellGrid::neighbours(std::span<const Vec2> positions, NeighbourList& out) const {
  const std::size_t n = positions.size();
  out.offset.assign(n + 1, 0);
  // Pass 1 counts, pass 2 fills: no per-thread buffers, and the result does not
  // depend on the thread count.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    int count = 0;
    for_each_near(positions[i], positions, [&](std::size_t j) { count += (j != i); });
    out.offset[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  out.index.resize(static_cast<std::size_t>(out.offset[n]));
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    int k = out.offset[i];
    for_each_near(positions[i], positions, [&](std::size_t j) {
      if (j != i) out.index[static_cast<std::size_t>(k++)] = static_cast<int>(j);
    });
    std::sort(out.index.begin() + out.offset[i], out.index.begin() + out.offset[i + 1]);
  }
}

NeighbourList brute_force_neighbours(std::span<const Vec2> positions, double radius) {
  NeighbourList out;
  const std::size_t n = positions.size();
  out.offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && (positions[j] - positions[i]).norm() < radius)
        out.index.push_back(static_cast<int>(j));
    out.offset[i + 1] = static_cast<int>(out.index.size());
  }
  return out;
}

}  // namespace isphbs
