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
  // Bins of half the cutoff, and for each particle only the bins that can hold a point within
  // the cutoff of it: the columns (x, y) whose bin lies within the cutoff in the plane, and in
  // each column the z-bins of the chord through the sphere. That reads 2.4 times fewer
  // candidates in 3D than the 27 bins of edge cutoff (docs/performance.md, "Neighbour lists").
  const double edge = 0.5 * cutoff;
  long nb[3];
  for (int k = 0; k < 3; ++k) nb[k] = std::max(1L, static_cast<long>((hi[k] - lo[k]) / edge) + 1);
  if (dimension == 2) nb[1] = 1;
  const std::size_t nbins = static_cast<std::size_t>(nb[0] * nb[1] * nb[2]);
  // The bin of a coordinate; the same rounding for particles and for the search ranges, so
  // a point inside a range is in one of the range's bins (floor of a monotone expression).
  // (Truncation toward zero is the floor wherever the clamp at 0 does not decide.)
  const double perEdge = 1.0 / edge;
  auto binCoord = [&](double x, int k) {
    return std::clamp(static_cast<long>((x - lo[k]) * perEdge), 0L, nb[k] - 1);
  };
  auto binOf = [&](const Vec3& x) {
    return static_cast<std::size_t>((binCoord(x.x, 0) * nb[1] + (dimension == 2 ? 0 : binCoord(x.y, 1))) * nb[2] +
                                    binCoord(x.z, 2));
  };
  // Counting sort of particles into bins.
  binStart_.assign(nbins + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++binStart_[binOf(p.position[i]) + 1];
  for (std::size_t b = 0; b < nbins; ++b) binStart_[b + 1] += binStart_[b];
  binOrder_.resize(n);
  binFill_.assign(binStart_.begin(), binStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) binOrder_[binFill_[binOf(p.position[i])]++] = static_cast<std::uint32_t>(i);
  const double c2 = cutoff * cutoff;
  // Ranges are widened by a hair so that rounding never drops a bin that holds a pair; the
  // pair test itself is exact (|r| < cutoff), so a wider range only reads a few more points.
  const double reach = cutoff * (1.0 + 1e-9);
  // Positions copied in bin order, so that the candidates of a bin column are read as one
  // contiguous run; the z-bins of an (x, y) column are adjacent in this numbering.
  binned_.resize(n);
  for (std::size_t s = 0; s < n; ++s) binned_[s] = p.position[binOrder_[s]];
  // Rows are written without a branch per candidate (the store always happens, the end
  // advances only for a pair): with the tight ranges above 43 % of the candidates are
  // pairs, and a branch on each would be mispredicted often.
  wallBinned_.resize(n);
  for (std::size_t s = 0; s < n; ++s) wallBinned_[s] = p.kind[binOrder_[s]] == Kind::Wall;
  index_.resize(std::max<std::size_t>(index_.capacity(), owned * (dimension == 2 ? 16 : 48)));
  std::size_t end = 0;
  // Squared distance from coordinate x to the slab of bin b along axis k (0 inside it).
  auto gap2 = [&](double x, long b, int k) {
    const double below = lo[k] + static_cast<double>(b) * edge - x, above = x - (lo[k] + static_cast<double>(b + 1) * edge);
    const double g = std::max(0.0, std::max(below, above) - 1e-9 * edge);
    return g * g;
  };
  for (std::size_t i = 0; i < owned; ++i) {
    const Vec3 xi = p.position[i];
    const std::uint32_t self = static_cast<std::uint32_t>(i);
    const bool wallOnly = p.kind[i] == Kind::Dummy;
    const long bxLo = binCoord(xi.x - reach, 0), bxHi = binCoord(xi.x + reach, 0);
    const long byLo = dimension == 2 ? 0 : binCoord(xi.y - reach, 1), byHi = dimension == 2 ? 0 : binCoord(xi.y + reach, 1);
    for (long bx = bxLo; bx <= bxHi; ++bx) {
      const double gx2 = gap2(xi.x, bx, 0);
      for (long by = byLo; by <= byHi; ++by) {
        const double left = c2 - gx2 - (dimension == 2 ? 0.0 : gap2(xi.y, by, 1));
        if (left <= 0) continue;
        const double half = std::sqrt(left) * (1.0 + 1e-9);
        const std::size_t column = static_cast<std::size_t>((bx * nb[1] + by) * nb[2]);
        const std::uint32_t sBegin = binStart_[column + static_cast<std::size_t>(binCoord(xi.z - half, 2))];
        const std::uint32_t sEnd = binStart_[column + static_cast<std::size_t>(binCoord(xi.z + half, 2)) + 1];
        if (end + (sEnd - sBegin) > index_.size()) index_.resize(2 * index_.size() + (sEnd - sBegin));
        std::uint32_t* out = index_.data();
        for (std::uint32_t s = sBegin; s < sEnd; ++s) {
          const std::uint32_t j = binOrder_[s];
          const bool pair = (norm2(binned_[s] - xi) < c2) & (j != self) & (!wallOnly | (wallBinned_[s] != 0));
          out[end] = j;
          end += pair;
        }
      }
    }
    start_[i + 1] = end;
  }
  index_.resize(end);
}

}  // namespace tsunagi
