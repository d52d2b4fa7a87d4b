#include "fluid/wall_particles.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "fluid/polyline.h"

namespace isphbs {
namespace {

/// A hash grid over the particles of one wall, to drop duplicate dummies at corners and
/// to find each dummy's nearest wall particle.
class PointHash {
 public:
  explicit PointHash(double cell) : cell_(cell) {}
  void insert(const Vec2& x, std::size_t id) { cells_[key(cell_of(x.x()), cell_of(x.y()))].push_back(id); }
  template <class F>
  void for_each_near(const Vec2& x, int reach, F&& f) const {
    const long long cx = cell_of(x.x()), cy = cell_of(x.y());
    for (long long a = cx - reach; a <= cx + reach; ++a)
      for (long long b = cy - reach; b <= cy + reach; ++b) {
        const auto it = cells_.find(key(a, b));
        if (it == cells_.end()) continue;
        for (std::size_t id : it->second) f(id);
      }
  }

 private:
  long long cell_of(double v) const { return static_cast<long long>(std::floor(v / cell_)); }
  static long long key(long long a, long long b) { return a * 73856093LL ^ b * 19349663LL; }
  double cell_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

/// Dummies of a closed outline whose wall line stands behind its surface (eq. 15c): rings at
/// whole spacings behind the wall line, each with an even number of particles evenly spaced
/// along it from its first vertex. An outline symmetric about either axis through that
/// vertex gets symmetric dummies (a circle's added mass then has no cross terms, which the
/// columns below, merged in walking order, left at 7 % on a circle's smaller wall line), and a
/// box whose sides are whole spacings gets the lattice. The rings stop where the outline
/// has no room for the next. Where a part of the outline is thinner than the rings reach (a
/// deck over a slot of water between two hulls), a ring crosses the wall line of the
/// opposite face and runs on outside the outline, into the water; a ring particle is
/// therefore kept only if it stands at least (layer − ½) dx behind every part of the wall
/// line: its own depth less half a spacing, so that the rings of two faces stop about where
/// they meet instead of running through each other (the surface layout's columns, held to
/// dx/2, merge or drop the candidates that come closer than dx/2 to one another instead).
void add_dummy_rings(ParticleSet& ps, std::span<const Vec2> line, const WallSpec& wall, double dx, int layers) {
  for (int layer = 1; layer <= layers; ++layer) {
    std::vector<Vec2> ring;
    try {
      ring = offset_behind(line, true, layer * dx);
    } catch (const std::invalid_argument&) {
      return;
    }
    const std::size_t n = ring.size();
    std::vector<double> at(n + 1, 0.0);  // arc length from the first vertex to each vertex
    for (std::size_t k = 0; k < n; ++k) at[k + 1] = at[k] + (ring[(k + 1) % n] - ring[k]).norm();
    const double perimeter = at[n];
    const int count = 2 * std::max(1, static_cast<int>(std::lround(perimeter / (2.0 * dx))));
    std::size_t seg = 0;
    for (int j = 0; j < count; ++j) {
      const double s = perimeter * j / count;
      while (seg + 1 < n && at[seg + 1] <= s) ++seg;
      const double f = (s - at[seg]) / (at[seg + 1] - at[seg]);
      const Vec2 c = ring[seg] + f * (ring[(seg + 1) % n] - ring[seg]);
      if (signed_distance(c, line, true) > -(layer - 0.5) * dx) continue;
      const std::size_t id = ps.add(wall.dummy_kind, c);
      ps.body[id] = wall.body;
    }
  }
}

}  // namespace

int dummy_layers_for(double support, double dx) {
  return std::max(2, static_cast<int>(std::ceil(support / dx - 0.5 - 1e-9)));
}

std::vector<Vec2> offset_behind(std::span<const Vec2> v, bool closed, double behind) {
  const std::size_t nv = v.size();
  if (nv < 2 || (closed && nv < 3)) throw std::invalid_argument("a wall needs at least two vertices");
  const std::size_t segments = closed ? nv : nv - 1;
  std::vector<Vec2> normal(segments);
  for (std::size_t s = 0; s < segments; ++s) {
    if (!((v[(s + 1) % nv] - v[s]).norm() > 0.0)) throw std::invalid_argument("a wall has a zero-length segment");
    normal[s] = left_normal(v[s], v[(s + 1) % nv]);
  }
  std::vector<Vec2> out(v.begin(), v.end());
  if (behind == 0.0) return out;
  for (std::size_t k = 0; k < nv; ++k) {
    const bool has_prev = closed || k > 0, has_next = closed || k + 1 < nv;
    if (!has_prev || !has_next) {
      // An open end moves behind and as far on along its segment: a segment that is a whole
      // number of spacings long between a corner and the end stays one behind it (the
      // corner adds b, the end b), so that a tank's side wall continues the fill's lattice.
      const std::size_t s = has_next ? k : k - 1;
      const Vec2 outward = (has_next ? v[k] - v[k + 1] : v[k] - v[k - 1]).normalized();
      out[k] = v[k] - behind * normal[s] + behind * outward;
      continue;
    }
    // A vertex moves to where the two moved segments' lines cross: x − v = −b (n₀ + n₁)/(1 + n₀·n₁)
    // satisfies (x − v)·n₀ = (x − v)·n₁ = −b.
    const Vec2 n_prev = normal[(k + segments - 1) % segments], n_next = normal[k];
    const double c = 1.0 + n_prev.dot(n_next);
    if (c < 1e-6) throw std::invalid_argument("a wall folds back on itself");
    out[k] = v[k] - behind * (n_prev + n_next) / c;
  }
  for (std::size_t s = 0; s < segments; ++s)
    if (!((out[(s + 1) % nv] - out[s]).dot(v[(s + 1) % nv] - v[s]) > 0.0))
      throw std::invalid_argument("a segment of " + std::to_string((v[(s + 1) % nv] - v[s]).norm()) +
                                  " m is too short for wall particles " + std::to_string(behind) +
                                  " m behind the surface (fluid.wall_layout: behind): the feature is thinner "
                                  "than dx; use wall_layout: surface or a finer dx");
  return out;
}

std::size_t add_wall_particles(ParticleSet& ps, const WallSpec& wall, double dx, int layers) {
  // The particles stand on `line`, the surface moved wall.behind against its normals
  // (eq. 15c); each stands for its share of the surface itself.
  const std::span<const Vec2> surface = wall.vertices;
  const std::vector<Vec2> line = offset_behind(surface, wall.closed, wall.behind);
  const std::span<const Vec2> v = line;
  const std::size_t nv = v.size();
  const std::size_t segments = wall.closed ? nv : nv - 1;
  const std::size_t first = ps.size();

  // Segment normals and particle spacing (each segment split into a whole number of gaps);
  // `share` is the surface length per gap.
  std::vector<Vec2> seg_normal(segments);
  std::vector<int> gaps(segments);
  std::vector<double> spacing(segments), share(segments);
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2 a = v[s], b = v[(s + 1) % nv];
    const double len = (b - a).norm();
    seg_normal[s] = left_normal(a, b);
    gaps[s] = std::max(1, static_cast<int>(std::lround(len / dx)));
    spacing[s] = len / gaps[s];
    share[s] = (surface[(s + 1) % nv] - surface[s]).norm() / gaps[s];
  }

  // Wall particles: vertices get the bisector normal and half of each adjacent length.
  PointHash hash(dx);
  auto add_wall = [&](const Vec2& x, const Vec2& n, double area, const Vec2& surface_point) {
    const std::size_t id = ps.add(wall.wall_kind, x);
    ps.normal[id] = n;
    ps.area[id] = area;
    const Vec2 d = surface_point - x;
    ps.surface_offset[id] = Vec2(d.dot(n), d.dot(Vec2(-n.y(), n.x())));
    ps.body[id] = wall.body;
    hash.insert(x, id);
  };
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2 a = v[s], b = v[(s + 1) % nv];
    const bool has_prev = wall.closed || s > 0;
    Vec2 n0 = seg_normal[s];
    double area0 = 0.5 * share[s];
    if (has_prev) {
      // A vertex stands for half of each adjacent gap: its area vector is the sum of the two
      // halves, so that Σ P ΔS n of a load is exact at corners (a bisector normal with the
      // full length would over-count a 90° corner by √2).
      const std::size_t prev = (s + segments - 1) % segments;
      const Vec2 area_vector = 0.5 * share[prev] * seg_normal[prev] + 0.5 * share[s] * seg_normal[s];
      if (area_vector.norm() < 1e-9 * share[s]) throw std::invalid_argument("a wall folds back on itself");
      n0 = area_vector.normalized();
      area0 = area_vector.norm();
    }
    // Each particle stands for the point of the surface segment at the same fraction.
    const Vec2 sa = surface[s], sb = surface[(s + 1) % nv];
    add_wall(a, n0, area0, sa);
    for (int k = 1; k < gaps[s]; ++k) {
      const double f = double(k) / gaps[s];
      add_wall(a + (b - a) * f, seg_normal[s], share[s], sa + (sb - sa) * f);
    }
    if (!wall.closed && s + 1 == segments) add_wall(b, seg_normal[s], 0.5 * share[s], sb);
  }
  const std::size_t walls_end = ps.size();
  if (wall.closed && wall.behind > 0.0) {
    add_dummy_rings(ps, v, wall, dx, layers);
  } else {
    // Dummy layers behind each segment. First each segment's own candidates (the columns
    // behind its particles): where neighbours' candidates meet at a vertex, closer than dx/2,
    // they merge into their mean, so that no segment takes precedence over the next and a
    // curved outline gets no handedness from the walking direction (a body's added mass must
    // not couple x and y). Then the columns extended past shared vertices fill concave
    // corners where nothing stands yet. Candidates on the fluid side (convex corners) are dropped.
    const double min_gap2 = 0.25 * dx * dx;
    auto behind_wall = [&](const Vec2& c) {
      const double sd = signed_distance(c, v, wall.closed);
      return sd <= -0.5 * dx && sd >= -(layers + 0.5) * dx;
    };
    auto candidate = [&](std::size_t s, int layer, int k) {
      const Vec2 a = v[s], b = v[(s + 1) % nv];
      const Vec2 t = (b - a) / (b - a).norm();
      return Vec2(a + (k * spacing[s]) * t - (layer * dx) * seg_normal[s]);
    };
    std::vector<Vec2> sum;
    std::vector<int> count;
    PointHash cluster_hash(dx);
    for (std::size_t s = 0; s < segments; ++s)
      for (int layer = 1; layer <= layers; ++layer)
        for (int k = 0; k <= gaps[s]; ++k) {
          const Vec2 c = candidate(s, layer, k);
          if (!behind_wall(c)) continue;
          std::size_t found = sum.size();
          cluster_hash.for_each_near(c, 1, [&](std::size_t id) {
            if (found == sum.size() && (sum[id] / count[id] - c).squaredNorm() < min_gap2) found = id;
          });
          if (found == sum.size()) {
            cluster_hash.insert(c, sum.size());
            sum.push_back(c);
            count.push_back(1);
          } else {
            sum[found] += c;
            ++count[found];
          }
        }
    auto add_dummy = [&](const Vec2& c) {
      bool taken = false;
      hash.for_each_near(c, 1, [&](std::size_t id) { taken = taken || (ps.position[id] - c).squaredNorm() < min_gap2; });
      if (taken || !behind_wall(c)) return;
      const std::size_t id = ps.add(wall.dummy_kind, c);
      ps.body[id] = wall.body;
      hash.insert(c, id);
    };
    for (std::size_t m = 0; m < sum.size(); ++m) add_dummy(sum[m] / count[m]);
    for (std::size_t s = 0; s < segments; ++s) {
      const int ext_lo = (wall.closed || s > 0) ? layers : 0;
      const int ext_hi = (wall.closed || s + 1 < segments) ? layers : 0;
      for (int layer = 1; layer <= layers; ++layer) {
        for (int k = -ext_lo; k < 0; ++k) add_dummy(candidate(s, layer, k));
        for (int k = gaps[s] + 1; k <= gaps[s] + ext_hi; ++k) add_dummy(candidate(s, layer, k));
      }
    }
  }

  // Each dummy extrapolates from its nearest wall particle (eq. 17).
  for (std::size_t d = walls_end; d < ps.size(); ++d) {
    double best = std::numeric_limits<double>::infinity();
    int reach = layers + 1;
    hash.for_each_near(ps.position[d], reach, [&](std::size_t id) {
      if (id >= walls_end || id < first) return;
      const double d2 = (ps.position[id] - ps.position[d]).squaredNorm();
      if (d2 < best) { best = d2; ps.wall_of[d] = static_cast<int>(id); }
    });
  }
  return ps.size() - first;
}

}  // namespace isphbs
