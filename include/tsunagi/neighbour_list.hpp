#pragma once
// Compact (CSR) neighbour lists of the owned particles into all local particles (owned and
// ghosts), from a bin grid of edge cutoff / 2, reading for each particle only the bins the
// sphere of the cutoff reaches. No communication.
#include <cstdint>
#include <span>
#include <vector>

#include "tsunagi/particles.hpp"

namespace tsunagi {

class NeighbourList {
 public:
  /// Pairs (i owned, j any, j != i) with |r_j - r_i| < cutoff at the time of the build. A
  /// dummy particle's row holds only its wall-particle neighbours: a dummy's one use of its
  /// neighbours is the wall pressure it takes (extrapolateDummyPressure); its number density
  /// is not needed, and a full row for every dummy (a third of a tank's particles) would be
  /// built, stored and read for nothing.
  void build(const Particles& p, double cutoff, int dimension);
  /// No pairs: `owned` empty rows (a scene without fluid reads no neighbours).
  void clear(std::size_t owned) {
    start_.assign(owned + 1, 0);
    index_.clear();
  }

  std::span<const std::uint32_t> of(std::size_t i) const {
    return {index_.data() + start_[i], index_.data() + start_[i + 1]};
  }
  std::size_t numRows() const { return start_.empty() ? 0 : start_.size() - 1; }
  std::size_t numEntries() const { return index_.size(); }
  double cutoff() const { return cutoff_; }

 private:
  std::vector<std::uint64_t> start_;
  std::vector<std::uint32_t> index_;
  std::vector<std::uint32_t> binStart_, binOrder_, binFill_;  // reused between builds
  std::vector<Vec3> binned_;  // positions in bin order, reused between builds
  std::vector<std::uint8_t> wallBinned_;  // 1 for a Wall particle, in bin order
  double cutoff_ = 0;
};

}  // namespace tsunagi
