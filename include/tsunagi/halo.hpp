#pragma once
// Halo exchange and migration: small objects over the plain particle arrays (Cabana style).
// The physics never sees them; the Domain calls them between kernels.
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "tsunagi/decomposition.hpp"
#include "tsunagi/particles.hpp"

namespace tsunagi {

/// Ghost pattern: which owned particles go, as ghosts, to which rank (itself for periodic
/// images), with which periodic shift. Built from the voxel grid: a particle is sent to
/// every rank owning a voxel adjacent to its own (voxel edge >= re + skin).
class Halo {
 public:
  /// Drop the old ghosts, compute the pattern from the owned particles, and append the new
  /// ghosts with every field. Collective.
  void build(MPI_Comm comm, const Decomposition& dec, Particles& p);
  /// Refresh the selected fields of every ghost from its owner. Collective.
  void forward(MPI_Comm comm, Particles& p, FieldMask mask);
  std::size_t numGhosts() const { return numGhosts_; }
  std::size_t numNeighbourRanks() const { return sends_.size(); }

 private:
  struct Route {
    int rank;
    std::vector<std::uint32_t> index;  // owned particles to send
    std::vector<std::uint8_t> shift;   // periodic image code per particle (0: none)
    std::size_t recvCount = 0, recvStart = 0;  // ghosts from that rank, where they go
  };
  void exchange(MPI_Comm comm, Particles& p, FieldMask mask);

  std::vector<Route> sends_;          // one per destination (sorted by rank)
  std::vector<Route> recvs_;          // one per source (sorted by rank)
  Vec3 period_;                       // periodic lengths
  std::size_t numGhosts_ = 0;
  std::vector<std::vector<char>> sendBuf_, recvBuf_;
};

struct MigrationStats {
  std::size_t sent = 0, received = 0;
  std::size_t removed = 0;  // left the domain (counted, not a crash)
  std::int64_t removedFluid = 0, removedOther = 0;
};

/// Move owned particles that now lie in another rank's block to that rank, with every field;
/// wrap periodic positions; remove (and count) particles outside the domain. Collective.
/// Ghosts are dropped. Order of the remaining owned particles is kept; arrivals are appended
/// in source-rank order, so the result is deterministic.
MigrationStats migrate(MPI_Comm comm, const Decomposition& dec, Particles& p);

/// Contiguous global numbering of the owned particles for which isRow[i] is true:
/// offset from MPI_Exscan. Writes ppeRow for owned ones (-1 where not a row). Returns
/// {first row, number of local rows, global rows}. The caller forwards kPpeRow to ghosts.
struct RowRange { std::int64_t first = 0, local = 0, global = 0; };
RowRange numberRows(MPI_Comm comm, Particles& p, const std::vector<std::uint8_t>& isRow);

}  // namespace tsunagi
