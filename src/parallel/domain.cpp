#include "tsunagi/domain.hpp"

#include <algorithm>
#include <cmath>

#include "tsunagi/mpi_check.hpp"

namespace tsunagi {

Domain::Domain(MPI_Comm comm, const Box& box, std::array<bool, 3> periodic, int dimension, double re,
               double skin, double imbalanceLimit)
    : comm_(comm), dim_(dimension), re_(re), skin_(skin), imbalanceLimit_(imbalanceLimit) {
  TSUNAGI_MPI(MPI_Comm_rank(comm, &rank_));
  TSUNAGI_MPI(MPI_Comm_size(comm, &size_));
  const VoxelGrid grid(box, re + skin, periodic, dimension);
  // Blocks of 4 voxels per side: coarse enough for METIS, fine enough to balance.
  dec_ = Decomposition(grid, 4, size_);
}

void Domain::distribute(Particles& p) {
  repartition(p);
  rebuild(p);
}

void Domain::repartition(Particles& p) {
  std::vector<std::int64_t> weights(static_cast<std::size_t>(dec_.numBlocks()), 0);
  for (std::size_t i = 0; i < p.numOwned; ++i)
    if (dec_.grid().inside(p.position[i])) ++weights[static_cast<std::size_t>(dec_.blockOf(dec_.grid().wrap(p.position[i])))];
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, weights.data(), static_cast<int>(weights.size()), MPI_INT64_T, MPI_SUM, comm_));
  dec_.partition(comm_, weights);
  ++stats_.repartitions;
}

void Domain::rebuild(Particles& p) {
  const MigrationStats ms = migrate(comm_, dec_, p);
  long long removed[2] = {ms.removedFluid, ms.removedOther};
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, removed, 2, MPI_LONG_LONG, MPI_SUM, comm_));
  stats_.removedFluid += removed[0];
  stats_.removedOther += removed[1];

  long long owned = static_cast<long long>(p.numOwned), maxOwned = 0, total = 0;
  TSUNAGI_MPI(MPI_Allreduce(&owned, &maxOwned, 1, MPI_LONG_LONG, MPI_MAX, comm_));
  TSUNAGI_MPI(MPI_Allreduce(&owned, &total, 1, MPI_LONG_LONG, MPI_SUM, comm_));
  const double mean = static_cast<double>(total) / size_;
  stats_.imbalance = mean > 0 ? maxOwned / mean : 1.0;
  stats_.globalOwned = total;
  if (size_ > 1 && stats_.imbalance > imbalanceLimit_ && total > 0) {
    repartition(p);
    migrate(comm_, dec_, p);
    owned = static_cast<long long>(p.numOwned);
    TSUNAGI_MPI(MPI_Allreduce(&owned, &maxOwned, 1, MPI_LONG_LONG, MPI_MAX, comm_));
    stats_.imbalance = maxOwned / mean;
  }

  halo_.build(comm_, dec_, p);
  long long ghosts = static_cast<long long>(p.numGhosts());
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, &ghosts, 1, MPI_LONG_LONG, MPI_SUM, comm_));
  stats_.ghostFraction = total > 0 ? static_cast<double>(ghosts) / total : 0.0;

  neighbours_.build(p, re_ + skin_, dim_);
  reference_.assign(p.position.begin(), p.position.begin() + static_cast<long>(p.numOwned));
  ++stats_.rebuilds;
}

bool Domain::refresh(Particles& p, FieldMask mask, bool force) {
  double maxMove2 = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    const double d2 = norm2(p.position[i] - reference_[i]);
    if (!(d2 <= maxMove2)) maxMove2 = std::isnan(d2) ? INFINITY : d2;
  }
  int need = force || maxMove2 > 0.25 * skin_ * skin_ ? 1 : 0;
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, &need, 1, MPI_INT, MPI_MAX, comm_));
  if (need) {
    rebuild(p);
    return true;
  }
  halo_.forward(comm_, p, mask);
  return false;
}

}  // namespace tsunagi
