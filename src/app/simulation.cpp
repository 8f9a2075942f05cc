// The time loop. One step, in the order of method.md section 2:
//   predict -> migrate/halo -> PND and free surface -> assemble and solve the PPE
//   -> body forces (Allreduce) -> correct -> integrate bodies -> probes -> output.
#include "tsunagi/simulation.hpp"

#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "json.hpp"
#include "tsunagi/exit_codes.hpp"
#include "tsunagi/job_memory.hpp"
#include "tsunagi/lattice.hpp"
#include "tsunagi/mesh.hpp"
#include "tsunagi/mpi_check.hpp"

namespace tsunagi {
namespace fs = std::filesystem;

namespace {
volatile std::sig_atomic_t gInterrupt = 0;
extern "C" void onSignal(int) { gInterrupt = 1; }

double wallNow() { return MPI_Wtime(); }

const char* kindName(int k) {
  static const char* names[] = {"fluid", "wall", "dummy", "rigid"};
  return names[k];
}

/// "up to 5e+13" (or "more than 1e+308" when it overflowed).
std::string countText(double n) {
  if (!std::isfinite(n)) return "more than 1e+308";
  std::ostringstream o;
  o << "up to ";
  if (n < 1e9) o << std::llround(n);
  else o << std::setprecision(3) << n;
  return o.str();
}

/// "30.9 PiB" (or "more than 1e+308 bytes").
std::string bytesText(double b) {
  if (!std::isfinite(b)) return "more than 1e+308 bytes";
  static const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (b >= 1024.0 && u < 6) { b /= 1024.0; ++u; }
  std::ostringstream o;
  o << std::setprecision(3) << b << " " << units[u];
  return o.str();
}

}  // namespace

const char* breakdownName(Breakdown b) {
  switch (b) {
    case Breakdown::None: return "none";
    case Breakdown::NonFinite: return "non_finite";
    case Breakdown::VelocityBlowup: return "velocity_blowup";
    case Breakdown::PpeDiverged: return "ppe_diverged";
    case Breakdown::AllFluidLost: return "all_fluid_lost";
    case Breakdown::Interrupted: return "interrupted";
  }
  return "?";
}

void installSignalHandlers() {
  std::signal(SIGTERM, onSignal);
  std::signal(SIGUSR1, onSignal);
  // Ctrl-C: the first one ends the run like SIGTERM (finish the step, checkpoint, exit 6);
  // the handler then resets, so a second Ctrl-C kills at once, as users expect.
  struct sigaction interrupt {};
  interrupt.sa_handler = onSignal;
  sigemptyset(&interrupt.sa_mask);
  interrupt.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &interrupt, nullptr);
}
bool interruptRequested() { return gInterrupt != 0; }

Simulation::Simulation(MPI_Comm comm, SceneSpec scene, RunOptions options)
    : comm_(comm), scene_(std::move(scene)), options_(std::move(options)) {
  TSUNAGI_MPI(MPI_Comm_rank(comm_, &rank_));
  TSUNAGI_MPI(MPI_Comm_size(comm_, &size_));
  wallStart_ = wallNow();
  outDir_ = options_.outputDirectory.empty() ? scene_.output.directory : options_.outputDirectory;
  c_ = latticeConstants(scene_.dimension, scene_.spacing, scene_.mps.reRatio,
                        scene_.mps.poly6Density ? DensityKernel::Poly6 : DensityKernel::Singular);
  for (const auto& g : scene_.geometry) hasFluid_ |= g.type == GeometryType::FluidBox;
  refuseIfTooLarge();

  GenerationReport report;
  generateParticles(scene_, rank_, size_, p_, &report);
  meshPoints_ = report.meshPoints;
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, meshPoints_.data(), static_cast<int>(meshPoints_.size()), MPI_INT64_T,
                            MPI_SUM, comm_));
  warnOfEmptyMeshes();
  if (!scene_.bodies.empty()) {
    TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, report.bodyInSolid.data(), static_cast<int>(report.bodyInSolid.size()),
                              MPI_INT64_T, MPI_SUM, comm_));
    TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, report.bodyPairOverlap.data(), static_cast<int>(report.bodyPairOverlap.size()),
                              MPI_INT64_T, MPI_SUM, comm_));
    const std::size_t nb = scene_.bodies.size();
    for (std::size_t b = 0; b < nb; ++b)
      if (report.bodyInSolid[b] > 0)
        throw SceneError(scene_.bodies[b].where + ": body '" + scene_.bodies[b].name + "' overlaps a wall (" +
                         std::to_string(report.bodyInSolid[b]) + " lattice points of it lie in a tank wall, solid or paddle)");
    for (std::size_t a = 0; a < nb; ++a)
      for (std::size_t b = a + 1; b < nb; ++b)
        if (report.bodyPairOverlap[a * nb + b] > 0)
          throw SceneError(scene_.bodies[b].where + ": bodies '" + scene_.bodies[a].name + "' and '" +
                           scene_.bodies[b].name + "' overlap (" + std::to_string(report.bodyPairOverlap[a * nb + b]) +
                           " lattice points)");
  }
  domain_ = std::make_unique<Domain>(comm_, simulationDomain(scene_), scene_.domain.periodic, scene_.dimension,
                                     c_.re, scene_.mps.skin * scene_.spacing, scene_.mps.repartitionImbalance);
  domain_->setNeighbourListNeeded(hasFluid_ || ContactStage::wanted(scene_));  // contact reads the body particles' neighbours
  domain_->distribute(p_);

  long long counts[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < p_.numOwned; ++i) ++counts[static_cast<int>(p_.kind[i])];
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, counts, 4, MPI_LONG_LONG, MPI_SUM, comm_));
  for (int k = 0; k < 4; ++k) { initialCounts_[k] = counts[k]; initialTotal_ += counts[k]; }
  if (hasFluid_ && counts[0] == 0)
    throw SceneError(scene_.file + ": the fluid boxes of 'geometry' hold no particle (are they inside walls or bodies?)");
  hasFluid_ = counts[0] > 0;
  diag_.initialFluidVolume = counts[0] * std::pow(scene_.spacing, scene_.dimension);

  setUpBodies();
  if (ContactStage::wanted(scene_)) contact_ = std::make_unique<ContactStage>(comm_, scene_, p_, bodies_);
  for (const auto& w : scene_.waveMakers) paddles_.emplace_back(w, std::fabs(scene_.gravity.z));
  probeWindows_.resize(scene_.probes.size());
  probeValues_.assign(scene_.probes.size(), 0.0);
  const Box dom = simulationDomain(scene_);
  if (scene_.dimension == 3 && scene_.domain.periodic[1]) gaugeSlabWidth_ = dom.hi.y - dom.lo.y;
  // Blow-up limit: far above any speed gravity can give within the domain's height.
  velocityLimit_ = std::max(10.0, 20.0 * std::sqrt(norm(scene_.gravity) * (dom.hi.z - dom.lo.z)));
  for (const auto& pr : scene_.probes) {
    Vec3 x = pr.position;
    if (pr.type == ProbeType::Runup) continue;  // the whole domain from x = from: nothing to lie outside
    if (pr.type == ProbeType::WaveGauge) x.z = 0.5 * (dom.lo.z + dom.hi.z);
    if (!dom.contains(x) && !(scene_.dimension == 2 && x.x >= dom.lo.x && x.x <= dom.hi.x && x.z >= dom.lo.z && x.z <= dom.hi.z))
      throw SceneError(pr.where + ": probe '" + pr.name + "' lies outside the simulation domain");
  }
  if (hasFluid_ && scene_.fluid.reference.enabled) checkPressureReference();
  if (hasFluid_) {
    setDefaultPpeOptions(defaultPpeTolerance(scene_.mps));
    // A kept hierarchy's set-up counts as 6 CG iterations in the rule that rebuilds it
    // (docs/performance.md, "Keeping the AMG hierarchy").
    solver_ = std::make_unique<PressureSolver>(comm_, keepsAmgHierarchyByDefault(scene_.mps) ? 6.0 : 0.0);
  }
}

void Simulation::checkPressureReference() {
  // The key is for water that has no free surface: where there is one, its P = 0 sets the
  // level, and a reference would move the surface's pressure away from zero.
  const PressureReference& ref = scene_.fluid.reference;
  numberDensity(p_, domain_->neighbours(), c_, neighbourCount_);
  markFreeSurface(p_, neighbourCount_, c_, scene_.mps.surfaceThreshold);
  const ProbeSums at = pressureProbeSums(p_, c_, ref.position);
  double sums[2] = {at.weight, 0.0};
  for (std::size_t i = 0; i < p_.numOwned; ++i)
    if (p_.kind[i] == Kind::Fluid && p_.surface[i]) sums[1] += 1;
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, comm_));
  std::ostringstream m;
  m << ref.where << ": key 'fluid.pressure_reference': ";
  if (!(sums[0] > 0)) {
    m << "its position (" << ref.position.x << ", " << ref.position.y << ", " << ref.position.z
      << ") m has no water or wall particle within re = " << c_.re << " m; put it inside the water";
    throw SceneError(m.str());
  }
  if (sums[1] > 0) {
    m << "the water has a free surface (" << static_cast<long>(sums[1])
      << " fluid particles on it at t = 0), whose P = 0 already fixes the pressure level; the key is for water "
         "that fills a closed region (a culvert, a pressurised chamber): remove it";
    throw SceneError(m.str());
  }
}

Simulation::~Simulation() = default;

void Simulation::refuseIfTooLarge() const {
  // A scene whose particles cannot fit in the job's memory is refused before any is made:
  // the bound from the primitives' extents against what the nodes report available.
  const double particles = particleCountBound(scene_);
  const double perParticle = memoryPerParticle(scene_, c_, hasFluid_);
  const double needed = particles * perParticle;
  const JobMemory memory = jobMemory(comm_);
  if (!(needed > memory.bytes)) return;
  std::ostringstream m;
  m << (scene_.spacingWhere.empty() ? scene_.file : scene_.spacingWhere) << ": key 'spacing': at l0 = "
    << scene_.spacing << " m the scene's primitives hold " << countText(particles)
    << " particles (their extents divided by l0), which need " << (std::isfinite(needed) ? "about " : "") << bytesText(needed) << " at "
    << std::llround(perParticle) << " bytes a particle (the --check estimate), more than the " << bytesText(memory.bytes)
    << " available to the job (what its " << memory.nodes << " node" << (memory.nodes > 1 ? "s" : "") << " report"
    << (memory.nodes > 1 ? "" : "s") << " available)";
  const double fit = scene_.spacing * std::pow(needed / memory.bytes, 1.0 / scene_.dimension);
  if (std::isfinite(fit) && memory.bytes > 0) m << "; a spacing of " << std::setprecision(2) << fit * 1.05 << " m would fit";
  m << ": increase 'spacing', or run on more nodes";
  throw SceneError(m.str());
}

void Simulation::setUpBodies() {
  const std::size_t nb = scene_.bodies.size();
  if (nb == 0) return;
  // Per body: count, sum of arms (3), sum of outer products (9), about the nominal centre.
  std::vector<double> sums(nb * 13, 0.0);
  for (std::size_t i = 0; i < p_.numOwned; ++i) {
    if (p_.kind[i] != Kind::Rigid) continue;
    const int b = p_.group[i];
    const Vec3 r = p_.position[i] - scene_.bodies[b].center;
    double* s = &sums[b * 13];
    s[0] += 1;
    for (int k = 0; k < 3; ++k) s[1 + k] += r[k];
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 3; ++k) s[4 + 3 * a + k] += r[a] * r[k];
  }
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, sums.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM, comm_));
  const double vol = std::pow(scene_.spacing, scene_.dimension);
  bodies_.resize(nb);
  bodyLoads_.assign(nb, Eigen::Matrix<double, 6, 1>::Zero());
  std::vector<std::int64_t> particles(nb);
  for (std::size_t b = 0; b < nb; ++b) particles[b] = static_cast<std::int64_t>(sums[b * 13]);
  bodyExits_.start(std::move(particles));
  for (std::size_t b = 0; b < nb; ++b) {
    const BodySpec& spec = scene_.bodies[b];
    MassSums ms;
    ms.count = sums[b * 13];
    if (ms.count == 0) throw SceneError(spec.where + ": body '" + spec.name + "' holds no particle (smaller than the spacing, or inside a wall?)");
    for (int k = 0; k < 3; ++k) ms.first[k] = sums[b * 13 + 1 + k];
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 3; ++k) ms.second(a, k) = sums[b * 13 + 4 + 3 * a + k];
    Vec3 v = spec.initialVelocity, w = spec.initialAngularVelocity;
    if (spec.motion == BodyMotion::Fixed) v = w = Vec3{};
    bodies_[b] = makeBody(ms, toEigen(spec.center), spec.density * vol, scene_.spacing, scene_.dimension, v, w);
  }
  // The outlines of bodies.xmf: a box body's own box; for a sphere, cylinder or mesh the box
  // that bounds the shape the scene gives (not the particles: the lattice's steps would show).
  // Kept about the particles' centre of mass, which the pose moves.
  bodyFrameOutlines_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const BodySpec& spec = scene_.bodies[b];
    Vec3 half;
    Vec3 mid = spec.center;
    switch (spec.shape) {
      case BodyShape::Box: half = 0.5 * spec.size; break;
      case BodyShape::Sphere: half = {spec.radius, spec.radius, spec.radius}; break;
      case BodyShape::Cylinder:
        half = {spec.radius, spec.radius, spec.radius};
        half[spec.axis] = 0.5 * spec.length;
        break;
      case BodyShape::Mesh: {
        const Box bb = bodyBounds(spec);  // in 2D the cut's bounds, not the whole mesh's
        half = 0.5 * (bb.hi - bb.lo);
        mid = 0.5 * (bb.hi + bb.lo);
        break;
      }
    }
    const Eigen::Vector3d lo = toEigen(mid - half) - bodies_[b].x, hi = toEigen(mid + half) - bodies_[b].x;
    auto corner = [&](bool x, bool y, bool z) {
      return Eigen::Vector3d(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
    };
    auto& c = bodyFrameOutlines_[b];
    if (scene_.dimension == 2) {  // round the x-z rectangle; y is 0 like the particles'
      const Eigen::Vector3d unused = Eigen::Vector3d::Zero();
      c = {corner(0, 0, 0), corner(1, 0, 0), corner(1, 0, 1), corner(0, 0, 1), unused, unused, unused, unused};
      for (auto& k : c) k.y() = 0;
    } else {
      c = {corner(0, 0, 0), corner(1, 0, 0), corner(1, 1, 0), corner(0, 1, 0),
           corner(0, 0, 1), corner(1, 0, 1), corner(1, 1, 1), corner(0, 1, 1)};
    }
  }
  for (std::size_t i = 0; i < p_.numOwned; ++i) {
    if (p_.kind[i] != Kind::Rigid) continue;
    const RigidBodyState& b = bodies_[p_.group[i]];
    p_.offset[i] = p_.position[i] - toVec3(b.x);  // body frame = world frame at t = 0
    p_.velocity[i] = toVec3(b.v + b.omega.cross(toEigen(p_.offset[i])));
  }
  forceRebuild_ = true;  // ghosts must see the offsets and velocities
}

double Simulation::chooseTimeStep() const {
  // Courant limit on the predicted velocity: (u_max + |g| dt) dt <= C l0, solved for dt;
  // viscous limit dt <= 0.2 l0^2 / nu; never above the scene's dt_max. Body particles keep
  // C <= kBodyCourant: eq. 15 between bodies and the contact model (whose search margin,
  // 2.5 kBodyCourant l0, covers two bodies closing at that rate) are validated at it; at a
  // margin of 0.75 l0 a corner meeting a face came out differently with the bodies' order
  // swapped (validation.contact_corner_on_face).
  double umax[2] = {0, 0};  // fluid and paddles; body particles
  for (std::size_t i = 0; i < p_.numOwned; ++i) {
    if (p_.kind[i] == Kind::Fluid) umax[0] = std::max(umax[0], norm(p_.velocity[i]));
    else if (p_.kind[i] == Kind::Rigid) umax[1] = std::max(umax[1], norm(p_.velocity[i]));
  }
  for (const auto& pm : paddles_) umax[0] = std::max(umax[0], std::fabs(pm.velocity()));
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, umax, 2, MPI_DOUBLE, MPI_MAX, comm_));
  const double l0 = scene_.spacing, g = norm(scene_.gravity);
  auto courantLimit = [&](double u, double C) {
    if (g > 0) return (-u + std::sqrt(u * u + 4 * g * C * l0)) / (2 * g);
    return u > 0 ? C * l0 / u : std::numeric_limits<double>::infinity();
  };
  double dt = scene_.time.dtMax;
  dt = std::min(dt, courantLimit(umax[0], scene_.time.courant));
  if (!scene_.bodies.empty()) dt = std::min(dt, courantLimit(umax[1], std::min(scene_.time.courant, kBodyCourant)));
  // Acceleration limit: the pressure kick of a step scales with g dt; above about
  // 0.1 sqrt(l0 / g) the semi-implicit step overshoots even when the fluid is at rest
  // (docs/stability.md: still water at dt = 14 ms gained 150 % energy in one step).
  if (g > 0 && hasFluid_) dt = std::min(dt, scene_.time.accelerationNumber * std::sqrt(l0 / g));
  if (hasFluid_ && scene_.fluid.viscosity > 0) dt = std::min(dt, 0.2 * l0 * l0 / scene_.fluid.viscosity);
  // Land exactly on schedule boundaries of prescribed bodies, and on the end time. A step that
  // reaches the end time but for the run loop's tolerance (1e-12 s) is kept whole: shortened
  // by the round-off of the summed time, the last step of a run would differ from the same
  // step of a longer run, and the run's final checkpoint would not continue it
  // byte-identically (--restart latest --set time.end=...).
  // The steps before a mark are evened out over the last kLandingSteps: the PPE weights its
  // number-density source by 1/dt^2, so the pressure of water at rest scales as dt^-2 for a step
  // after dt falls, and a sliver of a last step (17 us after 1 ms steps) kicked the fluid and
  // every load (a fixed body in still water read 22,647 N for 100 N; halving the last step
  // still read 202 N). Evened out, the step falls by at most 1/kLandingSteps once (about 10 %
  // on the pressure for that step). A distance that is already a whole number of steps (a
  // fixed step that divides the end time) is left alone, so such runs keep their steps.
  constexpr double kLandingSteps = 20;
  auto landOn = [&dt](double left) {
    if (!(left > 1e-12)) return;
    if (dt > left - 1e-9 * dt) { dt = left; return; }
    const double steps = left / dt;
    if (steps >= kLandingSteps || std::fabs(steps - std::round(steps)) < 1e-6) return;
    dt = left / std::ceil(steps);
  };
  for (const auto& b : scene_.bodies)
    for (const auto& e : b.schedule) landOn(e.until - t_);
  const double left = scene_.time.end - t_;
  if (std::fabs(dt - left) > 1e-12) landOn(left);
  return dt;
}

void Simulation::advance() {
  const double dt = chooseTimeStep();
  lastDt_ = dt;
  {
    StageScope s(clock_, Stage::Neighbours);
    domain_->refresh(p_, kPosition | kVelocity, forceRebuild_);
    forceRebuild_ = false;
  }
  predict(dt);
  {
    StageScope s(clock_, Stage::Neighbours);
    domain_->refresh(p_, kPosition | kVelocity);
  }
  if (hasFluid_) {
    numberDensityAndSurface();
    solvePressure(dt);
  }
  if (!bodies_.empty() && (hasFluid_ || contact_)) bodyForces();  // fluid loads and contact measure: one Allreduce
  if (hasFluid_) {
    if (!paddles_.empty()) paddleWork(dt);
    correct(dt);
    if (scene_.mps.shifting > 0) shift(dt);
  }
  if (!bodies_.empty()) integrateBodies(dt);
  t_ += dt;
  ++step_;
  particleSteps_ += static_cast<double>(domain_->stats().globalOwned);
  if (!bodies_.empty())
    bodyExits_.check(comm_, p_, domain_->decomposition().grid(), scene_, bodies_, t_, domain_->stats().removedOther);
  checkHealth();
  if (!scene_.probes.empty()) sampleProbes(dt);
}

void Simulation::predict(double dt) {
  StageScope s(clock_, Stage::Predict);
  for (auto& pm : paddles_) pm.advanceTo(t_ + dt);
  if (hasFluid_) viscousAcceleration(p_, domain_->neighbours(), c_, scene_.fluid.viscosity, acc_);
  const Vec3 g = scene_.gravity;
  for (std::size_t i = 0; i < p_.numOwned; ++i) {
    switch (p_.kind[i]) {
      case Kind::Fluid:
        p_.velocity[i] += (acc_[i] + g) * dt;
        p_.position[i] += p_.velocity[i] * dt;
        break;
      case Kind::Rigid: {
        // Body particles are predicted as if fluid (gravity only); the body update places
        // them rigidly afterwards.
        const BodySpec& spec = scene_.bodies[p_.group[i]];
        if (spec.motion == BodyMotion::Fixed) break;
        if (spec.gravity) p_.velocity[i] += g * dt;
        p_.position[i] += p_.velocity[i] * dt;
        break;
      }
      case Kind::Wall:
      case Kind::Dummy:
        if (p_.group[i] >= 0) {  // paddle of a wave maker
          const PaddleMotion& pm = paddles_[p_.group[i]];
          p_.position[i] = p_.offset[i] + Vec3{pm.displacement(), 0, 0};
          p_.velocity[i] = Vec3{pm.velocity(), 0, 0};
        }
        break;
    }
  }
}

void Simulation::numberDensityAndSurface() {
  StageScope s(clock_, Stage::NumberDensity);
  numberDensity(p_, domain_->neighbours(), c_, neighbourCount_);
  markFreeSurface(p_, neighbourCount_, c_, scene_.mps.surfaceThreshold);
  isRow_.assign(p_.numOwned, 0);
  // With the extrapolated surface condition a surface particle is a row too, unless it is
  // spray (fewer than a quarter of the lattice's neighbours): there P = 0 stays exact enough.
  const bool surfaceRows = scene_.mps.surfacePressure == SurfacePressure::Extrapolated;
  const std::int32_t sprayLimit = c_.N0 / 4;
  // Under the hydrostatic wall pressure a wall particle on the free surface is in the air and
  // keeps P = 0: as a Robin row in a column of dry wall particles (whose moments nearly
  // cancel) it carried the waterline's pressure up the wall, 40 Pa 3 l0 above the water.
  const bool dryWallRows = scene_.mps.wallPressure != WallPressure::Hydrostatic;
  for (std::size_t i = 0; i < p_.numOwned; ++i)
    isRow_[i] = hasPressure(p_.kind[i]) &&
                (!p_.surface[i] || (surfaceRows && neighbourCount_[i] >= sprayLimit && (dryWallRows || p_.kind[i] != Kind::Wall)));
  const RowRange rows = numberRows(comm_, p_, isRow_);
  // Extrapolated-surface rows next to the surface read the ghosts' flags; the default does not.
  domain_->forward(p_, surfaceRows ? (kPpeRow | kSurface) : kPpeRow);
  ppeRows_ = rows;
}

void Simulation::solvePressure(double dt) {
  const Vec3 rhoG = scene_.mps.wallPressure == WallPressure::Hydrostatic ? scene_.gravity * scene_.fluid.density : Vec3{};
  PpeParameters pp{scene_.fluid.density, dt, scene_.mps.gamma, scene_.mps.compressibility,
                   scene_.mps.surfacePressure == SurfacePressure::Extrapolated, scene_.mps.pndRelaxationTime, rhoG};
  lastPpe_ = solver_->solve(p_, domain_->neighbours(), c_, pp, ppeRows_, &clock_);
  if (!lastPpe_.converged()) {
    std::ostringstream m;
    m << "the pressure Poisson equation did not converge at step " << step_ + 1 << ", t = " << t_ + dt
      << " s: " << lastPpe_.reasonText() << " after " << lastPpe_.iterations << " iterations (residual "
      << lastPpe_.residualNorm << ", right-hand side " << lastPpe_.rhsNorm << ")";
    throw BreakdownError(Breakdown::PpeDiverged, m.str());
  }
  ++ppeSolves_;
  if (lastPpe_.newHierarchy) ++ppeSetups_;
  ppeIterationsSum_ += static_cast<double>(lastPpe_.iterations);
  ppeIterationsMax_ = std::max<long>(ppeIterationsMax_, lastPpe_.iterations);
  const double rel = lastPpe_.rhsNorm > 0 ? lastPpe_.residualNorm / lastPpe_.rhsNorm : 0.0;
  ppeResidualMax_ = std::max(ppeResidualMax_, rel);
  if (scene_.fluid.reference.enabled) fixPressureLevel();
  if (scene_.mps.clampNegativePressure)
    for (std::size_t i = 0; i < p_.numOwned; ++i) p_.pressure[i] = std::max(0.0, p_.pressure[i]);
  {
    StageScope s(clock_, Stage::Neighbours);
    domain_->forward(p_, kPressure);
  }
  extrapolateDummyPressure(p_, domain_->neighbours(), c_, rhoG);
  StageScope s(clock_, Stage::Neighbours);
  domain_->forward(p_, kPressure);
}

void Simulation::fixPressureLevel() {
  // Without a particle on the free surface no row has the Dirichlet value P = 0: the PPE fixes
  // the pressure's gradient, and its level only through the weak compressibility term
  // rho alpha / dt^2, which lets it float with the mean number-density error (tens of kPa).
  // A constant added to every pressure changes no gradient, so the level is set afterwards:
  // the kernel-weighted pressure at the scene's reference point is made its value. Surface
  // particles that appear later are voids in the closed water (checkPressureReference refused
  // a free surface at t = 0); their rows keep the level the reference gives.
  const PressureReference& ref = scene_.fluid.reference;
  const ProbeSums at = pressureProbeSums(p_, c_, ref.position);
  double sums[3] = {at.weightedPressure, at.weight, 0.0};
  for (std::size_t i = 0; i < p_.numOwned; ++i)
    if (p_.kind[i] == Kind::Fluid && p_.surface[i]) sums[2] += 1;
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, sums, 3, MPI_DOUBLE, MPI_SUM, comm_));
  if (!(sums[1] > 0)) {  // the water has left the point: no level to read
    if (!referenceIdleWarned_ && rank_ == 0)
      std::cerr << "tsunagi: warning: fluid.pressure_reference not applied from t = " << t_
                << " s: no water within re of its position (said once)\n";
    referenceIdleWarned_ = true;
    return;
  }
  if (sums[2] > 0 && !referenceVoidWarned_ && rank_ == 0)
    std::cerr << "tsunagi: warning: " << static_cast<long>(sums[2]) << " fluid particles on a free surface at t = " << t_
              << " s in water whose level fluid.pressure_reference fixes (a void, e.g. behind a body or under the "
                 "lid); the level stays fixed (said once)\n";
  referenceVoidWarned_ = referenceVoidWarned_ || sums[2] > 0;
  referenceShift_ = ref.pressure - sums[0] / sums[1];
  ++referenceSteps_;
  for (std::size_t i = 0; i < p_.numOwned; ++i)
    if (hasPressure(p_.kind[i])) p_.pressure[i] += referenceShift_;
}

void Simulation::bodyForces() {
  StageScope s(clock_, Stage::Bodies);
  const std::size_t nb = bodies_.size();
  // Fluid loads first (6 per body), then the contact stage's measure (src/app/contact_stage.cpp).
  const std::size_t contactSize = contact_ ? contact_->prepare(bodies_) : 0;
  std::vector<double> loads(6 * nb + contactSize, 0.0);
  std::vector<Eigen::Matrix3d> rot(nb);
  for (std::size_t b = 0; b < nb; ++b) rot[b] = bodies_[b].rotation();
  if (contact_) contact_->measure(p_, domain_->neighbours(), bodies_, std::span<double>(loads).subspan(6 * nb));
  const bool pressureCoupling = scene_.mps.coupling == Coupling::Pressure;
  if (hasFluid_ && pressureCoupling && scene_.mps.bodyPressureLevel) {
    // Each body's pressure level for eq. 15: its smallest particle pressure while it is wet all
    // round, 0 (the air's) while any of its particles is on a free surface: then its wetted
    // surface is open and a constant would not drop out. The same on every rank.
    std::vector<double> smallest(2 * nb, std::numeric_limits<double>::infinity());  // min P, then -dry
    for (std::size_t i = 0; i < p_.numOwned; ++i) {
      if (p_.kind[i] != Kind::Rigid) continue;
      const int b = p_.group[i];
      smallest[b] = std::min(smallest[b], p_.pressure[i]);
      if (p_.surface[i]) smallest[nb + b] = -1.0;
    }
    TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, smallest.data(), static_cast<int>(2 * nb), MPI_DOUBLE, MPI_MIN, comm_));
    bodyLevel_.assign(nb, 0.0);
    for (std::size_t b = 0; b < nb; ++b)
      if (smallest[nb + b] > 0 && std::isfinite(smallest[b])) bodyLevel_[b] = smallest[b];
  } else {
    bodyLevel_.clear();
  }
  for (std::size_t i = 0; hasFluid_ && i < p_.numOwned; ++i) {
    if (p_.kind[i] != Kind::Rigid) continue;
    const int b = p_.group[i];
    const Vec3 f = pressureCoupling
                       ? pressureInteractionForce(p_, domain_->neighbours(), c_, i, scene_.mps.cn, bodyLevel_,
                                                  scene_.mps.bodyFaceCorrection)
                       : velocityChangeForce(p_, domain_->neighbours(), c_, i);
    const Vec3 arm = toVec3(rot[b] * toEigen(p_.offset[i]));
    const Vec3 tau = cross(arm, f);
    for (int k = 0; k < 3; ++k) { loads[6 * b + k] += f[k]; loads[6 * b + 3 + k] += tau[k]; }
  }
  // One reduction for all bodies: every rank then integrates the same numbers.
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, loads.data(), static_cast<int>(loads.size()), MPI_DOUBLE, MPI_SUM, comm_));
  for (std::size_t b = 0; b < nb; ++b) {
    for (int k = 0; k < 3; ++k) {
      bodies_[b].fluidForce[k] = loads[6 * b + k];
      bodies_[b].fluidTorque[k] = loads[6 * b + 3 + k];
    }
  }
  if (contact_) contact_->collect(std::span<const double>(loads).subspan(6 * nb), bodies_);
}

void Simulation::paddleWork(double dt) {
  // Work of the wave makers on the water, W += F . U dt with F the eq. 15 load of the
  // fluid on the paddle's wall particles: the energy budget's input (diagnostics.csv).
  StageScope s(clock_, Stage::Bodies);
  double power = 0;
  for (std::size_t i = 0; i < p_.numOwned; ++i) {
    if (p_.kind[i] != Kind::Wall || p_.group[i] < 0) continue;
    const Vec3 f = pressureInteractionForce(p_, domain_->neighbours(), c_, i, 1.0);
    power -= dot(f, p_.velocity[i]);  // the force of the paddle on the water is -f
  }
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, &power, 1, MPI_DOUBLE, MPI_SUM, comm_));
  diag_.waveMakerWork += power * dt;
}

void Simulation::correct(double dt) {
  {
    StageScope s(clock_, Stage::Correct);
    correctFluid(p_, domain_->neighbours(), c_, scene_.fluid.density, dt, scene_.mps.gradientCorrection);
  }
  if (!scene_.mps.collision) return;
  {  // the collisions read the neighbours at their corrected positions and velocities, the
     // ghosts too: without this exchange a pair across a rank boundary met the other's
     // predicted state, and 2 ranks collided other pairs than 1
    StageScope s(clock_, Stage::Neighbours);
    domain_->forward(p_, kPosition | kVelocity);
  }
  StageScope s(clock_, Stage::Correct);
  collide(p_, domain_->neighbours(), scene_.mps.collisionDistance * scene_.spacing,
          scene_.mps.wallCollisionDistance * scene_.spacing, scene_.mps.collisionRestitution, dt);
}

void Simulation::shift(double dt) {
  {  // the shift reads the neighbours at their corrected positions, and their surface flags
    StageScope s(clock_, Stage::Neighbours);
    domain_->forward(p_, kPosition | kSurface);
  }
  StageScope s(clock_, Stage::Correct);
  shiftParticles(p_, domain_->neighbours(), c_, scene_.mps.shifting, dt, 0.1 * scene_.spacing);
}

void Simulation::integrateBodies(double dt) {
  StageScope s(clock_, Stage::Bodies);
  const Eigen::Vector3d g = toEigen(scene_.gravity);
  if (contact_) {
    // Free bodies: fluid loads and gravity held over the step, contact in sub-steps.
    std::vector<BodyLoads> external(bodies_.size());
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      RigidBodyState& body = bodies_[b];
      if (!hasFluid_) { body.fluidForce.setZero(); body.fluidTorque.setZero(); }
      external[b].force = body.fluidForce + (scene_.bodies[b].gravity ? Eigen::Vector3d(body.mass * g) : Eigen::Vector3d::Zero());
      external[b].torque = body.fluidTorque;
      // A pushed or towed body (a force schedule) is integrated with contact like a free one.
      const BodySpec& spec = scene_.bodies[b];
      if (const ScheduleEntry* e = spec.motion == BodyMotion::Prescribed ? scheduleAt(spec, t_) : nullptr) {
        external[b].force += toEigen(e->force) + body.mass * toEigen(e->acceleration);
        external[b].torque += toEigen(e->torque) + body.inertia() * toEigen(e->angularAcceleration);
      }
    }
    std::vector<double> energyBefore(bodies_.size());
    for (std::size_t b = 0; b < bodies_.size(); ++b) energyBefore[b] = bodies_[b].kineticEnergy();
    std::vector<double> paddleVelocity;
    for (const auto& pm : paddles_) paddleVelocity.push_back(pm.velocity());
    contact_->advance(bodies_, external, paddleVelocity, dt);
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      if (contact_->isFree(static_cast<int>(b)) && scene_.bodies[b].motion == BodyMotion::Prescribed &&
          scheduleAt(scene_.bodies[b], t_))
        diag_.prescribedWork += bodies_[b].kineticEnergy() - energyBefore[b];  // as below: in vacuum
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodySpec& spec = scene_.bodies[b];
    RigidBodyState& body = bodies_[b];
    if (!hasFluid_) { body.fluidForce.setZero(); body.fluidTorque.setZero(); }
    if (spec.motion == BodyMotion::Fixed || (contact_ && contact_->isFree(static_cast<int>(b)))) continue;
    BodyLoads loads;
    loads.force = body.fluidForce + (spec.gravity ? Eigen::Vector3d(body.mass * g) : Eigen::Vector3d::Zero());
    loads.torque = body.fluidTorque;
    const ScheduleEntry* e = spec.motion == BodyMotion::Prescribed ? scheduleAt(spec, t_) : nullptr;
    const double energyBefore = body.kineticEnergy();
    if (e && e->kinematic) {
      advanceBodyKinematic(body, toEigen(e->velocity), toEigen(e->angularVelocity), dt, scene_.dimension);
    } else {
      if (e) {
        loads.force += toEigen(e->force) + body.mass * toEigen(e->acceleration);
        loads.torque += toEigen(e->torque) + body.inertia() * toEigen(e->angularAcceleration);
      }
      advanceBody(body, loads, dt, scene_.dimension);
    }
    if (e) diag_.prescribedWork += body.kineticEnergy() - energyBefore;  // work of the schedule (in vacuum)
  }
  std::vector<Eigen::Matrix3d> rot(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b) rot[b] = bodies_[b].rotation();
  for (std::size_t i = 0; i < p_.numOwned; ++i) {
    if (p_.kind[i] != Kind::Rigid) continue;
    const RigidBodyState& body = bodies_[p_.group[i]];
    const Eigen::Vector3d arm = rot[p_.group[i]] * toEigen(p_.offset[i]);
    p_.position[i] = toVec3(body.x + arm);
    p_.velocity[i] = toVec3(body.v + body.omega.cross(arm));
  }
}

void Simulation::sampleProbes(double dt) {
  StageScope s(clock_, Stage::Probes);
  const std::size_t n = scene_.probes.size();
  std::vector<double> sums(2 * n, 0.0), depths(n, 0.0), highest;
  bool runup = false;
  for (std::size_t k = 0; k < n; ++k) {
    const ProbeSpec& pr = scene_.probes[k];
    if (pr.type == ProbeType::Pressure) {
      const ProbeSums ps = pressureProbeSums(p_, c_, pr.position);
      sums[2 * k] = ps.weightedPressure;
      sums[2 * k + 1] = ps.weight;
    } else if (pr.type == ProbeType::WaveGauge) {
      depths[k] = gaugeColumnDepth(p_, c_, pr.position, pr.halfWidth, gaugeSlabWidth_);
    } else {
      if (!runup) highest.assign(n, -std::numeric_limits<double>::infinity());
      runup = true;
      highest[k] = runupHeight(p_, domain_->neighbours(), c_, pr.runupFrom, pr.minNeighbours);
    }
  }
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, sums.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM, comm_));
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, depths.data(), static_cast<int>(depths.size()), MPI_DOUBLE, MPI_SUM, comm_));
  if (runup)
    TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, highest.data(), static_cast<int>(n), MPI_DOUBLE, MPI_MAX, comm_));
  for (std::size_t k = 0; k < n; ++k) {
    const ProbeSpec& pr = scene_.probes[k];
    double value;
    if (pr.type == ProbeType::Pressure) value = sums[2 * k + 1] > 0 ? sums[2 * k] / sums[2 * k + 1] : 0.0;
    else if (pr.type == ProbeType::WaveGauge) value = pr.bed + depths[k] - pr.stillLevel;
    // The water's edge lies half a spacing above its highest particle's centre (as the free
    // surface does above the surface particles): still water reads 0.
    else value = std::isfinite(highest[k]) ? highest[k] + 0.5 * scene_.spacing - pr.stillLevel
                                           : std::numeric_limits<double>::quiet_NaN();
    auto& win = probeWindows_[k];
    win.push_back({t_, value, dt});
    if (pr.window <= 0) {
      while (win.size() > 1) win.pop_front();
      probeValues_[k] = value;
      continue;
    }
    while (!win.empty() && win.front().t <= t_ - pr.window + 1e-12) win.pop_front();
    double acc = 0, span = 0;
    for (const Sample& smp : win) { acc += smp.value * smp.dt; span += smp.dt; }
    probeValues_[k] = span > 0 ? acc / span : value;
  }
}

void Simulation::checkHealth() {
  // Local check, then agreement: the lowest rank that found a problem tells everyone.
  int code = 0;
  std::string message;
  const double limit = velocityLimit_;
  // The scan stays cheap (it runs every step over every particle): the message, with its
  // stream, is made only for the first particle that failed.
  for (std::size_t i = 0; i < p_.numOwned; ++i) {
    const Vec3& x = p_.position[i];
    const Vec3& v = p_.velocity[i];
    if (!std::isfinite(x.x + x.y + x.z) || !std::isfinite(v.x + v.y + v.z) || !std::isfinite(p_.pressure[i])) {
      code = static_cast<int>(Breakdown::NonFinite);
    } else if (norm(v) > limit) {
      code = static_cast<int>(Breakdown::VelocityBlowup);
    } else {
      continue;
    }
    std::ostringstream m;
    if (code == static_cast<int>(Breakdown::NonFinite)) {
      m << "a non-finite value (NaN or Inf) in particle " << p_.id[i] << " (" << kindName(static_cast<int>(p_.kind[i]))
        << ") on rank " << rank_;
    } else {
      m << "particle " << p_.id[i] << " (" << kindName(static_cast<int>(p_.kind[i])) << ") on rank " << rank_
        << " reached " << norm(v) << " m/s (limit " << limit << " m/s)";
    }
    m << " at (" << x.x << ", " << x.y << ", " << x.z << ") m, step " << step_ << ", t = " << t_ << " s";
    message = m.str();
    break;
  }
  int worst = code;
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_INT, MPI_MAX, comm_));
  if (worst == 0) {
    const auto& st = domain_->stats();
    if (hasFluid_ && initialCounts_[0] > 0 && st.removedFluid >= initialCounts_[0])
      throw BreakdownError(Breakdown::AllFluidLost, "every fluid particle has left the domain by t = " + std::to_string(t_) + " s");
    return;
  }
  int reporter = code == worst ? rank_ : size_;
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, &reporter, 1, MPI_INT, MPI_MIN, comm_));
  int len = static_cast<int>(message.size());
  TSUNAGI_MPI(MPI_Bcast(&len, 1, MPI_INT, reporter, comm_));
  message.resize(static_cast<std::size_t>(len));
  TSUNAGI_MPI(MPI_Bcast(message.data(), len, MPI_CHAR, reporter, comm_));
  throw BreakdownError(static_cast<Breakdown>(worst), message);
}

}  // namespace tsunagi
