#pragma once
// The scene as plain data: what a YAML scene file says, validated, in SI units.
// Every key is documented in docs/scene.md with its unit and default.
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tsunagi/config.hpp"
#include "tsunagi/vec3.hpp"

namespace tsunagi {

class SurfaceMesh;  // tsunagi/mesh.hpp
class MeshSection;  // tsunagi/mesh.hpp
class HeightField;  // tsunagi/terrain.hpp

struct Box {
  Vec3 lo, hi;
  bool contains(const Vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

/// The largest Courant number of body particles, whatever time.courant says: the body-fluid
/// force (eq. 15) and the contact model, whose search margin is 2.5 kBodyCourant l0, are
/// validated at it (docs/numerics.md, "Time step").
inline constexpr double kBodyCourant = 0.2;
/// The default time.courant under mps.scheme: paper (the default numerics': TimeSpec::courant).
inline constexpr double kPaperCourant = 0.2;

struct TimeSpec {
  double end = 0;              // s
  double dtMax = 1e-3;         // s, the largest step the solver may take
  double courant = 0.3;        // u dt / l0 limit (docs/numerics.md, "Time step": as accurate as 0.2)
  double accelerationNumber = 0.1;  // dt <= this * sqrt(l0 / g)
  double outputInterval = 0.05;  // s between particle files and diagnostics rows
  double bodiesInterval = 0;     // s between bodies.csv rows (0: the output interval)
  double probeInterval = 1e-3;   // s between probes.csv rows
  double progressInterval = 2.0; // s of wall time between progress lines
};

/// The pressure level of water that has no free surface (a filled culvert, a pressurised
/// chamber): the PPE fixes only its gradient there, so the scene names one point and its
/// pressure (docs/numerics.md, "Water without a free surface").
struct PressureReference {
  bool enabled = false;
  Vec3 position;          // m, inside the water
  double pressure = 0;    // Pa, gauge
  std::string where;      // file:line:col for messages
};

struct FluidSpec {
  double density = 1000;     // kg/m^3
  double viscosity = 1e-6;   // kinematic, m^2/s
  PressureReference reference;
};

enum class Coupling { Pressure /* paper eq. 15 */, Velocity /* paper eq. 14 */ };

/// Where the free-surface condition P = 0 holds: at the surface particles (the paper's MPS),
/// or half a spacing outside them, where the water's surface is (docs/numerics.md,
/// "The free-surface pressure").
enum class SurfacePressure { AtParticles, Extrapolated };

/// The set of numerics `mps.scheme` starts from; a scene's own mps keys then override it
/// (docs/numerics.md, "Schemes: the default and the paper's plain MPS").
///   Default: corrected gradient, shifting 2, P = 0 extrapolated to the water's surface,
///            fluid collisions from 0.9 l0 (the set the validations pass with).
///   Paper:   the paper's plain MPS: plain gradient, no shifting, P = 0 on the surface
///            particles, fluid collisions from 0.5 l0.
enum class MpsScheme { Default, Paper };

/// The pressure the wall model gives the wall and dummy particles (docs/numerics.md,
/// "Limitation: particle walls"):
///   Mean:        dummies take the kernel-weighted mean of the wall particles within re; dummy
///                neighbours are absent from a PPE row's Laplacian; a wall particle on the free
///                surface is a surface row like a fluid one.
///   Hydrostatic: the Neumann condition dP/dn = rho g.n (Adami, Hu & Adams 2012): a dummy
///                takes the walls' pressures plus rho g.(r_dummy - r_wall), a PPE row sees its
///                dummy neighbours as ghosts P_i + rho g.r_ij, and a wall particle on the free
///                surface (in the air) keeps P = 0.
enum class WallPressure { Mean, Hydrostatic };

struct MpsSpec {
  MpsScheme scheme = MpsScheme::Default;
  double reRatio = 2.1;            // re / l0
  double surfaceThreshold = 0.8;   // free surface if N_i < threshold * N0
  double gamma = 0.05;             // PND-error weight in the PPE source (Tanaka & Masunaga)
  double pndRelaxationTime = 0;    // tau [s]; > 0: gamma = min(1, (dt / tau)^2) in place of gamma
  bool poly6Density = false;       // number density with (1 - r^2/re^2)^3 instead of re/r - 1
  double compressibility = 1e-9;   // alpha [1/Pa]
  bool clampNegativePressure = true;
  Coupling coupling = Coupling::Pressure;
  double cn = 1.0;                 // PND coefficient of eq. 15 (docs/numerics.md)
  bool bodyPressureLevel = true;   // eq. 15 with each body's smallest pressure removed (paper: off)
  bool bodyFaceCorrection = false; // eq. 15 divided by the other phase's density at each face (opt-in)
  bool collision = true;           // particle collision model for too-close pairs
  double collisionDistance = 0.9;  // fluid pairs closer than this * l0 are pushed apart (paper: 0.5)
  double wallCollisionDistance = 0.75;  // fluid-wall/body pairs: a particle between two wall
                                        // particles (0.5 l0 from each) must still collide
  double collisionRestitution = 0.2;
  bool gradientCorrection = true;  // first-order corrected pressure gradient of the fluid (paper: off)
  double shifting = 2;             // A of the particle shifting, dr = -A re |u| dt grad C; 0: off (paper)
  SurfacePressure surfacePressure = SurfacePressure::Extrapolated;  // paper: AtParticles
  WallPressure wallPressure = WallPressure::Mean;
  double skin = 0.3;               // neighbour-list skin / l0
  double repartitionImbalance = 1.25;  // repartition when max/mean owned exceeds this
};

/// The MpsSpec of a scheme, every other member at its default.
MpsSpec mpsScheme(MpsScheme scheme);
/// Whether the PPE keeps its AMG hierarchy across steps by default (-ppe_amg_reuse 6): not
/// under the paper's plain MPS, which turns the different solver error of a kept hierarchy
/// into 1- and 2-rank runs that drift apart (docs/performance.md).
inline bool keepsAmgHierarchyByDefault(const MpsSpec& m) { return m.scheme != MpsScheme::Paper; }
/// The PPE's default relative tolerance (-ppe_ksp_rtol): 1e-7 under the default numerics, where
/// loads, levels and 1- against 2-rank runs move by less than their scatter from 1e-8 and CG
/// needs an eighth fewer iterations (at 1e-6 the solitary wave's celerity on 2 ranks left its
/// 3 % band); 1e-8 under the paper's plain MPS, which amplifies the solver's error into 1- and
/// 2-rank runs 1 % apart at 1e-6 (docs/performance.md, "Tolerance").
inline double defaultPpeTolerance(const MpsSpec& m) { return m.scheme == MpsScheme::Paper ? 1e-8 : 1e-7; }

struct DomainSpec {
  bool given = false;
  Box box;
  std::array<bool, 3> periodic{false, false, false};
};

enum class GeometryType { FluidBox, Tank, SolidBox };
struct GeometrySpec {
  GeometryType type;
  std::string where;   // file:line:col for messages
  Box box;             // fluid/solid: the box; tank: the inner (wet) region, open top;
                       // shape: mesh: the mesh's bounds; shape: terrain: its footprint
                       // from the solid's bottom to the highest node
  int waveMaker = -1;  // solid box moved by this wave maker
  std::shared_ptr<const SurfaceMesh> mesh;  // shape: mesh (fluid, solid, tank): the closed surface
  std::shared_ptr<const MeshSection> section;  // shape: mesh in 2D: its cut by y = cut_y, which
                                               // the lattice asks in place of the mesh
  std::shared_ptr<const HeightField> terrain;  // shape: terrain (solid): the floor z = h(x, y)
  bool terrainBase = false;  // terrain: box.lo.z is a given base (a face with its own layers)
};

enum class BodyShape { Box, Sphere, Cylinder, Mesh };
enum class BodyMotion { Free, Fixed, Prescribed };

/// One interval of a prescribed-motion schedule; applies for t < until.
struct ScheduleEntry {
  double until = 0;                  // s
  bool kinematic = false;            // true: velocity/angularVelocity given; else forces
  Vec3 force, torque;                // N, N m (added to fluid forces and gravity)
  Vec3 acceleration, angularAcceleration;  // m/s^2, rad/s^2 (times M, I)
  Vec3 velocity, angularVelocity;    // m/s, rad/s
};

struct BodySpec {
  std::string name;
  std::string where;
  BodyShape shape = BodyShape::Box;
  Vec3 center;        // m, nominal (the particles' own centre of mass is used after generation)
  Vec3 size;          // box edges, m
  double radius = 0;  // sphere/cylinder, m
  double length = 0;  // cylinder, along `axis`
  int axis = 1;       // cylinder axis 0=x,1=y,2=z
  std::shared_ptr<const SurfaceMesh> mesh;  // shape: mesh: the closed surface (center: its centroid)
  std::shared_ptr<const MeshSection> section;  // shape: mesh in 2D: its cut by y = cut_y
                                               // (center: the cut's area centroid)
  double density = 0; // kg/m^3
  BodyMotion motion = BodyMotion::Free;
  bool gravity = true;            // gravity acts on a free/prescribed body
  std::vector<ScheduleEntry> schedule;  // prescribed: after the last entry the body is free
  bool freeAfterSchedule = true;  // prescribed: after the schedule, move freely (no fluid force if none)
  Vec3 initialVelocity, initialAngularVelocity;
  std::string material;  // contact: picks a line of contact.pairs ("" none)

  /// Moved by its loads at every step of the run: a free body, or a prescribed one whose
  /// schedule gives only forces and accelerations (a tow, a push) and that is free after it.
  /// These are the bodies the contact stage integrates; a kinematic schedule makes a body a
  /// moving wall to them.
  bool integratedFromLoads() const {
    if (motion == BodyMotion::Free) return true;
    if (motion != BodyMotion::Prescribed || !freeAfterSchedule) return false;
    for (const auto& e : schedule)
      if (e.kinematic) return false;
    return true;
  }
};

enum class PaddleLaw { Solitary, Table };
struct WaveMakerSpec {
  std::string name;
  std::string where;
  Box paddle;            // initial paddle region (solid box), m
  PaddleLaw law = PaddleLaw::Solitary;
  double height = 0;     // target wave height H, m
  double depth = 0;      // still-water depth h, m
  double start = 0;      // s, time at which the paddle starts
  std::vector<std::pair<double, double>> table;  // (t, X) for PaddleLaw::Table
};

enum class ProbeType { Pressure, WaveGauge, Runup };
struct ProbeSpec {
  std::string name;
  std::string where;
  ProbeType type = ProbeType::Pressure;
  Vec3 position;      // pressure: the point; gauge: x (and y) of the vertical line
  double window = 0;  // s, moving-average window of a pressure probe (0: instantaneous)
  double bed = 0;         // m, gauges: z of the bed under the gauge
  double stillLevel = 0;  // m, gauges report bed + water depth - stillLevel
  double halfWidth = 0;   // m, gauges: half-width of the tent kernel (0: 2 l0)
  double runupFrom = -1e300;  // m, run-up: only fluid at x >= this counts (the beach, not the paddle)
  int minNeighbours = 2;      // run-up: fluid neighbours within re a particle needs to count (no lone drops)
};

struct OutputSpec {
  std::string directory = "out";
  bool particles = true;
  bool diagnosticsEveryStep = false;
  double compressibilityWarning = 0.05;  // warn once when mean |n - n0|/n0 exceeds this
};

struct CheckpointSpec {
  long everySteps = 0;         // 0: off
  double everyWallSeconds = 0; // 0: off
  int keep = 2;
};

/// Debris contact (docs/scene.md, "contact"): a linear spring-dashpot with Coulomb friction
/// between free bodies and whatever they touch. One material pair's coefficients:
struct ContactPairSpec {
  std::string where;
  std::string first, second;  // material names (a body's `material`, or contact.wall_material)
  double restitution = 0.5, friction = 0.5;
};
struct ContactSpec {
  bool enabled = true;
  double restitution = 0.5;  // e in [0, 1]
  double friction = 0.5;     // Coulomb mu >= 0
  double overlap = 0.001;    // allowed overlap of a body resting under its weight, / l0
  double stiffness = 0;      // k_n, N/m (2D: N/m per m); 0: from `overlap`
  int substeps = 0;          // body sub-steps per fluid step; 0: automatic (T / 100)
  std::string wallMaterial;  // material of tanks, solids and paddles ("" none)
  std::vector<ContactPairSpec> pairs;
};

struct SceneSpec {
  std::string file;
  std::string title;
  int dimension = 3;
  double spacing = 0;  // l0, m
  std::string spacingWhere;  // file:line:col of the spacing key, for checks made after parsing
  TimeSpec time;
  FluidSpec fluid;
  Vec3 gravity{0, 0, -9.81};
  MpsSpec mps;
  DomainSpec domain;
  std::vector<GeometrySpec> geometry;
  std::vector<BodySpec> bodies;
  std::vector<WaveMakerSpec> waveMakers;
  std::vector<ProbeSpec> probes;
  ContactSpec contact;
  OutputSpec output;
  CheckpointSpec checkpoint;
  std::vector<std::pair<std::string, std::string>> petscOptions;  // "ppe_ksp_rtol" -> "1e-8"
  std::string text;  // the scene as parsed (overrides applied), stored with outputs
  std::vector<std::string> warnings;  // valid but probably not meant (printed at start and by --check)

  double influenceRadius() const { return mps.reRatio * spacing; }
};

/// The extent of a box along the axes a scene uses: "x [0, 0.2] m, z [0, 0.1] m"; a side at
/// infinity reads "z >= 0 m", an axis infinite on both sides is left out.
std::string extentText(const Box& box, int dimension);

/// Read and validate a scene (SceneError with file:line:col on any problem).
SceneSpec parseScene(const Config& config);
/// The `contact:` section and the bodies' `material` keys (src/core/scene_contact.cpp).
void parseContact(const Config& config, SceneSpec& scene);
SceneSpec loadScene(const std::string& file, const std::vector<std::string>& overrides = {});

}  // namespace tsunagi
