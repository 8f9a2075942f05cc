#include "tsunagi/pressure_solver.hpp"

#include <algorithm>
#include <cstdio>
#include <unordered_map>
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

void setDefaultPpeOptions(double rtol) {
  // 3D-suited BoomerAMG: HMIS coarsening, ext+i interpolation, P_max 4, strong threshold
  // 0.5, one level of aggressive coarsening (the usual choice for 3D Poisson problems).
  setIfAbsent("-ppe_ksp_type", "cg");
  char rtolText[32];
  std::snprintf(rtolText, sizeof rtolText, "%g", rtol);
  setIfAbsent("-ppe_ksp_rtol", rtolText);
  setIfAbsent("-ppe_ksp_max_it", "500");
  setIfAbsent("-ppe_pc_type", "hypre");
  setIfAbsent("-ppe_pc_hypre_type", "boomeramg");
  setIfAbsent("-ppe_pc_hypre_boomeramg_coarsen_type", "HMIS");
  setIfAbsent("-ppe_pc_hypre_boomeramg_interp_type", "ext+i");
  setIfAbsent("-ppe_pc_hypre_boomeramg_P_max", "4");
  setIfAbsent("-ppe_pc_hypre_boomeramg_strong_threshold", "0.5");
  setIfAbsent("-ppe_pc_hypre_boomeramg_agg_nl", "1");
  // One forward Gauss-Seidel sweep down and one backward sweep up (hypre's own pairing; the
  // cycle stays symmetric, as CG needs) instead of a symmetric sweep on both legs: half the
  // smoothing work per cycle at the same iteration count (docs/performance.md, "Smoother").
  setIfAbsent("-ppe_pc_hypre_boomeramg_relax_type_down", "SOR/Jacobi");
  setIfAbsent("-ppe_pc_hypre_boomeramg_relax_type_up", "backward-SOR/Jacobi");
  // -ppe_amg_reuse has no entry here: its default depends on the scheme (PressureSolver).
}

std::string PpeResult::reasonText() const { return KSPConvergedReasons[reason]; }

PressureSolver::PressureSolver(MPI_Comm comm, double keepHierarchyCost) : comm_(comm) {
  if (MPI_Comm_size(comm_, &size_) != MPI_SUCCESS) throw std::runtime_error("MPI_Comm_size failed");
  TSUNAGI_PETSC(KSPCreate(comm_, &ksp_));
  TSUNAGI_PETSC(KSPSetOptionsPrefix(ksp_, "ppe_"));
  TSUNAGI_PETSC(KSPSetType(ksp_, KSPCG));
  PC pc;
  TSUNAGI_PETSC(KSPGetPC(ksp_, &pc));
  TSUNAGI_PETSC(PCSetType(pc, PCHYPRE));
  TSUNAGI_PETSC(PCHYPRESetType(pc, "boomeramg"));
  TSUNAGI_PETSC(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
  TSUNAGI_PETSC(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED));
  PetscBool set = PETSC_FALSE;
  reuseCost_ = static_cast<PetscReal>(keepHierarchyCost);
  if (PetscOptionsGetReal(nullptr, "ppe_", "-amg_reuse", &reuseCost_, &set) != PETSC_SUCCESS || !(reuseCost_ >= 0))
    throw SceneError("PETSc option -ppe_amg_reuse must be a number >= 0 (0: a new AMG hierarchy every solve)");
  // -ppe_* options from the command line (and the scene's petsc: block) win over the defaults.
  if (KSPSetFromOptions(ksp_) != PETSC_SUCCESS) {
    const char* text = nullptr;
    PetscErrorMessage(PETSC_ERR_ARG_WRONG, &text, nullptr);
    throw SceneError("PETSc rejected an option of the pressure solver: check the scene's petsc: block and the "
                     "-ppe_ options on the command line (run with -help to list them)");
  }
}

double PressureSolver::relativeTolerance() const {
  PetscReal rtol = 0, abstol = 0, dtol = 0;
  PetscInt maxIt = 0;
  TSUNAGI_PETSC(KSPGetTolerances(ksp_, &rtol, &abstol, &dtol, &maxIt));
  return static_cast<double>(rtol);
}

PressureSolver::~PressureSolver() {
  if (x_) VecDestroy(&x_);
  if (b_) VecDestroy(&b_);
  if (A_) MatDestroy(&A_);
  if (ksp_) KSPDestroy(&ksp_);
}

Mat PressureSolver::createMatrix(CsrBlock& diagonal, CsrBlock& offDiagonal, PetscInt local, PetscInt global) const {
  Mat A = nullptr;
  if (size_ == 1) {
    TSUNAGI_PETSC(MatCreateSeqAIJWithArrays(comm_, local, local, diagonal.rowStart.data(), diagonal.columns.data(),
                                            diagonal.values.data(), &A));
  } else {
    TSUNAGI_PETSC(MatCreateMPIAIJWithSplitArrays(comm_, local, local, global, global, diagonal.rowStart.data(),
                                                 diagonal.columns.data(), diagonal.values.data(),
                                                 offDiagonal.rowStart.data(), offDiagonal.columns.data(),
                                                 offDiagonal.values.data(), &A));
  }
  TSUNAGI_PETSC(MatSetOptionsPrefix(A, "ppe_"));
  TSUNAGI_PETSC(MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE));
  TSUNAGI_PETSC(MatSetOption(A, MAT_SPD, PETSC_TRUE));
  return A;
}

void PressureSolver::assemble(const Particles& p, const NeighbourList& nl, const MpsConstants& c,
                              const PpeParameters& pp, const RowRange& rows) {
  const PetscInt first = static_cast<PetscInt>(rows.first), local = static_cast<PetscInt>(rows.local);
  // The matrix in PETSc's own split CSR, built here in one pass of the kernel and handed to
  // PETSc without a copy: the "diagonal" block (columns of this rank's rows, local indices,
  // the diagonal among them) and the "off-diagonal" block (global indices), each row sorted
  // and merged. Merging matters in a periodic direction narrower than 2 re, where a particle
  // sees two images of one neighbour (or of itself) and their coefficients add up.
  // The old matrix goes first: it reads these arrays.
  if (A_) TSUNAGI_PETSC(MatDestroy(&A_));
  rowParticle_.clear();
  rhs_.clear();
  diagonal_.clear();
  offDiagonal_.clear();
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.ppeRow[i] < 0) continue;
    ppeRow(p, nl, c, pp, i, row_);
    entries_.clear();
    entries_.push_back({static_cast<PetscInt>(p.ppeRow[i]), row_.diagonal});
    for (std::size_t m = 0; m < row_.columns.size(); ++m)
      entries_.push_back({static_cast<PetscInt>(row_.columns[m]), row_.values[m]});
    // Insertion sort: a row of some 33 entries arrives in bin order, mostly runs of rising
    // columns, where it moves few entries (std::sort's set-up costs more on rows this short).
    for (std::size_t m = 1; m < entries_.size(); ++m) {
      const Entry e = entries_[m];
      std::size_t k = m;
      for (; k > 0 && entries_[k - 1].column > e.column; --k) entries_[k] = entries_[k - 1];
      entries_[k] = e;
    }
    PetscInt lastColumn = -1;
    CsrBlock* lastBlock = nullptr;
    for (const Entry& e : entries_) {
      const bool mine = e.column >= first && e.column < first + local;
      CsrBlock& block = mine ? diagonal_ : offDiagonal_;
      if (e.column == lastColumn) {
        lastBlock->values.back() += e.value;
        continue;
      }
      block.columns.push_back(mine ? e.column - first : e.column);
      block.values.push_back(e.value);
      lastColumn = e.column;
      lastBlock = &block;
    }
    diagonal_.rowStart.push_back(static_cast<PetscInt>(diagonal_.columns.size()));
    offDiagonal_.rowStart.push_back(static_cast<PetscInt>(offDiagonal_.columns.size()));
    rowParticle_.push_back(i);
    rhs_.push_back(row_.rhs);
  }
  if (reuseCost_ > 0) offColumns_ = offDiagonal_.columns;
  A_ = createMatrix(diagonal_, offDiagonal_, local, static_cast<PetscInt>(rows.global));

  if (b_) {
    PetscInt n = 0, N = 0;
    TSUNAGI_PETSC(VecGetLocalSize(b_, &n));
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
  for (std::size_t r = 0; r < rowParticle_.size(); ++r) {
    bArr[r] = rhs_[r];
    xArr[r] = p.pressure[rowParticle_[r]];  // the last pressure as the initial guess
  }
  TSUNAGI_PETSC(VecRestoreArray(b_, &bArr));
  TSUNAGI_PETSC(VecRestoreArray(x_, &xArr));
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
  assemble(p, nl, c, pp, rows);
  if (clock) clock->stop(Stage::PpeAssembly);

  if (clock) clock->start(Stage::AmgSetup);
  // The hierarchy of an earlier solve is kept (-ppe_amg_reuse) when the rule allows it and
  // the rows are the particles it was built for, in the same order on every rank; CG then
  // solves this step's matrix with it. Every input to the decision is part of the state a
  // checkpoint restores, so a continuation decides as the uninterrupted run.
  const PetscInt local = static_cast<PetscInt>(rows.local);
  bool reuse = false;
  if (keep_) {
    int same = static_cast<PetscInt>(setupIds_.size()) == local ? 1 : 0;
    for (std::size_t r = 0; same && r < rowParticle_.size(); ++r) same = setupIds_[r] == p.id[rowParticle_[r]] ? 1 : 0;
    if (MPI_Allreduce(MPI_IN_PLACE, &same, 1, MPI_INT, MPI_MIN, comm_) != MPI_SUCCESS)
      throw std::runtime_error("MPI_Allreduce failed");
    reuse = same != 0;
  }
  // The number of unknowns changes as particles reach or leave the free surface; the
  // preconditioner must then be rebuilt from scratch. KSPReset also drops the viewers the
  // options made (-ppe_ksp_view printed nothing after it), so the options are read again.
  if (!reuse && lastLocal_ >= 0 && (local != lastLocal_ || rows.global != lastGlobal_)) {
    TSUNAGI_PETSC(KSPReset(ksp_));
    TSUNAGI_PETSC(KSPSetFromOptions(ksp_));
  }
  lastLocal_ = local;
  lastGlobal_ = rows.global;
  TSUNAGI_PETSC(KSPSetReusePreconditioner(ksp_, reuse ? PETSC_TRUE : PETSC_FALSE));
  TSUNAGI_PETSC(KSPSetOperators(ksp_, A_, A_));
  TSUNAGI_PETSC(KSPSetUp(ksp_));
  result.newHierarchy = !reuse;
  if (!reuse && reuseCost_ > 0) {
    // Keep this matrix for a checkpoint: its storage moves to the set-up's (A_ reads it there).
    std::swap(diagonal_, setupDiagonal_);
    std::swap(offDiagonal_, setupOffDiagonal_);
    std::swap(offColumns_, setupOffColumns_);
    setupIds_.resize(rowParticle_.size());
    for (std::size_t r = 0; r < rowParticle_.size(); ++r) setupIds_[r] = p.id[rowParticle_[r]];
    setupFirst_ = static_cast<PetscInt>(rows.first);
  }
  if (clock) clock->stop(Stage::AmgSetup);

  if (clock) clock->start(Stage::CgSolve);
  TSUNAGI_PETSC(KSPSolve(ksp_, b_, x_));
  TSUNAGI_PETSC(KSPGetConvergedReason(ksp_, &result.reason));
  TSUNAGI_PETSC(KSPGetIterationNumber(ksp_, &result.iterations));
  if (reuseCost_ > 0) {
    // Keep the hierarchy while the iterations it adds to a solve (over its first solve's) stay
    // below the mean cost per solve since it was built, its set-up counted as reuseCost_
    // iterations: a new one is built after the solve whose extra iterations reach that mean.
    if (!reuse) {
      setupIterations_ = result.iterations;
      cycleSolves_ = cycleExtra_ = 0;
    }
    const PetscInt extra = result.iterations - setupIterations_;
    ++cycleSolves_;
    cycleExtra_ += extra;
    keep_ = static_cast<PetscReal>(extra) * static_cast<PetscReal>(cycleSolves_) <
            reuseCost_ + static_cast<PetscReal>(cycleExtra_);
  }
  PetscReal rnorm = 0, bnorm = 0;
  TSUNAGI_PETSC(KSPGetResidualNorm(ksp_, &rnorm));
  TSUNAGI_PETSC(VecNorm(b_, NORM_2, &bnorm));
  result.residualNorm = rnorm;
  result.rhsNorm = bnorm;
  const PetscScalar* sol = nullptr;
  TSUNAGI_PETSC(VecGetArrayRead(x_, &sol));
  for (std::size_t r = 0; r < rowParticle_.size(); ++r) p.pressure[rowParticle_[r]] = sol[r];
  TSUNAGI_PETSC(VecRestoreArrayRead(x_, &sol));
  if (clock) clock->stop(Stage::CgSolve);
  return result;
}

bool PressureSolver::saveHierarchy(const Particles& p, SavedHierarchy& out) const {
  out = SavedHierarchy{};
  // Each row of the set-up's matrix goes with its particle (by id: the owned order may have
  // changed since); a particle that left this rank means new rows, hence a new hierarchy.
  int kept = keep_ ? 1 : 0;
  std::unordered_map<std::int64_t, std::size_t> owned;
  if (kept) {
    owned.reserve(p.numOwned);
    for (std::size_t i = 0; i < p.numOwned; ++i) owned.emplace(p.id[i], i);
    for (std::int64_t id : setupIds_) if (!owned.count(id)) { kept = 0; break; }
  }
  long long width = 0;
  for (std::size_t r = 0; kept && r < setupIds_.size(); ++r)
    width = std::max<long long>(width, setupDiagonal_.rowStart[r + 1] - setupDiagonal_.rowStart[r] +
                                           setupOffDiagonal_.rowStart[r + 1] - setupOffDiagonal_.rowStart[r]);
  if (MPI_Allreduce(MPI_IN_PLACE, &kept, 1, MPI_INT, MPI_MIN, comm_) != MPI_SUCCESS ||
      MPI_Allreduce(MPI_IN_PLACE, &width, 1, MPI_LONG_LONG, MPI_MAX, comm_) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Allreduce failed");
  if (!kept) return false;
  const std::size_t w = static_cast<std::size_t>(width);
  out.width = static_cast<PetscInt>(width);
  out.row.assign(p.numOwned, -1);
  out.columns.assign(p.numOwned * w, -1);
  out.values.assign(p.numOwned * w, 0.0);
  for (std::size_t r = 0; r < setupIds_.size(); ++r) {
    const std::size_t i = owned.at(setupIds_[r]);
    out.row[i] = setupFirst_ + static_cast<std::int64_t>(r);
    // The row in global column order: the diagonal block's columns (local) and the
    // off-diagonal block's (global) merged, as assemble() sorted them.
    PetscInt d = setupDiagonal_.rowStart[r], o = setupOffDiagonal_.rowStart[r];
    const PetscInt dEnd = setupDiagonal_.rowStart[r + 1], oEnd = setupOffDiagonal_.rowStart[r + 1];
    for (std::size_t k = 0; d < dEnd || o < oEnd; ++k) {
      const bool takeDiagonal =
          o >= oEnd || (d < dEnd && setupDiagonal_.columns[d] + setupFirst_ < setupOffColumns_[o]);
      out.columns[i * w + k] = takeDiagonal ? setupDiagonal_.columns[d] + setupFirst_ : setupOffColumns_[o];
      out.values[i * w + k] = takeDiagonal ? setupDiagonal_.values[d++] : setupOffDiagonal_.values[o++];
    }
  }
  out.counters = {setupIterations_, cycleSolves_, cycleExtra_};
  return true;
}

void PressureSolver::restoreHierarchy(const Particles& p, const SavedHierarchy& in) {
  if (in.counters.size() != 3 || in.row.size() != p.numOwned ||
      in.columns.size() != p.numOwned * static_cast<std::size_t>(in.width) || in.values.size() != in.columns.size())
    throw std::invalid_argument("PressureSolver::restoreHierarchy: arrays do not match the owned particles");
  std::vector<std::pair<std::int64_t, std::size_t>> rows;  // (global row, particle)
  for (std::size_t i = 0; i < p.numOwned; ++i)
    if (in.row[i] >= 0) rows.push_back({in.row[i], i});
  std::sort(rows.begin(), rows.end());
  long long local = static_cast<long long>(rows.size()), global = 0;
  if (MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm_) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Allreduce failed");
  setupFirst_ = rows.empty() ? 0 : static_cast<PetscInt>(rows.front().first);
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (rows[r].first != setupFirst_ + static_cast<std::int64_t>(r))
      throw std::invalid_argument("PressureSolver::restoreHierarchy: the saved rows of a rank are not contiguous");
  setupDiagonal_.clear();
  setupOffDiagonal_.clear();
  setupIds_.clear();
  const std::size_t w = static_cast<std::size_t>(in.width);
  for (const auto& [row, i] : rows) {
    for (std::size_t k = 0; k < w && in.columns[i * w + k] >= 0; ++k) {
      const PetscInt column = static_cast<PetscInt>(in.columns[i * w + k]);
      const bool mine = column >= setupFirst_ && column < setupFirst_ + static_cast<PetscInt>(local);
      CsrBlock& block = mine ? setupDiagonal_ : setupOffDiagonal_;
      block.columns.push_back(mine ? column - setupFirst_ : column);
      block.values.push_back(in.values[i * w + k]);
    }
    setupDiagonal_.rowStart.push_back(static_cast<PetscInt>(setupDiagonal_.columns.size()));
    setupOffDiagonal_.rowStart.push_back(static_cast<PetscInt>(setupOffDiagonal_.columns.size()));
    setupIds_.push_back(p.id[i]);
  }
  setupOffColumns_ = setupOffDiagonal_.columns;
  // The same matrix on the same ranks gives BoomerAMG's set-up the same hierarchy.
  Mat A = createMatrix(setupDiagonal_, setupOffDiagonal_, static_cast<PetscInt>(local), static_cast<PetscInt>(global));
  TSUNAGI_PETSC(KSPSetReusePreconditioner(ksp_, PETSC_FALSE));
  TSUNAGI_PETSC(KSPSetOperators(ksp_, A, A));
  TSUNAGI_PETSC(KSPSetUp(ksp_));
  TSUNAGI_PETSC(MatDestroy(&A));  // the KSP holds it until the next solve's matrix replaces it
  lastLocal_ = static_cast<PetscInt>(local);
  lastGlobal_ = static_cast<PetscInt>(global);
  setupIterations_ = static_cast<PetscInt>(in.counters[0]);
  cycleSolves_ = static_cast<PetscInt>(in.counters[1]);
  cycleExtra_ = static_cast<PetscInt>(in.counters[2]);
  keep_ = true;
}

}  // namespace tsunagi
