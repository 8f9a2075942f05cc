#pragma once
// Domain decomposition by voxel blocks: a voxel grid of edge >= re + skin over the domain,
// voxels grouped into blocks, blocks partitioned over ranks with METIS. The block -> rank
// map is replicated: every rank can tell the owner of any position.
#include <mpi.h>

#include <array>
#include <cstdint>
#include <vector>

#include "tsunagi/scene.hpp"
#include "tsunagi/vec3.hpp"

namespace tsunagi {

class VoxelGrid {
 public:
  VoxelGrid() = default;
  VoxelGrid(const Box& domain, double minEdge, std::array<bool, 3> periodic, int dimension);

  const Box& domain() const { return domain_; }
  long count(int k) const { return n_[k]; }
  double edge(int k) const { return edge_[k]; }
  bool periodic(int k) const { return periodic_[k]; }
  int dimension() const { return dim_; }
  double length(int k) const { return domain_.hi[k] - domain_.lo[k]; }

  /// Voxel coordinate of a position along k, clamped into the grid.
  long coord(const Vec3& x, int k) const;
  /// True if x lies inside the domain along every non-periodic axis.
  bool inside(const Vec3& x) const;
  /// Wrap x into the domain along periodic axes.
  Vec3 wrap(Vec3 x) const;

 private:
  Box domain_;
  long n_[3] = {1, 1, 1};
  double edge_[3] = {1, 1, 1};
  std::array<bool, 3> periodic_{false, false, false};
  int dim_ = 3;
};

class Decomposition {
 public:
  Decomposition() = default;
  Decomposition(const VoxelGrid& grid, int voxelsPerBlock, int numRanks);

  const VoxelGrid& grid() const { return grid_; }
  long numBlocks() const { return nb_[0] * nb_[1] * nb_[2]; }
  long blockCount(int k) const { return nb_[k]; }
  int voxelsPerBlock() const { return vpb_; }
  long blockOfVoxel(long vx, long vy, long vz) const;
  long blockOf(const Vec3& x) const;
  int ownerOfBlock(long b) const { return owner_[static_cast<std::size_t>(b)]; }
  int ownerOf(const Vec3& x) const { return ownerOfBlock(blockOf(x)); }
  const std::vector<int>& owners() const { return owner_; }
  void setOwners(std::vector<int> owners) { owner_ = std::move(owners); }

  /// Partition the block graph (26-neighbour adjacency, periodic wrap) with METIS, vertex
  /// weight = particles in the block + 1. Rank 0 partitions, the result is broadcast, so
  /// every rank holds the same map. Deterministic for given weights.
  void partition(MPI_Comm comm, const std::vector<std::int64_t>& blockWeights);

 private:
  VoxelGrid grid_;
  int vpb_ = 4;
  int ranks_ = 1;
  long nb_[3] = {1, 1, 1};
  std::vector<int> owner_;
};

}  // namespace tsunagi
