#include "tsunagi/decomposition.hpp"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tsunagi/mpi_check.hpp"

namespace tsunagi {

VoxelGrid::VoxelGrid(const Box& domain, double minEdge, std::array<bool, 3> periodic, int dimension)
    : domain_(domain), periodic_(periodic), dim_(dimension) {
  for (int k = 0; k < 3; ++k) {
    const double len = domain.hi[k] - domain.lo[k];
    if (dimension == 2 && k == 1) { n_[k] = 1; edge_[k] = len; continue; }
    if (periodic[k]) {
      // A whole number of voxels per period, each at least minEdge wide.
      n_[k] = std::max(1L, static_cast<long>(std::floor(len / minEdge)));
      edge_[k] = len / static_cast<double>(n_[k]);
    } else {
      n_[k] = std::max(1L, static_cast<long>(std::ceil(len / minEdge)));
      edge_[k] = minEdge;
    }
  }
}

long VoxelGrid::coord(const Vec3& x, int k) const {
  const long c = static_cast<long>(std::floor((x[k] - domain_.lo[k]) / edge_[k]));
  return std::clamp(c, 0L, n_[k] - 1);
}

bool VoxelGrid::inside(const Vec3& x) const {
  for (int k = 0; k < 3; ++k) {
    if (periodic_[k] || (dim_ == 2 && k == 1)) continue;
    if (!(x[k] >= domain_.lo[k] && x[k] <= domain_.hi[k])) return false;  // false for NaN too
  }
  return true;
}

Vec3 VoxelGrid::wrap(Vec3 x) const {
  for (int k = 0; k < 3; ++k) {
    if (!periodic_[k]) continue;
    const double len = length(k);
    if (x[k] < domain_.lo[k]) x[k] += len * std::ceil((domain_.lo[k] - x[k]) / len);
    if (x[k] >= domain_.hi[k]) x[k] -= len * std::floor((x[k] - domain_.lo[k]) / len);
  }
  return x;
}

Decomposition::Decomposition(const VoxelGrid& grid, int voxelsPerBlock, int numRanks)
    : grid_(grid), vpb_(voxelsPerBlock), ranks_(numRanks) {
  for (int k = 0; k < 3; ++k) nb_[k] = (grid.count(k) + vpb_ - 1) / vpb_;
  owner_.assign(static_cast<std::size_t>(numBlocks()), 0);
}

long Decomposition::blockOfVoxel(long vx, long vy, long vz) const {
  return ((vx / vpb_) * nb_[1] + vy / vpb_) * nb_[2] + vz / vpb_;
}

long Decomposition::blockOf(const Vec3& x) const {
  return blockOfVoxel(grid_.coord(x, 0), grid_.coord(x, 1), grid_.coord(x, 2));
}

void Decomposition::partition(MPI_Comm comm, const std::vector<std::int64_t>& weights) {
  const long nblocks = numBlocks();
  owner_.assign(static_cast<std::size_t>(nblocks), 0);
  if (ranks_ == 1) return;
  int rank = 0;
  TSUNAGI_MPI(MPI_Comm_rank(comm, &rank));
  int status = 0;
  if (rank == 0) {
    std::vector<idx_t> xadj{0}, adjncy, vwgt;
    xadj.reserve(static_cast<std::size_t>(nblocks) + 1);
    for (long bx = 0; bx < nb_[0]; ++bx)
      for (long by = 0; by < nb_[1]; ++by)
        for (long bz = 0; bz < nb_[2]; ++bz) {
          const long self = (bx * nb_[1] + by) * nb_[2] + bz;
          std::vector<idx_t> nbrs;
          for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dz = -1; dz <= 1; ++dz) {
                long c[3] = {bx + dx, by + dy, bz + dz};
                bool ok = true;
                for (int k = 0; k < 3; ++k) {
                  if (c[k] >= 0 && c[k] < nb_[k]) continue;
                  if (grid_.periodic(k) && nb_[k] > 2) c[k] = (c[k] + nb_[k]) % nb_[k];
                  else ok = false;
                }
                if (!ok) continue;
                const long other = (c[0] * nb_[1] + c[1]) * nb_[2] + c[2];
                if (other != self) nbrs.push_back(static_cast<idx_t>(other));
              }
          std::sort(nbrs.begin(), nbrs.end());
          nbrs.erase(std::unique(nbrs.begin(), nbrs.end()), nbrs.end());
          adjncy.insert(adjncy.end(), nbrs.begin(), nbrs.end());
          xadj.push_back(static_cast<idx_t>(adjncy.size()));
          vwgt.push_back(static_cast<idx_t>(weights[static_cast<std::size_t>(self)] + 1));
        }
    idx_t nvtxs = static_cast<idx_t>(nblocks), ncon = 1, nparts = ranks_, objval = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 7;  // deterministic
    options[METIS_OPTION_NUMBERING] = 0;
    std::vector<idx_t> part(static_cast<std::size_t>(nblocks), 0);
    if (nvtxs < nparts) {
      for (long b = 0; b < nblocks; ++b) part[b] = static_cast<idx_t>(b % ranks_);
    } else {
      const int rc = ranks_ <= 8
          ? METIS_PartGraphRecursive(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr,
                                     nullptr, &nparts, nullptr, nullptr, options, &objval, part.data())
          : METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr,
                                nullptr, &nparts, nullptr, nullptr, options, &objval, part.data());
      status = rc == METIS_OK ? 0 : rc;
    }
    for (long b = 0; b < nblocks; ++b) owner_[static_cast<std::size_t>(b)] = static_cast<int>(part[b]);
  }
  TSUNAGI_MPI(MPI_Bcast(&status, 1, MPI_INT, 0, comm));
  if (status != 0) throw std::runtime_error("METIS failed to partition the block graph (code " + std::to_string(status) + ")");
  TSUNAGI_MPI(MPI_Bcast(owner_.data(), static_cast<int>(nblocks), MPI_INT, 0, comm));
}

}  // namespace tsunagi
