#include "tsunagi/domain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tsunagi/mpi_check.hpp"

namespace tsunagi {
namespace {
// Work per particle for the partition and its imbalance: dummies only enter the neighbour
// search and the number density; wall particles have PPE rows, but about half a fluid row's
// entries (their dummy neighbours are no unknowns) and no gradient, shifting or collision;
// fluid and body particles do all of it. With equal weights the busier rank did 1.4x the mean
// matrix work; with a wall particle counted as a fluid one, the MatMult flops were 1.3x apart
// at 431k particles on 2 ranks, 1.2x with walls at half (docs/performance.md).
int workWeight(Kind k) {
  switch (k) {
    case Kind::Dummy: return 1;
    case Kind::Wall: return 2;
    default: return 4;
  }
}
}  // namespace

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
    if (dec_.grid().inside(p.position[i]))
      weights[static_cast<std::size_t>(dec_.blockOf(dec_.grid().wrap(p.position[i])))] += workWeight(p.kind[i]);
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

  // Imbalance of the work the partition balances (workWeight).
  auto load = [&p] {
    long long w = 0;
    for (std::size_t i = 0; i < p.numOwned; ++i) w += workWeight(p.kind[i]);
    return w;
  };
  long long owned = static_cast<long long>(p.numOwned), total = 0, mine = load(), maxLoad = 0, sumLoad = 0;
  TSUNAGI_MPI(MPI_Allreduce(&owned, &total, 1, MPI_LONG_LONG, MPI_SUM, comm_));
  TSUNAGI_MPI(MPI_Allreduce(&mine, &maxLoad, 1, MPI_LONG_LONG, MPI_MAX, comm_));
  TSUNAGI_MPI(MPI_Allreduce(&mine, &sumLoad, 1, MPI_LONG_LONG, MPI_SUM, comm_));
  const double meanLoad = static_cast<double>(sumLoad) / size_;
  stats_.imbalance = meanLoad > 0 ? maxLoad / meanLoad : 1.0;
  stats_.globalOwned = total;
  // Repartition when the imbalance passes the limit, but not again and again when the blocks
  // cannot do better (one small body alone in a large domain): after a repartition the bar
  // rises to 10 % above what it achieved.
  if (size_ > 1 && stats_.imbalance > std::max(imbalanceLimit_, repartitionBar_) && total > 0) {
    repartition(p);
    migrate(comm_, dec_, p);
    mine = load();
    TSUNAGI_MPI(MPI_Allreduce(&mine, &maxLoad, 1, MPI_LONG_LONG, MPI_MAX, comm_));
    stats_.imbalance = maxLoad / meanLoad;
    repartitionBar_ = stats_.imbalance > imbalanceLimit_ ? 1.1 * stats_.imbalance : 0.0;
  }

  buildHaloAndNeighbours(p);
  ++stats_.rebuilds;
}

void Domain::buildHaloAndNeighbours(Particles& p) {
  halo_.build(comm_, dec_, p);
  long long ghosts = static_cast<long long>(p.numGhosts());
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, &ghosts, 1, MPI_LONG_LONG, MPI_SUM, comm_));
  stats_.ghostFraction = stats_.globalOwned > 0 ? static_cast<double>(ghosts) / stats_.globalOwned : 0.0;

  if (neighboursNeeded_)
    neighbours_.build(p, re_ + skin_, dim_);
  else
    neighbours_.clear(p.numOwned);
  reference_.assign(p.position.begin(), p.position.begin() + static_cast<long>(p.numOwned));
}

void Domain::restore(Particles& p, const std::vector<Vec3>& reference, double repartitionBar,
                     const DomainStats& stats) {
  if (reference.size() != p.numOwned)
    throw std::invalid_argument("Domain::restore: " + std::to_string(reference.size()) + " reference positions for " +
                                std::to_string(p.numOwned) + " owned particles");
  p.removeGhosts();
  // Build at the positions of the last build, then put the current ones back: the halo sends
  // the same particles to the same ranks, and the list holds the same pairs in the same order.
  std::vector<Vec3> now = reference;
  std::swap(p.position, now);  // p.position: the last build's positions; now: the current ones
  stats_ = stats;               // the ghost fraction is taken over the saved global count
  buildHaloAndNeighbours(p);
  std::copy(now.begin(), now.end(), p.position.begin());
  halo_.forward(comm_, p, kAllFields);
  repartitionBar_ = repartitionBar;
}

void Domain::carryCounts(const DomainStats& saved) {
  stats_.removedFluid = saved.removedFluid;
  stats_.removedOther = saved.removedOther;
  stats_.rebuilds += saved.rebuilds;
  stats_.repartitions += saved.repartitions;
}

bool Domain::refresh(Particles& p, FieldMask mask, bool force) {
  // A forced rebuild skips the scan: the owned set may no longer be the one reference_ was
  // taken of (a checkpoint read on this rank).
  double maxMove2 = 0;
  for (std::size_t i = 0; !force && i < p.numOwned; ++i) {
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
