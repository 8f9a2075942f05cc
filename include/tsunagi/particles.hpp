#pragma once
// Structure-of-arrays particle storage. Owned particles come first, ghosts after
// (LAMMPS/Cabana convention): indices [0, numOwned) are this rank's, [numOwned, size())
// are copies of other ranks' particles (or periodic images) kept current by the halo.
#include <cstdint>
#include <vector>

#include "tsunagi/vec3.hpp"

namespace tsunagi {

enum class Kind : std::uint8_t {
  Fluid = 0,
  Wall = 1,   // first wall layer: takes part in the PPE, carries the wall velocity
  Dummy = 2,  // layers behind the wall: fill the number density only
  Rigid = 3,  // particle of a rigid body (free, fixed or prescribed)
};

/// Bit mask of particle fields, used to choose what the halo forwards and migration moves.
enum Field : unsigned {
  kId = 1u << 0,
  kKind = 1u << 1,
  kGroup = 1u << 2,
  kPosition = 1u << 3,
  kVelocity = 1u << 4,
  kPressure = 1u << 5,
  kNumberDensity = 1u << 6,
  kSurface = 1u << 7,
  kOffset = 1u << 8,
  kPpeRow = 1u << 9,
  kAllFields = (1u << 10) - 1,
};
using FieldMask = unsigned;

struct Particles {
  std::vector<std::int64_t> id;     // global id, unique, independent of rank count
  std::vector<Kind> kind;
  std::vector<std::int32_t> group;  // Rigid: body index; Wall/Dummy: wave-maker index; else -1
  std::vector<Vec3> position;       // m
  std::vector<Vec3> velocity;       // m/s
  std::vector<double> pressure;     // Pa
  std::vector<double> numberDensity;  // PND n_i [-]
  std::vector<std::uint8_t> surface;  // 1: free surface (Dirichlet P = 0)
  std::vector<Vec3> offset;         // Rigid: body-frame offset from the centre of mass;
                                    // moving walls: rest position; else unused
  std::vector<std::int64_t> ppeRow; // global PPE row of this particle's pressure, -1 if none

  std::size_t numOwned = 0;

  std::size_t size() const { return id.size(); }
  std::size_t numGhosts() const { return size() - numOwned; }

  void resize(std::size_t n);
  void reserve(std::size_t n);
  /// Drop ghosts, keep owned particles.
  void removeGhosts() { resize(numOwned); }
  /// Append one particle (all fields) and return its index; does not change numOwned.
  std::size_t append(std::int64_t gid, Kind k, std::int32_t grp, const Vec3& x, const Vec3& v);
  /// Copy particle `from` over particle `to` (all fields).
  void copy(std::size_t from, std::size_t to);

  /// Calls f(std::vector<T>&) for each field selected by mask, in a fixed order.
  template <class F> void forEachField(FieldMask mask, F&& f) {
    if (mask & kId) f(id);
    if (mask & kKind) f(kind);
    if (mask & kGroup) f(group);
    if (mask & kPosition) f(position);
    if (mask & kVelocity) f(velocity);
    if (mask & kPressure) f(pressure);
    if (mask & kNumberDensity) f(numberDensity);
    if (mask & kSurface) f(surface);
    if (mask & kOffset) f(offset);
    if (mask & kPpeRow) f(ppeRow);
  }
  /// Bytes per particle for the fields in mask (message sizes, memory estimates).
  static std::size_t bytesPerParticle(FieldMask mask);
};

}  // namespace tsunagi
