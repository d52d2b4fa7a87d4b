// Unit tests of the cell-linked-list neighbour search (fluid/neighbour_search.h) and of
// ParticleSet::reorder (fluid/particles.h). Neighbour sets are discrete, so every
// comparison here is exact.
//
// Radii are chosen incommensurate with any lattice spacing used: CellGrid tests
// |d|² < r² while brute_force_neighbours tests |d| < r, and the two round differently for
// pairs at exactly the radius (e.g. a lattice of dx = 0.1 with r = 0.1 gives 2720 vs 3040
// pairs). The solver's radius 1.1·2h = 2.86 dx is never a lattice distance, so those ties
// do not arise there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "fluid/neighbour_search.h"
#include "fluid/particles.h"

namespace isphbs {
namespace {

std::vector<Vec2> uniform_cloud(std::size_t n, const Vec2& lo, const Vec2& hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  std::vector<Vec2> x(n);
  for (Vec2& p : x) p = {ux(rng), uy(rng)};
  return x;
}

/// A few tight Gaussian clusters plus a sparse background: many particles share cells.
std::vector<Vec2> clustered_cloud(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-3.0, 2.0);
  std::normal_distribution<double> g(0.0, 0.05);
  std::vector<Vec2> centres(5);
  for (Vec2& c : centres) c = {u(rng), u(rng)};
  std::vector<Vec2> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 10 == 0) x[i] = {u(rng), u(rng)};
    else x[i] = centres[i % centres.size()] + Vec2(g(rng), g(rng));
  }
  return x;
}

void expect_same_lists(const NeighbourList& a, const NeighbourList& b) {
  ASSERT_EQ(a.offset, b.offset);
  ASSERT_EQ(a.index, b.index);
}

void check_against_brute_force(const std::vector<Vec2>& x, double radius) {
  CellGrid grid;
  grid.build(x, radius);
  NeighbourList cells;
  grid.neighbours(x, cells);
  const NeighbourList brute = brute_force_neighbours(x, radius);
  expect_same_lists(cells, brute);
  // The property is not vacuous: the clouds do have neighbours.
  if (x.size() > 100) {
    EXPECT_GT(brute.index.size(), x.size() / 4);
  }
  // Lists are sorted and exclude the particle itself.
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto nb = cells.of(i);
    EXPECT_TRUE(std::is_sorted(nb.begin(), nb.end()));
    EXPECT_EQ(std::count(nb.begin(), nb.end(), static_cast<int>(i)), 0);
  }
}

TEST(NeighbourSearch, CellGridEqualsBruteForceOnUniformClouds) {
  for (unsigned seed : {1u, 2u, 3u, 4u})
    for (std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{37}, std::size_t{500}, std::size_t{5000}}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << " n " << n);
      // Negative and positive coordinates, non-square box, radius not commensurate with it.
      const auto x = uniform_cloud(n, {-1.3, -0.45}, {0.7, 0.31}, seed);
      check_against_brute_force(x, 0.0317);
    }
}

TEST(NeighbourSearch, CellGridEqualsBruteForceOnClusteredClouds) {
  for (unsigned seed : {11u, 12u, 13u})
    for (std::size_t n : {std::size_t{300}, std::size_t{5000}}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << " n " << n);
      check_against_brute_force(clustered_cloud(n, seed), 0.0213);
    }
}

TEST(NeighbourSearch, CellGridEqualsBruteForceOnDegenerateLines) {
  // All points on one horizontal line (one row of cells), one vertical line, and a
  // diagonal line; coordinates negative; spacing incommensurate with the radius.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5.0, -1.0);
  for (int orientation = 0; orientation < 3; ++orientation) {
    std::vector<Vec2> x(2000);
    for (Vec2& p : x) {
      const double s = u(rng);
      p = orientation == 0 ? Vec2(s, -2.5) : orientation == 1 ? Vec2(-0.75, s) : Vec2(s, 0.5 * s - 1.0);
    }
    SCOPED_TRACE(testing::Message() << "orientation " << orientation);
    check_against_brute_force(x, 0.0123);
  }
  // All points coincident: every pair is a neighbour (distance 0 < radius).
  const std::vector<Vec2> same(50, Vec2(-0.2, 0.3));
  check_against_brute_force(same, 0.01);
  CellGrid grid;
  grid.build(same, 0.01);
  NeighbourList nl;
  grid.neighbours(same, nl);
  EXPECT_EQ(nl.index.size(), 50u * 49u);
}

TEST(NeighbourSearch, CellGridEqualsBruteForceOnAJitteredLattice) {
  // The layout the solver sees: a lattice of spacing dx, jittered, radius 1.1·2·1.3 dx.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> j(-0.2, 0.2);
  const double dx = 0.01;
  std::vector<Vec2> x;
  for (int a = -30; a < 40; ++a)
    for (int b = -10; b < 25; ++b) x.emplace_back((a + j(rng)) * dx, (b + j(rng)) * dx);
  check_against_brute_force(x, 1.1 * 2.0 * 1.3 * dx);
}

TEST(NeighbourSearch, ForEachNearEqualsBruteForceAtArbitraryPoints) {
  const auto x = uniform_cloud(3000, {-0.6, -0.2}, {0.4, 0.5}, 21);
  const double radius = 0.043;
  CellGrid grid;
  grid.build(x, radius);
  // Query points inside the cloud, just outside its bounding box (clamped cells), and far away.
  auto queries = uniform_cloud(400, {-0.7, -0.3}, {0.5, 0.6}, 22);
  queries.emplace_back(-0.6 - 0.5 * radius, 0.0);
  queries.emplace_back(0.4 + 0.9 * radius, 0.1);
  queries.emplace_back(0.0, 0.5 + 0.99 * radius);
  queries.emplace_back(10.0, -10.0);
  queries.push_back(x[17]);  // a particle's own position finds that particle
  std::size_t total = 0;
  for (const Vec2& q : queries) {
    std::vector<std::size_t> found;
    grid.for_each_near(q, x, [&](std::size_t j) { found.push_back(j); });
    std::sort(found.begin(), found.end());
    std::vector<std::size_t> expect;
    for (std::size_t j = 0; j < x.size(); ++j)
      if ((x[j] - q).norm() < radius) expect.push_back(j);
    EXPECT_EQ(found, expect) << "query " << q.transpose();
    total += expect.size();
  }
  EXPECT_GT(total, queries.size());  // non-vacuous
}

/// Cell of x as documented: square cells of side `radius` anchored at the bounding-box minimum.
std::vector<long long> cell_keys(const std::vector<Vec2>& x, double radius) {
  Vec2 lo = x[0], hi = x[0];
  for (const Vec2& p : x) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const long long nx = static_cast<long long>(std::floor((hi.x() - lo.x()) / radius)) + 1;
  std::vector<long long> key(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    key[i] = static_cast<long long>(std::floor((x[i].y() - lo.y()) / radius)) * nx +
             static_cast<long long>(std::floor((x[i].x() - lo.x()) / radius));
  return key;
}

TEST(NeighbourSearch, CellOrderIsAPermutationGroupedByCell) {
  for (unsigned seed : {31u, 32u}) {
    const auto x = seed == 31u ? uniform_cloud(4000, {-1.0, -1.0}, {1.0, 0.5}, seed) : clustered_cloud(4000, seed);
    const double radius = 0.05;
    CellGrid grid;
    grid.build(x, radius);
    const auto order = grid.cell_order();
    ASSERT_EQ(order.size(), x.size());
    std::vector<std::size_t> sorted(order.begin(), order.end());
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::size_t> iota(x.size());
    std::iota(iota.begin(), iota.end(), std::size_t{0});
    EXPECT_EQ(sorted, iota) << "cell_order is not a permutation";
    // Grouped by cell: the cell key never decreases along the order (cell-major), and
    // within one cell the original index order is kept (stable counting sort).
    const auto key = cell_keys(x, radius);
    for (std::size_t k = 1; k < order.size(); ++k) {
      const long long a = key[order[k - 1]], b = key[order[k]];
      ASSERT_LE(a, b) << "at position " << k;
      if (a == b) {
        EXPECT_LT(order[k - 1], order[k]);
      }
    }
  }
}

TEST(NeighbourSearch, BuildRejectsBadInput) {
  const std::vector<Vec2> x = {{0.0, 0.0}, {1.0, 1.0}};
  CellGrid grid;
  EXPECT_THROW(grid.build(x, 0.0), std::invalid_argument);
  EXPECT_THROW(grid.build(x, -1.0), std::invalid_argument);
  const std::vector<Vec2> nan = {{0.0, 0.0}, {std::nan(""), 1.0}};
  EXPECT_THROW(grid.build(nan, 0.1), std::runtime_error);
  // An empty set is fine and has no neighbours.
  const std::vector<Vec2> none;
  grid.build(none, 0.1);
  NeighbourList nl;
  grid.neighbours(none, nl);
  EXPECT_EQ(nl.offset.size(), 1u);
  EXPECT_TRUE(nl.index.empty());
}

/// A particle set in which every field of every particle holds a distinct value.
ParticleSet labelled_set(std::size_t n) {
  ParticleSet ps;
  const Kind kinds[] = {Kind::fluid, Kind::wall, Kind::dummy, Kind::body_wall, Kind::body_dummy};
  for (std::size_t i = 0; i < n; ++i) {
    const double v = static_cast<double>(i);
    const std::size_t id = ps.add(kinds[i % 5], Vec2(v, -v));
    ps.velocity[id] = {v + 0.1, v + 0.2};
    ps.pressure[id] = v + 0.3;
    ps.body[id] = static_cast<int>(i) + 1000;
    ps.free_surface[id] = static_cast<std::uint8_t>(i % 2);
    ps.pressure_gradient[id] = {v + 0.4, v + 0.5};
    ps.normal[id] = {v + 0.6, v + 0.7};
    ps.area[id] = v + 0.8;
    ps.acceleration[id] = {v + 0.9, v + 1.0};
    ps.local[id] = {v + 1.1, v + 1.2};
    ps.local_normal[id] = {v + 1.3, v + 1.4};
  }
  // Dummies point at the wall particle just before them (dummy i → wall i−1); the
  // body dummies are orphans (−1).
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == Kind::dummy) ps.wall_of[i] = static_cast<int>(i) - 1;
  return ps;
}

TEST(ParticleSetReorder, MovesEveryFieldTogetherAndRemapsWallOf) {
  const std::size_t n = 203;
  const ParticleSet before = labelled_set(n);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64(99));
  ParticleSet after = before;
  after.reorder(order);
  ASSERT_EQ(after.size(), n);
  int remapped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t o = order[i];
    EXPECT_EQ(after.position[i], before.position[o]);
    EXPECT_EQ(after.velocity[i], before.velocity[o]);
    EXPECT_EQ(after.pressure[i], before.pressure[o]);
    EXPECT_EQ(after.kind[i], before.kind[o]);
    EXPECT_EQ(after.body[i], before.body[o]);
    EXPECT_EQ(after.free_surface[i], before.free_surface[o]);
    EXPECT_EQ(after.pressure_gradient[i], before.pressure_gradient[o]);
    EXPECT_EQ(after.normal[i], before.normal[o]);
    EXPECT_EQ(after.area[i], before.area[o]);
    EXPECT_EQ(after.acceleration[i], before.acceleration[o]);
    EXPECT_EQ(after.local[i], before.local[o]);
    EXPECT_EQ(after.local_normal[i], before.local_normal[o]);
    // wall_of is an index: it must point at the same (moved) wall particle.
    if (before.wall_of[o] < 0) {
      EXPECT_EQ(after.wall_of[i], -1);
    } else {
      ASSERT_GE(after.wall_of[i], 0);
      ASSERT_LT(after.wall_of[i], static_cast<int>(n));
      EXPECT_EQ(after.position[static_cast<std::size_t>(after.wall_of[i])],
                before.position[static_cast<std::size_t>(before.wall_of[o])]);
      EXPECT_EQ(after.kind[static_cast<std::size_t>(after.wall_of[i])], Kind::wall);
      ++remapped;
    }
  }
  EXPECT_GT(remapped, 30);
  EXPECT_EQ(after.count(Kind::dummy), before.count(Kind::dummy));
}

TEST(ParticleSetReorder, CellOrderPreservesTheNeighbourRelation) {
  // Reordering by cell_order and searching again gives the same pairs, relabelled.
  const auto x = clustered_cloud(2000, 41);
  ParticleSet ps;
  for (const Vec2& p : x) ps.add(Kind::fluid, p);
  const double radius = 0.03;
  CellGrid grid;
  grid.build(ps.position, radius);
  NeighbourList before;
  grid.neighbours(ps.position, before);
  const std::vector<std::size_t> order(grid.cell_order().begin(), grid.cell_order().end());
  ps.reorder(order);
  grid.build(ps.position, radius);
  NeighbourList after;
  grid.neighbours(ps.position, after);
  ASSERT_EQ(after.index.size(), before.index.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    std::vector<std::size_t> mapped;
    for (int j : after.of(i)) mapped.push_back(order[static_cast<std::size_t>(j)]);
    std::sort(mapped.begin(), mapped.end());
    const auto nb = before.of(order[i]);
    EXPECT_EQ(mapped, std::vector<std::size_t>(nb.begin(), nb.end()));
  }
}

}  // namespace
}  // namespace isphbs
