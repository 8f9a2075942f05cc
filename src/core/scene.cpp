// Scene file -> SceneSpec. Keys, units and defaults: docs/scene.md.
#include "tsunagi/scene.hpp"

#include "tsunagi/lattice.hpp"
#include "tsunagi/mesh.hpp"
#include "tsunagi/terrain.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace tsunagi {
namespace {

Vec3 toVec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

/// A point/extent in scene coordinates. 3D scenes give [x, y, z]; 2D scenes (x-z plane)
/// give [x, z] (or [x, y, z] with y ignored).
Vec3 requirePoint(const Config& c, const std::string& key, int dim) {
  if (dim == 2) {
    // [x, z]; [x, y, z] is accepted with y ignored. Errors speak of the 2-vector form.
    if (c.list(key).size() == 3) {
      const auto v = c.requireVector(key, 3);
      return {v[0], 0.0, v[2]};
    }
    const auto v = c.requireVector(key, 2);
    return {v[0], 0.0, v[1]};
  }
  return toVec3(c.requireVector(key, 3));
}

Vec3 getPoint(const Config& c, const std::string& key, int dim, Vec3 fallback) {
  if (!c.has(key)) return fallback;
  return requirePoint(c, key, dim);
}

double positive(const Config& c, const std::string& key, double value) {
  if (!(value > 0)) c.fail(key, "must be positive, got " + std::to_string(value));
  return value;
}
double nonNegative(const Config& c, const std::string& key, double value) {
  if (value < 0) c.fail(key, "must not be negative, got " + std::to_string(value));
  return value;
}

Box requireBox(const Config& c, int dim) {
  Box b{requirePoint(c, "min", dim), requirePoint(c, "max", dim)};
  for (int k = 0; k < 3; ++k) {
    if (dim == 2 && k == 1) continue;
    if (!(b.hi[k] > b.lo[k])) c.fail("max", "must exceed 'min' in every coordinate");
  }
  return b;
}

BodyShape parseShape(const Config& c) {
  const auto s = c.get<std::string>("shape", "box");
  if (s == "box") return BodyShape::Box;
  if (s == "sphere") return BodyShape::Sphere;
  if (s == "cylinder") return BodyShape::Cylinder;
  if (s == "mesh") return BodyShape::Mesh;
  c.fail("shape", "must be one of box, sphere, cylinder, mesh; got '" + s + "'");
}

/// A file named in the scene: an absolute path as given, a relative one from the scene
/// file's directory.
std::string sceneRelative(const Config& c, const std::string& file) {
  if (file.empty() || file[0] == '/') return file;
  const std::string sceneFile = c.where().substr(0, c.where().find(':'));
  const auto dir = sceneFile.find_last_of('/');
  return dir == std::string::npos ? file : sceneFile.substr(0, dir + 1) + file;
}

/// `shape: mesh`: file, scale, rotate, translate, and in a 2D scene cut_y (docs/scene.md).
/// `what` names the item in messages ("a fluid mesh"). The mesh must be closed: its inside is
/// what it fills. A 2D scene (the x-z plane) takes its cross-section by the plane y = cut_y.
struct MeshItem {
  std::shared_ptr<const SurfaceMesh> mesh;
  std::shared_ptr<const MeshSection> section;  // 2D only
};
MeshItem parseMesh(const Config& c, int dim, const char* what) {
  const std::string path = sceneRelative(c, c.require<std::string>("file"));
  MeshPlacement place;
  place.scale = positive(c, "scale", c.get<double>("scale", 1.0));
  place.rotateDegrees = getPoint(c, "rotate", 3, Vec3{});
  // The mesh is placed in space before a 2D scene cuts it: [x, z] moves it in the plane as a
  // 2D point does, and three numbers move it across the plane too (their y is used, not
  // ignored as a 2D point's is: it decides what the plane cuts).
  const bool planar = dim == 2 && c.has("translate") && c.list("translate").size() == 2;
  place.translate = planar ? requirePoint(c, "translate", 2) : getPoint(c, "translate", 3, Vec3{});
  std::shared_ptr<const SurfaceMesh> mesh;
  try {
    mesh = SurfaceMesh::load(path, place);
  } catch (const MeshError& e) {
    c.fail("file", e.what());
  }
  if (!mesh->closed()) {
    std::ostringstream m;
    m << "mesh file '" << path << "' is not closed: " << mesh->borderEdges() << " of its edges border only one of its "
      << mesh->triangles() << " triangles" << (mesh->borderEdges() == 0 ? " (or it is not manifold)" : "")
      << "; " << what << " must be a watertight surface, its inside is what it fills";
    c.fail("file", m.str());
  }
  if (dim == 3) return {mesh, nullptr};
  // The mid-plane by default: a mesh extruded along y (a 2D shape drawn in a 3D tool) is cut
  // where it is whole, away from its end caps.
  const bool given = c.has("cut_y");
  const double y = given ? c.require<double>("cut_y") : 0.5 * (mesh->lo().y + mesh->hi().y);
  auto cut = SurfaceMesh::section(mesh, y);
  if (cut->empty()) {
    std::ostringstream m;
    const double lo = mesh->lo().y, hi = mesh->hi().y;
    m << (given ? "the plane y = " : "the mesh's mid-plane y = ") << y << " m" << (given ? "" : " (cut_y's default)");
    if (y < lo || y > hi)
      m << " lies outside the mesh's y range [" << lo << ", " << hi << "] m (mesh '" << path
        << "', after its scale, rotate and translate): a 2D scene takes a mesh's cross-section by the plane "
           "y = cut_y; give cut_y within that range";
    else
      m << " cuts no area of the mesh '" << path << "' (its y range [" << lo << ", " << hi << "] m; the plane "
        << (given ? "only grazes it or passes through a gap in it" : "passes through a gap in it")
        << "): give cut_y where the mesh has a cross-section";
    c.fail("cut_y", m.str());
  }
  return {mesh, cut};
}

Box meshBox(const SurfaceMesh& m) { return Box{m.lo(), m.hi()}; }

/// `shape: terrain` (docs/scene.md, "Terrain"): a floor z = h(x, y) from a height grid or a
/// bed profile: file, scale, translate, base. Its box is the footprint from the solid's
/// bottom (the base, or the wall layers under the lowest node) to the highest node.
void parseTerrain(const Config& c, const SceneSpec& s, GeometrySpec& gs) {
  const int dim = s.dimension;
  const std::string path = sceneRelative(c, c.require<std::string>("file"));
  const double scale = positive(c, "scale", c.get<double>("scale", 1.0));
  const Vec3 translate = getPoint(c, "translate", dim, Vec3{});
  try {
    gs.terrain = HeightField::load(path, scale, translate);
  } catch (const TerrainError& e) {
    c.fail("file", e.what());
  }
  const HeightField& t = *gs.terrain;
  if (dim == 2 && !t.isProfile())
    c.fail("file", "terrain file '" + path + "' is a grid of " + std::to_string(t.ny()) +
                       " rows: a 2D scene (x-z plane) takes a bed profile z(x), a grid of nrows 1 or a file of "
                       "'x, z' rows");
  if (dim == 3 && t.isProfile())
    c.fail("file", "terrain file '" + path + "' is a profile z(x): a 3D scene needs a grid of at least 2 rows");
  const double wall = wallLayers(s) * s.spacing;
  gs.box.lo = Vec3{t.xLo(), dim == 2 ? 0.0 : t.yLo(), t.minHeight() - wall};
  gs.box.hi = Vec3{t.xHi(), dim == 2 ? 0.0 : t.yHi(), t.maxHeight()};
  if (c.has("base")) {
    const double base = c.require<double>("base");
    if (base > t.minHeight()) {
      std::ostringstream m;
      m << "must not lie above the terrain's lowest node (z = " << t.minHeight() << " m), got " << base;
      c.fail("base", m.str());
    }
    gs.box.lo.z = base;
    gs.terrainBase = true;
  }
}

BodyMotion parseMotion(const Config& c) {
  const auto s = c.get<std::string>("motion", "free");
  if (s == "free") return BodyMotion::Free;
  if (s == "fixed") return BodyMotion::Fixed;
  if (s == "prescribed") return BodyMotion::Prescribed;
  c.fail("motion", "must be one of free, fixed, prescribed; got '" + s + "'");
}

ScheduleEntry parseScheduleEntry(const Config& c, int dim, double previousUntil) {
  ScheduleEntry e;
  e.until = c.require<double>("until");
  if (!(e.until > previousUntil)) c.fail("until", "schedule times must increase");
  const Vec3 zero{};
  e.force = getPoint(c, "force", 3, zero);
  e.torque = getPoint(c, "torque", 3, zero);
  e.acceleration = getPoint(c, "acceleration", 3, zero);
  e.angularAcceleration = getPoint(c, "angular_acceleration", 3, zero);
  const bool hasV = c.has("velocity"), hasW = c.has("angular_velocity");
  e.kinematic = hasV || hasW;
  e.velocity = getPoint(c, "velocity", 3, zero);
  e.angularVelocity = getPoint(c, "angular_velocity", 3, zero);
  if (e.kinematic && (c.has("force") || c.has("torque") || c.has("acceleration") ||
                      c.has("angular_acceleration")))
    c.fail("", "give either velocities or forces/accelerations in one schedule entry, not both");
  (void)dim;
  return e;
}

/// What a tank or a solid box can hold: a tank what lies between its side walls above its
/// floor (its inner region, open above), a solid box what lies on it (its footprint, from its
/// base up). Along a periodic axis either holds everything.
struct Holder {
  std::size_t geometry;  // index in `geometry`
  const char* what;
  Box column;
};

std::vector<Holder> holders(const SceneSpec& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<Holder> out;
  for (std::size_t g = 0; g < s.geometry.size(); ++g) {
    const GeometrySpec& gs = s.geometry[g];
    if (gs.type == GeometryType::FluidBox) continue;
    Box col = gs.box;
    col.hi.z = inf;
    for (int k = 0; k < 3; ++k)
      if (s.domain.periodic[k]) { col.lo[k] = -inf; col.hi[k] = inf; }
    out.push_back({g, gs.type == GeometryType::Tank ? "tank" : gs.terrain ? "terrain" : "solid box", col});
  }
  return out;
}

std::string holdersText(const SceneSpec& s, const std::vector<Holder>& hs) {
  constexpr std::size_t kShown = 3;
  std::ostringstream o;
  for (std::size_t h = 0; h < hs.size() && h < kShown; ++h)
    o << (h ? "; " : "") << "the " << hs[h].what << " geometry." << hs[h].geometry << " holds "
      << extentText(hs[h].column, s.dimension);
  if (hs.size() > kShown) o << "; and " << hs.size() - kShown << " more";
  return o.str();
}

/// A free or prescribed body that no tank or solid box can hold falls away (docs/scene.md,
/// "Checks that need the whole scene"). Fixed bodies are structures: they may stand anywhere
/// in the domain, and are checked against it only.
void checkBodiesHeld(const Config& c, SceneSpec& s) {
  const std::vector<Holder> hs = holders(s);
  if (hs.empty()) return;  // bodies in open space (no tank, no solid): nothing to fall off
  const double tol = 1e-9 * s.spacing;
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    const BodySpec& body = s.bodies[b];
    if (body.motion == BodyMotion::Fixed) continue;
    const Box bb = bodyBounds(body);
    bool over = false, within = false;
    for (const Holder& h : hs) {
      bool o = true, w = true;
      for (int k = 0; k < 3; ++k) {
        if (s.dimension == 2 && k == 1) continue;
        o = o && bb.lo[k] < h.column.hi[k] && bb.hi[k] > h.column.lo[k];
        w = w && bb.lo[k] >= h.column.lo[k] - tol && bb.hi[k] <= h.column.hi[k] + tol;
      }
      over = over || o;
      within = within || w;
    }
    if (within) continue;
    const std::string key = "bodies." + std::to_string(b) + (body.shape == BodyShape::Mesh ? ".file" : ".center");
    const std::string who = "body '" + body.name + "' ";
    const std::string spans = ": it spans " + extentText(bb, s.dimension) + "; " + holdersText(s, hs);
    if (over) {
      s.warnings.push_back(c.where(key) + ": " + who + "lies partly outside every tank and solid box" + spans +
                           " (the part outside hangs over a wall top or beside a solid box)");
      continue;
    }
    const bool falls = body.motion == BodyMotion::Free && body.gravity && s.gravity.z < 0;
    if (falls)
      c.fail(key, who + "lies outside every tank and solid box" + spans + "; a free body there falls away "
                  "(move its center over a tank's floor, or give motion: fixed to a structure outside the tanks)");
    s.warnings.push_back(c.where(key) + ": " + who + "lies outside every tank and solid box" + spans + " (" +
                         (body.motion == BodyMotion::Prescribed ? "a prescribed body may be moved in by its schedule"
                                                                : "it does not fall: no gravity acts on it") + ")");
  }
}

}  // namespace

std::string extentText(const Box& box, int dimension) {
  std::ostringstream o;
  const char* sep = "";
  for (int k = 0; k < 3; ++k) {
    if (dimension == 2 && k == 1) continue;
    const bool lo = std::isfinite(box.lo[k]), hi = std::isfinite(box.hi[k]);
    if (!lo && !hi) continue;
    o << sep << "xyz"[k];
    if (lo && hi) o << " [" << box.lo[k] << ", " << box.hi[k] << "] m";
    else if (lo) o << " >= " << box.lo[k] << " m";
    else o << " <= " << box.hi[k] << " m";
    sep = ", ";
  }
  return o.str();
}

double boxSize(const Box& b) {
  double size = 0;
  for (int k = 0; k < 3; ++k) size = std::max(size, b.hi[k] - b.lo[k]);
  return size;
}

/// A mesh 100 times the size of every box primitive of the scene (tank, solid, fluid box) is
/// a unit slip, not a design: refused with the scales that would fix it, before the lattice
/// of a 1000-times mesh is counted.
void checkMeshUnits(const Config& c, const SceneSpec& s) {
  double primitives = 0;
  for (const auto& g : s.geometry)
    if (!g.mesh && !g.terrain) primitives = std::max(primitives, boxSize(g.box));
  if (!(primitives > 0)) return;
  auto check = [&](const std::string& key, const std::string& what, const Box& b) {
    const double size = boxSize(b);
    if (size < 100 * primitives) return;
    std::ostringstream m;
    m << what << " is " << std::setprecision(3) << size << " m across, " << size / primitives
      << " times the largest box of the scene (" << primitives
      << " m): a mesh in millimetres needs scale: 0.001, in centimetres scale: 0.01";
    c.fail(key, m.str());
  };
  for (std::size_t g = 0; g < s.geometry.size(); ++g)
    if (s.geometry[g].mesh)
      check("geometry." + std::to_string(g) + ".file", "the mesh '" + s.geometry[g].mesh->name() + "'", s.geometry[g].box);
  for (std::size_t b = 0; b < s.bodies.size(); ++b)
    if (s.bodies[b].shape == BodyShape::Mesh)
      check("bodies." + std::to_string(b) + ".file",
            "body '" + s.bodies[b].name + "' (mesh '" + s.bodies[b].mesh->name() + "')", bodyBounds(s.bodies[b]));
}

MpsSpec mpsScheme(MpsScheme scheme) {
  MpsSpec m;
  m.scheme = scheme;
  if (scheme == MpsScheme::Paper) {
    m.gradientCorrection = false;
    m.shifting = 0;
    m.surfacePressure = SurfacePressure::AtParticles;
    m.collisionDistance = 0.5;
    m.bodyPressureLevel = false;
  }
  return m;
}

SceneSpec parseScene(const Config& c) {
  SceneSpec s;
  s.title = c.get<std::string>("title", "");
  s.dimension = c.get<int>("dimension", 3);
  if (s.dimension != 2 && s.dimension != 3) c.fail("dimension", "must be 2 or 3");
  const int dim = s.dimension;
  s.spacing = positive(c, "spacing", c.require<double>("spacing"));
  s.spacingWhere = c.where("spacing");

  // time
  {
    const Config t = c.child("time");
    s.time.end = positive(t, "end", t.require<double>("end"));
    s.time.dtMax = positive(t, "dt_max", t.get<double>("dt_max", s.time.dtMax));
    s.time.courant = positive(t, "courant", t.get<double>("courant", s.time.courant));
    if (s.time.courant > 1.0) t.fail("courant", "must not exceed 1");
    s.time.accelerationNumber = positive(t, "acceleration_number", t.get<double>("acceleration_number", s.time.accelerationNumber));
    if (s.time.accelerationNumber > 1.0) t.fail("acceleration_number", "must not exceed 1");
    s.time.outputInterval = positive(t, "output_interval", t.get<double>("output_interval", s.time.end / 20));
    s.time.probeInterval = positive(t, "probe_interval", t.get<double>("probe_interval", s.time.probeInterval));
    s.time.bodiesInterval = positive(t, "bodies_interval", t.get<double>("bodies_interval", s.time.outputInterval));
    s.time.progressInterval = positive(t, "progress_interval", t.get<double>("progress_interval", s.time.progressInterval));
  }
  if (c.has("fluid")) {
    const Config f = c.child("fluid");
    s.fluid.density = positive(f, "density", f.get<double>("density", s.fluid.density));
    s.fluid.viscosity = nonNegative(f, "viscosity", f.get<double>("viscosity", s.fluid.viscosity));
    if (f.has("pressure_reference")) {
      const Config r = f.child("pressure_reference");
      s.fluid.reference.enabled = true;
      s.fluid.reference.where = r.where();
      s.fluid.reference.position = requirePoint(r, "position", dim);
      s.fluid.reference.pressure = r.get<double>("pressure", 0.0);
      if (!std::isfinite(s.fluid.reference.pressure)) r.fail("pressure", "must be a finite number of Pa");
    }
  }
  s.gravity = getPoint(c, "gravity", dim, s.gravity);

  if (c.has("mps")) {
    const Config m = c.child("mps");
    auto& p = s.mps;
    // The scheme first: the keys below read its values as their defaults, so a key given
    // explicitly wins over the scheme.
    const auto scheme = m.get<std::string>("scheme", "default");
    if (scheme == "default") p = mpsScheme(MpsScheme::Default);
    else if (scheme == "paper") p = mpsScheme(MpsScheme::Paper);
    else m.fail("scheme", "must be 'default' (corrected gradient, shifting, extrapolated surface pressure, "
                          "collisions from 0.9 l0) or 'paper' (the paper's plain MPS); got '" + scheme + "'");
    p.reRatio = m.get<double>("influence_radius", p.reRatio);
    if (!(p.reRatio > 1.0)) m.fail("influence_radius", "must exceed 1 (it is re / l0); got " + std::to_string(p.reRatio));
    if (p.reRatio > 4.0) m.fail("influence_radius", "above 4 l0 is not supported (neighbour lists grow as re^d)");
    p.surfaceThreshold = m.get<double>("surface_threshold", p.surfaceThreshold);
    if (!(p.surfaceThreshold > 0 && p.surfaceThreshold < 1)) m.fail("surface_threshold", "must lie in (0, 1)");
    p.gamma = m.get<double>("pnd_weight", p.gamma);
    if (p.gamma < 0 || p.gamma > 1) m.fail("pnd_weight", "must lie in [0, 1]");
    p.pndRelaxationTime = nonNegative(m, "pnd_relaxation_time", m.get<double>("pnd_relaxation_time", p.pndRelaxationTime));
    const auto kernel = m.get<std::string>("density_kernel", p.poly6Density ? "poly6" : "singular");
    if (kernel == "singular") p.poly6Density = false;
    else if (kernel == "poly6") p.poly6Density = true;
    else m.fail("density_kernel", "must be 'singular' (re/r - 1, the paper's) or 'poly6' ((1 - r^2/re^2)^3); got '" + kernel + "'");
    p.compressibility = nonNegative(m, "compressibility", m.get<double>("compressibility", p.compressibility));
    p.clampNegativePressure = m.get<bool>("clamp_negative_pressure", p.clampNegativePressure);
    const auto coupling = m.get<std::string>("coupling", "pressure");
    if (coupling == "pressure") p.coupling = Coupling::Pressure;
    else if (coupling == "velocity") p.coupling = Coupling::Velocity;
    else m.fail("coupling", "must be 'pressure' (paper eq. 15) or 'velocity' (eq. 14); got '" + coupling + "'");
    p.cn = positive(m, "cn", m.get<double>("cn", p.cn));
    p.bodyPressureLevel = m.get<bool>("body_pressure_level", p.bodyPressureLevel);
    p.bodyFaceCorrection = m.get<bool>("body_face_correction", p.bodyFaceCorrection);
    p.collision = m.get<bool>("collision", p.collision);
    p.collisionDistance = positive(m, "collision_distance", m.get<double>("collision_distance", p.collisionDistance));
    if (p.collisionDistance >= 1.0) m.fail("collision_distance", "must be below 1 (a fraction of l0)");
    p.wallCollisionDistance = positive(m, "wall_collision_distance", m.get<double>("wall_collision_distance", p.wallCollisionDistance));
    if (p.wallCollisionDistance >= 1.0) m.fail("wall_collision_distance", "must be below 1 (a fraction of l0)");
    p.collisionRestitution = nonNegative(m, "collision_restitution", m.get<double>("collision_restitution", p.collisionRestitution));
    if (p.collisionRestitution > 1.0) m.fail("collision_restitution", "must lie in [0, 1]");
    p.gradientCorrection = m.get<bool>("gradient_correction", p.gradientCorrection);
    p.shifting = nonNegative(m, "shifting", m.get<double>("shifting", p.shifting));
    if (p.shifting > 10.0) m.fail("shifting", "must not exceed 10 (A of dr = -A re |u| dt grad C; 1-3 is usual)");
    const auto surface = m.get<std::string>("surface_pressure", p.surfacePressure == SurfacePressure::Extrapolated ? "extrapolated" : "particles");
    if (surface == "particles") p.surfacePressure = SurfacePressure::AtParticles;
    else if (surface == "extrapolated") p.surfacePressure = SurfacePressure::Extrapolated;
    else m.fail("surface_pressure", "must be 'particles' (P = 0 on the surface particles, the paper's) or 'extrapolated' "
                                    "(P = 0 half a spacing outside them, at the water's surface); got '" + surface + "'");
    const auto wall = m.get<std::string>("wall_pressure", p.wallPressure == WallPressure::Hydrostatic ? "hydrostatic" : "mean");
    if (wall == "mean") p.wallPressure = WallPressure::Mean;
    else if (wall == "hydrostatic") p.wallPressure = WallPressure::Hydrostatic;
    else m.fail("wall_pressure", "must be 'mean' (dummies take the walls' mean pressure) or 'hydrostatic' (the Neumann "
                                 "condition dP/dn = rho g.n for dummies and PPE rows); got '" + wall + "'");
    p.skin = nonNegative(m, "skin", m.get<double>("skin", p.skin));
    p.repartitionImbalance = m.get<double>("repartition_imbalance", p.repartitionImbalance);
    if (p.repartitionImbalance <= 1.0) m.fail("repartition_imbalance", "must exceed 1");
  }
  // The paper's plain MPS keeps the Courant number it is validated at, 0.2 (0.3 is the default
  // numerics'; docs/numerics.md, "Time step"), unless the scene gives one.
  if (s.mps.scheme == MpsScheme::Paper && !c.child("time").has("courant")) s.time.courant = kPaperCourant;
  {
    // Courant numbers measured on the dam break (docs/numerics.md, "Time step"; docs/stability.md,
    // "Large Courant numbers"): under the default numerics up to 0.3 the wall's impact pressure
    // stays as close to the C = 0.05 run as at 0.2; at 0.4-0.5 it comes 12-85 ms early at
    // l0 = a/40-a/50; from 0.6 the run breaks down at those spacings, and at 0.5 one of them
    // completes or breaks down with the solver's rounding. The plain gradient breaks down at 1
    // at l0 = 0.01 m.
    const bool corrected = s.mps.gradientCorrection;
    const double accurate = corrected ? 0.3 : 0.25, stable = corrected ? 0.4 : 0.25;
    if (s.time.courant > accurate) {
      std::ostringstream w;
      w << c.child("time").where("courant") << ": time.courant = " << s.time.courant;
      if (s.time.courant > stable)
        w << " exceeds " << stable << ", the largest measured stable under "
          << (corrected ? "the default numerics" : "the plain gradient") << ": fast flow may break down";
      else
        w << " exceeds " << accurate << ": fast flow runs ahead of itself (a dam break's impact on the far wall came"
          << " 12-85 ms early at 0.4-0.5)";
      w << " (docs/numerics.md, \"Time step\")";
      s.warnings.push_back(w.str());
    }
  }

  if (c.has("domain")) {
    const Config d = c.child("domain");
    s.domain.given = true;
    s.domain.box = requireBox(d, dim);
    if (d.has("periodic")) {
      const auto per = d.list("periodic");
      if (per.size() != static_cast<std::size_t>(dim)) d.fail("periodic", "expected " + std::to_string(dim) + " booleans");
      (void)per;
      for (int k = 0, i = 0; k < 3; ++k) {
        if (dim == 2 && k == 1) continue;
        s.domain.periodic[k] = d.require<bool>("periodic." + std::to_string(i++));
      }
      if (s.domain.periodic[2]) d.fail("periodic", "the vertical direction (z) cannot be periodic");
    }
    for (int k = 0; k < 3; ++k) {
      if (!s.domain.periodic[k]) continue;
      const double len = s.domain.box.hi[k] - s.domain.box.lo[k];
      const double n = len / s.spacing;
      if (std::fabs(n - std::round(n)) > 1e-6) d.fail("periodic", "a periodic length must be a whole number of particle spacings");
      // One image on each side is all the halo makes: the period must hold the whole stencil.
      if (n < s.mps.reRatio + s.mps.skin) d.fail("periodic", "a periodic length must be at least re + skin (" +
                                                 std::to_string((s.mps.reRatio + s.mps.skin) * s.spacing) + " m)");
    }
  }

  for (const Config& g : c.list("geometry")) {
    GeometrySpec gs;
    gs.where = g.where();
    const auto type = g.require<std::string>("type");
    if (type == "fluid") gs.type = GeometryType::FluidBox;
    else if (type == "tank") gs.type = GeometryType::Tank;
    else if (type == "solid") gs.type = GeometryType::SolidBox;
    else g.fail("type", "must be one of fluid, tank, solid; got '" + type + "'");
    const auto shape = g.get<std::string>("shape", "box");
    if (shape == "mesh") {
      const MeshItem item = parseMesh(g, dim, gs.type == GeometryType::FluidBox ? "a fluid mesh"
                                              : gs.type == GeometryType::Tank   ? "a tank mesh (its wet region)"
                                                                                : "a solid mesh");
      gs.mesh = item.mesh;
      gs.section = item.section;
      gs.box = gs.section ? Box{gs.section->lo(), gs.section->hi()} : meshBox(*gs.mesh);
    } else if (shape == "terrain") {
      if (gs.type != GeometryType::SolidBox)
        g.fail("shape", "shape: terrain is a floor: give it type: solid (and the water over it as a fluid box, "
                        "which the terrain cuts)");
      parseTerrain(g, s, gs);
    } else if (shape != "box") {
      g.fail("shape", "must be 'box', 'mesh' or 'terrain'; got '" + shape + "'");
    } else {
      gs.box = requireBox(g, dim);
    }
    if (gs.mesh || gs.terrain) {
      // A mesh's or a terrain's surface lies where its file puts it: no lattice alignment is
      // asked of it.
    } else if (gs.type == GeometryType::FluidBox) {
      // Fluid fills the lattice points (i + 1/2) l0 inside the box: a face off the lattice is
      // filled to the nearest whole layer, so the water is not as deep (or long) as written
      // (the flume's 0.45 m at l0 = 0.02 m is 0.44 m, and every wave gauge reads 1 cm low).
      for (int k = 0; k < 3; ++k) {
        if (dim == 2 && k == 1) continue;
        for (const double v : {gs.box.lo[k], gs.box.hi[k]}) {
          const double filled = std::ceil(v / s.spacing - 0.5 - 1e-9) * s.spacing;
          if (std::fabs(filled - v) > 1e-6 * s.spacing) {
            std::ostringstream w;
            w << gs.where << ": fluid box face " << "xyz"[k] << " = " << v << " m is not on the lattice of l0 = "
              << s.spacing << " m: the water is filled to " << filled << " m";
            s.warnings.push_back(w.str());
          }
        }
      }
    } else {
      // Walls are built from lattice cells: a face between two lattice planes would leave a
      // column of points that is neither wall nor fluid.
      for (const char* key : {"min", "max"}) {
        const Vec3 v = std::string(key) == "min" ? gs.box.lo : gs.box.hi;
        for (int k = 0; k < 3; ++k) {
          if (dim == 2 && k == 1) continue;
          if (k == 2 && gs.type == GeometryType::Tank && std::string(key) == "max") continue;  // open top
          const double cells = v[k] / s.spacing;
          if (std::fabs(cells - std::round(cells)) > 1e-6)
            g.fail(key, "a tank or solid face must lie on the lattice: coordinates must be multiples of spacing (" +
                            std::to_string(s.spacing) + " m); nearest " + std::to_string(std::floor(cells) * s.spacing) +
                            " or " + std::to_string(std::ceil(cells) * s.spacing));
        }
      }
    }
    s.geometry.push_back(gs);
  }

  for (const Config& b : c.list("bodies")) {
    BodySpec bs;
    bs.where = b.where();
    bs.name = b.require<std::string>("name");
    for (const auto& other : s.bodies)
      if (other.name == bs.name) b.fail("name", "two bodies are named '" + bs.name + "'");
    bs.shape = parseShape(b);
    if (bs.shape == BodyShape::Mesh) {
      const MeshItem item = parseMesh(b, dim, "a body mesh");
      bs.mesh = item.mesh;
      bs.section = item.section;
      bs.center = bs.section ? bs.section->centroid() : bs.mesh->centroid();
    } else {
      bs.center = requirePoint(b, "center", dim);
    }
    if (bs.shape == BodyShape::Mesh) {
    } else if (bs.shape == BodyShape::Box) {
      bs.size = requirePoint(b, "size", dim);
      for (int k = 0; k < 3; ++k)
        if (!(dim == 2 && k == 1) && !(bs.size[k] > 0)) b.fail("size", "every edge must be positive");
    } else {
      bs.radius = positive(b, "radius", b.require<double>("radius"));
      if (bs.shape == BodyShape::Cylinder) {
        bs.length = dim == 2 ? 0 : positive(b, "length", b.require<double>("length"));
        const auto ax = b.get<std::string>("axis", "y");
        if (ax == "x") bs.axis = 0; else if (ax == "y") bs.axis = 1; else if (ax == "z") bs.axis = 2;
        else b.fail("axis", "must be x, y or z");
      }
    }
    bs.motion = parseMotion(b);
    bs.density = bs.motion == BodyMotion::Fixed ? b.get<double>("density", 1000.0) : b.require<double>("density");
    positive(b, "density", bs.density);
    bs.gravity = b.get<bool>("gravity", true);
    bs.initialVelocity = getPoint(b, "velocity", dim, Vec3{});
    bs.initialAngularVelocity = getPoint(b, "angular_velocity", 3, Vec3{});
    if (bs.motion == BodyMotion::Prescribed) {
      double prev = 0;
      for (const Config& e : b.list("schedule")) {
        bs.schedule.push_back(parseScheduleEntry(e, dim, prev));
        prev = bs.schedule.back().until;
      }
      if (bs.schedule.empty()) b.fail("schedule", "a prescribed body needs a schedule of at least one entry");
    } else if (b.has("schedule")) {
      b.fail("schedule", "only a body with motion: prescribed takes a schedule");
    }
    s.bodies.push_back(bs);
  }

  for (const Config& w : c.list("wave_makers")) {
    WaveMakerSpec ws;
    ws.where = w.where();
    ws.name = w.require<std::string>("name");
    ws.paddle = requireBox(w.child("paddle"), dim);
    const auto law = w.get<std::string>("law", "solitary");
    ws.start = nonNegative(w, "start", w.get<double>("start", 0.0));
    if (law == "solitary") {
      ws.law = PaddleLaw::Solitary;
      ws.height = positive(w, "height", w.require<double>("height"));
      ws.depth = positive(w, "depth", w.require<double>("depth"));
      if (ws.height > 0.78 * ws.depth) w.fail("height", "a solitary wave higher than 0.78 times the depth breaks");
    } else if (law == "table") {
      ws.law = PaddleLaw::Table;
      const std::string path = sceneRelative(c, w.require<std::string>("file"));
      std::ifstream in(path);
      if (!in) w.fail("file", "cannot read paddle table '" + path + "'");
      std::string line;
      int lineNo = 0;
      while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0]))) continue;
        for (auto& ch : line) if (ch == ',') ch = ' ';
        std::istringstream ls(line);
        double t, x;
        if (!(ls >> t >> x)) w.fail("file", path + ":" + std::to_string(lineNo) + ": expected 'time, displacement'");
        if (!ws.table.empty() && !(t > ws.table.back().first))
          w.fail("file", path + ":" + std::to_string(lineNo) + ": times must increase");
        ws.table.emplace_back(t, x);
      }
      if (ws.table.size() < 2) w.fail("file", "paddle table '" + path + "' needs at least two rows");
    } else {
      w.fail("law", "must be 'solitary' or 'table'; got '" + law + "'");
    }
    s.waveMakers.push_back(ws);
  }

  for (const Config& p : c.list("probes")) {
    ProbeSpec ps;
    ps.where = p.where();
    ps.name = p.require<std::string>("name");
    for (const auto& other : s.probes)
      if (other.name == ps.name) p.fail("name", "two probes are named '" + ps.name + "'");
    const auto type = p.require<std::string>("type");
    if (type == "pressure") {
      ps.type = ProbeType::Pressure;
      ps.position = requirePoint(p, "position", dim);
      ps.window = nonNegative(p, "window", p.get<double>("window", 0.0));
    } else if (type == "wave_gauge") {
      ps.type = ProbeType::WaveGauge;
      ps.position.x = p.require<double>("x");
      ps.position.y = dim == 3 ? p.get<double>("y", 0.0) : 0.0;
      ps.bed = p.get<double>("bed", 0.0);
      ps.stillLevel = p.get<double>("still_level", 0.0);
      if (p.has("width")) {
        ps.halfWidth = positive(p, "width", p.get<double>("width", 0.0));
        if (ps.halfWidth < s.spacing) p.fail("width", "must be at least the particle spacing l0 (" + std::to_string(s.spacing) + " m); narrower gauges only see particle noise");
      }
    } else if (type == "runup") {
      ps.type = ProbeType::Runup;
      ps.stillLevel = p.get<double>("still_level", 0.0);
      ps.runupFrom = p.get<double>("from", ps.runupFrom);
      ps.position.x = ps.runupFrom;
      ps.minNeighbours = p.get<int>("min_neighbours", ps.minNeighbours);
      if (ps.minNeighbours < 0) p.fail("min_neighbours", "must not be negative, got " + std::to_string(ps.minNeighbours));
    } else {
      p.fail("type", "must be 'pressure', 'wave_gauge' or 'runup'; got '" + type + "'");
    }
    s.probes.push_back(ps);
  }

  if (c.has("output")) {
    const Config o = c.child("output");
    s.output.directory = o.get<std::string>("directory", s.output.directory);
    s.output.particles = o.get<bool>("particles", s.output.particles);
    s.output.diagnosticsEveryStep = o.get<bool>("diagnostics_every_step", false);
    s.output.compressibilityWarning = positive(o, "compressibility_warning", o.get<double>("compressibility_warning", s.output.compressibilityWarning));
  }
  if (c.has("checkpoint")) {
    const Config k = c.child("checkpoint");
    s.checkpoint.everySteps = k.get<long>("every_steps", 0);
    if (s.checkpoint.everySteps < 0) k.fail("every_steps", "must not be negative");
    s.checkpoint.everyWallSeconds = nonNegative(k, "every_wall_seconds", k.get<double>("every_wall_seconds", 0.0));
    s.checkpoint.keep = k.get<int>("keep", 2);
    if (s.checkpoint.keep < 1) k.fail("keep", "must be at least 1");
  }
  s.petscOptions = c.scalarEntries("petsc");
  for (const auto& [key, value] : s.petscOptions)
    if (!key.empty() && key[0] == '-')
      c.fail("petsc." + key, "give the option name without the leading '-' (e.g. ppe_ksp_rtol)");

  parseContact(c, s);

  // Cross-checks that need the whole scene.
  if (s.geometry.empty() && s.bodies.empty()) c.fail("geometry", "the scene has no geometry and no bodies: nothing to simulate");
  bool anyFluid = false;
  for (const auto& g : s.geometry) anyFluid |= g.type == GeometryType::FluidBox;
  if (!anyFluid && s.bodies.empty()) c.fail("geometry", "the scene has no fluid and no bodies");
  if (s.time.dtMax > s.time.end) c.child("time").fail("dt_max", "exceeds time.end");
  checkMeshUnits(c, s);
  if (s.domain.given) {
    // Everything must lie inside the given domain along its non-periodic axes.
    auto inside = [&](const Box& b) {
      for (int k = 0; k < 3; ++k) {
        if ((dim == 2 && k == 1) || s.domain.periodic[k]) continue;
        if (b.lo[k] < s.domain.box.lo[k] - 1e-12 || b.hi[k] > s.domain.box.hi[k] + 1e-12) return false;
      }
      return true;
    };
    const double wall = wallLayers(s) * s.spacing;
    const auto geometry = c.list("geometry");
    for (std::size_t g = 0; g < s.geometry.size(); ++g) {
      Box b = s.geometry[g].box;
      const char* what = "the fluid box";
      if (s.geometry[g].type == GeometryType::Tank) {
        what = "the tank (with its walls)";
        for (int k = 0; k < 3; ++k) { b.lo[k] -= wall; if (k != 2) b.hi[k] += wall; }
      } else if (s.geometry[g].type == GeometryType::SolidBox) {
        what = "the solid box";
      }
      if (!inside(b) && s.geometry[g].mesh)
        c.fail("geometry." + std::to_string(g) + ".file",
               std::string(s.geometry[g].type == GeometryType::SolidBox ? "the solid"
                           : s.geometry[g].type == GeometryType::Tank   ? "the tank (with its walls)"
                                                                        : "the fluid") + " mesh '" +
                   s.geometry[g].mesh->name() + "' extends outside the simulation domain: it spans " +
                   extentText(b, dim) + ", the domain " + extentText(s.domain.box, dim) +
                   " (check its scale, translate and rotate)");
      if (!inside(b) && s.geometry[g].terrain)
        c.fail("geometry." + std::to_string(g) + ".file",
               "the terrain '" + s.geometry[g].terrain->name() + "' (with its wall layers) extends outside the "
               "simulation domain: it spans " + extentText(b, dim) + ", the domain " + extentText(s.domain.box, dim) +
               " (check its scale and translate)");
      if (!inside(b)) c.fail("geometry." + std::to_string(g), std::string(what) + " extends outside the simulation domain");
    }
    for (std::size_t b = 0; b < s.bodies.size(); ++b) {
      const Box bb = bodyBounds(s.bodies[b]);
      const bool mesh = s.bodies[b].shape == BodyShape::Mesh;
      if (!inside(bb))
        c.fail("bodies." + std::to_string(b) + (mesh ? ".file" : ".center"),
               "body '" + s.bodies[b].name + "'" + (mesh ? " (mesh '" + s.bodies[b].mesh->name() + "')" : "") +
                   " extends outside the simulation domain: it spans " + extentText(bb, dim) + ", the domain " +
                   extentText(s.domain.box, dim) + (mesh ? " (check its scale, translate and rotate)" : ""));
    }
  }
  checkBodiesHeld(c, s);

  c.rejectUnknownKeys();
  s.text = c.dump();
  return s;
}

SceneSpec loadScene(const std::string& file, const std::vector<std::string>& overrides) {
  SceneSpec s = parseScene(Config::load(file, overrides));
  s.file = file;
  return s;
}

}  // namespace tsunagi
