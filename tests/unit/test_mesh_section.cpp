// LINK: tsunagi_core
// The cut of a closed mesh by a plane y = const (MeshSection), what a 2D scene takes of a mesh:
// its area, its in-plane distance (not the 3D one, which is shorter where the surface is
// oblique to the plane), cuts through vertices and around holes, the empty cut, and a disk
// body from a cylinder mesh against the disk primitive. A cylinder of radius 5 l0 along y cut
// at its middle: the cut's 128-gon has pi r^2 sin(2 pi / 128) / (2 pi / 128) = 0.9996 pi r^2;
// the lattice points inside a disk of radius 5 l0 depend on where its centre lies in a cell
// (the lattice, not the mesh, sets that error), so each placement must give the primitive's
// count and the mean over five placements must come within 1 % of pi r^2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tsunagi/lattice.hpp"
#include "tsunagi/mesh.hpp"
#include "tsunagi/mesh_shapes.hpp"
#include "tsunagi/scene.hpp"
#include "rigid_count.hpp"

using namespace tsunagi;

namespace {
std::shared_ptr<const SurfaceMesh> meshOf(const Triangles& t) { return SurfaceMesh::fromTriangles(t.vertices, t.faces); }
}  // namespace

TEST(MeshSection, CylinderAlongYCutAtItsMiddleIsADisk) {
  const double l0 = 0.01, r = 5 * l0, disk = M_PI * r * r;
  const auto cylinder = meshOf(cylinderTriangles({0.3, 0.1, 0.4}, r, 0.2, 1, 128));
  ASSERT_TRUE(cylinder->closed());
  const auto cut = SurfaceMesh::section(cylinder, 0.1);
  ASSERT_FALSE(cut->empty());
  EXPECT_EQ(cut->segments(), 256u);  // both triangles of every side quad cross: half a chord each
  std::printf("cut of the 128-gon cylinder: area %.6e m^2, pi r^2 %.6e m^2 (%+.4f %%)\n", cut->area(), disk,
              100 * (cut->area() / disk - 1));
  EXPECT_NEAR(cut->area() / disk, 1.0, 0.01);
  EXPECT_NEAR(cut->centroid().x, 0.3, 1e-12);
  EXPECT_NEAR(cut->centroid().z, 0.4, 1e-12);
  EXPECT_NEAR(cut->lo().x, 0.3 - r, 1e-12);
  EXPECT_NEAR(cut->hi().z, 0.4 + r, 1e-12);

  // As a body of a 2D scene, against the disk primitive (a sphere body in 2D), at centres
  // across a lattice cell: a corner, an edge's middle and three in between. Not a lattice
  // point: 12 lattice points lie exactly on that circle (3-4-5 and 5-0), where the primitive's
  // r^2 < R^2 is decided by round-off and the inscribed 128-gon leaves them out (77 against 71
  // particles about the lattice point (0.205, 0.205)).
  const std::string path = testing::TempDir() + "tsunagi_cylinder_y.stl";
  ASSERT_TRUE(writeStl(path, cylinderTriangles({0, 0, 0}, 1.0, 4.0, 1, 128), true));
  const double shifts[][2] = {{0, 0}, {0.5, 0}, {0.25, 0}, {0.25, 0.5}, {0.75, 0.25}};
  double meanMesh = 0;
  for (const auto& sh : shifts) {
    const double x = 0.2 + sh[0] * l0, z = 0.2 + sh[1] * l0;
    char c[64], t[80];
    std::snprintf(c, sizeof c, "[%.6f, %.6f]", x, z);
    std::snprintf(t, sizeof t, "[%.6f, 0.7, %.6f]", x, z);  // across the plane: the cut stays the mid-plane's
    const std::string head = "dimension: 2\nspacing: 0.01\ntime: {end: 0.01}\nbodies:\n  - {name: disk, density: 500, ";
    const std::size_t prim = rigidCount(head + "shape: sphere, radius: 0.05, center: " + c + "}\n");
    const std::size_t fromMesh = rigidCount(head + "shape: mesh, file: " + path + ", scale: 0.05, translate: " + t + "}\n");
    std::printf("centre %s: disk primitive %zu, cylinder cut %zu particles (pi r^2 / l0^2 = %.2f)\n", c, prim, fromMesh,
                disk / (l0 * l0));
    // The 128-gon lies inside the circle by at most r (1 - cos(pi / 128)) = 1.5e-3 l0: a lattice
    // point that close to the circle is rare; allow one.
    EXPECT_NEAR(static_cast<double>(fromMesh), static_cast<double>(prim), 1.0);
    meanMesh += static_cast<double>(fromMesh) / std::size(shifts);
  }
  std::printf("mean over the centres: %.2f particles, %+.3f %% on pi r^2\n", meanMesh,
              100 * (meanMesh * l0 * l0 / disk - 1));
  EXPECT_NEAR(meanMesh * l0 * l0 / disk, 1.0, 0.01);
}

TEST(MeshSection, DistanceIsInThePlaneNotInSpace) {
  // A slab 0.04 m thick, rotated 60 degrees about x: the plane y = 0 cuts its faces along
  // z = +-0.02 / cos 60 = +-0.04 m. From (0, 0, 0.01) the cut lies 0.03 m away in the plane;
  // the slanted face, 0.03 cos 60 = 0.015 m away in space.
  Triangles slab = boxTriangles({-0.5, -0.1, -0.02}, {0.5, 0.1, 0.02});
  for (auto& v : slab.vertices) {
    const double c = 0.5, s = std::sqrt(3.0) / 2;
    v = {v.x, c * v.y - s * v.z, s * v.y + c * v.z};
  }
  const auto mesh = meshOf(slab);
  const auto cut = SurfaceMesh::section(mesh, 0.0);
  const Vec3 p{0, 0, 0.01};
  EXPECT_NEAR(cut->distanceWithin(p, 0.05), 0.03, 1e-12);
  EXPECT_NEAR(mesh->distance(p), 0.015, 1e-12);
  EXPECT_NEAR(cut->hi().z, 0.04, 1e-12);
  EXPECT_NEAR(cut->area(), 1.0 * 0.08, 1e-12);
  // Beyond the limit, or far from the cut: infinity, as SurfaceMesh::distanceWithin.
  EXPECT_TRUE(std::isinf(cut->distanceWithin(p, 0.02)));
  EXPECT_TRUE(cut->touchesSquare(p, 0.03 + 1e-9));
  EXPECT_FALSE(cut->touchesSquare(p, 0.03 - 1e-9));
  EXPECT_TRUE(cut->inside(p));
  EXPECT_FALSE(cut->inside({0, 0, 0.05}));
}

TEST(MeshSection, CutThroughVerticesAndAroundAHole) {
  // An icosphere has vertices on its equator y = 0: a cut through them counts them as above
  // the plane and still closes into one loop, a polygon just inside the circle.
  const double r = 0.05;
  const auto sphere = meshOf(sphereTriangles({0, 0, 0}, r, 4));
  const auto cut = SurfaceMesh::section(sphere, 0.0);
  ASSERT_FALSE(cut->empty());
  std::printf("icosphere (5120 triangles) cut through its equator: area %+.4f %% on pi r^2\n",
              100 * (cut->area() / (M_PI * r * r) - 1));
  EXPECT_NEAR(cut->area() / (M_PI * r * r), 1.0, 0.01);
  EXPECT_NEAR(cut->centroid().x, 0.0, 1e-6);
  EXPECT_NEAR(cut->centroid().z, 0.0, 1e-6);

  // A hollow box: the outer box and a cavity inside it (oriented into the solid): the cut's
  // area is the outer rectangle's less the cavity's, and the cavity is outside.
  Triangles shell = boxTriangles({0, 0, 0}, {0.1, 0.1, 0.1});
  const Triangles cavity = boxTriangles({0.02, 0.02, 0.03}, {0.07, 0.08, 0.09});
  const std::size_t base = shell.vertices.size();
  shell.vertices.insert(shell.vertices.end(), cavity.vertices.begin(), cavity.vertices.end());
  for (const auto& f : cavity.faces) shell.faces.push_back({base + f[0], base + f[1], base + f[2]});
  const auto hollow = meshOf(shell);
  ASSERT_TRUE(hollow->closed());
  const auto ring = SurfaceMesh::section(hollow, 0.05);
  EXPECT_NEAR(ring->area(), 0.1 * 0.1 - 0.05 * 0.06, 1e-12);
  EXPECT_EQ(ring->segments(), 16u);  // two rectangles, two triangles' segments per side
  EXPECT_TRUE(ring->inside({0.01, 0, 0.05}));
  EXPECT_FALSE(ring->inside({0.04, 0, 0.05}));
  EXPECT_NEAR(ring->distanceWithin({0.04, 0, 0.05}, 0.05), 0.02, 1e-12);  // to the cavity's wall x = 0.02
}

TEST(MeshSection, PlaneOutsideOrGrazingIsEmpty) {
  const auto box = meshOf(boxTriangles({0, 0, 0}, {0.1, 0.06, 0.1}));
  EXPECT_TRUE(SurfaceMesh::section(box, 0.07)->empty());
  EXPECT_TRUE(SurfaceMesh::section(box, -0.01)->empty());
  // Through the bottom face: every vertex counts as above the plane, nothing crosses.
  EXPECT_TRUE(SurfaceMesh::section(box, 0.0)->empty());
  EXPECT_FALSE(SurfaceMesh::section(box, 1e-9)->empty());
  EXPECT_NEAR(SurfaceMesh::section(box, 0.03)->area(), 0.01, 1e-15);
}
