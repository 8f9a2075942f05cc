#pragma once
// Triangulated primitives and STL writers: meshes for tests and benchmarks of
// tsunagi/mesh.hpp (a box, a sphere, a cylinder), written as files the scene reader then reads.
#include <array>
#include <string>
#include <vector>

#include "tsunagi/vec3.hpp"

namespace tsunagi {

struct Triangles {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::size_t, 3>> faces;  // outward-oriented (counter-clockwise seen from outside)
};

/// The 12 triangles of the box [lo, hi].
Triangles boxTriangles(const Vec3& lo, const Vec3& hi);
/// An icosphere: the icosahedron refined `level` times (20 * 4^level triangles), vertices on
/// the sphere (the polyhedron lies inside it).
Triangles sphereTriangles(const Vec3& center, double radius, int level);

/// A closed cylinder of `sides` side quads (two triangles each) and two fan caps, its axis along
/// `axis` (0 = x, 1 = y, 2 = z) through `center`, vertices on the circle of `radius` (the
/// polygon lies inside it), `length` from cap to cap.
Triangles cylinderTriangles(const Vec3& center, double radius, double length, int axis, int sides);

/// Write as STL, binary (80-byte header, float32) or ASCII. False if the file cannot be written.
bool writeStl(const std::string& path, const Triangles& t, bool binary);

}  // namespace tsunagi
