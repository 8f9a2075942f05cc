// LINK: tsunagi_core
// NeighbourList (neighbour_list.hpp) against an O(N^2) brute force: the same pair criterion
// |r_j - r_i|^2 < cutoff^2 (strict), rows only for owned particles, ghosts (indices >=
// numOwned) as neighbours. The comparison is of exact index sets: there is no tolerance.
#include "tsunagi/neighbour_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace tsunagi;

std::vector<std::vector<std::uint32_t>> bruteForce(const Particles& p, double cutoff) {
  std::vector<std::vector<std::uint32_t>> out(p.numOwned);
  const double c2 = cutoff * cutoff;
  for (std::size_t i = 0; i < p.numOwned; ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && norm2(p.position[j] - p.position[i]) < c2) out[i].push_back(static_cast<std::uint32_t>(j));
  return out;
}

/// Compares row by row; returns the number of pairs.
std::size_t expectSameAsBruteForce(const Particles& p, const NeighbourList& nl, double cutoff,
                                   const std::string& what) {
  const auto ref = bruteForce(p, cutoff);
  EXPECT_EQ(nl.numRows(), p.numOwned) << what;
  EXPECT_DOUBLE_EQ(nl.cutoff(), cutoff) << what;
  std::size_t pairs = 0, mismatches = 0;
  for (std::size_t i = 0; i < p.numOwned && i < nl.numRows(); ++i) {
    std::vector<std::uint32_t> got(nl.of(i).begin(), nl.of(i).end());
    const std::size_t before = got.size();
    std::sort(got.begin(), got.end());
    EXPECT_EQ(std::unique(got.begin(), got.end()), got.end()) << what << ": duplicate in row " << i;
    EXPECT_EQ(got.size(), before);
    if (got != ref[i] && ++mismatches <= 5)
      ADD_FAILURE() << what << ": row " << i << " has " << got.size() << " neighbours, brute force " << ref[i].size();
    pairs += ref[i].size();
  }
  EXPECT_EQ(mismatches, 0u) << what;
  EXPECT_EQ(nl.numEntries(), pairs) << what;
  return pairs;
}

Particles lattice(int dim, int n, double l0, const Vec3& origin) {
  Particles p;
  std::int64_t id = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < (dim == 3 ? n : 1); ++j)
      for (int k = 0; k < n; ++k)
        p.append(id++, Kind::Fluid, -1, Vec3{origin.x + i * l0, dim == 3 ? origin.y + j * l0 : 0.0, origin.z + k * l0}, Vec3{});
  p.numOwned = p.size();
  return p;
}

Particles randomCloud(int dim, std::size_t n, const Vec3& lo, const Vec3& hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  for (std::size_t m = 0; m < n; ++m) {
    Vec3 x{lo.x + (hi.x - lo.x) * u(rng), lo.y + (hi.y - lo.y) * u(rng), lo.z + (hi.z - lo.z) * u(rng)};
    if (dim == 2) x.y = 0;
    p.append(static_cast<std::int64_t>(m), Kind::Fluid, -1, x, Vec3{});
  }
  p.numOwned = p.size();
  return p;
}

class NeighbourListTest : public ::testing::TestWithParam<int> {};

TEST_P(NeighbourListTest, LatticeWithCutoffExactlyAtLatticeDistances) {
  // Integer lattice (l0 = 1: squared distances are exact integers). cutoff = 1, 2, 3 lie
  // exactly on lattice shells; strict r < cutoff excludes that shell.
  const int dim = GetParam();
  Particles p = lattice(dim, 9, 1.0, Vec3{-3.0, 2.0, 5.0});
  const std::size_t centre = dim == 3 ? (4 * 9 + 4) * 9 + 4 : 4 * 9 + 4;
  // Interior neighbour counts with strict inequality: 3D: r<1: 0; r<2: 6+12+8 = 26;
  // r<3: 26 + 6 (r=2) + 24 (sqrt5) + 24 (sqrt6) + 12 (sqrt8) = 92.  2D: 0, 8, 4+4+4+8+4 = 24.
  const std::size_t expect3[] = {0, 26, 92}, expect2[] = {0, 8, 24};
  NeighbourList nl;
  for (int c = 1; c <= 3; ++c) {
    const double cutoff = c;
    nl.build(p, cutoff, dim);
    expectSameAsBruteForce(p, nl, cutoff, "lattice cutoff " + std::to_string(c));
    EXPECT_EQ(nl.of(centre).size(), dim == 3 ? expect3[c - 1] : expect2[c - 1]) << "cutoff " << c;
    // A hair above the shell includes it.
    nl.build(p, cutoff * (1 + 1e-12), dim);
    expectSameAsBruteForce(p, nl, cutoff * (1 + 1e-12), "lattice cutoff+ " + std::to_string(c));
  }
  nl.build(p, 1.0 + 1e-12, dim);
  EXPECT_EQ(nl.of(centre).size(), dim == 3 ? 6u : 4u);
}

TEST_P(NeighbourListTest, PhysicalLatticeAtMpsRadius) {
  // l0 = 0.01 and re = 2.1 l0 (+ skin): the radius the solver uses.
  const int dim = GetParam();
  Particles p = lattice(dim, dim == 3 ? 10 : 25, 0.01, Vec3{0.005, 0.005, 0.005});
  NeighbourList nl;
  for (double cutoff : {0.021, 0.024, 0.02}) {
    nl.build(p, cutoff, dim);
    expectSameAsBruteForce(p, nl, cutoff, "l0 lattice cutoff " + std::to_string(cutoff));
  }
}

TEST_P(NeighbourListTest, RandomCloudWithGhosts) {
  const int dim = GetParam();
  const double cutoff = 0.024;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Particles p = randomCloud(dim, dim == 3 ? 3000 : 1500, Vec3{-0.1, -0.05, 0.0}, Vec3{0.1, 0.07, 0.13}, seed);
    // The last 30 % are ghosts: neighbours, but without a row.
    p.numOwned = p.size() * 7 / 10;
    NeighbourList nl;
    nl.build(p, cutoff, dim);
    const std::size_t pairs = expectSameAsBruteForce(p, nl, cutoff, "random seed " + std::to_string(seed));
    EXPECT_GT(pairs, p.numOwned);  // the cloud is dense enough to be a real test
    std::size_t ghostRefs = 0;
    for (std::size_t i = 0; i < nl.numRows(); ++i)
      for (auto j : nl.of(i)) ghostRefs += j >= p.numOwned;
    EXPECT_GT(ghostRefs, 0u);
  }
}

TEST_P(NeighbourListTest, GhostsOnlyAndEmpty) {
  const int dim = GetParam();
  NeighbourList nl;
  Particles empty;
  nl.build(empty, 0.1, dim);
  EXPECT_EQ(nl.numRows(), 0u);
  EXPECT_EQ(nl.numEntries(), 0u);
  // Owned particles only see ghosts that are near; a cloud of ghosts with no owned ones
  // gives no rows at all.
  Particles g = randomCloud(dim, 200, Vec3{0, 0, 0}, Vec3{0.1, 0.1, 0.1}, 9);
  g.numOwned = 0;
  nl.build(g, 0.03, dim);
  EXPECT_EQ(nl.numRows(), 0u);
  EXPECT_EQ(nl.numEntries(), 0u);
  g.numOwned = 1;
  nl.build(g, 0.03, dim);
  expectSameAsBruteForce(g, nl, 0.03, "one owned");
}

TEST_P(NeighbourListTest, RebuildAfterMotionAndDegenerateExtent) {
  // A rebuild replaces the previous lists; a cloud flat in one direction (one bin) and
  // a cloud much larger than the cutoff in one direction only.
  const int dim = GetParam();
  Particles p = randomCloud(dim, 800, Vec3{0, 0, 0}, Vec3{0.2, 0.2, 0.2}, 5);
  p.numOwned = 600;
  NeighbourList nl;
  nl.build(p, 0.03, dim);
  expectSameAsBruteForce(p, nl, 0.03, "before move");
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (auto& x : p.position) x += Vec3{u(rng), dim == 3 ? u(rng) : 0.0, u(rng)};
  nl.build(p, 0.03, dim);
  expectSameAsBruteForce(p, nl, 0.03, "after move");
  Particles flat = randomCloud(dim, 500, Vec3{0, 0, 0.05}, Vec3{1.0, dim == 3 ? 0.02 : 0.0, 0.05}, 6);
  nl.build(flat, 0.03, dim);
  expectSameAsBruteForce(flat, nl, 0.03, "flat");
  // Coincident particles are neighbours (r = 0 < cutoff) and not of themselves.
  Particles twin;
  twin.append(0, Kind::Fluid, -1, Vec3{0.5, 0, 0.5}, Vec3{});
  twin.append(1, Kind::Fluid, -1, Vec3{0.5, 0, 0.5}, Vec3{});
  twin.numOwned = 2;
  nl.build(twin, 0.03, dim);
  ASSERT_EQ(nl.of(0).size(), 1u);
  EXPECT_EQ(nl.of(0)[0], 1u);
  ASSERT_EQ(nl.of(1).size(), 1u);
  EXPECT_EQ(nl.of(1)[0], 0u);
}

// Regression: with bins exactly `cutoff` wide, rounding in floor((x - lo) / cutoff) could put
// two particles a few ulps closer than the cutoff two bins apart, and the 27-bin stencil
// missed the pair. Bins are now a hair wider than the cutoff.
TEST(NeighbourListEdgeCase, PairJustBelowCutoffAcrossBinBoundary) {
  const double c = 0.041761560915686807, lo = -0.82109361271069092;
  const double x1 = 0.34823009292853968, x2 = 0.38999165384422646;
  ASSERT_LT((x2 - x1) * (x2 - x1), c * c);
  Particles p;
  p.append(0, Kind::Fluid, -1, Vec3{lo, 0, 0}, Vec3{});  // sets the bin origin
  p.append(1, Kind::Fluid, -1, Vec3{x1, 0, 0}, Vec3{});
  p.append(2, Kind::Fluid, -1, Vec3{x2, 0, 0}, Vec3{});
  p.numOwned = 3;
  NeighbourList nl;
  nl.build(p, c, 3);
  expectSameAsBruteForce(p, nl, c, "pair at cutoff - 1 ulp");
}

INSTANTIATE_TEST_SUITE_P(Dim, NeighbourListTest, ::testing::Values(2, 3),
                         [](const ::testing::TestParamInfo<int>& info) { return info.param == 2 ? "D2" : "D3"; });

}  // namespace
