// Geometry from triangle meshes (shape: mesh): a mesh box gives the same particles, id for
// id and kind for kind, as the box primitive of the same size, as a solid (walls and dummy
// layers by distance to the surface), as a body and as a fluid region; at every rank count.
// The meshes are written here as STL files (ASCII and binary, in millimetres, rotated) and
// read back through the scene, so reading, placement and classification are all tested.
// In 2D the same meshes, extruded along y, are cut by a plane y = const: the cut gives the 2D
// box primitive's particles as a tank, a solid, a fluid and a body, also where the surface is
// oblique to the plane (a slab rotated about x: its layers follow the in-plane distance).
// The generation report counts the lattice points inside each geometry mesh over the ranks
// (none for a mesh thinner than the lattice: the warning of docs/scene.md).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tsunagi/lattice.hpp"
#include "tsunagi/mesh.hpp"
#include "tsunagi/mesh_shapes.hpp"
#include "tsunagi/scene.hpp"
#include "gather_particles.hpp"

using namespace tsunagi;

namespace {
using Record = GatheredParticle;
bool same(const Record& a, const Record& b) {
  return a.id == b.id && a.kind == b.kind && a.group == b.group && a.x == b.x && a.y == b.y && a.z == b.z;
}

std::vector<Record> generate(const std::string& yaml) {
  return gatherParticles(generateOwnSlab(parseScene(Config::fromString(yaml, "mesh_test.yaml"))));
}

/// Rank 0 writes the test's meshes; the others wait. Paths are absolute (the scene is a string).
std::string dir() {
  static std::string d;
  if (!d.empty()) return d;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  char tmpl[] = "/tmp/tsunagi_mesh_XXXXXX";
  std::string mine = rank == 0 ? std::string(mkdtemp(tmpl)) : std::string();
  int len = static_cast<int>(mine.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, MPI_COMM_WORLD);
  mine.resize(static_cast<std::size_t>(len));
  MPI_Bcast(mine.data(), len, MPI_CHAR, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    // A 20 x 60 x 30 mm block lying along y in the file, x along -y: rotate 90 degrees about z.
    EXPECT_TRUE(writeStl(mine + "/block_mm.stl", boxTriangles({0, -50, 0}, {60, -30, 30}), false));
    // The tank's 100 x 60 x 100 mm wet region, binary.
    EXPECT_TRUE(writeStl(mine + "/tank_mm.stl", boxTriangles({0, 0, 0}, {100, 60, 100}), true));
    // A 20 mm cube about the file's origin, binary.
    EXPECT_TRUE(writeStl(mine + "/cube_mm.stl", boxTriangles({-10, -10, -10}, {10, 10, 10}), true));
    // A slab 60 mm along x, 100 mm along y, 40 mm thick in z, in metres, to be rotated 60
    // degrees about x: the plane y = const then cuts its faces z = +-0.02 m obliquely, at
    // z = +-0.02 / cos 60 = +-0.04 m, where the 3D distance is half the in-plane one.
    EXPECT_TRUE(writeStl(mine + "/slab.stl", boxTriangles({0.02, -0.05, -0.02}, {0.08, 0.05, 0.02}), true));
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return d = mine;
}

const char* kHead = R"(
dimension: 3
spacing: 0.01
time: {end: 0.01}
geometry:
  - {type: tank,  min: [0, 0, 0], max: [0.1, 0.06, 0.1]}
)";
}  // namespace

TEST(MeshGeneration, MeshSolidIsTheBoxSolid) {
  const std::string boxes = std::string(kHead) + R"(
  - {type: fluid, min: [0, 0, 0], max: [0.1, 0.06, 0.05]}
  - {type: solid, min: [0.03, 0, 0], max: [0.05, 0.06, 0.03]}
)";
  const std::string mesh = std::string(kHead) + R"(
  - {type: fluid, min: [0, 0, 0], max: [0.1, 0.06, 0.05]}
  - {type: solid, shape: mesh, file: )" + dir() + R"(/block_mm.stl, scale: 0.001, rotate: [0, 0, 90]}
)";
  const auto a = generate(boxes), b = generate(mesh);
  ASSERT_GT(a.size(), 0u);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += !same(a[i], b[i]);
  EXPECT_EQ(differ, 0u);
  // The solid's wall and dummy layers are there: some particles of the block's region are Dummy.
  int dummiesInBlock = 0;
  for (const auto& r : b)
    dummiesInBlock += r.kind == static_cast<int>(Kind::Dummy) && r.x > 0.03 && r.x < 0.05 && r.z < 0.03;
  EXPECT_GT(dummiesInBlock, 0);
}

TEST(MeshGeneration, MeshBodyAndFluidAreTheBoxes) {
  const std::string boxes = std::string(kHead) + R"(
  - {type: fluid, min: [0.03, 0, 0], max: [0.05, 0.06, 0.03]}
bodies:
  - {name: cube, center: [0.07, 0.03, 0.07], size: [0.02, 0.02, 0.02], density: 500}
)";
  const std::string mesh = std::string(kHead) + R"(
  - {type: fluid, shape: mesh, file: )" + dir() + R"(/block_mm.stl, scale: 0.001, rotate: [0, 0, 90]}
bodies:
  - {name: cube, shape: mesh, file: )" + dir() + R"(/cube_mm.stl, scale: 0.001, rotate: [90, 0, 90],
     translate: [0.07, 0.03, 0.07], density: 500}
)";
  const auto a = generate(boxes), b = generate(mesh);
  ASSERT_GT(a.size(), 0u);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0, rigid = 0, fluid = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    differ += !same(a[i], b[i]);
    rigid += b[i].kind == static_cast<int>(Kind::Rigid);
    fluid += b[i].kind == static_cast<int>(Kind::Fluid);
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(rigid, 8u);           // 2 x 2 x 2 lattice points in the 20 mm cube
  EXPECT_EQ(fluid, 2u * 6 * 3);   // the 20 x 60 x 30 mm block
}

TEST(MeshGeneration, MeshTankIsTheBoxTank) {
  const std::string tail = R"(
  - {type: fluid, min: [0, 0, 0], max: [0.1, 0.06, 0.05]}
bodies:
  - {name: cube, center: [0.07, 0.03, 0.07], size: [0.02, 0.02, 0.02], density: 500}
)";
  const std::string mesh = R"(
dimension: 3
spacing: 0.01
time: {end: 0.01}
geometry:
  - {type: tank, shape: mesh, file: )" + dir() + R"(/tank_mm.stl, scale: 0.001}
)" + tail;
  const auto a = generate(std::string(kHead) + tail), b = generate(mesh);
  ASSERT_GT(a.size(), 0u);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0, walls = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    differ += !same(a[i], b[i]);
    walls += b[i].kind == static_cast<int>(Kind::Wall) || b[i].kind == static_cast<int>(Kind::Dummy);
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(walls, 16u * 12 * 13 - 10u * 6 * 10);  // (10+6) x (6+6) x (10+3) less the wet region
}

TEST(MeshGeneration, MeshReportsItsVolumeAndPlacement) {
  const auto m = SurfaceMesh::load(dir() + "/block_mm.stl", MeshPlacement{0.001, {0, 0, 90}, {1, 2, 3}});
  EXPECT_TRUE(m->closed());
  EXPECT_EQ(m->triangles(), 12u);
  EXPECT_NEAR(m->volume(), 0.02 * 0.06 * 0.03, 1e-12);
  EXPECT_NEAR(m->lo().x, 1.03, 1e-12);
  EXPECT_NEAR(m->hi().y, 2.06, 1e-12);
  EXPECT_NEAR(m->centroid().z, 3.015, 1e-12);
  EXPECT_TRUE(m->inside({1.04, 2.03, 3.01}));
  EXPECT_FALSE(m->inside({1.06, 2.03, 3.01}));
  EXPECT_NEAR(m->distance({1.04, 2.03, 3.01}), 0.01, 1e-12);
}

// ---- 2D: the cut of a mesh by a plane y = const ----

namespace {
const char* kHead2d = R"(
dimension: 2
spacing: 0.01
time: {end: 0.01}
geometry:
  - {type: tank,  min: [0, 0], max: [0.1, 0.1]}
)";

/// Particles of the two scenes, id for id; the number that differ.
std::size_t differences(const std::vector<Record>& a, const std::vector<Record>& b) {
  EXPECT_EQ(a.size(), b.size());
  if (a.size() != b.size()) return a.size() + b.size();
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += !same(a[i], b[i]);
  return differ;
}

std::size_t countKind(const std::vector<Record>& r, Kind k) {
  return static_cast<std::size_t>(std::count_if(r.begin(), r.end(), [&](const Record& q) { return q.kind == static_cast<int>(k); }));
}
}  // namespace

TEST(MeshGeneration2d, CutSolidIsTheBoxSolid) {
  // The block (x [30, 50] mm, y [0, 60] mm, z [0, 30] mm after its rotation), cut at its
  // mid-plane y = 0.03 m by default and at y = 0.001 m near its end: the 2D solid box both times.
  const std::string boxes = std::string(kHead2d) + R"(
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
  - {type: solid, min: [0.03, 0], max: [0.05, 0.03]}
)";
  const std::string mesh = std::string(kHead2d) + R"(
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
  - {type: solid, shape: mesh, file: )" + dir() + R"(/block_mm.stl, scale: 0.001, rotate: [0, 0, 90]}
)";
  const auto a = generate(boxes), b = generate(mesh);
  ASSERT_GT(a.size(), 0u);
  EXPECT_EQ(differences(a, b), 0u);
  EXPECT_EQ(differences(a, generate(mesh.substr(0, mesh.size() - 2) + ", cut_y: 0.001}\n")), 0u);
  EXPECT_GT(countKind(b, Kind::Dummy), 0u);
}

TEST(MeshGeneration2d, CutBodyAndFluidAreTheBoxes) {
  const std::string boxes = std::string(kHead2d) + R"(
  - {type: fluid, min: [0.03, 0], max: [0.05, 0.03]}
bodies:
  - {name: cube, center: [0.07, 0.07], size: [0.02, 0.02], density: 500}
)";
  // The cube's translate in 2D form, [x, z]: its mid-plane is then y = 0.
  const std::string mesh = std::string(kHead2d) + R"(
  - {type: fluid, shape: mesh, file: )" + dir() + R"(/block_mm.stl, scale: 0.001, rotate: [0, 0, 90]}
bodies:
  - {name: cube, shape: mesh, file: )" + dir() + R"(/cube_mm.stl, scale: 0.001, rotate: [90, 0, 90],
     translate: [0.07, 0.07], density: 500}
)";
  const auto a = generate(boxes), b = generate(mesh);
  ASSERT_GT(a.size(), 0u);
  EXPECT_EQ(differences(a, b), 0u);
  EXPECT_EQ(countKind(b, Kind::Rigid), 4u);      // 2 x 2 lattice points in the 20 mm square
  EXPECT_EQ(countKind(b, Kind::Fluid), 2u * 3);  // the 20 x 30 mm block
  // The body's nominal centre is the cut's area centroid.
  const SceneSpec s = parseScene(Config::fromString(mesh, "mesh_test.yaml"));
  EXPECT_NEAR(s.bodies[0].center.x, 0.07, 1e-12);
  EXPECT_NEAR(s.bodies[0].center.z, 0.07, 1e-12);
  EXPECT_EQ(s.bodies[0].center.y, 0.0);
}

TEST(MeshGeneration2d, CutTankIsTheBoxTank) {
  const std::string tail = R"(
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
bodies:
  - {name: cube, center: [0.07, 0.07], size: [0.02, 0.02], density: 500}
)";
  const std::string mesh = R"(
dimension: 2
spacing: 0.01
time: {end: 0.01}
geometry:
  - {type: tank, shape: mesh, file: )" + dir() + R"(/tank_mm.stl, scale: 0.001, cut_y: 0.02}
)" + tail;
  const auto a = generate(std::string(kHead2d) + tail), b = generate(mesh);
  ASSERT_GT(a.size(), 0u);
  EXPECT_EQ(differences(a, b), 0u);
  EXPECT_EQ(countKind(b, Kind::Wall) + countKind(b, Kind::Dummy), 16u * 13 - 10u * 10);  // (10+6) x (10+3) less the wet region
}

TEST(MeshGeneration2d, ObliqueCutLayersFollowTheInPlaneDistance) {
  // The slab rotated 60 degrees about x and cut at its mid-plane y = 0.03 m is the rectangle
  // x [0.02, 0.08] m, z [0.01, 0.09] m. Its wall and dummy layers are those of the 2D solid
  // box there only if a point's layer is its distance to the cut's segments: the 3D distance
  // to the slanted faces is half of it (layer 1 where the box has layers 1 and 2).
  const std::string head = R"(
dimension: 2
spacing: 0.01
time: {end: 0.01}
geometry:
  - {type: tank,  min: [0, 0], max: [0.2, 0.2]}
  - {type: fluid, min: [0, 0], max: [0.2, 0.1]}
)";
  const auto a = generate(head + "  - {type: solid, min: [0.02, 0.01], max: [0.08, 0.09]}\n");
  const auto b = generate(head + "  - {type: solid, shape: mesh, file: " + dir() +
                          "/slab.stl, rotate: [60, 0, 0], translate: [0, 0.03, 0.05]}\n");
  ASSERT_GT(a.size(), 0u);
  EXPECT_EQ(differences(a, b), 0u);
  std::size_t walls = 0, dummies = 0;  // of the rectangle's 6 x 8 points, all within its 3 layers
  for (const auto& r : b) {
    if (!(r.x > 0.02 && r.x < 0.08 && r.z > 0.01 && r.z < 0.09)) continue;
    walls += r.kind == static_cast<int>(Kind::Wall);
    dummies += r.kind == static_cast<int>(Kind::Dummy);
  }
  EXPECT_EQ(walls, 2u * 6 + 2u * 6);  // the ring next to its faces; by the 3D distance also the next ring in z
  EXPECT_EQ(dummies, 6u * 8 - 24);
}

// ---- the lattice points inside each geometry mesh (GenerationReport::meshPoints) ----

TEST(MeshGeneration, ReportCountsTheLatticePointsInsideEachMesh) {
  // Counted before the priorities, summed over the ranks' slabs: the tank mesh's wet region
  // (10 x 6 x 10), the block as a solid (2 x 6 x 3, also where the tank's walls or the fluid
  // might take it), the same block as a fluid, and a 6 mm cube between the lattice points (none).
  const std::string yaml = R"(
dimension: 3
spacing: 0.01
time: {end: 0.01}
geometry:
  - {type: tank, shape: mesh, file: )" + dir() + R"(/tank_mm.stl, scale: 0.001}
  - {type: fluid, shape: mesh, file: )" + dir() + R"(/block_mm.stl, scale: 0.001, rotate: [0, 0, 90]}
  - {type: solid, shape: mesh, file: )" + dir() + R"(/block_mm.stl, scale: 0.001, rotate: [0, 0, 90]}
  - {type: solid, shape: mesh, file: )" + dir() + R"(/cube_mm.stl, scale: 0.0003, translate: [0.0705, 0.0305, 0.0705]}
  - {type: fluid, min: [0, 0, 0], max: [0.1, 0.06, 0.05]}
)";
  const SceneSpec s = parseScene(Config::fromString(yaml, "mesh_test.yaml"));
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  Particles p;
  GenerationReport report;
  generateParticles(s, rank, size, p, &report);
  ASSERT_EQ(report.meshPoints.size(), 5u);
  ASSERT_EQ(MPI_Allreduce(MPI_IN_PLACE, report.meshPoints.data(), 5, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD), MPI_SUCCESS);
  EXPECT_EQ(report.meshPoints[0], 10 * 6 * 10);
  EXPECT_EQ(report.meshPoints[1], 2 * 6 * 3);
  EXPECT_EQ(report.meshPoints[2], 2 * 6 * 3);
  EXPECT_EQ(report.meshPoints[3], 0);
  EXPECT_EQ(report.meshPoints[4], 0);  // a box: not counted
}
