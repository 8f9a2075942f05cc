// RANKS: 1 2
// LINK: tsunagi_app
// The assembled PPE matrix (pressure_solver.hpp) of a small 2D water block in a tank:
// symmetric, diagonally dominant, the CG + BoomerAMG solution matches a direct LU solve of
// the same matrix, and the solution does not depend on the number of ranks (rank 0 repeats
// the whole pipeline alone on PETSC_COMM_SELF and compares particle by particle).
// Collective calls are made by every rank in the same order; a SIGALRM watchdog turns a
// hang into a failure.
#include <gtest/gtest.h>
#include <mpi.h>
#include <petscksp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "tsunagi/domain.hpp"
#include "tsunagi/lattice.hpp"
#include "tsunagi/mps.hpp"
#include "tsunagi/petsc_compat.hpp"
#include "tsunagi/pressure_solver.hpp"
#include "tsunagi/scene.hpp"

namespace {

using namespace tsunagi;

#define PCHK(call)                                         \
  do {                                                     \
    const PetscErrorCode pchk_rc_ = (call);                \
    ASSERT_EQ(pchk_rc_, PETSC_SUCCESS) << "PETSc: " #call; \
  } while (0)

constexpr double kL0 = 0.01;

int rankOf(MPI_Comm comm) { int r = 0; MPI_Comm_rank(comm, &r); return r; }
int sizeOf(MPI_Comm comm) { int s = 1; MPI_Comm_size(comm, &s); return s; }

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
double uniform(std::int64_t id, int c) {
  return static_cast<double>(splitmix(static_cast<std::uint64_t>(id) * 5u + static_cast<std::uint64_t>(c)) >> 11) * 0x1.0p-53;
}

/// 2D tank, inner 0.2 m x 0.3 m, water 0.1 m deep, l0 = 0.01 m (200 fluid particles, three
/// wall layers).
SceneSpec tankScene() {
  SceneSpec s;
  s.dimension = 2;
  s.spacing = kL0;
  GeometrySpec tank;
  tank.type = GeometryType::Tank;
  tank.box = Box{Vec3{0, -0.5 * kL0, 0}, Vec3{0.2, 0.5 * kL0, 0.3}};
  GeometrySpec water;
  water.type = GeometryType::FluidBox;
  water.box = Box{Vec3{0, -0.5 * kL0, 0}, Vec3{0.2, 0.5 * kL0, 0.1}};
  s.geometry = {tank, water};
  return s;
}

struct Solved {
  Particles p;
  RowRange rows;
  PpeResult result;
  std::int64_t fluid = 0;
};

/// The solver's pipeline for one step: generate (each rank its slab), perturb the fluid so
/// that both source terms are non-zero, distribute, PND, free surface, rows, solve.
void solveOnce(MPI_Comm comm, const SceneSpec& s, PressureSolver& solver, Solved& out, double dt = 1e-3) {
  const int rank = rankOf(comm), size = sizeOf(comm);
  Particles& p = out.p;
  generateParticles(s, rank, size, p);
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const std::int64_t id = p.id[i];
    // Positions jittered by up to 0.1 l0, a compressing, swirling velocity: functions of
    // the id, the same on any number of ranks.
    p.position[i] += Vec3{0.2 * kL0 * (uniform(id, 0) - 0.5), 0.0, 0.2 * kL0 * (uniform(id, 1) - 0.5)};
    const Vec3& x = p.position[i];
    p.velocity[i] = Vec3{0.05 * std::sin(31.4 * x.z), 0.0, -0.2 * x.z + 0.03 * std::cos(15.7 * x.x)};
  }
  Domain dom(comm, simulationDomain(s), s.domain.periodic, 2, s.influenceRadius(), s.mps.skin * kL0, s.mps.repartitionImbalance);
  dom.distribute(p);
  const MpsConstants c = latticeConstants(2, kL0, s.mps.reRatio);
  std::vector<std::int32_t> count;
  numberDensity(p, dom.neighbours(), c, count);
  markFreeSurface(p, count, c, s.mps.surfaceThreshold);
  std::vector<std::uint8_t> isRow(p.numOwned);
  for (std::size_t i = 0; i < p.numOwned; ++i) isRow[i] = hasPressure(p.kind[i]) && !p.surface[i];
  out.rows = numberRows(comm, p, isRow);
  dom.forward(p, kPpeRow);
  PpeParameters pp;
  pp.density = s.fluid.density;
  pp.dt = dt;
  pp.gamma = s.mps.gamma;
  pp.compressibility = s.mps.compressibility;
  out.result = solver.solve(p, dom.neighbours(), c, pp, out.rows);
  std::int64_t fluid = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) fluid += p.kind[i] == Kind::Fluid;
  MPI_Allreduce(&fluid, &out.fluid, 1, MPI_INT64_T, MPI_SUM, comm);
  p.removeGhosts();
}

/// (id, pressure) of every owned particle, gathered to rank 0 of comm, as a map.
std::map<std::int64_t, double> gatherPressures(MPI_Comm comm, const Particles& p) {
  std::vector<double> mine;
  for (std::size_t i = 0; i < p.numOwned; ++i) { mine.push_back(static_cast<double>(p.id[i])); mine.push_back(p.pressure[i]); }
  const int size = sizeOf(comm);
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) { displs[r] = total; total += counts[r]; }
  std::vector<double> all(rankOf(comm) == 0 ? total : 0);
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, comm);
  std::map<std::int64_t, double> out;
  for (std::size_t k = 0; k + 1 < all.size(); k += 2) out[static_cast<std::int64_t>(all[k])] = all[k + 1];
  return out;
}

/// The solution in row order, on every rank (from the particles' pressures).
std::vector<double> solutionByRow(MPI_Comm comm, const Particles& p, std::int64_t global) {
  std::vector<double> x(static_cast<std::size_t>(global), 0.0);
  for (std::size_t i = 0; i < p.numOwned; ++i)
    if (p.ppeRow[i] >= 0) x[static_cast<std::size_t>(p.ppeRow[i])] = p.pressure[i];
  MPI_Allreduce(MPI_IN_PLACE, x.data(), static_cast<int>(global), MPI_DOUBLE, MPI_SUM, comm);
  return x;
}

class PressureMatrix : public ::testing::Test {
 protected:
  void SetUp() override {
    alarm(120);
    setDefaultPpeOptions(1e-8);  // the paper's tolerance: the solves below are checked against it
  }
  void TearDown() override { alarm(0); }
};

TEST_F(PressureMatrix, SymmetricDominantAndMatchesDirectSolve) {
  const MPI_Comm comm = PETSC_COMM_WORLD;
  const SceneSpec s = tankScene();
  PressureSolver solver(comm);
  Solved sv;
  solveOnce(comm, s, solver, sv);
  ASSERT_TRUE(sv.result.converged()) << sv.result.reasonText();
  EXPECT_EQ(sv.fluid, 200);
  const PetscInt N = static_cast<PetscInt>(sv.rows.global);
  ASSERT_GT(N, 150);  // the interior fluid plus wet wall particles
  Mat A = solver.matrix();
  ASSERT_NE(A, nullptr);
  PetscInt m = 0, n = 0, ml = 0, nl = 0;
  PCHK(MatGetSize(A, &m, &n));
  PCHK(MatGetLocalSize(A, &ml, &nl));
  EXPECT_EQ(m, N);
  EXPECT_EQ(n, N);
  EXPECT_EQ(ml, sv.rows.local);
  EXPECT_GT(sv.rows.local, 0) << "every rank should own rows";
  // On more than one rank the matrix couples the ranks (off-process columns exist).
  PetscInt lo = 0, hi = 0;
  PCHK(MatGetOwnershipRange(A, &lo, &hi));
  EXPECT_EQ(lo, sv.rows.first);
  long offProcess = 0;
  for (PetscInt r = lo; r < hi; ++r) {
    PetscInt ncols = 0;
    const PetscInt* cols = nullptr;
    PCHK(MatGetRow(A, r, &ncols, &cols, nullptr));
    for (PetscInt k = 0; k < ncols; ++k) offProcess += cols[k] < lo || cols[k] >= hi;
    PCHK(MatRestoreRow(A, r, &ncols, &cols, nullptr));
  }
  MPI_Allreduce(MPI_IN_PLACE, &offProcess, 1, MPI_LONG, MPI_SUM, comm);
  if (sizeOf(comm) > 1) {
    EXPECT_GT(offProcess, 0);
  } else {
    EXPECT_EQ(offProcess, 0);
  }

  // Surface and dummy particles carry P = 0; all others are rows.
  int bad = 0;
  for (std::size_t i = 0; i < sv.p.numOwned; ++i) {
    const bool row = sv.p.ppeRow[i] >= 0;
    if (row != (hasPressure(sv.p.kind[i]) && !sv.p.surface[i])) ++bad;
    if (!row && sv.p.pressure[i] != 0.0) ++bad;
  }
  EXPECT_EQ(bad, 0);

  // The whole matrix on every rank (sequential), and the right-hand side.
  IS all;
  PCHK(ISCreateStride(PETSC_COMM_SELF, N, 0, 1, &all));
  Mat* subs = nullptr;
  PCHK(MatCreateSubMatrices(A, 1, &all, &all, MAT_INITIAL_MATRIX, &subs));
  Mat S = subs[0];
  VecScatter toAll;
  Vec bSeq;
  PCHK(VecScatterCreateToAll(solver.rhs(), &toAll, &bSeq));
  PCHK(VecScatterBegin(toAll, solver.rhs(), bSeq, INSERT_VALUES, SCATTER_FORWARD));
  PCHK(VecScatterEnd(toAll, solver.rhs(), bSeq, INSERT_VALUES, SCATTER_FORWARD));

  // Symmetry, checked entry by entry on a dense copy (MatIsSymmetric would just return the
  // MAT_SYMMETRIC flag the solver sets). a_ij and a_ji come from the same w(|r_j - r_i|)
  // (subtraction is exactly antisymmetric), so the matrix is symmetric bit for bit;
  // tolerance 1e-12 relative to the largest entry as asked, measured 0.
  Mat D;
  PCHK(MatConvert(S, MATSEQDENSE, MAT_INITIAL_MATRIX, &D));
  const PetscScalar* d = nullptr;
  PCHK(MatDenseGetArrayRead(D, &d));
  auto at = [&](PetscInt r, PetscInt c) { return d[c * N + r]; };  // column major
  double maxEntry = 0, maxAsym = 0, minMargin = 1e300;
  std::size_t strict = 0;
  for (PetscInt r = 0; r < N; ++r) {
    double off = 0;
    for (PetscInt c = 0; c < N; ++c) {
      maxEntry = std::max(maxEntry, std::fabs(at(r, c)));
      maxAsym = std::max(maxAsym, std::fabs(at(r, c) - at(c, r)));
      if (c != r) {
        off += std::fabs(at(r, c));
        if (at(r, c) > 0) ++bad;  // M-matrix: non-positive off-diagonals
      }
    }
    minMargin = std::min(minMargin, at(r, r) - off);
    if (at(r, r) - off > 10.0) ++strict;  // rows touching the surface (or walls without rows)
  }
  EXPECT_EQ(bad, 0) << "positive off-diagonal entries";
  EXPECT_LE(maxAsym, 1e-12 * maxEntry);
  // Diagonal dominance with margin rho alpha / dt^2 = 1 (Gershgorin: SPD).
  EXPECT_GE(minMargin, 1.0 * (1 - 1e-9));
  EXPECT_GT(strict, 10u);
  PCHK(MatDenseRestoreArrayRead(D, &d));
  PCHK(MatDestroy(&D));

  // Direct solve of the same system (LU on the sequential copy) vs the CG + BoomerAMG
  // solution with the options of SetUp (rtol 1e-8 on the unpreconditioned residual). The
  // matrix is well conditioned (diagonally dominant, Dirichlet surface close to every
  // particle), so the error is far below 1e-6 relative: measured 1.6e-10 (1 rank) and
  // 2.2e-10 (2 ranks) after 12 iterations, N = 222.
  KSP direct;
  PCHK(KSPCreate(PETSC_COMM_SELF, &direct));
  PCHK(KSPSetOptionsPrefix(direct, "direct_"));
  PCHK(KSPSetOperators(direct, S, S));
  PCHK(KSPSetType(direct, KSPPREONLY));
  PC pc;
  PCHK(KSPGetPC(direct, &pc));
  PCHK(PCSetType(pc, PCLU));
  Vec xd;
  PCHK(VecDuplicate(bSeq, &xd));
  PCHK(KSPSolve(direct, bSeq, xd));
  const std::vector<double> xcg = solutionByRow(comm, sv.p, N);
  const PetscScalar* xdArr = nullptr;
  PCHK(VecGetArrayRead(xd, &xdArr));
  double diff2 = 0, ref2 = 0;
  for (PetscInt r = 0; r < N; ++r) {
    diff2 += (xcg[r] - xdArr[r]) * (xcg[r] - xdArr[r]);
    ref2 += xdArr[r] * xdArr[r];
  }
  PCHK(VecRestoreArrayRead(xd, &xdArr));
  ASSERT_GT(ref2, 0.0);
  EXPECT_LT(std::sqrt(diff2 / ref2), 1e-6) << "CG vs LU, iterations " << sv.result.iterations;
  // The source terms are not trivial: an RMS pressure above 1 Pa.
  EXPECT_GT(std::sqrt(ref2 / N), 1.0);
  // CG's own residual report agrees with rtol.
  EXPECT_LE(sv.result.residualNorm, 1e-8 * sv.result.rhsNorm * (1 + 1e-6));

  PCHK(VecDestroy(&xd));
  PCHK(KSPDestroy(&direct));
  PCHK(VecDestroy(&bSeq));
  PCHK(VecScatterDestroy(&toAll));
  PCHK(MatDestroySubMatrices(1, &subs));
  PCHK(ISDestroy(&all));
}

// Regression: in a periodic direction narrower than 2 re (a quasi-2D slab three particles
// wide) a particle sees two periodic images of the same neighbour, so ppeRow() returns the
// same column twice; the solver must add them (ADD_VALUES), or the matrix is neither the
// operator ppeRow describes nor symmetric.
TEST_F(PressureMatrix, NarrowPeriodicSlabMatrixEqualsPpeRows) {
  const MPI_Comm comm = PETSC_COMM_WORLD;
  const int rank = rankOf(comm), size = sizeOf(comm);
  // Fluid block 10 x 3 x 8 at l0, periodic in y with width 3 l0 (< 2 re = 4.2 l0).
  const Box box{Vec3{-0.05, 0.0, -0.05}, Vec3{0.15, 0.03, 0.13}};
  Particles p;
  std::int64_t id = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 8; ++k, ++id)
        if (id % size == rank) p.append(id, Kind::Fluid, -1, Vec3{(i + 0.5) * kL0, (j + 0.5) * kL0, (k + 0.5) * kL0}, Vec3{});
  p.numOwned = p.size();
  const MpsConstants c = latticeConstants(3, kL0, 2.1);
  Domain dom(comm, box, {false, true, false}, 3, c.re, 0.3 * kL0, 1.25);
  dom.distribute(p);
  std::vector<std::int32_t> count;
  numberDensity(p, dom.neighbours(), c, count);
  markFreeSurface(p, count, c, 0.8);
  std::vector<std::uint8_t> isRow(p.numOwned);
  for (std::size_t i = 0; i < p.numOwned; ++i) isRow[i] = !p.surface[i];
  const RowRange rows = numberRows(comm, p, isRow);
  dom.forward(p, kPpeRow);
  PressureSolver solver(comm);
  const PpeParameters pp;
  solver.solve(p, dom.neighbours(), c, pp, rows);
  ASSERT_GT(rows.global, 0);
  Mat A = solver.matrix();
  // Row by row: the assembled entries against ppeRow's coefficients summed per column.
  PpeRow row;
  int bad = 0, duplicates = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.ppeRow[i] < 0) continue;
    ppeRow(p, dom.neighbours(), c, pp, i, row);
    std::map<PetscInt, double> want;
    want[static_cast<PetscInt>(p.ppeRow[i])] += row.diagonal;
    for (std::size_t m = 0; m < row.columns.size(); ++m) {
      duplicates += want.count(static_cast<PetscInt>(row.columns[m])) && row.columns[m] != p.ppeRow[i];
      want[static_cast<PetscInt>(row.columns[m])] += row.values[m];
    }
    const PetscInt r = static_cast<PetscInt>(p.ppeRow[i]);
    for (const auto& [col, v] : want) {
      PetscScalar got = 0;
      PCHK(MatGetValues(A, 1, &r, 1, &col, &got));
      if (std::fabs(got - v) > 1e-12 * row.diagonal && ++bad <= 3)
        ADD_FAILURE() << "A(" << r << "," << col << ") = " << got << ", the PPE row says " << v;
    }
  }
  int sums[2] = {bad, duplicates};
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_INT, MPI_SUM, comm);
  EXPECT_GT(sums[1], 0) << "the slab is narrow enough for two images of one neighbour";
  EXPECT_EQ(sums[0], 0) << "entries differ from the PPE rows";
}

TEST_F(PressureMatrix, KeptHierarchyAndItsCheckpoint) {
  // -ppe_amg_reuse 6 (off by default): the same rows keep the hierarchy; a solver restored from
  // saveHierarchy() takes the next solve bit for bit as the one that kept it.
  const MPI_Comm comm = PETSC_COMM_WORLD;
  const SceneSpec s = tankScene();
  ASSERT_EQ(PetscOptionsSetValue(nullptr, "-ppe_amg_reuse", "6"), PETSC_SUCCESS);
  struct ClearReuse {
    ~ClearReuse() { PetscOptionsClearValue(nullptr, "-ppe_amg_reuse"); }
  } clearReuse;
  PressureSolver a(comm);
  Solved first, second;
  solveOnce(comm, s, a, first);
  solveOnce(comm, s, a, second);
  ASSERT_TRUE(first.result.converged() && second.result.converged());
  EXPECT_TRUE(first.result.newHierarchy);
  EXPECT_FALSE(second.result.newHierarchy) << "the same rows keep the hierarchy";
  ASSERT_EQ(first.p.numOwned, second.p.numOwned);
  for (std::size_t i = 0; i < first.p.numOwned; ++i)
    ASSERT_EQ(first.p.pressure[i], second.p.pressure[i]) << "the same matrix and hierarchy, particle " << i;
  PressureSolver::SavedHierarchy saved;
  ASSERT_TRUE(a.saveHierarchy(second.p, saved));
  EXPECT_GT(saved.width, 4);
  PressureSolver b(comm);
  b.restoreHierarchy(second.p, saved);
  Solved viaA, viaB;  // another step (dt): another matrix and right-hand side, the same rows
  solveOnce(comm, s, a, viaA, 0.8e-3);
  solveOnce(comm, s, b, viaB, 0.8e-3);
  ASSERT_TRUE(viaA.result.converged()) << viaA.result.reasonText();
  ASSERT_TRUE(viaB.result.converged()) << viaB.result.reasonText() << " after " << viaB.result.iterations;
  EXPECT_FALSE(viaA.result.newHierarchy);
  EXPECT_FALSE(viaB.result.newHierarchy) << "the restored hierarchy is kept as the saved run keeps it";
  EXPECT_EQ(viaA.result.iterations, viaB.result.iterations);
  ASSERT_EQ(viaA.p.numOwned, viaB.p.numOwned);
  int differ = 0;
  for (std::size_t i = 0; i < viaA.p.numOwned; ++i) differ += viaA.p.pressure[i] != viaB.p.pressure[i];
  MPI_Allreduce(MPI_IN_PLACE, &differ, 1, MPI_INT, MPI_SUM, comm);
  EXPECT_EQ(differ, 0) << "pressures of the restored solver differ from the saved run's";
}

TEST_F(PressureMatrix, SolutionIndependentOfRankCount) {
  // Tight tolerance for this comparison only: the iterative solutions on different rank
  // counts (different AMG hierarchies) agree to about rtol * cond; with rtol 1e-12 the
  // per-particle pressures, the 2-norm and the sum agree to 1e-8 relative (measured: the
  // largest difference is 1e-13 of max |P| = 5.7 kPa).
  PetscBool had = PETSC_FALSE;
  PCHK(PetscOptionsHasName(nullptr, nullptr, "-ppe_ksp_rtol", &had));
  char old[64] = "";
  if (had) PCHK(PetscOptionsGetString(nullptr, nullptr, "-ppe_ksp_rtol", old, sizeof old, nullptr));
  PCHK(PetscOptionsSetValue(nullptr, "-ppe_ksp_rtol", "1e-12"));
  const SceneSpec s = tankScene();
  Solved par;
  {
    PressureSolver solver(PETSC_COMM_WORLD);
    solveOnce(PETSC_COMM_WORLD, s, solver, par);
    EXPECT_TRUE(par.result.converged()) << par.result.reasonText();
  }
  double sums[2] = {0, 0};  // sum P, sum P^2 over owned particles
  for (std::size_t i = 0; i < par.p.numOwned; ++i) {
    sums[0] += par.p.pressure[i];
    sums[1] += par.p.pressure[i] * par.p.pressure[i];
  }
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  const std::map<std::int64_t, double> parP = gatherPressures(PETSC_COMM_WORLD, par.p);
  if (rankOf(PETSC_COMM_WORLD) == 0) {
    Solved ser;
    PressureSolver solver(PETSC_COMM_SELF);
    solveOnce(PETSC_COMM_SELF, s, solver, ser);
    EXPECT_TRUE(ser.result.converged()) << ser.result.reasonText();
    EXPECT_EQ(ser.rows.global, par.rows.global);
    double serSum = 0, serSq = 0, maxP = 0;
    std::map<std::int64_t, double> serP;
    for (std::size_t i = 0; i < ser.p.numOwned; ++i) {
      serSum += ser.p.pressure[i];
      serSq += ser.p.pressure[i] * ser.p.pressure[i];
      maxP = std::max(maxP, std::fabs(ser.p.pressure[i]));
      serP[ser.p.id[i]] = ser.p.pressure[i];
    }
    ASSERT_GT(maxP, 0.0);
    EXPECT_NEAR(sums[0], serSum, 1e-8 * std::fabs(serSum));
    EXPECT_NEAR(std::sqrt(sums[1]), std::sqrt(serSq), 1e-8 * std::sqrt(serSq));
    ASSERT_EQ(parP.size(), serP.size());
    double worst = 0;
    for (const auto& [id, v] : serP) {
      const auto it = parP.find(id);
      ASSERT_NE(it, parP.end()) << "particle " << id << " missing in the parallel run";
      worst = std::max(worst, std::fabs(it->second - v));
    }
    EXPECT_LT(worst, 1e-8 * maxP);
  }
  if (had) PCHK(PetscOptionsSetValue(nullptr, "-ppe_ksp_rtol", old));
  else PCHK(PetscOptionsClearValue(nullptr, "-ppe_ksp_rtol"));
}

}  // namespace
