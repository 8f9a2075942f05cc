// RANKS: 1 2 3
// LINK: tsunagi_app
// Domain decomposition, halo and migration (domain.hpp, halo.hpp, decomposition.hpp) at 1,
// 2 and 3 ranks. Every rank can generate the whole cloud (positions and fields are
// functions of the global id), takes only the ids with id % size == rank, so the first
// distribution really scatters particles, and checks its own particles against an O(N^2)
// brute force over the whole cloud (with periodic images). The brute force does not depend
// on the rank count, so agreeing with it at 1, 2 and 3 ranks means the ranks agree.
//
// Every collective call is made by every rank in the same order; checks use EXPECT (no
// early return on one rank). A SIGALRM watchdog turns a hang into a failure.
#include "tsunagi/domain.hpp"

#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tsunagi/mps.hpp"

namespace {

using namespace tsunagi;

int rankOf() { int r = 0; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }
int sizeOf() { int s = 1; MPI_Comm_size(MPI_COMM_WORLD, &s); return s; }

constexpr double kL0 = 0.01, kReRatio = 2.1, kSkin = 0.3 * kL0, kImbalance = 1.25;

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
/// Uniform in [0, 1), a pure function of (seed, id, component).
double uniform(std::uint64_t seed, std::int64_t id, int c) {
  return static_cast<double>(splitmix(seed * 1000003u + static_cast<std::uint64_t>(id) * 7u + static_cast<std::uint64_t>(c)) >> 11) * 0x1.0p-53;
}

struct Case {
  std::string name;
  int dim;
  Box box;
  std::array<bool, 3> periodic;
  bool lattice;
  long n[3];            // lattice: points per axis (n[1] = 1 in 2D)
  std::int64_t count;   // random: number of particles
  std::uint64_t seed;

  std::int64_t total() const { return lattice ? n[0] * n[1] * n[2] : count; }
  double length(int k) const { return box.hi[k] - box.lo[k]; }
  Vec3 position(std::int64_t id) const {
    if (lattice) {
      const long i = static_cast<long>(id / (n[1] * n[2])), j = static_cast<long>((id / n[2]) % n[1]),
                 k = static_cast<long>(id % n[2]);
      return {box.lo.x + (i + 0.5) * kL0, dim == 3 ? box.lo.y + (j + 0.5) * kL0 : 0.0, box.lo.z + (k + 0.5) * kL0};
    }
    Vec3 x;
    for (int k = 0; k < 3; ++k) x[k] = box.lo[k] + length(k) * uniform(seed, id, k);
    if (dim == 2) x.y = 0;
    return x;
  }
  /// Every periodic image shift (including none).
  std::vector<Vec3> shifts() const {
    std::vector<Vec3> out{Vec3{}};
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const std::size_t m = out.size();
      for (std::size_t a = 0; a < m; ++a)
        for (double sgn : {1.0, -1.0}) {
          Vec3 s = out[a];
          s[k] = sgn * length(k);
          out.push_back(s);
        }
    }
    return out;
  }
};

Box box2(double xhi, double zhi) { return Box{Vec3{0, -0.5 * kL0, 0}, Vec3{xhi, 0.5 * kL0, zhi}}; }

std::vector<Case> cases() {
  const Box b3{Vec3{0, 0, 0}, Vec3{0.24, 0.12, 0.12}};
  std::vector<Case> c;
  c.push_back({"Lattice3D", 3, b3, {false, false, false}, true, {24, 12, 12}, 0, 0});
  c.push_back({"Lattice3DPeriodicY", 3, b3, {false, true, false}, true, {24, 12, 12}, 0, 0});
  c.push_back({"Random3DPeriodicY", 3, b3, {false, true, false}, false, {0, 0, 0}, 3000, 11});
  c.push_back({"Random3D", 3, Box{Vec3{-0.1, 0.2, -0.05}, Vec3{0.14, 0.32, 0.07}}, {false, false, false}, false, {0, 0, 0}, 3000, 12});
  // Quasi-2D flume: 3 particles across a periodic width of 3 l0 (one voxel, thinner than
  // twice the cutoff: a particle sees two images of the same neighbour).
  c.push_back({"Lattice3DNarrowPeriodicY", 3, Box{Vec3{0, 0, 0}, Vec3{0.24, 0.03, 0.12}}, {false, true, false}, true, {24, 3, 12}, 0, 0});
  c.push_back({"Lattice2DPeriodicX", 2, box2(0.48, 0.24), {true, false, false}, true, {48, 1, 24}, 0, 0});
  c.push_back({"Random2D", 2, box2(0.40, 0.20), {false, false, false}, false, {0, 0, 0}, 1500, 13});
  c.push_back({"Random2DPeriodicX", 2, box2(0.40, 0.20), {true, false, false}, false, {0, 0, 0}, 1500, 14});
  c.push_back({"Lattice2DNarrowPeriodicX", 2, box2(0.05, 0.30), {true, false, false}, true, {5, 1, 30}, 0, 0});
  return c;
}

/// This rank's share of the initial cloud: ids with id % size == rank.
Particles initialShare(const Case& cs) {
  Particles p;
  const int rank = rankOf(), size = sizeOf();
  for (std::int64_t id = rank; id < cs.total(); id += size) p.append(id, Kind::Fluid, -1, cs.position(id), Vec3{});
  p.numOwned = p.size();
  return p;
}

Domain makeDomain(const Case& cs) {
  return Domain(MPI_COMM_WORLD, cs.box, cs.periodic, cs.dim, kReRatio * kL0, kSkin, kImbalance);
}

/// All owned ids, gathered to rank 0 (empty elsewhere), sorted.
std::vector<std::int64_t> gatherIds(const Particles& p) {
  const int size = sizeOf();
  int n = static_cast<int>(p.numOwned);
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < size; ++r) { displs[r] = total; total += counts[r]; }
  std::vector<std::int64_t> all(rankOf() == 0 ? total : 0);
  MPI_Gatherv(p.id.data(), n, MPI_INT64_T, all.data(), counts.data(), displs.data(), MPI_INT64_T, 0, MPI_COMM_WORLD);
  std::sort(all.begin(), all.end());
  return all;
}

void expectAllIds(const Particles& p, std::int64_t total, const std::string& what) {
  const std::vector<std::int64_t> all = gatherIds(p);
  if (rankOf() != 0) return;
  ASSERT_EQ(static_cast<std::int64_t>(all.size()), total) << what;
  for (std::int64_t k = 0; k < total; ++k)
    if (all[static_cast<std::size_t>(k)] != k) {
      ADD_FAILURE() << what << ": ids differ from 0.." << total - 1 << " first at position " << k << " (" << all[k] << ")";
      return;
    }
}

// The kinds the migration test gives its particles (by id); the other tests keep all fluid.
Kind kindOf(std::int64_t id) { return static_cast<Kind>(id % 4); }

struct Reference {
  double nd = 0;
  int count = 0;                        // within re
  std::vector<std::int64_t> neighbours; // ids within re + skin (with multiplicity), sorted
};

/// Brute force over the whole cloud and every periodic image. Image distances are formed
/// as (x_j + shift) - x_i, exactly as the halo ships a shifted ghost, so the distances are
/// bitwise those the neighbour list sees. With `kinds`, a dummy particle's list holds only
/// wall particles and its number density is not computed (0), as NeighbourList::build and
/// numberDensity do.
Reference bruteForce(const Case& cs, const std::vector<Vec3>& all, std::int64_t i, bool kinds) {
  Reference ref;
  const double re = kReRatio * kL0, re2 = re * re, cut = re + kSkin, cut2 = cut * cut;
  const Vec3 xi = all[static_cast<std::size_t>(i)];
  const std::vector<Vec3> shifts = cs.shifts();
  const bool dummy = kinds && kindOf(i) == Kind::Dummy;
  for (std::size_t j = 0; j < all.size(); ++j)
    for (std::size_t s = 0; s < shifts.size(); ++s) {
      if (static_cast<std::int64_t>(j) == i && s == 0) continue;
      if (dummy) {
        if (kindOf(static_cast<std::int64_t>(j)) == Kind::Wall && norm2((all[j] + shifts[s]) - xi) < cut2)
          ref.neighbours.push_back(static_cast<std::int64_t>(j));
        continue;
      }
      const double r2 = norm2((all[j] + shifts[s]) - xi);
      if (r2 < cut2) ref.neighbours.push_back(static_cast<std::int64_t>(j));
      if (r2 < re2) {
        ref.nd += weight(std::sqrt(r2), re);
        ++ref.count;
      }
    }
  std::sort(ref.neighbours.begin(), ref.neighbours.end());
  return ref;
}

/// Number density of every owned particle, its neighbour count and its neighbour-list ids
/// against the brute force (by global id). Also checks ghost sanity. Returns the number of
/// owned particles checked (summed over ranks).
long expectNeighboursMatch(const Case& cs, Domain& dom, Particles& p, const std::vector<Vec3>& all,
                           const std::string& what, bool kinds = false) {
  const MpsConstants c = latticeConstants(cs.dim, kL0, kReRatio);
  std::vector<std::int32_t> count;
  numberDensity(p, dom.neighbours(), c, count);
  const std::vector<Vec3> shifts = cs.shifts();
  int bad = 0;
  auto fail = [&](const std::string& msg) {
    if (++bad <= 8) ADD_FAILURE() << what << " (rank " << rankOf() << "): " << msg;
  };
  // Ghosts: a valid id, at its particle's position plus a periodic shift, not a copy of an
  // own particle without shift, and no (id, shift) twice.
  std::map<std::pair<std::int64_t, std::size_t>, int> seen;
  std::vector<std::uint8_t> ownedHere(all.size(), 0);
  for (std::size_t i = 0; i < p.numOwned; ++i) ownedHere[static_cast<std::size_t>(p.id[i])] = 1;
  for (std::size_t g = p.numOwned; g < p.size(); ++g) {
    const std::int64_t id = p.id[g];
    if (id < 0 || id >= static_cast<std::int64_t>(all.size())) { fail("ghost with bad id " + std::to_string(id)); continue; }
    std::size_t which = shifts.size();
    for (std::size_t s = 0; s < shifts.size(); ++s)
      if (norm2(p.position[g] - (all[static_cast<std::size_t>(id)] + shifts[s])) == 0.0) which = s;
    if (which == shifts.size()) { fail("ghost " + std::to_string(id) + " is not at an image of its particle"); continue; }
    if (which == 0 && ownedHere[static_cast<std::size_t>(id)]) fail("ghost " + std::to_string(id) + " duplicates an owned particle");
    if (++seen[{id, which}] > 1) fail("ghost " + std::to_string(id) + " received twice with the same shift");
  }
  const Decomposition& dec = dom.decomposition();
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    const std::int64_t id = p.id[i];
    if (dec.ownerOf(p.position[i]) != rankOf()) fail("owned particle " + std::to_string(id) + " lies in another rank's block");
    if (norm2(p.position[i] - all[static_cast<std::size_t>(id)]) != 0.0) fail("particle " + std::to_string(id) + " moved");
    const Reference ref = bruteForce(cs, all, id, kinds);
    if (count[i] != ref.count)
      fail("particle " + std::to_string(id) + ": " + std::to_string(count[i]) + " neighbours within re, brute force " + std::to_string(ref.count));
    if (!(std::fabs(p.numberDensity[i] - ref.nd) <= 1e-12 * std::max(ref.nd, 1.0)))
      fail("particle " + std::to_string(id) + ": n = " + std::to_string(p.numberDensity[i]) + ", brute force " + std::to_string(ref.nd));
    std::vector<std::int64_t> got;
    for (const auto j : dom.neighbours().of(i)) got.push_back(p.id[j]);
    std::sort(got.begin(), got.end());
    if (got != ref.neighbours)
      fail("particle " + std::to_string(id) + ": neighbour list of " + std::to_string(got.size()) + " ids, brute force " +
           std::to_string(ref.neighbours.size()) + " within re + skin");
  }
  EXPECT_EQ(bad, 0) << what << " (rank " << rankOf() << ")";
  long checked = static_cast<long>(p.numOwned), total = 0;
  MPI_Allreduce(&checked, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

class DecompositionCase : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override { alarm(120); }
  void TearDown() override { alarm(0); }
};

// Tolerance for number densities: 1e-12 relative. The neighbour list and the brute force
// sum the same (bitwise equal) terms in different orders: rounding ~1e-15.
TEST_P(DecompositionCase, DistributeKeepsParticlesAndFindsEveryNeighbour) {
  const Case cs = GetParam();
  std::vector<Vec3> all(static_cast<std::size_t>(cs.total()));
  for (std::int64_t id = 0; id < cs.total(); ++id) all[static_cast<std::size_t>(id)] = cs.position(id);
  Particles p = initialShare(cs);
  Domain dom = makeDomain(cs);
  dom.distribute(p);
  EXPECT_EQ(dom.stats().globalOwned, cs.total());
  EXPECT_EQ(dom.stats().removedFluid + dom.stats().removedOther, 0);
  expectAllIds(p, cs.total(), cs.name + " after distribute");
  const long checked = expectNeighboursMatch(cs, dom, p, all, cs.name + " after distribute");
  EXPECT_EQ(checked, cs.total());
  // On a lattice, interior particles (and every particle across a periodic direction) have
  // exactly the lattice's n0: the images are placed right.
  if (cs.lattice) {
    const MpsConstants c = latticeConstants(cs.dim, kL0, kReRatio);
    long interior = 0, wrong = 0;
    for (std::size_t i = 0; i < p.numOwned; ++i) {
      bool deep = true;
      for (int k = 0; k < 3; ++k) {
        if (cs.periodic[k] || (cs.dim == 2 && k == 1)) continue;
        const double x = p.position[i][k];
        if (x - cs.box.lo[k] < 2.5 * kL0 || cs.box.hi[k] - x < 2.5 * kL0) deep = false;
      }
      if (!deep) continue;
      ++interior;
      if (std::fabs(p.numberDensity[i] - c.n0) > 1e-12 * c.n0) ++wrong;
    }
    long sums[2] = {interior, wrong};
    MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_GT(sums[0], 0);
    EXPECT_EQ(sums[1], 0) << cs.name << ": interior particles without n0";
  }
}

// ---- fields survive migration -----------------------------------------------------------

std::int32_t groupOf(std::int64_t id) { return static_cast<std::int32_t>(id % 7) - 1; }
Vec3 velocityOf(std::int64_t id) { return {1e-3 * static_cast<double>(id), -0.5 * static_cast<double>(id), std::sin(static_cast<double>(id))}; }
double pressureOf(std::int64_t id) { return 1000.0 + 0.25 * static_cast<double>(id); }
double ndOf(std::int64_t id) { return 3.0 + 1e-4 * static_cast<double>(id); }
std::uint8_t surfaceOf(std::int64_t id) { return static_cast<std::uint8_t>(id % 2); }
Vec3 offsetOf(std::int64_t id) { return Vec3{1.0, 2.0, -1.0} * (1e-3 * static_cast<double>(id)); }
std::int64_t rowOf(std::int64_t id) { return 5 * id + 1; }

/// Displacement of up to +-l0 per component (more than the skin, 0.3 l0).
Vec3 displacement(const Case& cs, std::int64_t id) {
  Vec3 d;
  for (int k = 0; k < 3; ++k) d[k] = kL0 * (2 * uniform(cs.seed + 99, id, k) - 1);
  if (cs.dim == 2) d.y = 0;
  return d;
}
/// Where the particle must end up: reflected at walls, wrapped across periodic sides.
Vec3 movedPosition(const Case& cs, std::int64_t id) {
  Vec3 x = cs.position(id) + displacement(cs, id);
  for (int k = 0; k < 3; ++k) {
    if (cs.dim == 2 && k == 1) continue;
    if (cs.periodic[k]) continue;  // wrapped by migration: see wrapped()
    if (x[k] < cs.box.lo[k]) x[k] = cs.box.lo[k] + (cs.box.lo[k] - x[k]);
    if (x[k] > cs.box.hi[k]) x[k] = cs.box.hi[k] - (x[k] - cs.box.hi[k]);
  }
  return x;
}
Vec3 wrapped(const Case& cs, Vec3 x) {
  for (int k = 0; k < 3; ++k) {
    if (!cs.periodic[k]) continue;
    if (x[k] < cs.box.lo[k]) x[k] += cs.length(k);
    else if (x[k] >= cs.box.hi[k]) x[k] -= cs.length(k);
  }
  return x;
}

TEST_P(DecompositionCase, MigrationCarriesEveryField) {
  const Case cs = GetParam();
  Particles p = initialShare(cs);
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    const std::int64_t id = p.id[i];
    p.kind[i] = kindOf(id);
    p.group[i] = groupOf(id);
    p.velocity[i] = velocityOf(id);
    p.pressure[i] = pressureOf(id);
    p.numberDensity[i] = ndOf(id);
    p.surface[i] = surfaceOf(id);
    p.offset[i] = offsetOf(id);
    p.ppeRow[i] = rowOf(id);
  }
  Domain dom = makeDomain(cs);
  dom.distribute(p);
  const long rebuilds = dom.stats().rebuilds;

  // A small move (below skin / 2 = 0.15 l0): no rebuild, the masked fields are forwarded.
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    p.position[i] += Vec3{0.1 * kL0, 0, 0};
    p.pressure[i] = -pressureOf(p.id[i]);
  }
  EXPECT_FALSE(dom.refresh(p, kPressure | kPosition));
  EXPECT_EQ(dom.stats().rebuilds, rebuilds);
  int bad = 0;
  for (std::size_t g = p.numOwned; g < p.size(); ++g)
    if (p.pressure[g] != -pressureOf(p.id[g])) ++bad;
  EXPECT_EQ(bad, 0) << "ghost pressures not forwarded";
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    p.position[i] -= Vec3{0.1 * kL0, 0, 0};
    p.pressure[i] = pressureOf(p.id[i]);
  }

  // A large move: every particle by up to l0 (> skin): the refresh must rebuild.
  for (std::size_t i = 0; i < p.numOwned; ++i) p.position[i] = movedPosition(cs, p.id[i]);
  EXPECT_TRUE(dom.refresh(p, kPosition));
  EXPECT_EQ(dom.stats().rebuilds, rebuilds + 1);
  EXPECT_EQ(dom.stats().globalOwned, cs.total());
  expectAllIds(p, cs.total(), cs.name + " after migration");

  std::vector<Vec3> all(static_cast<std::size_t>(cs.total()));
  for (std::int64_t id = 0; id < cs.total(); ++id) all[static_cast<std::size_t>(id)] = wrapped(cs, movedPosition(cs, id));
  bad = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // owned and ghosts: the halo ships all fields
    const std::int64_t id = p.id[i];
    const bool ok = p.kind[i] == kindOf(id) && p.group[i] == groupOf(id) && norm2(p.velocity[i] - velocityOf(id)) == 0 &&
                    p.pressure[i] == pressureOf(id) && p.numberDensity[i] == ndOf(id) && p.surface[i] == surfaceOf(id) &&
                    norm2(p.offset[i] - offsetOf(id)) == 0 && p.ppeRow[i] == rowOf(id);
    if (!ok && ++bad <= 5)
      ADD_FAILURE() << cs.name << " rank " << rankOf() << ": fields of particle " << id << (i < p.numOwned ? " (owned)" : " (ghost)")
                    << " changed in transit";
  }
  EXPECT_EQ(bad, 0);
  // Number density after the move against the brute force at the new positions (this also
  // checks the owned positions, bit for bit, and the ghost images).
  const long checked = expectNeighboursMatch(cs, dom, p, all, cs.name + " after migration", true);
  EXPECT_EQ(checked, cs.total());
}

// ---- restore from a checkpoint ----------------------------------------------------------

/// The neighbour list as global ids, row by row, in its order.
std::vector<std::vector<std::int64_t>> neighbourIds(const Domain& dom, const Particles& p) {
  std::vector<std::vector<std::int64_t>> rows(p.numOwned);
  for (std::size_t i = 0; i < p.numOwned; ++i)
    for (const std::uint32_t j : dom.neighbours().of(i)) rows[i].push_back(p.id[j]);
  return rows;
}

// A checkpoint written between rebuilds: the owned particles in their order, the positions
// of the last build, the partition and the statistics. Domain::restore on a fresh domain (as
// a restarted run has one) must give the very halo and neighbour list the running domain has,
// ghosts and pairs in the same order, so the two continue alike.
TEST_P(DecompositionCase, RestoreRebuildsTheSavedHaloAndNeighbourList) {
  const Case cs = GetParam();
  Particles p = initialShare(cs);
  Domain dom = makeDomain(cs);
  dom.distribute(p);
  // Moves below skin / 2 (0.15 l0): no rebuild; the ghosts follow by forwarding.
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    Vec3 d;
    for (int k = 0; k < 3; ++k) d[k] = 0.1 * kL0 * (2 * uniform(cs.seed + 7, p.id[i], k) - 1) / std::sqrt(3.0);
    if (cs.dim == 2) d.y = 0;
    p.position[i] += d;
    p.velocity[i] = velocityOf(p.id[i]);
  }
  EXPECT_FALSE(dom.refresh(p, kPosition | kVelocity));

  Particles saved = p;
  saved.removeGhosts();
  Particles q = initialShare(cs);
  Domain fresh = makeDomain(cs);
  fresh.distribute(q);  // what a restarted run has before it reads the checkpoint
  q = saved;
  fresh.decomposition().setOwners(dom.decomposition().owners());
  fresh.restore(q, dom.reference(), dom.repartitionBar(), dom.stats());

  ASSERT_EQ(q.size(), p.size()) << cs.name << " rank " << rankOf() << ": ghost count";
  int bad = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (q.id[i] != p.id[i] || norm2(q.position[i] - p.position[i]) != 0 || norm2(q.velocity[i] - p.velocity[i]) != 0) ++bad;
  EXPECT_EQ(bad, 0) << cs.name << ": particles or ghosts differ in order, position or velocity";
  EXPECT_EQ(neighbourIds(fresh, q), neighbourIds(dom, p)) << cs.name << ": neighbour lists differ";
  EXPECT_EQ(fresh.stats().rebuilds, dom.stats().rebuilds);
  EXPECT_EQ(fresh.stats().ghostFraction, dom.stats().ghostFraction);
  EXPECT_EQ(fresh.stats().globalOwned, dom.stats().globalOwned);
  EXPECT_EQ(fresh.reference().size(), dom.reference().size());

  // The next rebuild comes at the same step: the displacement is measured from the same build.
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    p.position[i] += Vec3{0.2 * kL0, 0, 0};
    q.position[i] += Vec3{0.2 * kL0, 0, 0};
  }
  EXPECT_TRUE(dom.refresh(p, kPosition));
  EXPECT_TRUE(fresh.refresh(q, kPosition));
  ASSERT_EQ(q.size(), p.size());
  EXPECT_EQ(q.id, p.id) << cs.name << ": the rebuilds differ";
}

TEST(DecompositionRemoval, ParticlesLeavingTheDomainAreCountedAndDropped) {
  alarm(120);
  // Every 50th particle leaves through the (non-periodic) top, one gets a NaN position:
  // they are removed and counted by kind, everything else stays.
  const Case cs = cases()[1];  // Lattice3DPeriodicY
  Particles p = initialShare(cs);
  for (std::size_t i = 0; i < p.numOwned; ++i) p.kind[i] = kindOf(p.id[i]);
  Domain dom = makeDomain(cs);
  dom.distribute(p);
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.id[i] % 50 == 0) p.position[i].z = cs.box.hi.z + 0.05;
    if (p.id[i] == 7) p.position[i].x = std::nan("");
  }
  EXPECT_TRUE(dom.refresh(p, kPosition));
  std::int64_t fluid = 0, other = 0;
  for (std::int64_t id = 0; id < cs.total(); ++id)
    if (id % 50 == 0 || id == 7) (kindOf(id) == Kind::Fluid ? fluid : other) += 1;
  EXPECT_EQ(dom.stats().removedFluid, fluid);
  EXPECT_EQ(dom.stats().removedOther, other);
  EXPECT_EQ(dom.stats().globalOwned, cs.total() - fluid - other);
  const std::vector<std::int64_t> ids = gatherIds(p);
  if (rankOf() == 0) {
    std::vector<std::int64_t> want;
    for (std::int64_t id = 0; id < cs.total(); ++id)
      if (!(id % 50 == 0 || id == 7)) want.push_back(id);
    EXPECT_EQ(ids, want);
  }
  alarm(0);
}

// ---- global row numbering ---------------------------------------------------------------

TEST_P(DecompositionCase, NumberRowsContiguousAndForwarded) {
  const Case cs = GetParam();
  Particles p = initialShare(cs);
  Domain dom = makeDomain(cs);
  dom.distribute(p);
  const int rank = rankOf(), size = sizeOf();
  std::vector<std::uint8_t> isRow(p.numOwned);
  for (std::size_t i = 0; i < p.numOwned; ++i) isRow[i] = p.id[i] % 3 != 0;
  for (std::size_t g = p.numOwned; g < p.size(); ++g) p.ppeRow[g] = -7;  // must be overwritten
  const RowRange rr = numberRows(MPI_COMM_WORLD, p, isRow);

  long long local = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) local += isRow[i];
  std::vector<long long> locals(size);
  MPI_Allgather(&local, 1, MPI_LONG_LONG, locals.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD);
  long long first = 0;
  for (int r = 0; r < rank; ++r) first += locals[r];
  std::int64_t expectedGlobal = 0;
  for (std::int64_t id = 0; id < cs.total(); ++id) expectedGlobal += id % 3 != 0;
  EXPECT_EQ(rr.first, first);
  EXPECT_EQ(rr.local, local);
  EXPECT_EQ(rr.global, expectedGlobal);
  std::int64_t next = rr.first;
  int bad = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    const std::int64_t want = isRow[i] ? next++ : -1;
    if (p.ppeRow[i] != want) ++bad;
  }
  EXPECT_EQ(bad, 0) << "rows not contiguous in owned order";
  EXPECT_EQ(next, rr.first + rr.local);

  // Every ghost gets its owner's row.
  dom.forward(p, kPpeRow);
  std::vector<std::int64_t> mine;
  for (std::size_t i = 0; i < p.numOwned; ++i) { mine.push_back(p.id[i]); mine.push_back(p.ppeRow[i]); }
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(size), displs(size);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < size; ++r) { displs[r] = total; total += counts[r]; }
  std::vector<std::int64_t> pairs(static_cast<std::size_t>(total));
  MPI_Allgatherv(mine.data(), n, MPI_INT64_T, pairs.data(), counts.data(), displs.data(), MPI_INT64_T, MPI_COMM_WORLD);
  std::vector<std::int64_t> rowById(static_cast<std::size_t>(cs.total()), -9);
  for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) rowById[static_cast<std::size_t>(pairs[k])] = pairs[k + 1];
  bad = 0;
  for (std::size_t g = p.numOwned; g < p.size(); ++g)
    if (p.ppeRow[g] != rowById[static_cast<std::size_t>(p.id[g])]) ++bad;
  EXPECT_EQ(bad, 0) << "ghosts without their owner's row";
  // Rows are a permutation of 0..global-1.
  if (rank == 0) {
    std::vector<std::int64_t> rows;
    for (auto r : rowById) if (r >= 0) rows.push_back(r);
    std::sort(rows.begin(), rows.end());
    ASSERT_EQ(static_cast<std::int64_t>(rows.size()), expectedGlobal);
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k] != static_cast<std::int64_t>(k)) { ADD_FAILURE() << "row " << k << " missing"; break; }
  }
}

INSTANTIATE_TEST_SUITE_P(Clouds, DecompositionCase, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

// ---- repartition --------------------------------------------------------------------------

class Repartition : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override { alarm(120); }
  void TearDown() override { alarm(0); }
};

TEST_P(Repartition, SkewedCloudIsRebalanced) {
  // A uniform random cloud, distributed, then squeezed into the low-x half of the domain:
  // the ranks owning that half get nearly everything. A forced refresh must repartition and
  // bring the imbalance (max / mean owned) below the Domain's threshold again. Measured:
  // 2 ranks 2.00 -> 1.03 (2D), 1.74 -> 1.09 (3D); 3 ranks 1.81 -> 1.04, 1.56 -> 1.15.
  const int dim = GetParam();
  Case cs = dim == 3 ? Case{"Skew3D", 3, Box{Vec3{0, 0, 0}, Vec3{0.48, 0.24, 0.24}}, {false, false, false}, false, {0, 0, 0}, 6000, 21}
                     : Case{"Skew2D", 2, box2(0.96, 0.48), {false, false, false}, false, {0, 0, 0}, 4000, 22};
  Particles p = initialShare(cs);
  Domain dom = makeDomain(cs);
  dom.distribute(p);
  const int size = sizeOf();
  if (size > 1) {
    EXPECT_LT(dom.stats().imbalance, kImbalance) << "uniform cloud after distribute";
  }
  const long parts = dom.stats().repartitions;
  for (std::size_t i = 0; i < p.numOwned; ++i) p.position[i].x = cs.box.lo.x + 0.5 * (p.position[i].x - cs.box.lo.x);
  // What the old partition would give: the test only means something if this is skewed.
  std::vector<long long> wouldOwn(size, 0);
  for (std::size_t i = 0; i < p.numOwned; ++i) ++wouldOwn[dom.decomposition().ownerOf(p.position[i])];
  MPI_Allreduce(MPI_IN_PLACE, wouldOwn.data(), size, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  const double skew = *std::max_element(wouldOwn.begin(), wouldOwn.end()) / (static_cast<double>(cs.total()) / size);
  if (size > 1) {
    EXPECT_GT(skew, kImbalance) << "the squeeze did not unbalance the ranks";
  }

  EXPECT_TRUE(dom.refresh(p, 0, true));
  expectAllIds(p, cs.total(), cs.name + " after repartition");
  EXPECT_EQ(dom.stats().globalOwned, cs.total());
  long long owned = static_cast<long long>(p.numOwned), maxOwned = 0;
  MPI_Allreduce(&owned, &maxOwned, 1, MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  const double imbalance = maxOwned / (static_cast<double>(cs.total()) / size);
  EXPECT_NEAR(dom.stats().imbalance, imbalance, 1e-12);
  if (size == 1) {
    EXPECT_EQ(dom.stats().imbalance, 1.0);
    EXPECT_EQ(dom.stats().repartitions, parts);  // nothing to balance on one rank
  } else {
    EXPECT_LT(dom.stats().imbalance, kImbalance) << "skew before " << skew;
    EXPECT_EQ(dom.stats().repartitions, parts + 1);
  }
  for (std::size_t i = 0; i < p.numOwned; ++i)
    if (dom.decomposition().ownerOf(p.position[i]) != rankOf()) { ADD_FAILURE() << "particle in a foreign block"; break; }
  // And the halo built on the new partition is complete (number density vs brute force).
  std::vector<Vec3> all(static_cast<std::size_t>(cs.total()));
  for (std::int64_t id = 0; id < cs.total(); ++id) {
    Vec3 x = cs.position(id);
    x.x = cs.box.lo.x + 0.5 * (x.x - cs.box.lo.x);
    all[static_cast<std::size_t>(id)] = x;
  }
  EXPECT_EQ(expectNeighboursMatch(cs, dom, p, all, cs.name + " after repartition"), cs.total());
}

INSTANTIATE_TEST_SUITE_P(Dim, Repartition, ::testing::Values(2, 3),
                         [](const ::testing::TestParamInfo<int>& info) { return info.param == 2 ? "D2" : "D3"; });

}  // namespace
