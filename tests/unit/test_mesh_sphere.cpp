// LINK: tsunagi_core
// A sphere body from a mesh (an icosphere of 20480 triangles, radius 5 l0) against the sphere
// primitive and the analytic volume. At r = 5 l0 the lattice itself is the limit: the points
// (i + 1/2) l0 inside a ball of radius 5 about a cell corner number 552 (+5.4 % on
// 4/3 pi 125 = 523.6), about a lattice point 485 (-7.4 %); only the mean over positions is the
// volume. So the mesh must give the primitive's count at each position, and the mean over
// five positions must come within 1 % of the analytic volume.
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

TEST(MeshSphere, BodyVolumeAgainstPrimitiveAndAnalytic) {
  const double l0 = 0.01, r = 5 * l0;
  const std::string path = testing::TempDir() + "tsunagi_sphere_r1.stl";
  const auto tri = sphereTriangles({0, 0, 0}, 1.0, 5);
  ASSERT_TRUE(writeStl(path, tri, true));
  const auto mesh = SurfaceMesh::load(path, MeshPlacement{r, {}, {}});
  const double analytic = 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_EQ(mesh->triangles(), 20480u);
  EXPECT_NEAR(mesh->volume() / analytic, 1.0, 2e-3);  // the inscribed polyhedron

  // Centres across a lattice cell: a corner, a face centre and three in between. Not a lattice
  // point: 30 lattice points lie exactly on that sphere (3-4-5 and 5-0-0), where the
  // primitive's test r^2 < R^2 is decided by round-off (506 of 485 to 515) and the inscribed
  // polyhedron leaves them out (488).
  const double shifts[][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.25, 0, 0}, {0.25, 0.5, 0.75}, {0.75, 0.25, 0.5}};
  double meanMesh = 0;
  for (const auto& sh : shifts) {
    char c[96];
    std::snprintf(c, sizeof c, "[%.6f, %.6f, %.6f]", 0.2 + sh[0] * l0, 0.2 + sh[1] * l0, 0.2 + sh[2] * l0);
    const std::string head = "dimension: 3\nspacing: 0.01\ntime: {end: 0.01}\nbodies:\n  - {name: ball, density: 500, ";
    const std::size_t prim = rigidCount(head + "shape: sphere, radius: 0.05, center: " + c + "}\n");
    const std::size_t fromMesh =
        rigidCount(head + "shape: mesh, file: " + path + ", scale: 0.05, translate: " + c + "}\n");
    std::printf("centre %s: primitive %zu, mesh %zu particles (analytic %.1f)\n", c, prim, fromMesh, analytic / (l0 * l0 * l0));
    // The polyhedron lies inside the sphere, by at most r (1 - cos(edge angle / 2)) ~ 3e-4 r:
    // a lattice point that close to the sphere is rare; allow two.
    EXPECT_NEAR(static_cast<double>(fromMesh), static_cast<double>(prim), 2.0);
    meanMesh += static_cast<double>(fromMesh) / std::size(shifts);
  }
  EXPECT_NEAR(meanMesh * l0 * l0 * l0 / analytic, 1.0, 0.01);
}
