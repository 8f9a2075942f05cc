#include "tsunagi/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

namespace tsunagi {

void NeighbourList::build(const Particles& p, double cutoff, int dimension) {
  cutoff_ = cutoff;
  const std::size_t n = p.size(), owned = p.numOwned;
  start_.assign(owned + 1, 0);
  index_.clear();
  if (n == 0) return;
  Vec3 lo = p.position[0], hi = p.position[0];
  for (const Vec3& x : p.position)
    for (int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], x[k]); hi[k] = std::max(hi[k], x[k]); }
  // Bins a hair wider than the cutoff: rounding in the bin index must never put a pair
  // closer than the cutoff two bins apart.
  const double edge = cutoff * (1.0 + 1e-12);
  long nb[3];
  for (int k = 0; k < 3; ++k) nb[k] = std::max(1L, static_cast<long>((hi[k] - lo[k]) / edge) + 1);
  if (dimension == 2) nb[1] = 1;
  const std::size_t nbins = static_cast<std::size_t>(nb[0] * nb[1] * nb[2]);
  auto binCoord = [&](const Vec3& x, int k) {
    return std::min(nb[k] - 1, static_cast<long>((x[k] - lo[k]) / edge));
  };
  auto binOf = [&](const Vec3& x) {
    return static_cast<std::size_t>((binCoord(x, 0) * nb[1] + binCoord(x, 1)) * nb[2] + binCoord(x, 2));
  };
  // Counting sort of particles into bins.
  binStart_.assign(nbins + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++binStart_[binOf(p.position[i]) + 1];
  for (std::size_t b = 0; b < nbins; ++b) binStart_[b + 1] += binStart_[b];
  binOrder_.resize(n);
  binFill_.assign(binStart_.begin(), binStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) binOrder_[binFill_[binOf(p.position[i])]++] = static_cast<std::uint32_t>(i);
  const double c2 = cutoff * cutoff;
  const long dyRange = dimension == 2 ? 0 : 1;
  // Positions copied in bin order, so that the candidates of a bin column are read as one
  // contiguous run; the three z-bins of an (x, y) column are adjacent in this numbering. The
  // pairs and their order are those of a scan bin by bin (the kernels' sums do not change).
  binned_.resize(n);
  for (std::size_t s = 0; s < n; ++s) binned_[s] = p.position[binOrder_[s]];
  index_.reserve(owned * (dimension == 2 ? 16 : 48));
  for (std::size_t i = 0; i < owned; ++i) {
    const Vec3& xi = p.position[i];
    const bool wallOnly = p.kind[i] == Kind::Dummy;
    const long cx = binCoord(xi, 0), cy = binCoord(xi, 1), cz = binCoord(xi, 2);
    const long zLo = std::max(0L, cz - 1), zHi = std::min(nb[2] - 1, cz + 1);
    for (long dx = -1; dx <= 1; ++dx) {
      const long bx = cx + dx;
      if (bx < 0 || bx >= nb[0]) continue;
      for (long dy = -dyRange; dy <= dyRange; ++dy) {
        const long by = cy + dy;
        if (by < 0 || by >= nb[1]) continue;
        const std::size_t column = static_cast<std::size_t>((bx * nb[1] + by) * nb[2]);
        const std::uint32_t sEnd = binStart_[column + static_cast<std::size_t>(zHi) + 1];
        for (std::uint32_t s = binStart_[column + static_cast<std::size_t>(zLo)]; s < sEnd; ++s) {
          if (norm2(binned_[s] - xi) >= c2) continue;
          const std::uint32_t j = binOrder_[s];
          if (j != i && (!wallOnly || p.kind[j] == Kind::Wall)) index_.push_back(j);
        }
      }
    }
    start_[i + 1] = index_.size();
  }
}

}  // namespace tsunagi
