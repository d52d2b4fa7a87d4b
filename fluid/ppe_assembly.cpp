#include "fluid/ppe_assembly.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <omp.h>

#include "fluid/sph_operators.h"

namespace isphbs {
namespace {

using Entry = PpeEntry;

/// Collects one row: coefficients by particle, dummies folded into their wall column.
class RowBuilder {
 public:
  RowBuilder(const PpeInputs& in, const std::vector<int>& unknown_of) : in_(in), unknown_of_(unknown_of) {}

  /// Starts a row of at most `capacity` entries.
  void reset(std::size_t capacity) {
    if (entries_.size() < capacity) entries_.resize(capacity);
    size_ = 0;
    pending_.clear();
    rhs_ = 0.0;
    folded_dummy_ = false;
  }
  /// Adds c·P_j to the row's left-hand side.
  void add(std::size_t j, double c) {
    if (c == 0.0) return;  // pairs in the search skin but outside the kernel support
    if (is_dummy(in_.particles.kind[j])) add_dummy(j, c);
    else entries_[size_++] = {unknown_of_[j], c};
  }
  void add_rhs(double v) { rhs_ += v; }
  /// A right-hand side q·∇P_w in the imposed gradient of wall particle w: the Neumann
  /// row's n·∇P_w (16), or the extrapolation's Σ W (x_w − x_f)·∇P_w (16c).
  void add_wall_rhs(std::size_t w, const Vec2& q) {
    rhs_ += q.dot(in_.wall_gradient[w]);
    if (in_.particles.kind[w] == Kind::body_wall) pending_.push_back({0, static_cast<int>(w), q});
  }
  /// Sorts and merges by column, flips the sign if asked (positive diagonals), writes the
  /// columns and values out; returns their number.
  int finish(double sign, int row, int* column, double* value, double& rhs, std::vector<WallGradientTerm>& terms) {
    for (const WallGradientTerm& t : pending_) terms.push_back({row, t.wall, sign * t.q});
    const auto by_column = [](const Entry& a, const Entry& b) { return a.column < b.column; };
    const Entry* sorted = entries_.data();
    if (folded_dummy_) {
      // A wall's column can collect three or more entries (the wall and its dummies, from
      // each loop): their sum depends on the order std::sort leaves them in, so sort.
      std::sort(entries_.data(), entries_.data() + size_, by_column);
    } else {
      // Without dummies every column holds at most two entries, one per loop over the
      // neighbours, whose sum a + b does not depend on their order; and each loop adds its
      // columns in increasing order (neighbours are sorted, unknowns numbered in particle
      // order). Merging these runs gives what sorting would, bit for bit, in linear time.
      sorted = merge_runs(by_column);
    }
    int n = 0;
    for (const Entry* e = sorted; e != sorted + size_; ++e) {
      if (n > 0 && column[n - 1] == e->column) {
        value[n - 1] += sign * e->value;
      } else {
        column[n] = e->column;
        value[n++] = sign * e->value;
      }
    }
    rhs = sign * rhs_;
    return n;
  }

 private:
  /// A dummy's coefficient goes to its wall particle's column, its offset (17) to the
  /// right-hand side.
  [[gnu::noinline]] void add_dummy(std::size_t j, double c) {
    const ParticleSet& ps = in_.particles;
    const int w = ps.wall_of[j];
    if (w < 0) return;  // an orphan dummy has P = 0
    const auto ws = static_cast<std::size_t>(w);
    rhs_ -= c * dummy_pressure_offset(in_.wall_gradient[ws], in_.position[j], in_.position[ws]);
    if (ps.kind[ws] == Kind::body_wall) pending_.push_back({0, w, -c * (in_.position[j] - in_.position[ws])});
    entries_[size_++] = {unknown_of_[ws], c};
    folded_dummy_ = true;
  }

  /// Sorts entries_[0, size_), runs of increasing columns, by merging the runs (between
  /// entries_ and merged_); returns where the sorted entries are.
  template <class Less>
  const Entry* merge_runs(Less less) {
    const std::size_t n = size_;
    starts_.clear();
    starts_.push_back(0);
    for (std::size_t k = 1; k < n; ++k)
      if (!less(entries_[k - 1], entries_[k])) starts_.push_back(k);
    starts_.push_back(n);
    if (merged_.size() < n) merged_.resize(entries_.size());
    Entry* from = entries_.data();
    Entry* to = merged_.data();
    while (starts_.size() > 2) {
      std::size_t kept = 1;
      for (std::size_t r = 0; r + 1 < starts_.size(); r += 2) {
        const std::size_t s0 = starts_[r], s1 = starts_[r + 1];
        const std::size_t s2 = r + 2 < starts_.size() ? starts_[r + 2] : s1;
        std::merge(from + s0, from + s1, from + s1, from + s2, to + s0, less);
        starts_[kept++] = s2;
      }
      starts_.resize(kept);
      std::swap(from, to);
    }
    return from;
  }

  const PpeInputs& in_;
  const std::vector<int>& unknown_of_;
  std::vector<Entry> entries_, merged_;  ///< entries_[0, size_) is the row being built
  std::size_t size_ = 0;
  std::vector<std::size_t> starts_;
  std::vector<WallGradientTerm> pending_;
  double rhs_ = 0.0;
  bool folded_dummy_ = false;  ///< a dummy's coefficient went into its wall's column
};

/// Eq. (16d): whether the fluid neighbours of wall particle i alone span the plane — at
/// least wall_row_min_fluid of them within the support, their SFDI moment not singular. A
/// drop beside two wall particles leaves both SFDI rows fitting the same three points, so
/// the rows coincide and the pair's pressures run off in opposite directions (±5·10⁸ Pa in
/// the dam break, docs/validation.md); such a row takes the extrapolation (16c) instead.
bool fluid_spans_wall_row(std::size_t i, std::span<const int> nbrs, const ParticleSet& ps, std::span<const Vec2> x,
                          std::span<const std::uint8_t> active, const Kernel& kernel) {
  const auto fluid = [&](int j) {
    const auto js = static_cast<std::size_t>(j);
    return is_fluid(ps.kind[js]) && active[js] != 0;
  };
  const double support2 = kernel.support() * kernel.support();
  int count = 0;
  for (int j : nbrs)
    count += fluid(j) && (x[static_cast<std::size_t>(j)] - x[i]).squaredNorm() < support2;
  return count >= wall_row_min_fluid && !sfdi_moment(x[i], x, nbrs, kernel, fluid).singular;
}

/// A neighbour with a value computed once and used by a second pass over the row.
struct Cached {
  std::size_t j;
  Vec2 v;
};

}  // namespace

void assemble_ppe(const PpeInputs& in, const FluidParameters& p, double dt, PpeSystem& out) {
  const ParticleSet& ps = in.particles;
  const std::size_t n = ps.size();
  const auto x = in.position;
  const Kernel& kernel = p.kernel;
  const double volume = p.volume(), eta2 = p.eta2(), support = kernel.support();
  const double delta = p.free_surface_offset * p.dx;
  const double lap_scale = 1.0 / p.laplacian_scale();

  out.unknown_of.assign(n, -1);
  out.particle_of.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (!is_dummy(ps.kind[i])) {
      out.unknown_of[i] = static_cast<int>(out.particle_of.size());
      out.particle_of.push_back(static_cast<int>(i));
    }
  const std::size_t rows = out.particle_of.size();

  // Rows are written straight into the matrix's own arrays, sized to an upper bound of
  // each row's merged length: no separate scratch copy of the system. A row's columns are
  // its own and, per neighbour, the neighbour or (a dummy) its wall particle, so after
  // merging it has at most |neighbours| + 1 entries. Each thread builds a contiguous range
  // of rows and writes them back to back from where its range's bound starts; the ranges
  // are then moved down into place (the first is there already).
  std::vector<int>& bound = out.bound;
  bound.assign(rows + 1, 0);
  for (std::size_t r = 0; r < rows; ++r)
    bound[r + 1] = bound[r] + static_cast<int>(in.neighbours.of(static_cast<std::size_t>(out.particle_of[r])).size()) + 1;
  SparseMatrixR& a = out.matrix;
  a.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(rows));  // keeps the storage
  a.data().resize(static_cast<Eigen::Index>(bound[rows]), 0.1);  // grows with 10 % slack, never shrinks
  int* inner = a.innerIndexPtr();
  double* value = a.valuePtr();
  std::vector<int>& row_size = out.row_size;
  row_size.assign(rows, 0);
  out.rhs.resize(static_cast<Eigen::Index>(rows));
  int dry = 0, singular = 0, extrapolated = 0;
  const auto max_threads = static_cast<std::size_t>(omp_get_max_threads());
  out.thread_terms.resize(max_threads);
  for (auto& t : out.thread_terms) t.clear();
  std::vector<std::size_t> range_start(max_threads + 1, rows);  // rows of thread t: [start[t], start[t + 1])
  std::vector<int> written(max_threads, 0);                     // entries thread t wrote from bound[start[t]]

  const double support2 = support * support;
#pragma omp parallel reduction(+ : dry, singular, extrapolated)
  {
    RowBuilder row(in, out.unknown_of);
    std::vector<Cached> cached;  // per row: values of a first pass over the neighbours
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    std::vector<WallGradientTerm>& terms = out.thread_terms[t];
    const std::size_t r0 = rows * t / threads, r1 = rows * (t + 1) / threads;
    range_start[t] = r0;
    int cursor = bound[r0];
    for (std::size_t r = r0; r < r1; ++r) {
      const auto i = static_cast<std::size_t>(out.particle_of[r]);
      const auto nbrs = in.neighbours.of(i);
      const Kind ki = ps.kind[i];
      const SfdiMoment& m = in.moment[i];
      row.reset(2 * nbrs.size() + 1);  // Laplacian and SFDI loops, and the diagonal
      double sign = 1.0;
      const auto active = [&](std::size_t j) { return in.active[j] != 0; };
      if (is_fluid(ki) && ps.free_surface[i]) {
        // Eq. (15): P(xᵢ + δn) ≈ Pᵢ + δ n·∇Pᵢ = 0, with ∇P from SFDI; plain P = 0 when the
        // stencil is singular (an isolated droplet).
        double diag = 1.0;
        if (!m.singular && delta > 0.0) {
          const Vec2 n_fs = in.surface_normal[i];
          for (int j : nbrs) {
            const auto js = static_cast<std::size_t>(j);
            if (!active(js)) continue;
            const double c = delta * n_fs.dot(sfdi_weight(m.inverse, x[js] - x[i], kernel));
            row.add(js, c);
            diag -= c;
          }
        } else if (m.singular) {
          ++singular;
        }
        row.add(i, diag);
      } else if (is_fluid(ki)) {
        // Eq. (10): Σⱼ aᵢⱼ (Pᵢ − Pⱼ + rⱼᵢ·∇Pᵢ) — the Shao–Lo Laplacian made exact for
        // linear P on truncated supports by its SFDI first-order term. One pass evaluates
        // each pair's distance and kernel once, for its Laplacian weight aᵢⱼ and its SFDI
        // stencil vector; the second adds the first-order term, which needs s = Σ aᵢⱼ rᵢⱼ.
        // Same arithmetic, in the same order, as laplacian_weight and sfdi_weight.
        double diag = 0.0;
        Vec2 s = Vec2::Zero();
        const bool corrected = p.laplacian_correction && !m.singular;
        cached.clear();
        for (int j : nbrs) {
          const auto js = static_cast<std::size_t>(j);
          if (!active(js)) continue;
          const Vec2 rij = x[i] - x[js];
          const double r2 = rij.squaredNorm();
          const double r = std::sqrt(r2);
          double w = 0.0, dw = 0.0;
          kernel.value_and_derivative(r, w, dw);
          if (r2 < support2) {
            const double a = lap_scale * laplacian_weight_from(r2, r, dw, volume, eta2);
            diag += a;
            row.add(js, -a);
            s -= a * rij;
          }
          if (corrected) cached.push_back({js, sfdi_weight_from(m.inverse, x[js] - x[i], r2, w)});
        }
        if (corrected) {
          for (const Cached& e : cached) {
            const double c = s.dot(e.v);
            row.add(e.j, c);
            diag -= c;
          }
        } else if (p.laplacian_correction) {
          ++singular;
        }
        row.add(i, diag);
        double source = p.density * in.divergence[i] / dt;
        if (!in.density_ratio.empty())
          source += p.density * p.density_relaxation * (1.0 - in.density_ratio[i]) / (dt * dt);
        row.add_rhs(source);
        sign = -1.0;  // the Laplacian's diagonal is negative
      } else {
        // Wall particle, eq. (16): Σₖ cₖ (Pₖ − Pᵢ) = n·∇P_w, cₖ = n·M⁻¹ wₖ Δxₖ/rₖ².
        const bool wet = active(i);
        const Vec2 nw = ps.normal[i];
        // Row quality q = Σₖcₖ / Σₖ|cₖ| (eq. 16b): 1 when every neighbour enters with a
        // positive weight (P_w a weighted mean of its neighbours minus the imposed jump),
        // → 0 when the diagonal vanishes (a nearly singular row).
        double sum_c = 0.0, sum_abs = 0.0;
        cached.clear();  // the coefficients cₖ (in v.x()), for the row itself
        if (wet && !m.singular)
          for (int j : nbrs) {
            const auto js = static_cast<std::size_t>(j);
            if (!active(js) || !sfdi_uses(ki, ps.kind[js])) continue;
            const double c = nw.dot(sfdi_weight(m.inverse, x[js] - x[i], kernel));
            sum_c += c;
            sum_abs += std::abs(c);
            cached.push_back({js, Vec2(c, 0.0)});
          }
        if (!wet) {
          ++dry;
          row.add(i, 1.0);  // a dry wall carries the atmospheric pressure, P = 0
        } else if (!m.singular && sum_c >= p.wall_row_quality * sum_abs &&
                   fluid_spans_wall_row(i, nbrs, ps, x, in.active, kernel)) {
          double diag = 0.0;
          for (const Cached& e : cached) {
            const double c = e.v.x();
            row.add(e.j, c);
            diag -= c;
          }
          row.add(i, diag);
          row.add_wall_rhs(i, nw);
          sign = -1.0;  // fluid lies along +n, so the diagonal is negative
        } else {
          // Eq. (16c): a weak (or singular) SFDI row — a corner, or a wall touched by a
          // few particles of spray or of a thin tongue — is replaced by the Adami et al.
          // (2012) extrapolation P_w = Σ_f W_wf (P_f + ∇P_w·(x_w − x_f)) / Σ_f W_wf, a
          // convex combination of the fluid pressures that cannot amplify them, with the
          // same imposed gradient (16), so it is exact for the hydrostatic field too.
          double w_sum = 0.0;
          cached.clear();  // W_wf (in v.x())
          for (int j : nbrs) {
            const auto js = static_cast<std::size_t>(j);
            if (!is_fluid(ps.kind[js]) || !active(js)) continue;
            const double w = kernel.value((x[js] - x[i]).norm());
            w_sum += w;
            cached.push_back({js, Vec2(w, 0.0)});
          }
          if (w_sum > 0.0) {
            for (const Cached& e : cached) {
              const double w = e.v.x() / w_sum;
              row.add(e.j, -w);
              row.add_wall_rhs(i, w * (x[i] - x[e.j]));
            }
          }
          row.add(i, 1.0);
          ++extrapolated;
        }
      }
      double rhs = 0.0;
      row_size[r] = row.finish(sign, static_cast<int>(r), inner + cursor, value + cursor, rhs, terms);
      cursor += row_size[r];
      out.rhs[static_cast<Eigen::Index>(r)] = rhs;
    }
    written[t] = cursor - bound[r0];
  }
  out.dry_walls = dry;
  out.singular_rows = singular;
  out.body_wall_terms.clear();
  for (const auto& t : out.thread_terms) out.body_wall_terms.insert(out.body_wall_terms.end(), t.begin(), t.end());
  out.extrapolated_walls = extrapolated;

  // Into Eigen's compressed row storage: the range of thread t moves from bound[start]
  // down to outer[start] ≤ bound[start]; ranges move in order, and a range never reaches
  // past its own bound, so no source is overwritten before it has moved.
  int* outer = a.outerIndexPtr();
  outer[0] = 0;
  for (std::size_t r = 0; r < rows; ++r) outer[r + 1] = outer[r] + row_size[r];
  for (std::size_t t = 0; t < max_threads; ++t) {
    const std::size_t r0 = range_start[t];
    if (r0 >= rows || written[t] == 0 || outer[r0] == bound[r0]) continue;
    const auto len = static_cast<std::size_t>(written[t]);
    std::memmove(inner + outer[r0], inner + bound[r0], len * sizeof(int));
    std::memmove(value + outer[r0], value + bound[r0], len * sizeof(double));
  }
  a.resizeNonZeros(static_cast<Eigen::Index>(outer[rows]));  // shrinks the size, not the storage
}

void add_wall_gradient_change(const PpeSystem& system, std::span<const Vec2> gradient_change, Eigen::VectorXd& b) {
  // Each row's terms come from one thread in a fixed order: the sums do not depend on
  // the thread count.
  for (const WallGradientTerm& t : system.body_wall_terms)
    b[t.row] += t.q.dot(gradient_change[static_cast<std::size_t>(t.wall)]);
}

}  // namespace isphbs
