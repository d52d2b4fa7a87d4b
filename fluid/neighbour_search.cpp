#include "fluid/neighbour_search.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <omp.h>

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
  std::vector<int>& cell_of = cell_of_;
  cell_of.resize(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = cell_y(positions[i].y()) * nx_ + cell_x(positions[i].x());
    ++cell_start_[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  sorted_position_.resize(n);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(fill_[static_cast<std::size_t>(cell_of[i])]++);
    sorted_[k] = i;
    sorted_position_[k] = positions[i];
  }
}

void CellGrid::neighbours(std::span<const Vec2> positions, NeighbourList& out) const {
  const std::size_t n = positions.size();
  if (n != sorted_.size()) throw std::invalid_argument("CellGrid::neighbours: not the positions the grid was built from");
  out.offset.assign(n + 1, 0);
  // One pass: each thread searches a contiguous range of particles into its own buffer
  // (kept across calls), then, after the offsets are known, copies it into place. The
  // lists do not depend on the thread count. `positions` must be those the grid was
  // built from (their cell-ordered copy is read).
  thread_index_.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t i0 = n * t / threads, i1 = n * (t + 1) / threads;
    std::vector<int>& buffer = thread_index_[t];
    buffer.clear();
    for (std::size_t i = i0; i < i1; ++i) {
      const std::size_t first = buffer.size();
      for_each_slot_near(positions[i], i, [&](std::size_t k) { buffer.push_back(static_cast<int>(sorted_[k])); });
      // Insertion sort: a few tens of distinct indices, partly in order already (cells of
      // a row come in index order when the particles were reordered by cell).
      int* list = buffer.data() + first;
      const int m = static_cast<int>(buffer.size() - first);
      for (int a = 1; a < m; ++a) {
        const int v = list[a];
        int b = a;
        for (; b > 0 && list[b - 1] > v; --b) list[b] = list[b - 1];
        list[b] = v;
      }
      out.offset[i + 1] = m;
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
      out.index.resize(static_cast<std::size_t>(out.offset[n]));
    }
    std::copy(buffer.begin(), buffer.end(), out.index.begin() + out.offset[i0]);
  }
}

std::size_t CellGrid::memory_bytes() const {
  std::size_t bytes = cell_start_.capacity() * sizeof(int) + sorted_.capacity() * sizeof(std::size_t) +
                      sorted_position_.capacity() * sizeof(Vec2) + (cell_of_.capacity() + fill_.capacity()) * sizeof(int);
  for (const auto& b : thread_index_) bytes += b.capacity() * sizeof(int);
  return bytes;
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
