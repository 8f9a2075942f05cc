#pragma once
// The pressure Poisson equation as a distributed PETSc AIJ matrix with exact preallocation
// and global indices, solved by CG preconditioned with hypre BoomerAMG. KSP prefix "ppe_":
// every default below can be overridden from the scene's petsc: block or the command line.
#include <mpi.h>
#include <petscksp.h>

#include "tsunagi/petsc_compat.hpp"

#include <string>
#include <vector>

#include "tsunagi/halo.hpp"
#include "tsunagi/mps.hpp"
#include "tsunagi/profiling.hpp"

namespace tsunagi {

/// Install tsunagi's defaults for the PPE solver into PETSc's options database, without
/// overriding anything the user already set (command line or scene); rtol is the default of
/// -ppe_ksp_rtol (defaultPpeTolerance() of the scene's numerics).
void setDefaultPpeOptions(double rtol);

struct PpeResult {
  PetscInt iterations = 0;
  double residualNorm = 0, rhsNorm = 0;
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  bool newHierarchy = false;  // the AMG hierarchy was built for this solve (not kept from an earlier one)
  bool converged() const { return reason > 0; }
  std::string reasonText() const;
};

class PressureSolver {
 public:
  /// keepHierarchyCost: the default of -ppe_amg_reuse (the set-up's cost in CG iterations
  /// for the rule that keeps a BoomerAMG hierarchy across solves; 0 builds one every solve),
  /// used when neither the scene nor the command line gives the option.
  explicit PressureSolver(MPI_Comm comm, double keepHierarchyCost = 0);
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  /// Assemble rows for every owned particle with ppeRow >= 0, solve with the current
  /// pressures as initial guess, and write the solution into p.pressure of those particles
  /// (surface particles get 0). Collective. The caller checks result.converged().
  PpeResult solve(Particles& p, const NeighbourList& nl, const MpsConstants& c,
                  const PpeParameters& pp, const RowRange& rows, StageClock* clock = nullptr);

  /// The kept AMG hierarchy for a checkpoint (collective): when the next solve may keep it
  /// (-ppe_amg_reuse), the matrix it was built from, per owned particle: its row there (-1:
  /// none), its columns (global) and values padded with -1 and 0 to `width` (the widest row on
  /// any rank), and the rule's counters. Returns false (and empty arrays) when the next solve
  /// builds a new hierarchy anyway.
  struct SavedHierarchy {
    PetscInt width = 0;
    std::vector<std::int64_t> row, columns;
    std::vector<double> values;
    std::vector<std::int64_t> counters;  // first solve's iterations, solves and extra iterations since
  };
  bool saveHierarchy(const Particles& p, SavedHierarchy& out) const;
  /// Rebuild the hierarchy of saveHierarchy() on the same ranks and particles (collective):
  /// the next solve then decides to keep it exactly as the saved run would.
  void restoreHierarchy(const Particles& p, const SavedHierarchy& in);

  /// The relative tolerance the solves stop at (-ppe_ksp_rtol), for the run's summary.
  double relativeTolerance() const;

  /// The last assembled matrix (tests: symmetry, comparison with a direct solve).
  Mat matrix() const { return A_; }
  Vec rhs() const { return b_; }

 private:
  MPI_Comm comm_;
  KSP ksp_ = nullptr;
  Mat A_ = nullptr;
  Vec x_ = nullptr, b_ = nullptr;
  /// Builds this step's matrix A_ over the arrays below (PETSc uses them without a copy) and
  /// fills b_ and x_ (the last pressure as the initial guess).
  void assemble(const Particles& p, const NeighbourList& nl, const MpsConstants& c, const PpeParameters& pp,
                const RowRange& rows);
  struct Entry { PetscInt column; PetscScalar value; };
  struct CsrBlock {  // one block of PETSc's split CSR; rowStart begins with 0
    std::vector<PetscInt> rowStart{0}, columns;
    std::vector<PetscScalar> values;
    void clear() { rowStart.assign(1, 0); columns.clear(); values.clear(); }
  };
  int size_ = 1;
  PpeRow row_;
  std::vector<Entry> entries_;  // one row before sorting
  std::vector<std::size_t> rowParticle_;
  std::vector<PetscScalar> rhs_;
  CsrBlock diagonal_, offDiagonal_;  // the storage of A_: kept until A_ is destroyed
  PetscInt lastLocal_ = -1, lastGlobal_ = -1;
  Mat createMatrix(CsrBlock& diagonal, CsrBlock& offDiagonal, PetscInt local, PetscInt global) const;
  // Keeping the AMG hierarchy (-ppe_amg_reuse, docs/performance.md): the matrix it was built
  // from (its storage: swapped out of diagonal_ and offDiagonal_, no copy), its rows' particle
  // ids and first global row, the iterations of its first solve, its solves and their extra
  // iterations so far.
  PetscReal reuseCost_ = 0;
  CsrBlock setupDiagonal_, setupOffDiagonal_;
  // The off-diagonal block's global columns: PETSc renumbers the block's own array in place
  // (to its compacted off-process columns) when it creates the matrix.
  std::vector<PetscInt> offColumns_, setupOffColumns_;
  std::vector<std::int64_t> setupIds_;
  PetscInt setupFirst_ = 0, setupIterations_ = 0, cycleSolves_ = 0, cycleExtra_ = 0;
  bool keep_ = false;  // the next solve may keep the hierarchy (its rows permitting)
};

}  // namespace tsunagi
