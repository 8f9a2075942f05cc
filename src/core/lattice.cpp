#include "tsunagi/lattice.hpp"

#include "tsunagi/mesh.hpp"
#include "tsunagi/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace tsunagi {
namespace {

bool active(const SceneSpec& s, int k) { return !(s.dimension == 2 && k == 1); }

/// Chebyshev layer (1, 2, ...) of a point outside the tank's inner box, counting only the
/// walled directions; 0 when inside. Tanks are open at the top: above the inner box there
/// is no wall, and walls end at the inner box's top.
int tankLayer(const SceneSpec& s, const Box& inner, const Vec3& p) {
  const double l0 = s.spacing;
  if (p.z > inner.hi.z) return -1;  // above the tank: not part of it
  int layer = 0;
  for (int k = 0; k < 3; ++k) {
    if (!active(s, k) || s.domain.periodic[k]) continue;
    double out = 0;
    if (p[k] < inner.lo[k]) out = inner.lo[k] - p[k];
    if (k != 2 && p[k] > inner.hi[k]) out = p[k] - inner.hi[k];
    if (out > 0) layer = std::max(layer, static_cast<int>(std::ceil(out / l0 - 1e-9)));
  }
  return layer;
}

/// Layer of a point inside a solid box, counted from its nearest face (1 = outermost);
/// 0 when outside. Faces along periodic directions do not count.
int solidLayer(const SceneSpec& s, const Box& b, const Vec3& p) {
  double depth = std::numeric_limits<double>::max();
  for (int k = 0; k < 3; ++k) {
    if (!active(s, k)) continue;
    if (p[k] < b.lo[k] || p[k] > b.hi[k]) return 0;
    if (s.domain.periodic[k]) continue;
    depth = std::min({depth, p[k] - b.lo[k], b.hi[k] - p[k]});
  }
  return std::max(1, static_cast<int>(std::ceil(depth / s.spacing - 1e-9)));
}

/// A mesh item's questions, asked of its 2D cut in a 2D scene (in the plane: the distance to
/// the cross-section, not to the 3D surface) and of the mesh itself in 3D.
bool meshInside(const SurfaceMesh& m, const MeshSection* cut, const Vec3& p) {
  return cut ? cut->inside(p) : m.inside(p);
}
double meshDistanceWithin(const SurfaceMesh& m, const MeshSection* cut, const Vec3& p, double limit) {
  return cut ? cut->distanceWithin(p, limit) : m.distanceWithin(p, limit);
}
bool meshTouches(const SurfaceMesh& m, const MeshSection* cut, const Vec3& p, double halfEdge) {
  return cut ? cut->touchesSquare(p, halfEdge) : m.touchesCube(p, halfEdge);
}

/// Layer of a point inside a solid mesh, counted from the surface as for a box (the distance
/// to the nearest face of a box is its distance to the surface): 0 when outside. Periodic
/// axes are not special for a mesh.
int meshSolidLayer(const SceneSpec& s, const GeometrySpec& g, const Vec3& p) {
  if (!g.box.contains(p) || !meshInside(*g.mesh, g.section.get(), p)) return 0;
  const int layers = wallLayers(s);  // deeper than this: only "deep" matters, not how deep
  const double d = meshDistanceWithin(*g.mesh, g.section.get(), p, (layers + 0.5) * s.spacing);
  if (!std::isfinite(d)) return layers + 1;
  return std::max(1, static_cast<int>(std::ceil(d / s.spacing - 1e-9)));
}

/// A tank from a mesh: the closed mesh is the wet region, open above its highest point. A
/// point outside it and not above that height is in layer L, the smallest L whose cube of
/// half-edge L l0 about the point meets the surface: the Chebyshev distance, as for a box
/// tank, whose corners are square. Far points (beyond the walls) get layers + 1.
int meshTankLayer(const SceneSpec& s, const GeometrySpec& g, const Vec3& p) {
  if (p.z > g.box.hi.z) return -1;
  const int layers = wallLayers(s);
  const double wall = (layers + 1e-9) * s.spacing;
  for (int k = 0; k < 3; ++k)
    if (p[k] < g.box.lo[k] - wall || p[k] > g.box.hi[k] + wall) return layers + 1;
  if (meshInside(*g.mesh, g.section.get(), p)) return 0;
  for (int L = 1; L <= layers; ++L)
    if (meshTouches(*g.mesh, g.section.get(), p, (L + 1e-9) * s.spacing)) return L;
  return layers + 1;
}

/// Layer of a point in a terrain's solid: below the surface, inside the footprint, above the
/// base. Counted as for a solid box from its nearest face: the surface (the Euclidean distance
/// to the polyline or to the triangles), the footprint's sides along non-periodic axes and a
/// given base; 0 when outside, layers + 1 when deeper than the wall layers.
int terrainSolidLayer(const SceneSpec& s, const GeometrySpec& g, const Vec3& p) {
  if (!g.box.contains(p)) return 0;
  const HeightField& t = *g.terrain;
  if (p.z > t.height(p.x, p.y)) return 0;
  const int layers = wallLayers(s);
  double depth = t.distanceWithin(p, (layers + 0.5) * s.spacing);
  for (int k = 0; k < 2; ++k) {
    if (!active(s, k) || s.domain.periodic[k]) continue;
    depth = std::min({depth, p[k] - g.box.lo[k], g.box.hi[k] - p[k]});
  }
  if (g.terrainBase) depth = std::min(depth, p.z - g.box.lo.z);
  if (!(depth <= (layers + 0.5) * s.spacing)) return layers + 1;
  return std::max(1, static_cast<int>(std::ceil(depth / s.spacing - 1e-9)));
}

int geometryTankLayer(const SceneSpec& s, const GeometrySpec& g, const Vec3& p) {
  return g.mesh ? meshTankLayer(s, g, p) : tankLayer(s, g.box, p);
}

int geometrySolidLayer(const SceneSpec& s, const GeometrySpec& g, const Vec3& p) {
  if (g.terrain) return terrainSolidLayer(s, g, p);
  return g.mesh ? meshSolidLayer(s, g, p) : solidLayer(s, g.box, p);
}

bool insideBody(const SceneSpec& s, const BodySpec& b, const Vec3& p) {
  const Vec3 r = p - b.center;
  switch (b.shape) {
    case BodyShape::Mesh:
      return bodyBounds(b).contains(p) && meshInside(*b.mesh, b.section.get(), p);
    case BodyShape::Box:
      for (int k = 0; k < 3; ++k)
        if (active(s, k) && !(r[k] >= -0.5 * b.size[k] - 1e-12 && r[k] < 0.5 * b.size[k] - 1e-12)) return false;
      return true;
    case BodyShape::Sphere:
      return norm2(r) < b.radius * b.radius;
    case BodyShape::Cylinder: {
      const int ax = s.dimension == 2 ? 1 : b.axis;
      double radial = 0;
      for (int k = 0; k < 3; ++k)
        if (k != ax && active(s, k)) radial += r[k] * r[k];
      return radial < b.radius * b.radius && (s.dimension == 2 || std::fabs(r[ax]) < 0.5 * b.length);
    }
  }
  return false;
}

bool insideHalfOpen(const SceneSpec& s, const Box& b, const Vec3& p) {
  for (int k = 0; k < 3; ++k)
    if (active(s, k) && !(p[k] >= b.lo[k] && p[k] < b.hi[k])) return false;
  return true;
}

}  // namespace

int wallLayers(const SceneSpec& s) {
  return 1 + static_cast<int>(std::floor(s.mps.reRatio + 1e-9));
}

namespace {
/// classifyPoint. With `meshPoints` (one count per geometry item) it also counts, for every
/// item from a mesh, whether p lies inside the mesh (in 2D its cut; a tank's: its wet region),
/// whatever then takes the point: an item thinner than the lattice has none (the generation
/// report). `fluidInside` (one entry per item) then keeps a fluid mesh's answer for the fluid
/// test below, which would otherwise ask the mesh a second time.
PointClass classify(const SceneSpec& s, const Vec3& p, std::int64_t* meshPoints, signed char* fluidInside) {
  const int layers = wallLayers(s);
  // Solids first: tank walls, solid boxes, paddles. The smallest layer wins where they meet.
  int best = std::numeric_limits<int>::max();
  std::int32_t bestGroup = -1;
  bool deep = false;  // deep inside a solid: not generated, and nothing else may take its place
  for (std::size_t gi = 0; gi < s.geometry.size(); ++gi) {
    const GeometrySpec& g = s.geometry[gi];
    int layer = 0;
    if (g.type == GeometryType::Tank) layer = geometryTankLayer(s, g, p);
    else if (g.type == GeometryType::SolidBox) layer = geometrySolidLayer(s, g, p);
    if (meshPoints && g.mesh) {
      if (g.type == GeometryType::Tank) meshPoints[gi] += layer == 0;  // a mesh tank's 0: inside its wet region
      else if (g.type == GeometryType::SolidBox) meshPoints[gi] += layer > 0;
      else {
        fluidInside[gi] = g.box.contains(p) && meshInside(*g.mesh, g.section.get(), p);
        meshPoints[gi] += fluidInside[gi];
      }
    }
    if (layer > 0 && layer <= layers && layer < best) { best = layer; bestGroup = -1; }
    if (g.type == GeometryType::SolidBox && layer > layers) deep = true;
  }
  for (std::size_t w = 0; w < s.waveMakers.size(); ++w) {
    const int layer = solidLayer(s, s.waveMakers[w].paddle, p);
    if (layer > 0 && layer <= layers && layer <= best) { best = layer; bestGroup = static_cast<std::int32_t>(w); }
  }
  if (best != std::numeric_limits<int>::max()) return {true, best == 1 ? Kind::Wall : Kind::Dummy, bestGroup};
  if (deep) return {false, Kind::Fluid, -1};
  for (const auto& w : s.waveMakers)
    if (solidLayer(s, w.paddle, p) > layers) return {false, Kind::Fluid, -1};
  for (std::size_t b = 0; b < s.bodies.size(); ++b)
    if (insideBody(s, s.bodies[b], p)) return {true, Kind::Rigid, static_cast<std::int32_t>(b)};
  for (std::size_t gi = 0; gi < s.geometry.size(); ++gi) {
    const GeometrySpec& g = s.geometry[gi];
    if (g.type != GeometryType::FluidBox) continue;
    const bool in = !g.mesh ? insideHalfOpen(s, g.box, p)
                    : meshPoints ? fluidInside[gi] != 0
                                 : g.box.contains(p) && meshInside(*g.mesh, g.section.get(), p);
    if (!in) continue;
    // Fluid only inside a tank's wet region when the point lies within a tank's walls.
    bool blocked = false;
    for (const auto& t : s.geometry)
      if (t.type == GeometryType::Tank && geometryTankLayer(s, t, p) > 0) blocked = true;
    if (!blocked) return {true, Kind::Fluid, -1};
  }
  return {false, Kind::Fluid, -1};
}
}  // namespace

PointClass classifyPoint(const SceneSpec& s, const Vec3& p) { return classify(s, p, nullptr, nullptr); }

namespace {
/// Lattice points (i + 1/2) l0 in [lo, hi] along axis k, with a point within round-off of a
/// face counted in (upper) or out (lower); a periodic axis holds its period's points.
double pointsAlong(const SceneSpec& s, int k, double lo, double hi, bool upper) {
  if (!active(s, k)) return 1;
  if (s.domain.periodic[k]) return std::round((s.domain.box.hi[k] - s.domain.box.lo[k]) / s.spacing);
  const double eps = upper ? 1e-9 : -1e-9;
  const double n = std::floor(hi / s.spacing - 0.5 + eps) - std::ceil(lo / s.spacing - 0.5 - eps) + 1;
  return std::max(0.0, n);
}
double pointsIn(const SceneSpec& s, const Box& b, bool upper) {
  double n = 1;
  for (int k = 0; k < 3; ++k) n *= pointsAlong(s, k, b.lo[k], b.hi[k], upper);
  return n;
}
/// Points of `outer` that are not in `inner` (at most).
double shellPoints(const SceneSpec& s, const Box& outer, const Box& inner) {
  return std::max(0.0, pointsIn(s, outer, true) - pointsIn(s, inner, false));
}
/// Points within `layers` spacings inside the faces of a solid box (at most).
double solidShellPoints(const SceneSpec& s, const Box& b, int layers) {
  Box core = b;
  for (int k = 0; k < 3; ++k) {
    if (!active(s, k) || s.domain.periodic[k]) continue;
    core.lo[k] += layers * s.spacing;
    core.hi[k] -= layers * s.spacing;
  }
  return shellPoints(s, b, core);
}
/// Points within `layers` spacings of a terrain's surface, sides and base (at most): the
/// lattice points of boxes that cover the surface's neighbourhood, of strips along the sides
/// and of a slab over the base, but never more than its whole box holds.
double terrainPoints(const SceneSpec& s, const GeometrySpec& g, int layers) {
  const double w = layers * s.spacing;
  double n = 0;
  for (const auto& [lo, hi] : g.terrain->coveringBoxes(w)) n += pointsIn(s, Box{lo, hi}, true);
  for (int k = 0; k < 2; ++k) {
    if (!active(s, k) || s.domain.periodic[k]) continue;
    Box side = g.box;
    side.hi[k] = side.lo[k] + w;
    n += pointsIn(s, side, true);
    side = g.box;
    side.lo[k] = side.hi[k] - w;
    n += pointsIn(s, side, true);
  }
  if (g.terrainBase) {
    Box base = g.box;
    base.hi.z = base.lo.z + w;
    n += pointsIn(s, base, true);
  }
  return std::min(n, pointsIn(s, g.box, true));
}
}  // namespace

double particleCountBound(const SceneSpec& s) {
  const int layers = wallLayers(s);
  const double wall = layers * s.spacing;
  double n = 0;
  for (const auto& g : s.geometry) {
    switch (g.type) {
      case GeometryType::FluidBox: n += pointsIn(s, g.box, true); break;
      case GeometryType::SolidBox:
        if (g.terrain) n += terrainPoints(s, g, layers);
        else n += g.mesh ? pointsIn(s, g.box, true) : solidShellPoints(s, g.box, layers);  // a mesh: its bounds
        break;
      case GeometryType::Tank: {
        Box outer = g.box;  // walls on the floor and the sides, up to the inner box's top
        for (int k = 0; k < 3; ++k) {
          if (!active(s, k) || (s.domain.periodic[k] && !g.mesh)) continue;
          outer.lo[k] -= wall;
          if (k != 2) outer.hi[k] += wall;
        }
        n += g.mesh ? pointsIn(s, outer, true) : shellPoints(s, outer, g.box);  // a mesh: all of its walls' bounds
        break;
      }
    }
  }
  for (const auto& w : s.waveMakers) n += solidShellPoints(s, w.paddle, layers);
  for (const auto& b : s.bodies) n += pointsIn(s, bodyBounds(b), true);
  return n;
}

LatticeBox latticeBounds(const SceneSpec& s) {
  const double l0 = s.spacing;
  const int layers = wallLayers(s);
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  auto grow = [&](const Box& b, double pad) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], b.lo[k] - pad);
      hi[k] = std::max(hi[k], b.hi[k] + pad);
    }
  };
  for (const auto& g : s.geometry) grow(g.box, g.type == GeometryType::Tank ? layers * l0 : 0.0);
  for (const auto& w : s.waveMakers) grow(w.paddle, 0.0);
  for (const auto& b : s.bodies) grow(bodyBounds(b), 0.0);
  // Lattice indices are 64-bit (a particle's id is its index in the box): an extent that
  // would overflow them is refused before any index is computed.
  constexpr double kMaxPoints = 4.6e18;  // just below 2^62
  double points = 1;
  for (int k = 0; k < 3; ++k) {
    if (!active(s, k)) continue;
    const bool periodic = s.domain.periodic[k];  // its indices start at the domain's edge
    const double a = std::fabs((periodic ? s.domain.box.lo[k] : lo[k]) / l0);
    const double b = std::fabs((periodic ? s.domain.box.hi[k] : hi[k]) / l0);
    points *= periodic ? std::fabs(s.domain.box.hi[k] - s.domain.box.lo[k]) / l0 : (hi[k] - lo[k]) / l0 + 3;
    if (!(a < kMaxPoints && b < kMaxPoints && points < kMaxPoints)) {
      std::ostringstream m;
      m << (s.spacingWhere.empty() ? s.file : s.spacingWhere) << ": key 'spacing': the lattice of l0 = " << l0
        << " m over the scene's extent " << extentText(Box{lo, hi}, s.dimension)
        << " has more points than the 64-bit particle ids can number (2^62); increase 'spacing' "
           "or bring the primitives closer together";
      throw SceneError(m.str());
    }
  }
  LatticeBox box{};
  for (int k = 0; k < 3; ++k) {
    if (!active(s, k)) { box.lo[k] = 0; box.n[k] = 1; continue; }
    if (s.domain.periodic[k]) {
      // The periodic direction holds exactly length / l0 points, starting at the domain edge.
      box.lo[k] = static_cast<std::int64_t>(std::llround(s.domain.box.lo[k] / l0));
      box.n[k] = static_cast<std::int64_t>(std::llround((s.domain.box.hi[k] - s.domain.box.lo[k]) / l0));
      continue;
    }
    box.lo[k] = static_cast<std::int64_t>(std::floor(lo[k] / l0 - 0.5 + 1e-9)) - 1;
    const std::int64_t last = static_cast<std::int64_t>(std::ceil(hi[k] / l0 - 0.5 - 1e-9)) + 1;
    box.n[k] = last - box.lo[k] + 1;
  }
  return box;
}

Box simulationDomain(const SceneSpec& s) {
  if (s.domain.given) {
    Box d = s.domain.box;
    if (s.dimension == 2) { d.lo.y = -0.5 * s.spacing; d.hi.y = 0.5 * s.spacing; }
    return d;
  }
  const LatticeBox lb = latticeBounds(s);
  const double l0 = s.spacing;
  Box d;
  for (int k = 0; k < 3; ++k) {
    d.lo[k] = (lb.lo[k]) * l0;
    d.hi[k] = (lb.lo[k] + lb.n[k]) * l0;
  }
  // Room for splashes: a tenth of the extent and at least four influence radii, more above.
  for (int k = 0; k < 3; ++k) {
    if (!active(s, k)) { d.lo[k] = -0.5 * l0; d.hi[k] = 0.5 * l0; continue; }
    const double pad = std::max(0.1 * (d.hi[k] - d.lo[k]), 4 * s.influenceRadius());
    d.lo[k] -= pad;
    d.hi[k] += k == 2 ? 3 * pad : pad;
  }
  return d;
}

Box bodyBounds(const BodySpec& b) {
  if (b.shape == BodyShape::Mesh) return b.section ? Box{b.section->lo(), b.section->hi()} : Box{b.mesh->lo(), b.mesh->hi()};
  Vec3 half = b.shape == BodyShape::Box ? 0.5 * b.size : Vec3{b.radius, b.radius, b.radius};
  if (b.shape == BodyShape::Cylinder) half[b.axis] = std::max(b.radius, 0.5 * b.length);
  return Box{b.center - half, b.center + half};
}

void generateParticles(const SceneSpec& s, int part, int parts, Particles& out, GenerationReport* report) {
  const LatticeBox lb = latticeBounds(s);
  const std::size_t nb = s.bodies.size();
  if (report) {
    report->bodyInSolid.assign(nb, 0);
    report->bodyPairOverlap.assign(nb * nb, 0);
    report->meshPoints.assign(s.geometry.size(), 0);
  }
  std::vector<signed char> fluidInside(s.geometry.size(), 0);
  const double l0 = s.spacing;
  // In 128 bits: n[0] (up to 2^62) times the rank must not overflow.
  const auto slab = [&](int r) { return static_cast<std::int64_t>(static_cast<__int128>(lb.n[0]) * r / parts); };
  const std::int64_t i0 = slab(part), i1 = slab(part + 1);
  for (std::int64_t i = i0; i < i1; ++i)
    for (std::int64_t j = 0; j < lb.n[1]; ++j)
      for (std::int64_t k = 0; k < lb.n[2]; ++k) {
        Vec3 p{(lb.lo[0] + i + 0.5) * l0, 0.0, (lb.lo[2] + k + 0.5) * l0};
        if (active(s, 1)) p.y = (lb.lo[1] + j + 0.5) * l0;
        const PointClass pc =
            classify(s, p, report ? report->meshPoints.data() : nullptr, report ? fluidInside.data() : nullptr);
        if (report && nb > 0) {
          int first = -1;
          for (std::size_t b = 0; b < nb; ++b) {
            if (!insideBody(s, s.bodies[b], p)) continue;
            if (pc.kind == Kind::Wall || pc.kind == Kind::Dummy || !pc.exists) ++report->bodyInSolid[b];
            if (first >= 0) ++report->bodyPairOverlap[static_cast<std::size_t>(first) * nb + b];
            else first = static_cast<int>(b);
          }
        }
        if (!pc.exists) continue;
        const std::int64_t gid = (i * lb.n[1] + j) * lb.n[2] + k;
        Vec3 v{};
        if (pc.kind == Kind::Rigid) v = s.bodies[pc.group].initialVelocity;
        const std::size_t at = out.append(gid, pc.kind, pc.group, p, v);
        if (pc.group >= 0 && pc.kind != Kind::Rigid) out.offset[at] = p;  // paddle rest position
      }
  out.numOwned = out.size();
}

}  // namespace tsunagi
