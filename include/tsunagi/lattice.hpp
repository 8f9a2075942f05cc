#pragma once
// Particle generation on a cubic (square in 2D) lattice of spacing l0 from the scene's
// primitives. Every primitive is sampled on one global lattice with points at
// (i + 1/2) l0, so fluid, walls and bodies meet without gaps or overlaps, and the global id
// of a particle is its lattice index: the same on any number of ranks.
#include <cstdint>

#include "tsunagi/particles.hpp"
#include "tsunagi/scene.hpp"

namespace tsunagi {

/// Layers of wall particles: one wall layer plus enough dummy layers to fill the
/// number density of the wall layer within re (floor(re / l0) dummy layers).
int wallLayers(const SceneSpec& scene);

/// The lattice index box that covers every primitive (with its wall layers). A box whose
/// indices or point count would not fit the 64-bit ids (an absurd spacing, or primitives
/// absurdly far apart) is a SceneError on the key 'spacing'.
struct LatticeBox {
  std::int64_t lo[3], n[3];  // first index and count per axis (n[1] == 1 in 2D)
  std::int64_t count() const { return n[0] * n[1] * n[2]; }
};
LatticeBox latticeBounds(const SceneSpec& scene);

/// An upper bound of the number of particles generateParticles makes, from the primitives'
/// extents divided by l0 without enumerating a point: the lattice points of every fluid box
/// and body's bounding box, and of the wall layers of every tank, solid box and paddle
/// (primitives that overlap count twice). In floating point: an absurd spacing gives a huge
/// number or infinity, never an overflow.
double particleCountBound(const SceneSpec& scene);

/// The simulation domain: the scene's `domain` if given, else the bounding box of all
/// particles padded by a margin (documented in docs/scene.md).
Box simulationDomain(const SceneSpec& scene);

/// Generate the particles whose lattice x-index lies in slab `part` of `parts` (ranks
/// generate disjoint slabs; the decomposition then sends each particle to its owner).
/// All generated particles are appended as owned. Rigid particles get group = body index,
/// paddle particles group = wave-maker index (kind Wall/Dummy), others -1.
/// What the generation of one slab found wrong (the caller reduces over ranks): lattice
/// points of a body taken by a wall/solid/paddle, and points inside two bodies; and for the
/// geometry items from meshes, the lattice points inside each (a solid's or a fluid's mesh, a
/// tank's wet region; in 2D the mesh's cut), before the priorities give them to one item: a
/// mesh thinner than the lattice has none.
struct GenerationReport {
  std::vector<std::int64_t> bodyInSolid;     // per body
  std::vector<std::int64_t> bodyPairOverlap; // nb x nb, [a * nb + b] for a < b
  std::vector<std::int64_t> meshPoints;      // per geometry item (0 for boxes and terrains)
};
void generateParticles(const SceneSpec& scene, int part, int parts, Particles& out,
                       GenerationReport* report = nullptr);

/// Axis-aligned bounds of a body's shape.
Box bodyBounds(const BodySpec& b);

/// Which kind a lattice point gets (or none): exposed for tests.
struct PointClass { bool exists; Kind kind; std::int32_t group; };
PointClass classifyPoint(const SceneSpec& scene, const Vec3& p);

}  // namespace tsunagi
