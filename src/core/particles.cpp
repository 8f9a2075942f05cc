#include "tsunagi/particles.hpp"

namespace tsunagi {

void Particles::resize(std::size_t n) {
  forEachField(kAllFields, [n](auto& v) { v.resize(n); });
  if (numOwned > n) numOwned = n;
}

void Particles::reserve(std::size_t n) {
  forEachField(kAllFields, [n](auto& v) { v.reserve(n); });
}

std::size_t Particles::append(std::int64_t gid, Kind k, std::int32_t grp, const Vec3& x,
                              const Vec3& v) {
  id.push_back(gid);
  kind.push_back(k);
  group.push_back(grp);
  position.push_back(x);
  velocity.push_back(v);
  pressure.push_back(0.0);
  numberDensity.push_back(0.0);
  surface.push_back(0);
  offset.push_back(Vec3{});
  ppeRow.push_back(-1);
  return id.size() - 1;
}

void Particles::copy(std::size_t from, std::size_t to) {
  forEachField(kAllFields, [from, to](auto& v) { v[to] = v[from]; });
}

std::size_t Particles::bytesPerParticle(FieldMask mask) {
  std::size_t bytes = 0;
  Particles empty;
  empty.forEachField(mask, [&bytes](auto& v) { bytes += sizeof(typename std::decay_t<decltype(v)>::value_type); });
  return bytes;
}

}  // namespace tsunagi
