#include "tsunagi/pressure_solver.hpp"

#include <stdexcept>

#include "tsunagi/config.hpp"
#include <vector>

namespace tsunagi {
namespace {
/// Every PETSc return code is checked; a failure becomes an exception naming the call.
void check(PetscErrorCode rc, const char* what) {
  if (rc != PETSC_SUCCESS) {
    const char* text = nullptr;
    PetscErrorMessage(rc, &text, nullptr);
    throw std::runtime_error(std::string("PETSc call failed: ") + what + ": " + (text ? text : "?"));
  }
}
#define TSUNAGI_PETSC(call) check((call), #call)

void setIfAbsent(const char* name, const char* value) {
  PetscBool set = PETSC_FALSE;
  TSUNAGI_PETSC(PetscOptionsHasName(nullptr, nullptr, name, &set));
  if (!set) TSUNAGI_PETSC(PetscOptionsSetValue(nullptr, name, value));
}
}  // namespace

void setDefaultPpeOptions() {
  // 3D-suited BoomerAMG: HMIS coarsening, ext+i interpolation, P_max 4, strong threshold
  // 0.5, one level of aggressive coarsening (the usual choice for 3D Poisson problems).
  setIfAbsent("-ppe_ksp_type", "cg");
  setIfAbsent("-ppe_ksp_rtol", "1e-8");
  setIfAbsent("-ppe_ksp_max_it", "500");
  setIfAbsent("-ppe_pc_type", "hypre");
  setIfAbsent("-ppe_pc_hypre_type", "boomeramg");
  setIfAbsent("-ppe_pc_hypre_boomeramg_coarsen_type", "HMIS");
  setIfAbsent("-ppe_pc_hypre_boomeramg_interp_type", "ext+i");
  setIfAbsent("-ppe_pc_hypre_boomeramg_P_max", "4");
  setIfAbsent("-ppe_pc_hypre_boomeramg_strong_threshold", "0.5");
  setIfAbsent("-ppe_pc_hypre_boomeramg_agg_nl", "1");
}

std::string PpeResult::reasonText() const { return KSPConvergedReasons[reason]; }

PressureSolver::PressureSolver(MPI_Comm comm) : comm_(comm) {
  TSUNAGI_PETSC(KSPCreate(comm_, &ksp_));
  TSUNAGI_PETSC(KSPSetOptionsPrefix(ksp_, "ppe_"));
  TSUNAGI_PETSC(KSPSetType(ksp_, KSPCG));
  PC pc;
  TSUNAGI_PETSC(KSPGetPC(ksp_, &pc));
  TSUNAGI_PETSC(PCSetType(pc, PCHYPRE));
  TSUNAGI_PETSC(PCHYPRESetType(pc, "boomeramg"));
  TSUNAGI_PETSC(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
  TSUNAGI_PETSC(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED));
  // -ppe_* options from the command line (and the scene's petsc: block) win over the defaults.
  if (KSPSetFromOptions(ksp_) != PETSC_SUCCESS) {
    const char* text = nullptr;
    PetscErrorMessage(PETSC_ERR_ARG_WRONG, &text, nullptr);
    throw SceneError("PETSc rejected an option of the pressure solver: check the scene's petsc: block and the "
                     "-ppe_ options on the command line (run with -help to list them)");
  }
}

PressureSolver::~PressureSolver() {
  if (x_) VecDestroy(&x_);
  if (b_) VecDestroy(&b_);
  if (A_) MatDestroy(&A_);
  if (ksp_) KSPDestroy(&ksp_);
}

PpeResult PressureSolver::solve(Particles& p, const NeighbourList& nl, const MpsConstants& c,
                                const PpeParameters& pp, const RowRange& rows, StageClock* clock) {
  PpeResult result;
  for (std::size_t i = 0; i < p.numOwned; ++i)
    if (p.ppeRow[i] < 0) p.pressure[i] = 0.0;
  if (rows.global == 0) {
    result.reason = KSP_CONVERGED_ATOL;  // nothing to solve: every particle has P = 0 (surface, spray)
    return result;
  }
  if (clock) clock->start(Stage::PpeAssembly);
  // Exact preallocation: neighbours owned here go to the diagonal block, others off-diagonal.
  const PetscInt first = rows.first, local = rows.local;
  std::vector<PetscInt> dnz(static_cast<std::size_t>(local), 1), onz(static_cast<std::size_t>(local), 0);
  std::vector<std::size_t> rowParticle;
  rowParticle.reserve(static_cast<std::size_t>(local));
  const double re2 = c.re * c.re;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.ppeRow[i] < 0) continue;
    const std::size_t r = rowParticle.size();
    rowParticle.push_back(i);
    for (const std::uint32_t j : nl.of(i)) {
      if (p.ppeRow[j] < 0 || !hasPressure(p.kind[j])) continue;
      if (norm2(p.position[j] - p.position[i]) >= re2) continue;
      const std::int64_t col = p.ppeRow[j];
      (col >= first && col < first + local ? dnz[r] : onz[r]) += 1;
    }
  }
  if (A_) TSUNAGI_PETSC(MatDestroy(&A_));
  TSUNAGI_PETSC(MatCreate(comm_, &A_));
  TSUNAGI_PETSC(MatSetSizes(A_, local, local, rows.global, rows.global));
  TSUNAGI_PETSC(MatSetType(A_, MATAIJ));
  TSUNAGI_PETSC(MatSetOptionsPrefix(A_, "ppe_"));
  TSUNAGI_PETSC(MatSeqAIJSetPreallocation(A_, 0, dnz.data()));
  TSUNAGI_PETSC(MatMPIAIJSetPreallocation(A_, 0, dnz.data(), 0, onz.data()));
  TSUNAGI_PETSC(MatSetOption(A_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  TSUNAGI_PETSC(MatSetOption(A_, MAT_SYMMETRIC, PETSC_TRUE));
  TSUNAGI_PETSC(MatSetOption(A_, MAT_SPD, PETSC_TRUE));
  if (b_) {
    PetscInt n = 0;
    TSUNAGI_PETSC(VecGetLocalSize(b_, &n));
    PetscInt N = 0;
    TSUNAGI_PETSC(VecGetSize(b_, &N));
    if (n != local || N != rows.global) {
      TSUNAGI_PETSC(VecDestroy(&b_));
      TSUNAGI_PETSC(VecDestroy(&x_));
    }
  }
  if (!b_) {
    TSUNAGI_PETSC(VecCreateMPI(comm_, local, rows.global, &b_));
    TSUNAGI_PETSC(VecDuplicate(b_, &x_));
  }
  PetscScalar *bArr = nullptr, *xArr = nullptr;
  TSUNAGI_PETSC(VecGetArray(b_, &bArr));
  TSUNAGI_PETSC(VecGetArray(x_, &xArr));
  for (std::size_t r = 0; r < rowParticle.size(); ++r) {
    const std::size_t i = rowParticle[r];
    ppeRow(p, nl, c, pp, i, row_);
    const PetscInt gi = static_cast<PetscInt>(p.ppeRow[i]);
    // ADD_VALUES: in a periodic direction narrower than 2 re a particle sees two images of
    // the same neighbour (or of itself), and their coefficients must add up.
    TSUNAGI_PETSC(MatSetValue(A_, gi, gi, row_.diagonal, ADD_VALUES));
    if (!row_.columns.empty()) {
      static_assert(sizeof(PetscInt) == sizeof(std::int64_t) || sizeof(PetscInt) == 4);
      std::vector<PetscInt> cols(row_.columns.begin(), row_.columns.end());
      TSUNAGI_PETSC(MatSetValues(A_, 1, &gi, static_cast<PetscInt>(cols.size()), cols.data(), row_.values.data(), ADD_VALUES));
    }
    bArr[r] = row_.rhs;
    xArr[r] = p.pressure[i];
  }
  TSUNAGI_PETSC(VecRestoreArray(b_, &bArr));
  TSUNAGI_PETSC(VecRestoreArray(x_, &xArr));
  TSUNAGI_PETSC(MatAssemblyBegin(A_, MAT_FINAL_ASSEMBLY));
  TSUNAGI_PETSC(MatAssemblyEnd(A_, MAT_FINAL_ASSEMBLY));
  if (clock) clock->stop(Stage::PpeAssembly);

  if (clock) clock->start(Stage::AmgSetup);
  // The number of unknowns changes as particles reach or leave the free surface; the
  // preconditioner must then be rebuilt from scratch. KSPReset also drops the viewers the
  // options made (-ppe_ksp_view printed nothing after it), so the options are read again.
  if (lastLocal_ >= 0 && (local != lastLocal_ || rows.global != lastGlobal_)) {
    TSUNAGI_PETSC(KSPReset(ksp_));
    TSUNAGI_PETSC(KSPSetFromOptions(ksp_));
  }
  lastLocal_ = local;
  lastGlobal_ = rows.global;
  TSUNAGI_PETSC(KSPSetOperators(ksp_, A_, A_));
  TSUNAGI_PETSC(KSPSetUp(ksp_));
  if (clock) clock->stop(Stage::AmgSetup);

  if (clock) clock->start(Stage::CgSolve);
  TSUNAGI_PETSC(KSPSolve(ksp_, b_, x_));
  TSUNAGI_PETSC(KSPGetConvergedReason(ksp_, &result.reason));
  TSUNAGI_PETSC(KSPGetIterationNumber(ksp_, &result.iterations));
  PetscReal rnorm = 0, bnorm = 0;
  TSUNAGI_PETSC(KSPGetResidualNorm(ksp_, &rnorm));
  TSUNAGI_PETSC(VecNorm(b_, NORM_2, &bnorm));
  result.residualNorm = rnorm;
  result.rhsNorm = bnorm;
  const PetscScalar* sol = nullptr;
  TSUNAGI_PETSC(VecGetArrayRead(x_, &sol));
  for (std::size_t r = 0; r < rowParticle.size(); ++r) p.pressure[rowParticle[r]] = sol[r];
  TSUNAGI_PETSC(VecRestoreArrayRead(x_, &sol));
  if (clock) clock->stop(Stage::CgSolve);
  return result;
}

}  // namespace tsunagi
