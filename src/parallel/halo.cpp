#include "tsunagi/halo.hpp"

#include <algorithm>
#include <cstring>
#include <map>

#include "tsunagi/mpi_check.hpp"

namespace tsunagi {
namespace {

// Periodic image code: base-3 digit per axis, 0 = none, 1 = +L, 2 = -L.
Vec3 shiftOf(std::uint8_t code, const Vec3& period) {
  Vec3 s;
  for (int k = 0; k < 3; ++k) {
    const int d = (code / (k == 0 ? 1 : k == 1 ? 3 : 9)) % 3;
    s[k] = d == 1 ? period[k] : d == 2 ? -period[k] : 0.0;
  }
  return s;
}

template <class T>
void packField(const std::vector<T>& v, const std::vector<std::uint32_t>& idx, std::vector<char>& buf) {
  const std::size_t at = buf.size();
  buf.resize(at + idx.size() * sizeof(T));
  char* out = buf.data() + at;
  for (std::size_t n = 0; n < idx.size(); ++n) std::memcpy(out + n * sizeof(T), &v[idx[n]], sizeof(T));
}

template <class T>
const char* unpackField(std::vector<T>& v, std::size_t start, std::size_t count, const char* in) {
  std::memcpy(static_cast<void*>(v.data() + start), in, count * sizeof(T));
  return in + count * sizeof(T);
}

/// Sparse all-to-all of byte buffers: counts by MPI_Alltoall, data point to point.
void sparseExchange(MPI_Comm comm, const std::vector<std::vector<char>>& out, std::vector<std::vector<char>>& in) {
  int size = 1;
  TSUNAGI_MPI(MPI_Comm_size(comm, &size));
  std::vector<long long> sendCount(size), recvCount(size);
  for (int r = 0; r < size; ++r) sendCount[r] = static_cast<long long>(out[r].size());
  TSUNAGI_MPI(MPI_Alltoall(sendCount.data(), 1, MPI_LONG_LONG, recvCount.data(), 1, MPI_LONG_LONG, comm));
  in.assign(size, {});
  std::vector<MPI_Request> req;
  for (int r = 0; r < size; ++r) {
    if (recvCount[r] == 0) continue;
    in[r].resize(static_cast<std::size_t>(recvCount[r]));
    req.emplace_back();
    TSUNAGI_MPI(MPI_Irecv(in[r].data(), static_cast<int>(recvCount[r]), MPI_BYTE, r, 71, comm, &req.back()));
  }
  for (int r = 0; r < size; ++r) {
    if (sendCount[r] == 0) continue;
    req.emplace_back();
    TSUNAGI_MPI(MPI_Isend(out[r].data(), static_cast<int>(sendCount[r]), MPI_BYTE, r, 71, comm, &req.back()));
  }
  TSUNAGI_MPI(MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE));
}

}  // namespace

void Halo::build(MPI_Comm comm, const Decomposition& dec, Particles& p) {
  int rank = 0, size = 1;
  TSUNAGI_MPI(MPI_Comm_rank(comm, &rank));
  TSUNAGI_MPI(MPI_Comm_size(comm, &size));
  p.removeGhosts();
  const VoxelGrid& g = dec.grid();
  for (int k = 0; k < 3; ++k) period_[k] = g.periodic(k) ? g.length(k) : 0.0;

  std::map<int, Route> byRank;
  const long dyRange = g.dimension() == 2 ? 0 : 1;
  std::vector<std::pair<int, std::uint8_t>> targets;
  // Along each axis, the distinct (block, periodic shift) of the voxels c - 1, c, c + 1: at
  // most two in the usual case, so a particle asks for the owners of at most 8 blocks, not of
  // its 27 neighbour voxels. A representative voxel stands for each block.
  struct AxisBlock { long voxel, block; std::uint8_t code; };
  const int vpb = dec.voxelsPerBlock();
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    AxisBlock axis[3][3];
    int count[3] = {0, 0, 0};
    bool none = false;
    for (int k = 0; k < 3; ++k) {
      const long c = g.coord(p.position[i], k);
      const long range = (k == 1 && dyRange == 0) ? 0 : 1;
      for (long d = -range; d <= range; ++d) {
        long v = c + d;
        std::uint8_t code = 0;
        if (v < 0 || v >= g.count(k)) {
          if (!g.periodic(k)) continue;
          // Crossing the low side: the neighbour sees this particle shifted by +L.
          const bool low = v < 0;
          v = low ? v + g.count(k) : v - g.count(k);
          code = static_cast<std::uint8_t>((low ? 1 : 2) * (k == 0 ? 1 : k == 1 ? 3 : 9));
        }
        const long b = v / vpb;
        bool seen = false;
        for (int m = 0; m < count[k]; ++m) seen = seen || (axis[k][m].block == b && axis[k][m].code == code);
        if (!seen) axis[k][count[k]++] = {v, b, code};
      }
      none = none || count[k] == 0;
    }
    targets.clear();
    for (int a = 0; !none && a < count[0]; ++a)
      for (int b = 0; b < count[1]; ++b)
        for (int e = 0; e < count[2]; ++e) {
          const std::uint8_t code = static_cast<std::uint8_t>(axis[0][a].code + axis[1][b].code + axis[2][e].code);
          const int owner = dec.ownerOfBlock(dec.blockOfVoxel(axis[0][a].voxel, axis[1][b].voxel, axis[2][e].voxel));
          if (owner == rank && code == 0) continue;
          targets.emplace_back(owner, code);
        }
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    for (const auto& [r, code] : targets) {
      Route& route = byRank[r];
      route.rank = r;
      route.index.push_back(static_cast<std::uint32_t>(i));
      route.shift.push_back(code);
    }
  }
  sends_.clear();
  for (auto& [r, route] : byRank) sends_.push_back(std::move(route));

  // Tell each destination how many ghosts to expect.
  std::vector<long long> sendCount(size, 0), recvCount(size, 0);
  for (const Route& s : sends_) sendCount[s.rank] = static_cast<long long>(s.index.size());
  TSUNAGI_MPI(MPI_Alltoall(sendCount.data(), 1, MPI_LONG_LONG, recvCount.data(), 1, MPI_LONG_LONG, comm));
  recvs_.clear();
  std::size_t start = p.numOwned;
  for (int r = 0; r < size; ++r) {
    if (recvCount[r] == 0) continue;
    Route rr;
    rr.rank = r;
    rr.recvCount = static_cast<std::size_t>(recvCount[r]);
    rr.recvStart = start;
    start += rr.recvCount;
    recvs_.push_back(std::move(rr));
  }
  numGhosts_ = start - p.numOwned;
  p.resize(start);
  exchange(comm, p, kAllFields);
}

void Halo::forward(MPI_Comm comm, Particles& p, FieldMask mask) { exchange(comm, p, mask); }

void Halo::exchange(MPI_Comm comm, Particles& p, FieldMask mask) {
  sendBuf_.resize(sends_.size());
  recvBuf_.resize(recvs_.size());
  const std::size_t bpp = Particles::bytesPerParticle(mask);
  std::vector<MPI_Request> req;
  req.reserve(sends_.size() + recvs_.size());
  for (std::size_t n = 0; n < recvs_.size(); ++n) {
    recvBuf_[n].resize(recvs_[n].recvCount * bpp);
    req.emplace_back();
    TSUNAGI_MPI(MPI_Irecv(recvBuf_[n].data(), static_cast<int>(recvBuf_[n].size()), MPI_BYTE, recvs_[n].rank, 72, comm, &req.back()));
  }
  for (std::size_t n = 0; n < sends_.size(); ++n) {
    const Route& s = sends_[n];
    std::vector<char>& buf = sendBuf_[n];
    buf.clear();
    buf.reserve(s.index.size() * bpp);
    p.forEachField(mask, [&](auto& v) { packField(v, s.index, buf); });
    if (mask & kPosition) {
      // Periodic images carry shifted positions; positions follow id, kind, group in the buffer.
      std::size_t posAt = 0;
      if (mask & kId) posAt += s.index.size() * sizeof(std::int64_t);
      if (mask & kKind) posAt += s.index.size() * sizeof(Kind);
      if (mask & kGroup) posAt += s.index.size() * sizeof(std::int32_t);
      for (std::size_t m = 0; m < s.index.size(); ++m) {
        if (s.shift[m] == 0) continue;
        Vec3 x;
        std::memcpy(&x, buf.data() + posAt + m * sizeof(Vec3), sizeof(Vec3));
        x += shiftOf(s.shift[m], period_);
        std::memcpy(buf.data() + posAt + m * sizeof(Vec3), &x, sizeof(Vec3));
      }
    }
    req.emplace_back();
    TSUNAGI_MPI(MPI_Isend(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, s.rank, 72, comm, &req.back()));
  }
  TSUNAGI_MPI(MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE));
  for (std::size_t n = 0; n < recvs_.size(); ++n) {
    const char* in = recvBuf_[n].data();
    const Route& r = recvs_[n];
    p.forEachField(mask, [&](auto& v) { in = unpackField(v, r.recvStart, r.recvCount, in); });
  }
}

MigrationStats migrate(MPI_Comm comm, const Decomposition& dec, Particles& p) {
  int rank = 0, size = 1;
  TSUNAGI_MPI(MPI_Comm_rank(comm, &rank));
  TSUNAGI_MPI(MPI_Comm_size(comm, &size));
  p.removeGhosts();
  MigrationStats st;
  const VoxelGrid& g = dec.grid();
  std::vector<std::vector<std::uint32_t>> leaving(size);
  std::vector<std::uint8_t> keep(p.numOwned, 1);
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (!g.inside(p.position[i])) {
      keep[i] = 0;
      ++st.removed;
      (p.kind[i] == Kind::Fluid ? st.removedFluid : st.removedOther) += 1;
      continue;
    }
    p.position[i] = g.wrap(p.position[i]);
    const int owner = dec.ownerOf(p.position[i]);
    if (owner != rank) {
      keep[i] = 0;
      leaving[owner].push_back(static_cast<std::uint32_t>(i));
      ++st.sent;
    }
  }
  std::vector<std::vector<char>> out(size), in;
  for (int r = 0; r < size; ++r) {
    if (leaving[r].empty()) continue;
    const std::uint64_t count = leaving[r].size();
    out[r].resize(sizeof count);
    std::memcpy(out[r].data(), &count, sizeof count);
    p.forEachField(kAllFields, [&](auto& v) { packField(v, leaving[r], out[r]); });
  }
  sparseExchange(comm, out, in);
  // Compact the particles that stay, keeping their order.
  std::size_t w = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (!keep[i]) continue;
    if (w != i) p.copy(i, w);
    ++w;
  }
  p.numOwned = w;
  p.resize(w);
  for (int r = 0; r < size; ++r) {
    if (in[r].empty()) continue;
    std::uint64_t count = 0;
    std::memcpy(&count, in[r].data(), sizeof count);
    const char* data = in[r].data() + sizeof count;
    const std::size_t start = p.size();
    p.resize(start + count);
    p.forEachField(kAllFields, [&](auto& v) { data = unpackField(v, start, count, data); });
    st.received += count;
  }
  p.numOwned = p.size();
  return st;
}

RowRange numberRows(MPI_Comm comm, Particles& p, const std::vector<std::uint8_t>& isRow) {
  long long local = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) local += isRow[i] ? 1 : 0;
  long long first = 0, global = 0;
  TSUNAGI_MPI(MPI_Exscan(&local, &first, 1, MPI_LONG_LONG, MPI_SUM, comm));
  int rank = 0;
  TSUNAGI_MPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) first = 0;  // MPI_Exscan leaves rank 0's result undefined
  TSUNAGI_MPI(MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm));
  std::int64_t next = first;
  for (std::size_t i = 0; i < p.numOwned; ++i) p.ppeRow[i] = isRow[i] ? next++ : -1;
  return {first, local, global};
}

}  // namespace tsunagi
