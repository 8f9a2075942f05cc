// LINK: tsunagi_physics
// MPS operators (mps.hpp, method.md section 1) on perfect and perturbed lattices.
//
// Why so many checks are exact to rounding: on a perfect cubic (square) lattice every
// neighbour shell is symmetric, so sum_j r_ij w / r^2 = 0 and
// sum_j r_ij r_ij^T w / r^2 = (n0 / d) E. The MPS gradient and divergence of a linear field
// and the Laplacian of |x|^2 (lambda is defined by the very same lattice sum) are therefore
// exact, and the tolerances below are rounding tolerances (sums of ~30 terms, 1e-15 each).
#include "tsunagi/mps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace tsunagi;

constexpr double kReRatio = 2.1;

/// A perfect lattice block of n[0] x n[1] x n[2] particles (n[1] == 1 in 2D), spacing l0,
/// first particle at `origin`. All Fluid, all owned. Index = (i * n1 + j) * n2 + k.
Particles latticeBlock(int dim, const int n[3], double l0, const Vec3& origin) {
  Particles p;
  std::int64_t id = 0;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < (dim == 3 ? n[1] : 1); ++j)
      for (int k = 0; k < n[2]; ++k) {
        const Vec3 x{origin.x + i * l0, dim == 3 ? origin.y + j * l0 : 0.0, origin.z + k * l0};
        p.append(id++, Kind::Fluid, -1, x, Vec3{});
      }
  p.numOwned = p.size();
  return p;
}

std::string dimName(const ::testing::TestParamInfo<int>& info) { return info.param == 2 ? "D2" : "D3"; }

std::size_t indexOf(int dim, const int n[3], int i, int j, int k) {
  return static_cast<std::size_t>((i * (dim == 3 ? n[1] : 1) + (dim == 3 ? j : 0)) * n[2] + k);
}

// ---- latticeConstants ---------------------------------------------------------------------

TEST(LatticeConstants, ThreeDimensionalValues) {
  // Reference values from an independent lattice sum (shells 1, sqrt2, sqrt3, 2 with 6, 12,
  // 8, 6 points); 1e-4 relative matches the 6 significant digits quoted.
  const MpsConstants c = latticeConstants(3, 1.0, kReRatio);
  EXPECT_EQ(c.dim, 3);
  EXPECT_EQ(c.N0, 32);
  EXPECT_NEAR(c.n0, 14.4186, 1e-4 * 14.4186);
  EXPECT_NEAR(c.lambda, 1.70174, 1e-4 * 1.70174);
  EXPECT_DOUBLE_EQ(c.re, 2.1);
  EXPECT_DOUBLE_EQ(c.l0, 1.0);
}

TEST(LatticeConstants, TwoDimensionalValues) {
  const MpsConstants c = latticeConstants(2, 1.0, kReRatio);
  EXPECT_EQ(c.dim, 2);
  EXPECT_EQ(c.N0, 12);
  EXPECT_NEAR(c.n0, 6.5397, 1e-4 * 6.5397);
  EXPECT_NEAR(c.lambda, 1.38835, 1e-4 * 1.38835);
}

TEST(LatticeConstants, ScalingWithSpacing) {
  // n0 and N0 are dimensionless (w depends on r / re only); lambda is a length squared.
  // Tolerance 1e-12: the only difference between the two sums is rounding of r = l0 sqrt(.).
  for (int dim : {2, 3}) {
    const MpsConstants a = latticeConstants(dim, 1.0, kReRatio);
    for (double l0 : {0.01, 0.005, 0.37}) {
      const MpsConstants b = latticeConstants(dim, l0, kReRatio);
      EXPECT_EQ(b.N0, a.N0) << "dim " << dim << " l0 " << l0;
      EXPECT_NEAR(b.n0, a.n0, 1e-12 * a.n0) << "dim " << dim << " l0 " << l0;
      EXPECT_NEAR(b.lambda, a.lambda * l0 * l0, 1e-12 * a.lambda * l0 * l0) << "dim " << dim << " l0 " << l0;
      EXPECT_NEAR(b.re, kReRatio * l0, 1e-15);
    }
  }
}

TEST(LatticeConstants, IndependentLatticeSum) {
  // A second, independently written lattice sum over a much larger range of offsets.
  for (int dim : {2, 3}) {
    const double l0 = 0.01, re = kReRatio * l0;
    double sw = 0, sr2w = 0;
    int count = 0;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j)
        for (int k = -5; k <= 5; ++k) {
          if (dim == 2 && j != 0) continue;
          const double r = l0 * std::sqrt(static_cast<double>(i * i + j * j + k * k));
          if (r <= 0 || r >= re) continue;
          sw += re / r - 1;
          sr2w += r * r * (re / r - 1);
          ++count;
        }
    const MpsConstants c = latticeConstants(dim, l0, kReRatio);
    EXPECT_EQ(c.N0, count);
    EXPECT_NEAR(c.n0, sw, 1e-12 * sw);
    EXPECT_NEAR(c.lambda, sr2w / sw, 1e-12 * sr2w / sw);
  }
}

// ---- operators on a perfect lattice -------------------------------------------------------

struct Block {
  int dim;
  int n[3];
  double l0;
  Particles p;
  NeighbourList nl;
  MpsConstants c;
  std::size_t centre;
};

Block makeBlock(int dim) {
  Block b;
  b.dim = dim;
  b.n[0] = dim == 3 ? 9 : 15;
  b.n[1] = dim == 3 ? 9 : 1;
  b.n[2] = dim == 3 ? 9 : 15;
  b.l0 = 0.01;
  // An offset origin so that positions are not symmetric about 0 (P = |x|^2 then has a
  // non-zero gradient at the test particle).
  b.p = latticeBlock(dim, b.n, b.l0, Vec3{0.123, dim == 3 ? -0.071 : 0.0, 0.047});
  b.c = latticeConstants(dim, b.l0, kReRatio);
  // Neighbour list with a skin, as the Domain builds it: the operators must filter r < re.
  b.nl.build(b.p, b.c.re + 0.3 * b.l0, dim);
  const int m0 = b.n[0] / 2, m1 = dim == 3 ? b.n[1] / 2 : 0, m2 = b.n[2] / 2;
  b.centre = indexOf(dim, b.n, m0, m1, m2);
  return b;
}

/// The bottom two layers dummy, the third wall, the rest fluid: a floor as the lattice builds it.
void makeFloor(Block& b) {
  const int d = b.dim;
  const int ny = d == 3 ? b.n[1] : 1;
  for (int i = 0; i < b.n[0]; ++i)
    for (int j = 0; j < ny; ++j) {
      b.p.kind[indexOf(d, b.n, i, j, 0)] = Kind::Dummy;
      b.p.kind[indexOf(d, b.n, i, j, 1)] = Kind::Dummy;
      b.p.kind[indexOf(d, b.n, i, j, 2)] = Kind::Wall;
    }
}

class PerfectLattice : public ::testing::TestWithParam<int> {};

TEST_P(PerfectLattice, NumberDensityOfInteriorParticle) {
  Block b = makeBlock(GetParam());
  std::vector<std::int32_t> count;
  numberDensity(b.p, b.nl, b.c, count);
  ASSERT_EQ(count.size(), b.p.numOwned);
  EXPECT_EQ(count[b.centre], b.c.N0);
  // Same terms as latticeConstants, summed in another order: rounding only.
  EXPECT_NEAR(b.p.numberDensity[b.centre], b.c.n0, 1e-12 * b.c.n0);
  // A corner particle has fewer neighbours (sanity: the block is finite).
  EXPECT_LT(count[0], b.c.N0);
  EXPECT_LT(b.p.numberDensity[0], b.c.n0);
}

TEST_P(PerfectLattice, Poly6NumberDensityMatchesItsLatticeSum) {
  // The poly6 kernel's lattice constant: an independent sum of (1 - r^2/re^2)^3 over the
  // same offsets, and the interior particle of the block reproduces it (rounding only).
  Block b = makeBlock(GetParam());
  b.c = latticeConstants(b.dim, b.l0, kReRatio, DensityKernel::Poly6);
  double sum = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k) {
        if ((b.dim == 2 && j != 0) || (i == 0 && j == 0 && k == 0)) continue;
        const double q = 1.0 - (i * i + j * j + k * k) / (kReRatio * kReRatio);
        if (q > 0) sum += q * q * q;
      }
  EXPECT_NEAR(b.c.densityN0, sum, 1e-12 * sum);
  EXPECT_NEAR(b.c.n0, latticeConstants(b.dim, b.l0, kReRatio).n0, 1e-15);  // operators unchanged
  std::vector<std::int32_t> count;
  numberDensity(b.p, b.nl, b.c, count);
  EXPECT_NEAR(b.p.numberDensity[b.centre], b.c.densityN0, 1e-12 * sum);
}

TEST(NumberDensityKernel, Poly6IsMuchLessBiasedByDisorder) {
  // Why the poly6 option exists: random displacements of 0.1 l0 raise the mean number
  // density of the singular kernel re/r - 1 by about 3 % (it is convex and unbounded at
  // r -> 0), so a disordered fluid must dilate to get back to n0. Poly6's rise is several
  // times smaller (measured: 2D, 0.1 l0: singular +3.1 %, poly6 +0.45 %). The bound asks for
  // at least a factor 3, well inside the measured factor 7 for this seed-independent mean.
  const int n[3] = {41, 1, 41};
  const double l0 = 0.01;
  std::mt19937 gen(42);
  std::normal_distribution<double> noise(0.0, 0.1 * l0);
  double rise[2];
  for (const DensityKernel k : {DensityKernel::Singular, DensityKernel::Poly6}) {
    Particles p = latticeBlock(2, n, l0, Vec3{});
    for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += Vec3{noise(gen), 0.0, noise(gen)};
    const MpsConstants c = latticeConstants(2, l0, kReRatio, k);
    NeighbourList nl;
    nl.build(p, c.re, 2);
    std::vector<std::int32_t> count;
    numberDensity(p, nl, c, count);
    double sum = 0;
    int m = 0;
    for (int i = 5; i < n[0] - 5; ++i)
      for (int kk = 5; kk < n[2] - 5; ++kk, ++m) sum += p.numberDensity[indexOf(2, n, i, 0, kk)];
    rise[k == DensityKernel::Poly6] = sum / m / c.densityN0 - 1.0;
  }
  EXPECT_GT(rise[0], 0.015);
  EXPECT_LT(rise[1], rise[0] / 3.0);
}

TEST_P(PerfectLattice, GradientOfLinearFieldIsExact) {
  // P = P0 + a.x. Stabilised gradient: (d/n0) sum (P_j - Phat_i) r w / r^2. Subtracting
  // Phat_i adds (P_i - Phat_i) sum r w / r^2, which vanishes on a symmetric shell, so the
  // gradient stays exactly a (verified here: measured error ~1e-14 relative). Tolerance 1e-10
  // relative to |a| covers rounding of the ~30-term sum.
  Block b = makeBlock(GetParam());
  const Vec3 a = b.dim == 3 ? Vec3{3.0e3, -2.0e3, 5.0e3} : Vec3{3.0e3, 0.0, -4.0e3};
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.pressure[i] = 1.0e4 + dot(a, b.p.position[i]);
  const Vec3 g = pressureGradient(b.p, b.nl, b.c, b.centre);
  const double tol = 1e-10 * norm(a);
  EXPECT_NEAR(g.x, a.x, tol);
  EXPECT_NEAR(g.y, a.y, tol);
  EXPECT_NEAR(g.z, a.z, tol);
  // The stabilisation is really active: the minimum neighbour pressure is below P_i.
  double pmin = b.p.pressure[b.centre];
  for (auto j : b.nl.of(b.centre))
    if (norm(b.p.position[j] - b.p.position[b.centre]) < b.c.re) pmin = std::min(pmin, b.p.pressure[j]);
  EXPECT_LT(pmin, b.p.pressure[b.centre] - 10.0);
}

TEST_P(PerfectLattice, GradientIncludesDummyNeighbours) {
  // Dummy particles are part of the gradient stencil (mps.hpp: they carry the pressure
  // extrapolated from the wall). With the linear field on the dummies too the stencil is
  // complete and the gradient exact; a wrong dummy pressure must show up.
  Block b = makeBlock(GetParam());
  const Vec3 a{1.0e3, 0.0, 2.0e3};
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.pressure[i] = dot(a, b.p.position[i]);
  const std::size_t below = b.centre - 1;  // the neighbour just below (k - 1), r = l0
  b.p.kind[below] = Kind::Dummy;
  const Vec3 g0 = pressureGradient(b.p, b.nl, b.c, b.centre);
  EXPECT_NEAR(norm(g0 - a), 0.0, 1e-10 * norm(a));
  // Zero pressure on that dummy: it becomes the minimum, Phat = 0 - ..., and its term
  // (d/n0) (0 - Phat) (-l0 e_z) 1.1 / l0^2 changes the gradient by hundreds of Pa/m.
  b.p.pressure[below] = b.p.pressure[b.centre] - 1.0e3;
  const Vec3 g1 = pressureGradient(b.p, b.nl, b.c, b.centre);
  EXPECT_GT(norm(g1 - a), 0.1 * norm(a));
}

TEST_P(PerfectLattice, DummyPressureExtrapolatedFromWalls) {
  // Dummy pressure = sum_w w_ij P_j / sum_w w_ij over Wall particles within re; no wall
  // within re gives 0. Fluid and wall pressures are untouched. Rounding tolerance.
  Block b = makeBlock(GetParam());
  const int d = b.dim;
  makeFloor(b);  // P = 1000 + 10 * index
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.pressure[i] = 1000.0 + 10.0 * static_cast<double>(i);
  const Particles before = b.p;
  extrapolateDummyPressure(b.p, b.nl, b.c);
  for (std::size_t i = 0; i < b.p.size(); ++i) {
    if (b.p.kind[i] != Kind::Dummy) {
      EXPECT_EQ(b.p.pressure[i], before.pressure[i]) << i;
      continue;
    }
    double sum = 0, wsum = 0;
    for (std::size_t j = 0; j < b.p.size(); ++j) {
      if (b.p.kind[j] != Kind::Wall) continue;
      const double w = weight(norm(b.p.position[j] - b.p.position[i]), b.c.re);
      sum += w * before.pressure[j];
      wsum += w;
    }
    const double want = wsum > 0 ? sum / wsum : 0.0;
    EXPECT_NEAR(b.p.pressure[i], want, 1e-12 * std::max(1.0, std::fabs(want))) << i;
  }
  // The bottom layer is 2 l0 below the wall layer: only the wall particle straight above
  // is within re (the diagonal ones are at sqrt5 l0 > 2.1 l0), so it copies its pressure.
  const std::size_t bottom = indexOf(d, b.n, b.n[0] / 2, d == 3 ? b.n[1] / 2 : 0, 0);
  EXPECT_EQ(b.p.pressure[bottom], before.pressure[bottom + 2]);
  // A dummy with no wall within re gets 0.
  Block e = makeBlock(GetParam());
  for (std::size_t i = 0; i < e.p.size(); ++i) e.p.pressure[i] = 5.0;
  e.p.kind[e.centre] = Kind::Dummy;
  extrapolateDummyPressure(e.p, e.nl, e.c);
  EXPECT_EQ(e.p.pressure[e.centre], 0.0);
}

TEST_P(PerfectLattice, HydrostaticDummyPressureIsTheLinearField) {
  // With rhoG (mps.wall_pressure: hydrostatic) each wall's pressure is carried to the dummy by
  // rhoG.(r_d - r_w): a field P = P0 + rhoG.r on the walls is continued exactly into the
  // dummies (it stays positive here), where the mean copies the walls' pressure.
  Block b = makeBlock(GetParam());
  makeFloor(b);
  const Vec3 rhoG{0, 0, -9810.0};  // z is vertical in 2D and 3D
  const double p0 = 1.0e4;
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.pressure[i] = p0 + dot(rhoG, b.p.position[i]);
  const Particles before = b.p;
  extrapolateDummyPressure(b.p, b.nl, b.c, rhoG);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < b.p.size(); ++i) {
    if (b.p.kind[i] != Kind::Dummy) {
      EXPECT_EQ(b.p.pressure[i], before.pressure[i]) << i;
      continue;
    }
    bool wallWithinRe = false;
    for (std::size_t j = 0; j < b.p.size(); ++j)
      wallWithinRe = wallWithinRe || (b.p.kind[j] == Kind::Wall && norm(b.p.position[j] - b.p.position[i]) < b.c.re);
    if (!wallWithinRe) continue;
    EXPECT_NEAR(b.p.pressure[i], before.pressure[i], 1e-9 * p0) << i;
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}

TEST_P(PerfectLattice, LaplacianOfQuadraticFromPpeRow) {
  // <lap P>_i = sum_j a_ij (P_j - P_i) with a_ij = -values (ppeRow's off-diagonals) and
  // sum_j a_ij = diagonal when compressibility = 0. For P = |x|^2:
  //   (2d / (lambda n0)) sum_j (|r_ij|^2 + 2 x_i.r_ij) w_ij = 2d
  // exactly on a perfect lattice (the x_i.r_ij term cancels by symmetry, and lambda n0 is by
  // definition sum |r|^2 w). So the MPS Laplacian has no discretisation error here; it does
  // on irregular clouds. Measured error ~1e-13; asserted 1e-9 relative (cancellation of terms
  // ~|x|^2/l0^2 ~ 1e3 times the result).
  Block b = makeBlock(GetParam());
  const int d = b.dim;
  for (std::size_t i = 0; i < b.p.size(); ++i) {
    b.p.pressure[i] = norm2(b.p.position[i]);
    b.p.ppeRow[i] = static_cast<std::int64_t>(i);
  }
  std::vector<std::int32_t> count;
  numberDensity(b.p, b.nl, b.c, count);
  PpeParameters pp;
  pp.compressibility = 0.0;
  PpeRow row;
  ppeRow(b.p, b.nl, b.c, pp, b.centre, row);
  ASSERT_EQ(row.columns.size(), static_cast<std::size_t>(b.c.N0));
  double lap = 0, sumA = 0;
  for (std::size_t m = 0; m < row.columns.size(); ++m) {
    const double aij = -row.values[m];
    EXPECT_GT(aij, 0.0);
    sumA += aij;
    lap += aij * (b.p.pressure[static_cast<std::size_t>(row.columns[m])] - b.p.pressure[b.centre]);
  }
  EXPECT_NEAR(row.diagonal, sumA, 1e-12 * sumA);
  EXPECT_NEAR(lap, 2.0 * d, 1e-9 * 2 * d);

  // The same operator written directly with weight().
  double direct = 0;
  for (auto j : b.nl.of(b.centre)) {
    const double r = norm(b.p.position[j] - b.p.position[b.centre]);
    direct += (b.p.pressure[j] - b.p.pressure[b.centre]) * weight(r, b.c.re);
  }
  direct *= 2.0 * d / (b.c.lambda * b.c.n0);
  EXPECT_NEAR(direct, 2.0 * d, 1e-9 * 2 * d);

  // With compressibility the diagonal gains exactly rho alpha / dt^2.
  PpeParameters pc;
  pc.compressibility = 1e-9;
  pc.dt = 1e-3;
  pc.density = 1000;
  PpeRow row2;
  ppeRow(b.p, b.nl, b.c, pc, b.centre, row2);
  EXPECT_NEAR(row2.diagonal - row.diagonal, 1000 * 1e-9 / 1e-6, 1e-9 * row.diagonal);
}

TEST_P(PerfectLattice, DivergenceOfLinearVelocity) {
  // u = x (plus a constant): (d/n0) sum (r.r) w / r^2 = (d/n0) n0 = d. Rounding tolerance.
  Block b = makeBlock(GetParam());
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.velocity[i] = b.p.position[i] + Vec3{0.5, -0.25, 1.0};
  EXPECT_NEAR(velocityDivergence(b.p, b.nl, b.c, b.centre), static_cast<double>(b.dim), 1e-11 * b.dim);
  // A solenoidal field u = (z, 0, -x) (2D and 3D): zero divergence, also exactly.
  for (std::size_t i = 0; i < b.p.size(); ++i)
    b.p.velocity[i] = Vec3{b.p.position[i].z, 0.0, -b.p.position[i].x};
  EXPECT_NEAR(velocityDivergence(b.p, b.nl, b.c, b.centre), 0.0, 1e-11);
}

TEST_P(PerfectLattice, PpeSourceOfLatticeAtRest) {
  // At rest on a perfect lattice the interior source vanishes (div u = 0, n = n0); with a
  // compression n = 1.01 n0 the source is -gamma rho / dt^2 * 0.01, rhs = +that.
  Block b = makeBlock(GetParam());
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.ppeRow[i] = static_cast<std::int64_t>(i);
  std::vector<std::int32_t> count;
  numberDensity(b.p, b.nl, b.c, count);
  PpeParameters pp;
  PpeRow row;
  ppeRow(b.p, b.nl, b.c, pp, b.centre, row);
  EXPECT_NEAR(row.rhs, 0.0, 1e-12 * pp.gamma * pp.density / (pp.dt * pp.dt));
  b.p.numberDensity[b.centre] = 1.01 * b.c.n0;
  ppeRow(b.p, b.nl, b.c, pp, b.centre, row);
  const double expected = pp.gamma * pp.density / (pp.dt * pp.dt) * 0.01;
  EXPECT_NEAR(row.rhs, expected, 1e-9 * expected);
}

TEST_P(PerfectLattice, PndRelaxationTimeMakesThePndSourceIndependentOfTheStep) {
  // mps.pnd_relaxation_time tau: gamma = (dt / tau)^2, so that the PND part of the source of a
  // compressed particle at rest is rho / tau^2 * (n - n0) / n0 at every step; gamma <= 1.
  Block b = makeBlock(GetParam());
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.ppeRow[i] = static_cast<std::int64_t>(i);
  std::vector<std::int32_t> count;
  numberDensity(b.p, b.nl, b.c, count);
  b.p.numberDensity[b.centre] = 1.01 * b.c.n0;
  PpeParameters pp;
  pp.gamma = 0.3;  // ignored once tau is set
  pp.pndRelaxationTime = 3e-3;
  const double expected = pp.density / (3e-3 * 3e-3) * 0.01;
  for (const double dt : {5e-4, 1e-3, 2e-3}) {
    pp.dt = dt;
    EXPECT_NEAR(pndWeight(pp), (dt / 3e-3) * (dt / 3e-3), 1e-15);
    PpeRow row;
    ppeRow(b.p, b.nl, b.c, pp, b.centre, row);
    EXPECT_NEAR(row.rhs, expected, 1e-9 * expected) << "dt " << dt;
  }
  pp.dt = 4e-3;
  EXPECT_EQ(pndWeight(pp), 1.0);
  pp.pndRelaxationTime = 0;
  EXPECT_EQ(pndWeight(pp), 0.3);
}

INSTANTIATE_TEST_SUITE_P(Dim, PerfectLattice, ::testing::Values(2, 3),
                         dimName);

// ---- free surface ---------------------------------------------------------------------------

class FreeSurface : public ::testing::TestWithParam<int> {};

/// Number density and surface flags of a block, the way a step computes them; the counts.
std::vector<std::int32_t> markSurface(Block& b) {
  std::vector<std::int32_t> count;
  numberDensity(b.p, b.nl, b.c, count);
  markFreeSurface(b.p, count, b.c, 0.8);
  return count;
}

TEST_P(FreeSurface, TopLayerIsSurfaceSecondLayerIsNot) {
  // Counts for an interior column: 3D top layer 22 (of 32) < 25.6, second layer 31;
  // 2D top 8 (of 12) < 9.6, second 11.
  Block b = makeBlock(GetParam());
  const int d = b.dim;
  const std::vector<std::int32_t> count = markSurface(b);
  const int top = b.n[2] - 1;
  const int ny = d == 3 ? b.n[1] : 1;
  const int m0 = b.n[0] / 2, m1 = d == 3 ? b.n[1] / 2 : 0;
  EXPECT_EQ(count[indexOf(d, b.n, m0, m1, top)], d == 3 ? 22 : 8);
  EXPECT_EQ(count[indexOf(d, b.n, m0, m1, top - 1)], d == 3 ? 31 : 11);
  for (int i = 0; i < b.n[0]; ++i)
    for (int j = 0; j < ny; ++j) {
      EXPECT_EQ(b.p.surface[indexOf(d, b.n, i, j, top)], 1) << i << "," << j;
      const bool interior = i >= 2 && i <= b.n[0] - 3 && (d == 2 || (j >= 2 && j <= ny - 3));
      if (interior) {
        EXPECT_EQ(b.p.surface[indexOf(d, b.n, i, j, top - 1)], 0) << i << "," << j;
        EXPECT_EQ(b.p.surface[indexOf(d, b.n, i, j, top - 2)], 0) << i << "," << j;
      }
    }
  EXPECT_EQ(b.p.surface[b.centre], 0);
}

TEST_P(FreeSurface, DummyParticlesAreNeverSurface) {
  Block b = makeBlock(GetParam());
  const int d = b.dim;
  const int ny = d == 3 ? b.n[1] : 1;
  // The whole top layer and the whole first column become dummy: they have few neighbours,
  // but carry no pressure, so they must not be marked.
  for (int i = 0; i < b.n[0]; ++i)
    for (int j = 0; j < ny; ++j) b.p.kind[indexOf(d, b.n, i, j, b.n[2] - 1)] = Kind::Dummy;
  for (int k = 0; k < b.n[2]; ++k) b.p.kind[indexOf(d, b.n, 0, 0, k)] = Kind::Dummy;
  std::vector<std::int32_t> count;
  numberDensity(b.p, b.nl, b.c, count);
  markFreeSurface(b.p, count, b.c, 0.8);
  std::size_t dummies = 0;
  for (std::size_t i = 0; i < b.p.numOwned; ++i)
    if (b.p.kind[i] == Kind::Dummy) {
      ++dummies;
      EXPECT_EQ(b.p.surface[i], 0) << "dummy " << i << " count " << count[i];
    }
  EXPECT_GT(dummies, 10u);
  // Wall particles (they have a pressure) are marked like fluid ones.
  Block w = makeBlock(GetParam());
  for (auto& k : w.p.kind) k = Kind::Wall;
  numberDensity(w.p, w.nl, w.c, count);
  markFreeSurface(w.p, count, w.c, 0.8);
  EXPECT_EQ(w.p.surface[indexOf(d, w.n, w.n[0] / 2, d == 3 ? w.n[1] / 2 : 0, w.n[2] - 1)], 1);
}

TEST_P(FreeSurface, ExtrapolatedSurfaceRowPutsZeroPressureHalfASpacingOut) {
  // mps.surface_pressure: extrapolated. On the top layer of a lattice the row
  //   sum_j a_ij (P_i - P_j) + kappa_i P_i = 0
  // holds for the hydrostatic field P = rho g (H - z) with H half a spacing above the top
  // layer (there sum_j w r_ij points straight down), and for any linear field it means
  // P_i = -(l0/2) n.G. It has no source, and it is diagonally dominant. Rounding tolerance:
  // sums of ~30 terms of size rho g l0 lapCoef.
  Block b = makeBlock(GetParam());
  const int d = b.dim;
  markSurface(b);
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.ppeRow[i] = static_cast<std::int64_t>(i);
  const double top = b.p.position[indexOf(d, b.n, 0, 0, b.n[2] - 1)].z;
  const double rhoG = 1000 * 9.81;
  const std::size_t i = indexOf(d, b.n, b.n[0] / 2, d == 3 ? b.n[1] / 2 : 0, b.n[2] - 1);
  ASSERT_EQ(b.p.surface[i], 1);
  PpeParameters pp;
  pp.compressibility = 0.0;
  pp.extrapolatedSurface = true;
  pp.gamma = 0.5;  // a source would show
  b.p.numberDensity[i] *= 0.7;
  auto residual = [&](auto field) {
    PpeRow row;
    ppeRow(b.p, b.nl, b.c, pp, i, row);
    EXPECT_EQ(row.rhs, 0.0);
    double offDiagonal = 0;
    double r = row.diagonal * field(b.p.position[i]);
    for (std::size_t m = 0; m < row.columns.size(); ++m) {
      r += row.values[m] * field(b.p.position[static_cast<std::size_t>(row.columns[m])]);
      offDiagonal += std::fabs(row.values[m]);
    }
    EXPECT_GT(row.diagonal, 1.2 * offDiagonal);  // kappa: a one-sided first moment, not small
    return r / row.diagonal;
  };
  const double hydrostatic = residual([&](const Vec3& x) { return rhoG * (top + 0.5 * b.l0 - x.z); });
  EXPECT_NEAR(hydrostatic, 0.0, 1e-9 * rhoG * b.l0);
  // Zero at the particle (the default condition's field) does not satisfy it: the row
  // really moves the zero level. The residual is -(rho g l0/2) kappa/diagonal; kappa is about
  // half the diagonal (measured -0.25 rho g l0 in 2D, -0.22 in 3D).
  const double atParticles = residual([&](const Vec3& x) { return rhoG * (top - x.z); });
  EXPECT_LT(atParticles, -0.2 * rhoG * b.l0);
  // An interior row is unchanged by the option.
  PpeRow interior, plain;
  ppeRow(b.p, b.nl, b.c, pp, b.centre, interior);
  pp.extrapolatedSurface = false;
  ppeRow(b.p, b.nl, b.c, pp, b.centre, plain);
  EXPECT_EQ(interior.diagonal, plain.diagonal);
  EXPECT_EQ(interior.rhs, plain.rhs);
}

TEST_P(FreeSurface, ExtrapolatedSurfaceDropsThePndSourceNextToTheSurface) {
  // The second layer from the top is a row with a surface neighbour; its kernel reaches past
  // the water, so its number density is low by truncation (a little on the lattice, more on a
  // rough surface: set to 0.95 n0 here). With the
  // extrapolated condition its source is the divergence alone; by default (the paper's MPS)
  // it keeps the PND term. Rows deeper down keep it under both conditions.
  Block b = makeBlock(GetParam());
  const int d = b.dim;
  markSurface(b);
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.ppeRow[i] = static_cast<std::int64_t>(i);
  std::mt19937_64 rng(77 + d);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (auto& v : b.p.velocity) v = Vec3{u(rng), d == 3 ? u(rng) : 0.0, u(rng)};
  const std::size_t second = indexOf(d, b.n, b.n[0] / 2, d == 3 ? b.n[1] / 2 : 0, b.n[2] - 2);
  ASSERT_EQ(b.p.surface[second], 0);
  b.p.numberDensity[second] = 0.95 * b.c.densityN0;
  PpeParameters pp;
  pp.gamma = 0.05;
  auto rhs = [&](std::size_t i, bool extrapolated) {
    pp.extrapolatedSurface = extrapolated;
    PpeRow row;
    ppeRow(b.p, b.nl, b.c, pp, i, row);
    return row.rhs;
  };
  const double divergenceOnly = -pp.density / pp.dt * velocityDivergence(b.p, b.nl, b.c, second);
  EXPECT_NEAR(rhs(second, true), divergenceOnly, 1e-12 * std::fabs(divergenceOnly));
  // the default keeps the PND term, which here is not small against the divergence term
  EXPECT_GT(std::fabs(rhs(second, false) - divergenceOnly), 0.1 * std::fabs(divergenceOnly));
  EXPECT_EQ(rhs(b.centre, true), rhs(b.centre, false));
}

INSTANTIATE_TEST_SUITE_P(Dim, FreeSurface, ::testing::Values(2, 3),
                         dimName);

// ---- PPE row symmetry -----------------------------------------------------------------------

class PpeSymmetry : public ::testing::TestWithParam<int> {};

TEST_P(PpeSymmetry, CoefficientsSymmetricAndDiagonallyDominant) {
  const int d = GetParam();
  const int n[3] = {7, d == 3 ? 6 : 1, 8};
  const double l0 = 0.01;
  Particles p = latticeBlock(d, n, l0, Vec3{0, 0, 0});
  std::mt19937_64 rng(12345 + d);
  std::uniform_real_distribution<double> u(-0.2 * l0, 0.2 * l0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] += Vec3{u(rng), d == 3 ? u(rng) : 0.0, u(rng)};
    p.velocity[i] = Vec3{u(rng) * 100, d == 3 ? u(rng) * 100 : 0.0, u(rng) * 100};
  }
  // Bottom layer dummy, one column of walls: a mix of kinds like a real tank.
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j) p.kind[indexOf(d, n, i, j, 0)] = Kind::Dummy;
  for (int k = 1; k < n[2]; ++k) p.kind[indexOf(d, n, 0, 0, k)] = Kind::Wall;
  const MpsConstants c = latticeConstants(d, l0, kReRatio);
  NeighbourList nl;
  nl.build(p, c.re + 0.3 * l0, d);
  std::vector<std::int32_t> count;
  numberDensity(p, nl, c, count);
  markFreeSurface(p, count, c, 0.8);
  std::size_t rows = 0, surface = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool isRow = hasPressure(p.kind[i]) && !p.surface[i];
    p.ppeRow[i] = isRow ? static_cast<std::int64_t>(i) : -1;
    rows += isRow;
    surface += p.surface[i];
  }
  ASSERT_GT(rows, 20u);
  ASSERT_GT(surface, 5u);

  PpeParameters pp;
  std::map<std::pair<std::int64_t, std::int64_t>, double> offdiag;
  std::map<std::int64_t, double> diag;
  PpeRow row;
  std::size_t strictlyDominant = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.ppeRow[i] < 0) continue;
    ppeRow(p, nl, c, pp, i, row);
    ASSERT_EQ(row.columns.size(), row.values.size());
    double offSum = 0;
    for (std::size_t m = 0; m < row.columns.size(); ++m) {
      EXPECT_NE(row.columns[m], p.ppeRow[i]) << "diagonal entry among the columns";
      EXPECT_LT(row.values[m], 0.0);
      const auto key = std::make_pair(p.ppeRow[i], row.columns[m]);
      EXPECT_EQ(offdiag.count(key), 0u) << "duplicate column";
      offdiag[key] = row.values[m];
      offSum += std::fabs(row.values[m]);
    }
    diag[p.ppeRow[i]] = row.diagonal;
    EXPECT_GE(row.diagonal, offSum) << "row " << i;
    // The compressibility term alone makes every row strictly dominant.
    const double alphaTerm = pp.density * pp.compressibility / (pp.dt * pp.dt);
    EXPECT_GE(row.diagonal - offSum, alphaTerm * (1 - 1e-9)) << "row " << i;
    if (row.diagonal - offSum > 2 * alphaTerm) ++strictlyDominant;  // has surface neighbours
  }
  EXPECT_GT(strictlyDominant, 0u);
  for (const auto& [key, v] : offdiag) {
    const auto it = offdiag.find({key.second, key.first});
    ASSERT_NE(it, offdiag.end()) << "a(" << key.first << "," << key.second << ") has no transpose";
    EXPECT_EQ(it->second, v) << "a(" << key.first << "," << key.second << ")";  // bitwise
  }
}

INSTANTIATE_TEST_SUITE_P(Dim, PpeSymmetry, ::testing::Values(2, 3),
                         dimName);

// ---- collisions -----------------------------------------------------------------------------

Particles pair(Kind kj, const Vec3& xj, const Vec3& vi, const Vec3& vj) {
  Particles p;
  p.append(0, Kind::Fluid, -1, Vec3{0.1, 0.2, 0.3}, vi);
  p.append(1, kj, -1, Vec3{0.1, 0.2, 0.3} + xj, vj);
  p.numOwned = 2;
  return p;
}

TEST(Collide, ApproachingFluidPairSeparatesAndConservesMomentum) {
  const double l0 = 0.01, e = 0.2, dt = 1e-3;
  // Oblique: the pair axis is (3, 0, 4)/5, tangential velocity components must survive.
  const Vec3 axis{0.6, 0.0, 0.8};
  const Vec3 vi{1.0, 0.5, 0.3}, vj{-0.8, 0.1, -1.2};
  Particles p = pair(Kind::Fluid, axis * (0.4 * l0), vi, vj);
  const Vec3 x0 = p.position[0], x1 = p.position[1];
  NeighbourList nl;
  nl.build(p, 2.1 * l0, 3);
  const double relBefore = dot(vj - vi, axis);
  ASSERT_LT(relBefore, 0);
  EXPECT_EQ(collide(p, nl, 0.5 * l0, 0.5 * l0, e, dt), 2u);  // counted from both sides
  const Vec3 wi = p.velocity[0], wj = p.velocity[1];
  const double relAfter = dot(wj - wi, axis);
  EXPECT_GE(relAfter, 0.0);
  // Restitution: normal relative velocity reversed and scaled by e (1e-12: rounding).
  EXPECT_NEAR(relAfter, -e * relBefore, 1e-12);
  const Vec3 mom = (vi + vj) - (wi + wj);
  EXPECT_NEAR(norm(mom), 0.0, 1e-14);
  // Tangential components unchanged.
  const Vec3 ti = vi - axis * dot(vi, axis), tj = vj - axis * dot(vj, axis);
  EXPECT_NEAR(norm(ti - (wi - axis * dot(wi, axis))), 0.0, 1e-14);
  EXPECT_NEAR(norm(tj - (wj - axis * dot(wj, axis))), 0.0, 1e-14);
  // Positions move by the velocity change times dt.
  EXPECT_NEAR(norm(p.position[0] - (x0 + (wi - vi) * dt)), 0.0, 1e-15);
  EXPECT_NEAR(norm(p.position[1] - (x1 + (wj - vj) * dt)), 0.0, 1e-15);
}

TEST(Collide, RecedingOrDistantPairsUntouched) {
  const double l0 = 0.01;
  // Receding (close, moving apart).
  Particles p = pair(Kind::Fluid, Vec3{0.3 * l0, 0, 0}, Vec3{-1, 0.2, 0}, Vec3{1, 0, 0});
  const Particles before = p;
  NeighbourList nl;
  nl.build(p, 2.1 * l0, 3);
  EXPECT_EQ(collide(p, nl, 0.5 * l0, 0.5 * l0, 0.2, 1e-3), 0u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(p.velocity[i].x, before.velocity[i].x);
    EXPECT_EQ(p.velocity[i].y, before.velocity[i].y);
    EXPECT_EQ(p.position[i].x, before.position[i].x);
  }
  // Approaching but farther than the collision distance.
  Particles q = pair(Kind::Fluid, Vec3{0.6 * l0, 0, 0}, Vec3{1, 0, 0}, Vec3{-1, 0, 0});
  nl.build(q, 2.1 * l0, 3);
  EXPECT_EQ(collide(q, nl, 0.5 * l0, 0.5 * l0, 0.2, 1e-3), 0u);
  EXPECT_EQ(q.velocity[0].x, 1.0);
  EXPECT_EQ(q.velocity[1].x, -1.0);
}

TEST(Collide, WallActsAsInfiniteMass) {
  const double l0 = 0.01, e = 0.2;
  Particles p = pair(Kind::Wall, Vec3{0.4 * l0, 0, 0}, Vec3{1, 0, 0.7}, Vec3{0, 0, 0});
  NeighbourList nl;
  nl.build(p, 2.1 * l0, 3);
  EXPECT_EQ(collide(p, nl, 0.5 * l0, 0.5 * l0, e, 1e-3), 1u);
  EXPECT_NEAR(p.velocity[0].x, -e * 1.0, 1e-12);
  EXPECT_NEAR(p.velocity[0].z, 0.7, 1e-15);
  EXPECT_EQ(p.velocity[1].x, 0.0);  // the wall does not move
}

// ---- pressure interaction force (paper eq. 15) ---------------------------------------------

class InteractionForce : public ::testing::TestWithParam<int> {};

// Body half-space z < 0 (Rigid, group 0) under fluid z > 0 on an nx x ny x 8 lattice, uniform
// P everywhere; the fluid's layers `squeeze` l0 apart from squeeze l0 / 2 above the face.
// `column`: the body particles under the middle of the face, deepest first.
Particles halfSpaceBody(int d, int nx, double l0, double P, double squeeze, std::vector<std::size_t>& column) {
  const int ny = d == 3 ? nx : 1, nz = 8;  // z layers k = -4..3
  Particles p;
  std::int64_t id = 0;
  column.clear();
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = -nz / 2; k < nz / 2; ++k) {
        const bool body = k < 0;
        const double z = body ? (k + 0.5) * l0 : (k + 0.5) * l0 * squeeze;
        const std::size_t at = p.append(id++, body ? Kind::Rigid : Kind::Fluid, body ? 0 : -1,
                                        Vec3{(i + 0.5) * l0, d == 3 ? (j + 0.5) * l0 : 0.0, z}, Vec3{});
        p.pressure[at] = P;
        if (body && i == nx / 2 && (d == 2 || j == ny / 2)) column.push_back(at);
      }
  p.numOwned = p.size();
  return p;
}

TEST_P(InteractionForce, UniformPressureOnFlatFaceGivesP) {
  // Body half-space z < 0 (Rigid, group 0) under fluid z > 0, uniform P everywhere. For one
  // column of body particles, sum_i F_i = -V d/(Cn n0) 2P sum_{s_z > 0} s_z (s_z l0) w / r^2
  // (an offset s with s_z > 0 crosses the face from s_z body particles of the column)
  // = -V d/(Cn n0) 2P (n0 / (2 d l0)) = -P l0^(d-1) / Cn: pressure P on the face area.
  // Exact on the lattice; 1e-10 relative is rounding.
  const int d = GetParam();
  const double l0 = 0.01, P = 1234.5;
  std::vector<std::size_t> column;
  Particles p = halfSpaceBody(d, 7, l0, P, 1.0, column);
  ASSERT_EQ(column.size(), 4u);
  const MpsConstants c = latticeConstants(d, l0, kReRatio);
  NeighbourList nl;
  nl.build(p, c.re + 0.3 * l0, d);
  const double area = d == 3 ? l0 * l0 : l0;
  for (double cn : {1.0, 0.8}) {
    Vec3 F;
    for (std::size_t i : column) F += pressureInteractionForce(p, nl, c, i, cn);
    EXPECT_NEAR(F.z / area, -P / cn, 1e-10 * P) << "Cn " << cn;
    EXPECT_NEAR(F.x / area, 0.0, 1e-10 * P) << "Cn " << cn;
    EXPECT_NEAR(F.y / area, 0.0, 1e-10 * P) << "Cn " << cn;
  }
  // The deepest particle of the column (3.5 l0 below the face) feels nothing.
  const Vec3 deep = pressureInteractionForce(p, nl, c, column.front(), 1.0);
  EXPECT_EQ(norm(deep), 0.0);
  // A second body (group 1) is "other phase": retagging the fluid as body 1 leaves F as is;
  // retagging it as body 0 makes every pair internal, F = 0.
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid) { p.kind[i] = Kind::Rigid; p.group[i] = 1; }
  Vec3 F1;
  for (std::size_t i : column) F1 += pressureInteractionForce(p, nl, c, i, 1.0);
  EXPECT_NEAR(F1.z / area, -P, 1e-10 * P);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.group[i] == 1) p.group[i] = 0;
  Vec3 F0;
  for (std::size_t i : column) F0 += pressureInteractionForce(p, nl, c, i, 1.0);
  EXPECT_EQ(norm(F0), 0.0);
}

TEST_P(InteractionForce, FaceCorrectionReadsThePressureNotTheFluidsSpacing) {
  // The same half-space body under uniform P, the fluid compressed along z by 3 % (its layers
  // 0.97 l0 apart from 0.97 l0 / 2 above the face), as a long time step leaves it next to a
  // body. The pair sum counts the closer neighbours and reads more than P (+4.7 % in 2D,
  // +4.0 % in 3D here); divided by the face's density (mps.body_face_correction) it reads P on
  // the face area to within the share of the column's second row, whose few far neighbours are
  // left uncorrected (+0.26 % in 2D, +0.17 % in 3D; asserted to 0.5 %). On the lattice both
  // read P exactly.
  const int d = GetParam();
  const double l0 = 0.01, P = 1234.5;
  for (const double squeeze : {1.0, 0.97}) {
    std::vector<std::size_t> column;
    Particles p = halfSpaceBody(d, 9, l0, P, squeeze, column);
    const MpsConstants c = latticeConstants(d, l0, kReRatio);
    NeighbourList nl;
    nl.build(p, c.re + 0.3 * l0, d);
    const double area = d == 3 ? l0 * l0 : l0;
    Vec3 pairs, corrected;
    for (std::size_t i : column) {
      pairs += pressureInteractionForce(p, nl, c, i, 1.0);
      corrected += pressureInteractionForce(p, nl, c, i, 1.0, {}, true);
    }
    EXPECT_NEAR(corrected.x / area, 0.0, 1e-10 * P);
    EXPECT_NEAR(corrected.y / area, 0.0, 1e-10 * P);
    if (squeeze == 1.0) {
      EXPECT_NEAR(pairs.z / area, -P, 1e-10 * P);
      EXPECT_NEAR(corrected.z / area, -P, 1e-10 * P);
    } else {
      EXPECT_LT(pairs.z / area, -1.035 * P) << "the pair sum reads the compression";
      EXPECT_NEAR(corrected.z / area, -P, 5e-3 * P);
    }
  }
}

TEST_P(InteractionForce, FaceCorrectionIsOneOnTheLattice) {
  // A body of irregular outline (a staircase) in fluid on the lattice under a hydrostatic
  // pressure: every face particle, flat, convex or concave corner, holds its lattice share, so
  // the corrected load equals eq. 15's particle by particle, to rounding. With the fluid
  // disordered (each coordinate moved by up to 0.15 l0) the two differ.
  const int d = GetParam();
  const double l0 = 0.01;
  const int n = 12, ny = d == 3 ? 8 : 1;
  for (const double amplitude : {0.0, 0.3 * l0}) {
    Particles p;
    std::int64_t id = 0;
    std::uint64_t state = 12345;
    auto jitter = [&] {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5) * amplitude;
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < n; ++k) {
          const bool body = i >= 3 && i < 9 && k >= 3 && k < 3 + (i - 1) && (d == 2 || (j >= 2 && j < 6));
          Vec3 x{(i + 0.5) * l0, d == 3 ? (j + 0.5) * l0 : 0.0, (k + 0.5) * l0};
          if (!body) x += Vec3{jitter(), d == 3 ? jitter() : 0.0, jitter()};
          const std::size_t at = p.append(id++, body ? Kind::Rigid : Kind::Fluid, body ? 0 : -1, x, Vec3{});
          p.pressure[at] = 1000.0 * 9.81 * (n * l0 - x.z);
        }
    p.numOwned = p.size();
    const MpsConstants c = latticeConstants(d, l0, kReRatio);
    NeighbourList nl;
    nl.build(p, c.re + 0.3 * l0, d);
    double largest = 0, apart = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::Rigid) continue;
      const Vec3 pairs = pressureInteractionForce(p, nl, c, i, 1.0);
      const Vec3 corrected = pressureInteractionForce(p, nl, c, i, 1.0, {}, true);
      largest = std::max(largest, norm(pairs));
      apart = std::max(apart, norm(corrected - pairs));
    }
    ASSERT_GT(largest, 0.0);
    if (amplitude == 0.0) EXPECT_LT(apart, 1e-12 * largest);
    else EXPECT_GT(apart, 1e-3 * largest);
  }
}

INSTANTIATE_TEST_SUITE_P(Dim, InteractionForce, ::testing::Values(2, 3),
                         dimName);

}  // namespace

// ---- particle shifting ----------------------------------------------------------------------

namespace {
// An 11 x 11 square lattice (2D, x-z plane), every particle moving at 1 m/s along x.
Particles movingSquare(double l0, int n[3]) {
  n[0] = 11; n[1] = 1; n[2] = 11;
  Particles p = latticeBlock(2, n, l0, Vec3{0, 0, 0});
  for (auto& v : p.velocity) v = Vec3{1.0, 0, 0};
  return p;
}
}  // namespace

TEST(ParticleShifting, DisplacedParticleMovesBackAndUndisturbedLatticeStays) {
  const double l0 = 0.01, dt = 1e-3;
  int n[3];
  Particles p = movingSquare(l0, n);
  const std::size_t centre = indexOf(2, n, 5, 0, 5), far = indexOf(2, n, 2, 0, 5);
  const Vec3 displacement{0.1 * l0, 0, 0.05 * l0};
  p.position[centre] += displacement;
  const Particles before = p;
  NeighbourList nl;
  nl.build(p, kReRatio * l0, 2);
  const MpsConstants c = latticeConstants(2, l0, kReRatio);
  const double largest = shiftParticles(p, nl, c, 2.0, dt, 0.1 * l0);
  const Vec3 dr = p.position[centre] - before.position[centre];
  // Back towards its lattice site, by less than the displacement (no overshoot).
  EXPECT_LT(dot(dr, displacement), -0.01 * norm2(displacement));
  EXPECT_LT(norm(dr), norm(displacement));
  EXPECT_GT(largest, 0.0);
  // A particle with a full, symmetric stencil 3 l0 (> re) away does not move (rounding only).
  EXPECT_LT(norm(p.position[far] - before.position[far]), 1e-15);
}

TEST(ParticleShifting, NothingMovesAtRest) {
  const double l0 = 0.01;
  int n[3];
  Particles p = movingSquare(l0, n);
  for (auto& v : p.velocity) v = Vec3{};
  p.position[indexOf(2, n, 5, 0, 5)] += Vec3{0.2 * l0, 0, 0};
  const Particles before = p;
  NeighbourList nl;
  nl.build(p, kReRatio * l0, 2);
  EXPECT_EQ(shiftParticles(p, nl, latticeConstants(2, l0, kReRatio), 2.0, 1e-3, 0.1 * l0), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(norm(p.position[i] - before.position[i]), 0.0);
}

TEST(ParticleShifting, FreeSurfaceKeepsOnlyTangentialShift) {
  // The top row of a lattice sees neighbours only below: grad C points down, and an
  // unconstrained shift would lift the row off the water (checked first, so the test can
  // fail). Flagged as free surface, the top row and the row under it (a surface neighbour)
  // keep only the tangential part, which is zero on a flat lattice.
  const double l0 = 0.01, dt = 1e-3;
  int n[3];
  Particles p = movingSquare(l0, n);
  const std::size_t top = indexOf(2, n, 5, 0, 10), below = indexOf(2, n, 5, 0, 9);
  const MpsConstants c = latticeConstants(2, l0, kReRatio);
  NeighbourList nl;
  nl.build(p, kReRatio * l0, 2);
  Particles free = p;
  shiftParticles(free, nl, c, 2.0, dt, 0.1 * l0);
  EXPECT_GT(free.position[top].z - p.position[top].z, 1e-3 * l0);
  for (int i = 0; i < n[0]; ++i) p.surface[indexOf(2, n, i, 0, 10)] = 1;
  Particles kept = p;
  shiftParticles(kept, nl, c, 2.0, dt, 0.1 * l0);
  EXPECT_LT(norm(kept.position[top] - p.position[top]), 1e-15);
  EXPECT_LT(norm(kept.position[below] - p.position[below]), 1e-15);
}

TEST(ParticleShifting, ShiftIsCapped) {
  const double l0 = 0.01;
  int n[3];
  Particles p = movingSquare(l0, n);
  for (auto& v : p.velocity) v = Vec3{1000.0, 0, 0};
  const std::size_t centre = indexOf(2, n, 5, 0, 5);
  p.position[centre] += Vec3{0.2 * l0, 0, 0};
  const Particles before = p;
  NeighbourList nl;
  nl.build(p, kReRatio * l0, 2);
  const double largest = shiftParticles(p, nl, latticeConstants(2, l0, kReRatio), 2.0, 1e-3, 0.05 * l0);
  EXPECT_DOUBLE_EQ(largest, 0.05 * l0);
  EXPECT_NEAR(norm(p.position[centre] - before.position[centre]), 0.05 * l0, 1e-15);
}

// ---- first-order gradient correction --------------------------------------------------------

namespace {
Vec3 apply(const Eigen::Matrix3d& m, const Vec3& v) {
  const Eigen::Vector3d r = m * Eigen::Vector3d(v.x, v.y, v.z);
  return Vec3{r.x(), r.y(), r.z()};
}
// sum_j (phi_j - phi_i) r_ij w / r^2 for phi = a . x
Vec3 rawGradientSum(const Particles& p, const NeighbourList& nl, const MpsConstants& c, std::size_t i, const Vec3& a) {
  Vec3 s;
  for (const std::uint32_t j : nl.of(i)) {
    const Vec3 r = p.position[j] - p.position[i];
    const double r2 = norm2(r);
    if (r2 >= c.re * c.re || r2 <= 0) continue;
    s += r * (dot(a, r) * weight(std::sqrt(r2), c.re) / r2);
  }
  return s;
}
}  // namespace

class GradientCorrection : public ::testing::TestWithParam<int> {};

TEST_P(GradientCorrection, LinearFieldExactOnDisorderedLattice) {
  // 0.1 l0 random displacements: the plain MPS gradient of a linear field is off by several
  // per cent (checked, so the test can fail); the corrected one is exact to rounding (1e-9 of
  // |grad phi|: a 3x3 inverse of sums of ~30 terms).
  const int dim = GetParam();
  const double l0 = 0.01;
  const int n[3] = {9, dim == 3 ? 9 : 1, 9};
  Particles p = latticeBlock(dim, n, l0, Vec3{0, 0, 0});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1 * l0, 0.1 * l0);
  for (auto& x : p.position) x += Vec3{u(rng), dim == 3 ? u(rng) : 0.0, u(rng)};
  NeighbourList nl;
  nl.build(p, kReRatio * l0, dim);
  const MpsConstants c = latticeConstants(dim, l0, kReRatio);
  const Vec3 a{3.0, dim == 3 ? -2.0 : 0.0, 5.0};
  double worstPlain = 0, worstCorrected = 0;
  for (int i = 3; i <= 5; ++i)
    for (int j = (dim == 3 ? 3 : 0); j <= (dim == 3 ? 5 : 0); ++j)
      for (int k = 3; k <= 5; ++k) {
        const std::size_t q = indexOf(dim, n, i, j, k);
        const Vec3 sum = rawGradientSum(p, nl, c, q, a);
        const Eigen::Matrix3d m = gradientCorrection(p, nl, c, q);
        worstPlain = std::max(worstPlain, norm(sum * (c.dim / c.n0) - a) / norm(a));
        worstCorrected = std::max(worstCorrected, norm(apply(m, sum) - a) / norm(a));
      }
  EXPECT_GT(worstPlain, 1e-2);
  EXPECT_LT(worstCorrected, 1e-9);
}

TEST_P(GradientCorrection, LatticeIsPlainMpsAndSurfaceRowIsCorrected) {
  const int dim = GetParam();
  const double l0 = 0.01;
  const int n[3] = {9, dim == 3 ? 9 : 1, 9};
  Particles p = latticeBlock(dim, n, l0, Vec3{0, 0, 0});
  NeighbourList nl;
  nl.build(p, kReRatio * l0, dim);
  const MpsConstants c = latticeConstants(dim, l0, kReRatio);
  Eigen::Matrix3d m = gradientCorrection(p, nl, c, indexOf(dim, n, 4, dim == 3 ? 4 : 0, 4));
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(m(k / 3, k % 3), k % 4 == 0 ? c.dim / c.n0 : 0.0, 1e-12 * c.dim / c.n0);
  // The top row's stencil is one-sided; the hydrostatic gradient is still exact there.
  const std::size_t top = indexOf(dim, n, 4, dim == 3 ? 4 : 0, 8);
  const Vec3 a{0, 0, -9810.0};
  m = gradientCorrection(p, nl, c, top);
  EXPECT_LT(norm(apply(m, rawGradientSum(p, nl, c, top, a)) - a), 1e-9 * norm(a));
  // A lone pair has no invertible stencil: plain MPS.
  Particles two;
  two.append(0, Kind::Fluid, -1, Vec3{0, 0, 0}, Vec3{});
  two.append(1, Kind::Fluid, -1, Vec3{l0, 0, 0}, Vec3{});
  two.numOwned = 2;
  nl.build(two, kReRatio * l0, dim);
  m = gradientCorrection(two, nl, c, 0);
  for (int k = 0; k < 9; ++k) EXPECT_DOUBLE_EQ(m(k / 3, k % 3), k % 4 == 0 ? c.dim / c.n0 : 0.0);
}

INSTANTIATE_TEST_SUITE_P(Dim, GradientCorrection, ::testing::Values(2, 3),
                         [](const ::testing::TestParamInfo<int>& info) { return info.param == 2 ? "D2" : "D3"; });

// ---- wave gauge ------------------------------------------------------------------------------

TEST(WaveGauge, LatticeColumnGivesItsDepthForAnyWidth) {
  // The tent sampled on the lattice sums to 1 exactly (trapezoid rule of a piecewise-linear
  // hat whose half-width is a whole number of spacings), so the gauge reads the depth of a
  // resting lattice to rounding, whatever its width; in 3D across a 5-particle periodic slab.
  const double l0 = 0.01;
  for (int dim : {2, 3}) {
    const int n[3] = {60, dim == 3 ? 5 : 1, 10};  // 0.6 m long, 0.1 m deep
    Particles p = latticeBlock(dim, n, l0, Vec3{0.5 * l0, 0.5 * l0, 0.5 * l0});
    const MpsConstants c = latticeConstants(dim, l0, kReRatio);
    const Vec3 line{0.3, 0.025, 0};
    for (double w : {0.0, 0.05, 0.1})
      EXPECT_NEAR(gaugeColumnDepth(p, c, line, w), 0.1, 1e-12) << "dim " << dim << " half-width " << w;
    // A step in the surface: the gauge sees the mean depth of its tent.
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.position[i].x > 0.3 && p.position[i].z > 0.09) p.position[i].z = -1;  // removed
    Particles kept;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.position[i].z > 0) kept.append(static_cast<std::int64_t>(i), Kind::Fluid, -1, p.position[i], Vec3{});
    kept.numOwned = kept.size();
    EXPECT_NEAR(gaugeColumnDepth(kept, c, line, 0.1), 0.095, 1e-12) << "dim " << dim;
  }
}

TEST(WaveGauge, AveragesAcrossAPeriodicSlabWhateverItsWidth) {
  // A slab periodic in y only 3 spacings wide (the 3D flume at l0 = 0.02 m): a 2 l0 tent
  // across would reach past its periodic images, so the gauge averages the whole width. It reads
  // the lattice's depth, and a particle moving across the slab, even to its edge, changes nothing.
  const double l0 = 0.02;
  const int n[3] = {30, 3, 5};  // 0.6 m long, 0.06 m wide, 0.1 m deep
  Particles p = latticeBlock(3, n, l0, Vec3{0.5 * l0, 0.5 * l0, 0.5 * l0});
  const MpsConstants c = latticeConstants(3, l0, kReRatio);
  const Vec3 line{0.3, 0.03, 0};
  const double width = n[1] * l0;
  EXPECT_NEAR(gaugeColumnDepth(p, c, line, 0.1, width), 0.1, 1e-12);
  const double before = gaugeColumnDepth(p, c, line, 0.1, width);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::fabs(p.position[i].x - 0.31) < 1e-9) p.position[i].y = i % 2 ? 0.0 : width;  // to either edge
  EXPECT_NEAR(gaugeColumnDepth(p, c, line, 0.1, width), before, 1e-12);
  // The narrow tent of a non-periodic 3D gauge would have lost them.
  EXPECT_LT(gaugeColumnDepth(p, c, line, 0.1), before - 1e-3);
}
