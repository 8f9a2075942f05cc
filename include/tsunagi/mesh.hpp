#pragma once
// Closed triangle meshes as scene geometry (docs/scene.md, "shape: mesh"): read from STL
// (binary or ASCII) or OBJ, placed by scale, rotate, translate, and asked two questions by
// the lattice generation: is a point inside, and how far is it from the surface. Both are
// answered by CGAL (an AABB tree of the triangles and Side_of_triangle_mesh, which shoots
// rays through the same tree); docs/architecture.md says why CGAL. A 2D scene (the x-z plane)
// takes a mesh's cross-section by a plane y = const (MeshSection), asked the same questions in
// the plane. CGAL stays inside src/geometry/mesh.cpp: this header names no CGAL type. No MPI:
// every rank builds its own tree.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tsunagi/vec3.hpp"

namespace tsunagi {

/// How a mesh file's coordinates become scene coordinates:
///   p_scene = Rz(rotate.z) Ry(rotate.y) Rx(rotate.x) (scale p_file) + translate,
/// rotations in degrees about the scene's axes through the file's origin, x first.
struct MeshPlacement {
  double scale = 1;
  Vec3 rotateDegrees;
  Vec3 translate;
};

/// A mesh that cannot be read or used; the message names the file, the caller the key.
struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class MeshSection;

class SurfaceMesh {
 public:
  /// Read `path` (.stl binary or ASCII, .obj; by extension) and place it. Duplicate vertices
  /// are merged and degenerate triangles dropped (CGAL's polygon-soup repair), faces are
  /// oriented consistently where possible and polygons triangulated.
  static std::shared_ptr<const SurfaceMesh> load(const std::string& path, const MeshPlacement& placement = {});
  /// A mesh from triangles given in scene coordinates (tests, benchmarks).
  static std::shared_ptr<const SurfaceMesh> fromTriangles(const std::vector<Vec3>& vertices,
                                                          const std::vector<std::array<std::size_t, 3>>& triangles,
                                                          const std::string& name = "<triangles>");
  struct Impl;  // CGAL's mesh and tree (src/geometry/mesh.cpp)
  explicit SurfaceMesh(std::unique_ptr<Impl> impl, std::string name);
  ~SurfaceMesh();
  SurfaceMesh(const SurfaceMesh&) = delete;
  SurfaceMesh& operator=(const SurfaceMesh&) = delete;

  const std::string& name() const { return name_; }
  std::size_t triangles() const;
  std::size_t vertices() const;
  /// Edges with one face: 0 for a closed (watertight) mesh.
  std::size_t borderEdges() const;
  bool closed() const;
  /// Axis-aligned bounds of the vertices, m.
  Vec3 lo() const { return lo_; }
  Vec3 hi() const { return hi_; }
  /// Enclosed volume, m^3 (closed meshes; the absolute value, whatever the orientation).
  double volume() const;
  /// Centre of the enclosed volume, m (closed meshes).
  Vec3 centroid() const;
  /// Inside the closed surface or on it. Only for closed meshes (the caller checks closed()).
  bool inside(const Vec3& p) const;
  /// Euclidean distance from p to the nearest point of the surface, m.
  double distance(const Vec3& p) const;
  /// Whether a triangle meets the closed cube of half-edge `halfEdge` about p: the
  /// Chebyshev (L-infinity) distance to the surface is at most halfEdge.
  bool touchesCube(const Vec3& p, double halfEdge) const;
  /// The same where it is at most `limit`; +infinity where no triangle comes within the
  /// cube of half-edge `limit` about p. Far from the surface this costs a box query instead
  /// of a nearest-triangle search (in a sphere's centre every triangle is equally near).
  double distanceWithin(const Vec3& p, double limit) const;

  /// The cross-section of the closed mesh `mesh` by the plane y = `y`: what a 2D scene takes
  /// of it. Empty (MeshSection::empty()) when the plane misses the mesh or only grazes it (no
  /// enclosed area). A vertex in the plane counts as above it (the cut just below y).
  static std::shared_ptr<const MeshSection> section(const std::shared_ptr<const SurfaceMesh>& mesh, double y);

 private:
  std::unique_ptr<Impl> impl_;
  std::string name_;
  Vec3 lo_, hi_;
};

/// A closed mesh cut by the plane y = const: closed polygons in the x-z plane, the segments
/// where the triangles cross the plane (in an AABB tree), asked in the plane what a mesh is
/// asked in space. Points are given as Vec3 with their y ignored: a 2D lattice point (x, 0, z)
/// stands for (x, y(), z). Inside is the 3D mesh's inside at that point (the same
/// exact-predicate test as in 3D, so a cut needs no polygon test of its own); distances are to
/// the segments, in the plane: the wall layers of a 2D cut follow the cross-section, not the 3D
/// surface, which lies nearer where it is oblique to the plane.
class MeshSection {
 public:
  struct Impl;  // the segments and their AABB tree (src/geometry/mesh.cpp)
  MeshSection(std::unique_ptr<Impl> impl, std::shared_ptr<const SurfaceMesh> mesh, double y);
  ~MeshSection();
  MeshSection(const MeshSection&) = delete;
  MeshSection& operator=(const MeshSection&) = delete;

  /// The plane's y, m (scene coordinates).
  double y() const { return y_; }
  bool empty() const;
  /// Segments of the cut (one per triangle that crosses the plane).
  std::size_t segments() const;
  /// Bounds of the cut in x and z, m (y: 0, as a 2D scene's points).
  Vec3 lo() const { return lo_; }
  Vec3 hi() const { return hi_; }
  /// Area enclosed by the loops, m^2 (holes subtracted), and its centroid (x, 0, z), m.
  double area() const;
  Vec3 centroid() const;
  /// Inside the closed mesh at (p.x, y(), p.z), or on its surface.
  bool inside(const Vec3& p) const;
  /// In-plane distance from (p.x, p.z) to the nearest segment where it is at most `limit`;
  /// +infinity where no segment comes within the square of half-edge `limit` about p.
  double distanceWithin(const Vec3& p, double limit) const;
  /// Whether a segment meets the closed square of half-edge `halfEdge` about (p.x, p.z): the
  /// in-plane Chebyshev distance to the cut is at most halfEdge.
  bool touchesSquare(const Vec3& p, double halfEdge) const;

 private:
  std::unique_ptr<Impl> impl_;
  std::shared_ptr<const SurfaceMesh> mesh_;
  double y_;
  Vec3 lo_, hi_;
};

}  // namespace tsunagi
