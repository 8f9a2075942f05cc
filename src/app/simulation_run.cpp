// The run loop, --check, checkpoints and restart.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "agree_io.hpp"
#include "tsunagi/exit_codes.hpp"
#include "tsunagi/lattice.hpp"
#include "tsunagi/mesh.hpp"
#include "tsunagi/mpi_check.hpp"
#include "tsunagi/simulation.hpp"

namespace tsunagi {
namespace fs = std::filesystem;

namespace {
// Format 2 adds what a continuation needs to take every step as the uninterrupted run would:
// the positions of the last neighbour-list build, the decomposition's state, the diagnostics'
// maxima and the output schedule's last times. Format 3 adds the open contacts' tangential
// springs (contact_history). Format 4 adds the PPE's kept AMG hierarchy (the matrix it was
// built from, when the next solve may keep it) and the count of AMG set-ups. Format 1 (no
// "checkpoint_format") still loads.
constexpr std::int64_t kCheckpointFormat = 4;

std::string fingerprint(const SceneSpec& s, const std::int64_t counts[4]) {
  std::ostringstream f;
  f << "d" << s.dimension << " l0=" << std::setprecision(12) << s.spacing;
  for (int k = 0; k < 4; ++k) f << " n" << k << "=" << counts[k];
  for (const auto& b : s.bodies) f << " body:" << b.name;
  return f.str();
}

/// The fingerprint of the scene a checkpoint belongs to, without its bodies: what a scene
/// without a bodies: block must have to branch from it (rigid particles n3 = 0, no names).
std::string withoutBodies(const std::string& fp) {
  std::istringstream in(fp);
  std::string token, out;
  while (in >> token) {
    if (token.rfind("body:", 0) == 0) continue;
    if (token.rfind("n3=", 0) == 0) token = "n3=0";
    out += (out.empty() ? "" : " ") + token;
  }
  return out;
}

/// Write to `path` the rows of the CSV `from` whose first column is <= t (restart: the rows
/// after the checkpoint will be written again; branch: the parent's rows before it).
void keepCsvRowsUpTo(const std::string& from, const std::string& path, double t) {
  std::ifstream in(from);
  if (!in) return;
  std::ostringstream kept;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) { kept << line << '\n'; header = false; continue; }
    const double rowTime = std::strtod(line.c_str(), nullptr);
    if (rowTime <= t + 1e-12) kept << line << '\n';
  }
  in.close();
  const std::string tmp = path + ".tmp";
  { std::ofstream out(tmp, std::ios::trunc); out << kept.str(); if (!out) throw IoError("cannot rewrite '" + path + "'"); }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw IoError("cannot rename '" + tmp + "'");
}
}  // namespace

double memoryPerParticle(const SceneSpec& scene, const MpsConstants& c, bool hasFluid) {
  // Particle fields and ghosts, neighbour lists (N0 (1+skin)^d entries), and the PPE (about
  // N0+1 nonzeros a row: the matrix, hypre's copy and the AMG hierarchy, and the set-up's
  // matrix while a hierarchy is kept, the default outside the paper's scheme).
  const double fields = static_cast<double>(Particles::bytesPerParticle(kAllFields));
  const double nbrs = c.N0 * std::pow(1 + scene.mps.skin / scene.mps.reRatio, scene.dimension) * 4.0;
  const double matrixCopies = keepsAmgHierarchyByDefault(scene.mps) ? 4.0 : 3.0;
  const double ppe = hasFluid ? (c.N0 + 1) * 12.0 * matrixCopies : 0.0;
  return fields * 1.5 + nbrs + ppe;
}

namespace {
/// "the solid mesh 'plate.stl'": a geometry item from a mesh, for messages.
std::string meshItemText(const GeometrySpec& g) {
  const char* type = g.type == GeometryType::Tank ? "tank" : g.type == GeometryType::SolidBox ? "solid" : "fluid";
  return std::string("the ") + type + " mesh '" + g.mesh->name() + "'";
}
}  // namespace

void Simulation::warnOfEmptyMeshes() {
  // A geometry mesh with no lattice point inside it is thinner than the spacing everywhere (a
  // plate, a wall drawn as a sheet, a mesh in metres scaled as millimetres): nothing of it is
  // generated. A warning, not an error as for a body (which cannot move without mass): the
  // rest of the scene still runs, as a coarse trial run of a detailed scene would want; where
  // all the water is gone, "the fluid boxes hold no particle" stops the run.
  for (std::size_t g = 0; g < scene_.geometry.size(); ++g) {
    const GeometrySpec& gs = scene_.geometry[g];
    if (!gs.mesh || meshPoints_[g] > 0) continue;
    int thin = 0;  // the first of the axes that are thinnest but for round-off (a cube's: x)
    for (int k = 0; k < 3; ++k) {
      if (scene_.dimension == 2 && k == 1) continue;
      if (gs.box.hi[k] - gs.box.lo[k] < (1 - 1e-9) * (gs.box.hi[thin] - gs.box.lo[thin])) thin = k;
    }
    std::ostringstream m;
    m << gs.where << ": geometry." << g << ": " << meshItemText(gs);
    if (gs.section) m << " cut at y = " << gs.section->y() << " m";
    m << (gs.type == GeometryType::Tank ? " holds no lattice point in its wet region" : " holds no lattice point")
      << ": its smallest extent is " << gs.box.hi[thin] - gs.box.lo[thin] << " m (along " << "xyz"[thin]
      << "), the spacing l0 = " << scene_.spacing << " m; "
      << (gs.type == GeometryType::SolidBox ? "no wall is generated from it"
          : gs.type == GeometryType::Tank   ? "no water fits in it"
                                            : "no water is generated from it")
      << " (refine 'spacing' below its thickness, or check its scale)";
    scene_.warnings.push_back(m.str());
  }
}

void Simulation::printCheck() {
  std::vector<long long> owned(static_cast<std::size_t>(size_)), ghosts(static_cast<std::size_t>(size_));
  long long mine = static_cast<long long>(p_.numOwned), myGhosts = static_cast<long long>(p_.numGhosts());
  TSUNAGI_MPI(MPI_Gather(&mine, 1, MPI_LONG_LONG, owned.data(), 1, MPI_LONG_LONG, 0, comm_));
  TSUNAGI_MPI(MPI_Gather(&myGhosts, 1, MPI_LONG_LONG, ghosts.data(), 1, MPI_LONG_LONG, 0, comm_));
  if (rank_ != 0) return;
  for (const auto& w : scene_.warnings) std::cout << "warning: " << w << "\n";
  std::cout << "scene " << scene_.file << " is valid";
  if (!scene_.title.empty()) std::cout << ": " << scene_.title;
  std::cout << "\n  dimension " << scene_.dimension << ", spacing l0 = " << scene_.spacing << " m, re = " << c_.re
            << " m, n0 = " << c_.n0 << ", N0 = " << c_.N0 << ", lambda = " << c_.lambda << " m^2";
  if (c_.densityKernel == DensityKernel::Poly6) std::cout << ", number density (poly6) n0 = " << c_.densityN0;
  std::cout << "\n  particles:";
  static const char* names[] = {"fluid", "wall", "dummy", "rigid"};
  for (int k = 0; k < 4; ++k) std::cout << " " << names[k] << " " << initialCounts_[k];
  std::cout << " (total " << initialTotal_ << ")\n";
  for (int r = 0; r < size_; ++r) std::cout << "  rank " << r << ": " << owned[r] << " owned, " << ghosts[r] << " ghosts\n";
  for (std::size_t g = 0; g < scene_.geometry.size(); ++g) {
    const GeometrySpec& gs = scene_.geometry[g];
    if (!gs.mesh) continue;
    // The lattice points inside the mesh (whatever takes them), as l0^d each, against the
    // mesh's own volume integral, or in 2D the area of its cut: as for a body's particles.
    const double points = static_cast<double>(meshPoints_[g]) * std::pow(scene_.spacing, scene_.dimension);
    const double mesh = gs.section ? gs.section->area() : gs.mesh->volume();
    const double off = mesh > 0 ? points / mesh - 1 : 0;
    const char* measure = gs.section ? "area" : "volume";
    const char* unit = gs.section ? " m^2" : " m^3";
    std::cout << "  geometry." << g << ": " << meshItemText(gs);
    if (gs.section) std::cout << " cut at y = " << gs.section->y() << " m: " << gs.section->segments() << " segments, ";
    else std::cout << ": " << gs.mesh->triangles() << " triangles, ";
    std::cout << measure << " " << mesh << unit << " (lattice points " << points << unit << ", " << std::showpos
              << 100 * off << std::noshowpos << " %)\n";
    if (meshPoints_[g] > 0 && std::fabs(off) > 0.02)
      std::cout << "warning: geometry." << g << ": the lattice points inside " << meshItemText(gs) << " hold "
                << (gs.section ? "an area" : "a volume") << " that differs from the mesh" << (gs.section ? " cut" : "")
                << "'s by " << 100 * off << " % (more than 2 %): the mesh is only a few spacings thick somewhere, and "
                << (gs.type == GeometryType::SolidBox ? "its walls follow the lattice points, with gaps where it is thinner than l0"
                    : gs.type == GeometryType::Tank   ? "the water it holds follows the lattice points"
                                                      : "its water follows the lattice points")
                << " (refine 'spacing' to bring them closer)\n";
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const BodySpec& spec = scene_.bodies[b];
    std::cout << "  body '" << spec.name << "': mass " << bodies_[b].mass << " kg, centre of mass ("
              << bodies_[b].x.x() << ", " << bodies_[b].x.y() << ", " << bodies_[b].x.z() << ") m\n";
    if (!spec.mesh) continue;
    // The particles' volume (mass / density) against the mesh's own volume integral; in 2D
    // their area (mass per metre of depth / density) against the area of the mesh's cut.
    const double particles = bodies_[b].mass / spec.density;
    const double mesh = spec.section ? spec.section->area() : spec.mesh->volume();
    const double off = mesh > 0 ? particles / mesh - 1 : 0;
    const char* measure = spec.section ? "area" : "volume";
    const char* unit = spec.section ? " m^2" : " m^3";
    if (spec.section) {
      const Vec3 c = spec.section->centroid();
      std::cout << "    mesh " << spec.mesh->name() << " cut at y = " << spec.section->y() << " m: "
                << spec.section->segments() << " segments, area " << mesh << unit;
      std::cout << " (particles " << particles << unit << ", " << std::showpos << 100 * off << std::noshowpos
                << " %), centroid (" << c.x << ", " << c.z << ") m\n";
    } else {
      const Vec3 c = spec.mesh->centroid();
      std::cout << "    mesh " << spec.mesh->name() << ": " << spec.mesh->triangles() << " triangles, volume " << mesh
                << unit << " (particles " << particles << unit << ", " << std::showpos << 100 * off << std::noshowpos
                << " %), centroid (" << c.x << ", " << c.y << ", " << c.z << ") m\n";
    }
    if (std::fabs(off) > 0.02)
      std::cout << "warning: body '" << spec.name << "': its particles' " << measure << " differs from its mesh"
                << (spec.section ? " cut" : "") << "'s by " << 100 * off
                << " % (more than 2 %): the body is only a few spacings across; its mass and "
                   "buoyancy follow the particles (refine 'spacing' to bring them closer)\n";
  }
  const double bytes = static_cast<double>(initialTotal_) * memoryPerParticle(scene_, c_, hasFluid_);
  std::cout << "  memory estimate: " << std::setprecision(3) << bytes / (1024.0 * 1024.0) << " MiB in all ("
            << std::setprecision(4) << bytes / std::max<std::int64_t>(1, initialTotal_) << " bytes per particle)\n";
  std::cout << "  stages: " << (hasFluid_ ? "fluid (PND, PPE, correction) " : "") << (bodies_.empty() ? "" : "bodies ")
            << (contact_ ? "contact " : "") << (paddles_.empty() ? "" : "wave makers ") << (scene_.probes.empty() ? "" : "probes") << "\n";
}

int Simulation::run() {
  if (options_.checkOnly) {
    printCheck();
    return kExitSuccess;
  }
  // Output directory: created by rank 0, agreed by all.
  int ok = 1;
  std::string why;
  if (rank_ == 0) {
    std::error_code ec;
    fs::create_directories(outDir_, ec);
    const std::string probe = outDir_ + "/.tsunagi_write_test";
    std::FILE* f = ec ? nullptr : std::fopen(probe.c_str(), "w");
    if (!f) { ok = 0; why = "cannot write to the output directory '" + outDir_ + "': " + (ec ? ec.message() : std::strerror(errno)); }
    else { std::fclose(f); std::remove(probe.c_str()); }
  }
  TSUNAGI_MPI(MPI_Bcast(&ok, 1, MPI_INT, 0, comm_));
  if (!ok) {
    if (rank_ == 0) std::cerr << "tsunagi: error: " << why << "\n";
    return kExitIo;
  }
  xdmf_ = std::make_unique<XdmfSeries>(outDir_);
  if (!bodies_.empty()) {
    std::vector<std::string> names;
    for (const BodySpec& spec : scene_.bodies) names.push_back(spec.name);
    bodyOutlines_ = std::make_unique<BodyOutlineSeries>(outDir_, scene_.dimension, std::move(names));
  }
  const bool branching = !options_.branch.empty();
  const bool restarting = !options_.restart.empty() || branching;
  // A restart continues the CSVs of its own directory; a branch starts from its parent's.
  std::string csvSource = outDir_;
  try {
    if (branching) {
      fs::path parent = fs::path(options_.branch).parent_path();
      if (parent.empty()) parent = ".";
      std::error_code ec;
      if (fs::equivalent(parent, outDir_, ec))
        throw IoError("--branch '" + options_.branch + "' starts a new run: give an --output other than the "
                      "checkpoint's directory");
      csvSource = parent.string();
      restoreCheckpoint(options_.branch, true);
    } else if (restarting) {
      std::string file = options_.restart;
      if (file == "latest") file = findLatestCheckpoint();
      restoreCheckpoint(file, false);
    }
  } catch (const IoError& e) {
    if (rank_ == 0) std::cerr << "tsunagi: error: " << e.what() << "\n";
    return kExitIo;
  }
  if (rank_ == 0) {
    auto open = [&](std::ofstream& s, const std::string& name, const std::string& header) {
      const std::string path = outDir_ + "/" + name, from = csvSource + "/" + name;
      std::string parentHeader;
      if (restarting) {
        std::ifstream in(from);
        std::getline(in, parentHeader);
      }
      if (restarting && parentHeader == header) {  // a branch's parent may have other columns
        keepCsvRowsUpTo(from, path, t_);
        s.open(path, std::ios::app);
      } else {
        s.open(path, std::ios::trunc);
        s << header << '\n';
      }
    };
    if (!bodies_.empty())
      open(bodiesCsv_, "bodies.csv", "time,body,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,cfx,cfy,cfz,ctx,cty,ctz");
    if (contact_) open(contactsCsv_, "contacts.csv", "time,body,partner,x,y,z,nx,ny,nz,fn,ftx,fty,ftz");
    if (!scene_.probes.empty()) {
      std::string h = "time";
      for (const auto& pr : scene_.probes) h += "," + pr.name;
      open(probesCsv_, "probes.csv", h);
    }
    open(diagnosticsCsv_, "diagnostics.csv",
         "time,wall_time_s,step,dt,compressibility_mean,compressibility_max,divergence_rms,ppe_iterations,"
         "ppe_relative_residual,fluid_volume,fluid_volume_error,kinetic_fluid,potential_fluid,kinetic_bodies,"
         "potential_bodies,energy_total,wave_maker_work,prescribed_work,min_distance_over_l0,max_courant,"
         "particles_removed,imbalance,ghost_fraction");
    std::cout << "tsunagi " << (branching ? "branching" : restarting ? "restarting" : "running") << " " << scene_.file << " on " << size_
              << " rank" << (size_ > 1 ? "s" : "") << ": " << initialTotal_ << " particles, t = " << t_ << " -> "
              << scene_.time.end << " s, output in " << outDir_ << "/\n";
    for (const auto& w : scene_.warnings) std::cout << "warning: " << w << "\n";
    if (size_ > 1)
      std::cout << "decomposition: " << domain_->decomposition().numBlocks() << " voxel blocks over " << size_
                << " ranks, imbalance (max/mean owned) " << std::setprecision(3) << domain_->stats().imbalance
                << ", ghosts " << std::setprecision(3) << 100 * domain_->stats().ghostFraction << " % of owned\n";
    std::cout << std::flush;
  }
  stepsAtStart_ = step_;
  tAtStart_ = t_;
  std::string status = "completed", reason = "none", message;
  int code = kExitSuccess;
  try {
    if (!restarting) {
      if (hasFluid_) {  // the t = 0 output shows the initial number density and surface
        numberDensity(p_, domain_->neighbours(), c_, neighbourCount_);
        markFreeSurface(p_, neighbourCount_, c_, scene_.mps.surfaceThreshold);
      }
      computeDiagnostics();
      energyInitial_ = diag_.kineticFluid + diag_.potentialFluid + diag_.kineticBodies + diag_.potentialBodies;
      if (!scene_.probes.empty()) sampleProbes(0.0);
      writeOutputs(true);
    }
    lastCheckpointWall_ = MPI_Wtime();
    while (t_ < scene_.time.end - 1e-12) {
      advance();
      writeOutputs(false);
      printProgress(false);
      int stop = interruptRequested() ? 1 : 0;
      TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, &stop, 1, MPI_INT, MPI_MAX, comm_));
      if (stop) {
        maybeCheckpoint(true);
        throw BreakdownError(Breakdown::Interrupted, "interrupted by a signal at step " + std::to_string(step_) +
                                                         ", t = " + std::to_string(t_) + " s; a checkpoint was written: "
                                                         "rerun with --restart latest");
      }
      maybeCheckpoint(false);
    }
    writeOutputs(true);
    // A finished run that checkpoints leaves its final state too: it can be extended with
    // --restart latest --set time.end=... (docs/scene.md, checkpoint).
    const auto& ck = scene_.checkpoint;
    if ((ck.everySteps > 0 || ck.everyWallSeconds > 0) && lastCheckpointStep_ != step_) writeCheckpoint();
    printProgress(true);
  } catch (const BreakdownError& e) {
    status = e.why() == Breakdown::Interrupted ? "interrupted" : "failed";
    reason = breakdownName(e.why());
    message = e.what();
    code = e.why() == Breakdown::Interrupted ? kExitInterrupted : kExitBreakdown;
    if (rank_ == 0) std::cerr << "tsunagi: " << (code == kExitInterrupted ? "" : "numerical breakdown: ") << message << "\n"
                              << "  the last good output is kept in " << outDir_ << "/\n";
  } catch (const IoError& e) {
    status = "failed";
    reason = "io_error";
    message = e.what();
    code = kExitIo;
    if (rank_ == 0) std::cerr << "tsunagi: error: " << message << "\n  earlier outputs in " << outDir_ << "/ are intact\n";
  }
  try {
    writeSummary(status, reason, message);
  } catch (const IoError& e) {
    if (rank_ == 0) std::cerr << "tsunagi: error: " << e.what() << "\n";
    if (code == kExitSuccess) code = kExitIo;
  }
  if (rank_ == 0 && code == kExitSuccess) {
    const double wall = MPI_Wtime() - wallStart_;
    std::cout << "done: " << step_ - stepsAtStart_ << " steps to t = " << t_ << " s in " << std::setprecision(3) << wall
              << " s wall; PPE " << std::setprecision(3) << (ppeSolves_ ? ppeIterationsSum_ / ppeSolves_ : 0.0)
              << " iterations on average (max " << ppeIterationsMax_ << ")\n"
              << "results: " << outDir_ << "/summary.json, diagnostics.csv"
              << (bodies_.empty() ? "" : ", bodies.csv, bodies.xmf") << (contact_ ? ", contacts.csv" : "") << (scene_.probes.empty() ? "" : ", probes.csv") << "\n";
    if (scene_.output.particles)
      std::cout << "open in ParaView: paraview " << outDir_ << "/particles.xmf   (choose the XDMF Reader; "
                << "colour by pressure, Points representation)\n";
    if (!bodies_.empty())
      std::cout << "the bodies' outlines over time: " << outDir_ << "/bodies.xmf (the same reader; "
                << "Surface or Wireframe representation)\n";
  }
  return code;
}

void Simulation::maybeCheckpoint(bool force) {
  const auto& ck = scene_.checkpoint;
  bool due = force;
  if (ck.everySteps > 0 && step_ % ck.everySteps == 0) due = true;
  if (ck.everyWallSeconds > 0) {
    int wallDue = MPI_Wtime() - lastCheckpointWall_ >= ck.everyWallSeconds ? 1 : 0;
    TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, &wallDue, 1, MPI_INT, MPI_MAX, comm_));  // rank clocks differ
    due |= wallDue != 0;
  }
  if (!due) return;
  writeCheckpoint();
}

void Simulation::writeCheckpoint() {
  StageScope s(clock_, Stage::Output);
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%09ld.h5", step_);
  const std::string path = outDir_ + "/" + name;
  const std::size_t n = p_.numOwned;
  std::vector<std::uint8_t> kind(n);
  for (std::size_t i = 0; i < n; ++i) kind[i] = static_cast<std::uint8_t>(p_.kind[i]);
  std::vector<FieldView> fields = {
      {"position", FieldView::Type::Float64, 3, p_.position.data()},
      {"id", FieldView::Type::Int64, 1, p_.id.data()},
      {"kind", FieldView::Type::UInt8, 1, kind.data()},
      {"group", FieldView::Type::Int32, 1, p_.group.data()},
      {"velocity", FieldView::Type::Float64, 3, p_.velocity.data()},
      {"pressure", FieldView::Type::Float64, 1, p_.pressure.data()},
      {"offset", FieldView::Type::Float64, 3, p_.offset.data()},
      // The owned positions at the last build, in the same order: the halo and the neighbour
      // list are rebuilt from them on restart (Domain::restore).
      {"reference_position", FieldView::Type::Float64, 3, domain_->reference().data()},
  };
  // The PPE's kept AMG hierarchy as the matrix it was built from, each row with its particle
  // (-ppe_amg_reuse): a continuation rebuilds the same hierarchy and keeps it as this run would.
  PressureSolver::SavedHierarchy amg;
  const bool amgKept = solver_ && solver_->saveHierarchy(p_, amg);
  if (amgKept) {
    fields.push_back({"ppe_amg_row", FieldView::Type::Int64, 1, amg.row.data()});
    fields.push_back({"ppe_amg_columns", FieldView::Type::Int64, static_cast<int>(amg.width), amg.columns.data()});
    fields.push_back({"ppe_amg_values", FieldView::Type::Float64, static_cast<int>(amg.width), amg.values.data()});
  }
  const DomainStats& ds = domain_->stats();
  FileAttributes attrs;
  attrs.reals = {{"time", t_}, {"last_dt", lastDt_}, {"next_output", nextOutput_}, {"next_probe", nextProbe_}, {"next_bodies", nextBodies_},
                 {"wall_time_s", MPI_Wtime() - wallStart_ + wallAtRestart_}, {"ppe_iterations_sum", ppeIterationsSum_},
                 {"energy_initial", energyInitial_}, {"wave_maker_work", diag_.waveMakerWork},
                 {"prescribed_work", diag_.prescribedWork}, {"last_output_time", lastOutputTime_},
                 {"last_bodies_time", lastBodiesTime_}, {"last_probe_time", lastProbeTime_},
                 {"ppe_residual_max", ppeResidualMax_}, {"min_distance_min", minMinDistance_},
                 {"repartition_bar", domain_->repartitionBar()}, {"imbalance", ds.imbalance},
                 {"ghost_fraction", ds.ghostFraction}};
  attrs.integers = {{"checkpoint_format", kCheckpointFormat}, {"step", step_}, {"ranks", size_},
                    {"output_index", outputIndex_}, {"ppe_solves", ppeSolves_}, {"ppe_iterations_max", ppeIterationsMax_},
                    {"warned_compressibility", warnedCompressibility_ ? 1 : 0}, {"removed_fluid", ds.removedFluid},
                    {"removed_other", ds.removedOther}, {"rebuilds", ds.rebuilds}, {"repartitions", ds.repartitions},
                    {"global_owned", ds.globalOwned}, {"ppe_setups", ppeSetups_},
                    {"ppe_amg_width", amgKept ? static_cast<std::int64_t>(amg.width) : 0},
                    {"ppe_amg_setup_iterations", amgKept ? amg.counters[0] : 0},
                    {"ppe_amg_cycle_solves", amgKept ? amg.counters[1] : 0},
                    {"ppe_amg_cycle_extra", amgKept ? amg.counters[2] : 0},
                    {"bodies_left_count", static_cast<std::int64_t>(bodyExits_.exits().size())}};
  attrs.strings = {{"fingerprint", fingerprint(scene_, initialCounts_)}, {"scene", scene_.text}};
  // Replicated state, from rank 0: per-rank counts, partition, bodies, paddles, probe windows.
  long long mine = static_cast<long long>(n);
  std::vector<long long> counts(static_cast<std::size_t>(size_));
  TSUNAGI_MPI(MPI_Allgather(&mine, 1, MPI_LONG_LONG, counts.data(), 1, MPI_LONG_LONG, comm_));
  std::vector<std::int64_t> rankCounts(counts.begin(), counts.end());
  const auto& owners = domain_->decomposition().owners();
  std::vector<std::int64_t> partition(owners.begin(), owners.end());
  std::vector<double> bodyState;
  for (const auto& b : bodies_) {
    const double v[] = {b.x.x(), b.x.y(), b.x.z(), b.q.w(), b.q.x(), b.q.y(), b.q.z(),
                        b.momentum.x(), b.momentum.y(), b.momentum.z(), b.angularMomentum.x(), b.angularMomentum.y(),
                        b.angularMomentum.z(), b.v.x(), b.v.y(), b.v.z(), b.omega.x(), b.omega.y(), b.omega.z(),
                        b.fluidForce.x(), b.fluidForce.y(), b.fluidForce.z(), b.fluidTorque.x(), b.fluidTorque.y(),
                        b.fluidTorque.z()};
    bodyState.insert(bodyState.end(), std::begin(v), std::end(v));
  }
  std::vector<double> paddleState;
  for (const auto& pm : paddles_) { paddleState.push_back(pm.time()); paddleState.push_back(pm.displacement()); paddleState.push_back(pm.velocity()); }
  std::vector<double> windows;  // per probe: count, then (t, value, dt) triples
  for (const auto& w : probeWindows_) {
    windows.push_back(static_cast<double>(w.size()));
    for (const Sample& smp : w) { windows.push_back(smp.t); windows.push_back(smp.value); windows.push_back(smp.dt); }
  }
  std::vector<double> peakValues;  // per peak: maximum, time
  for (const Peak* pk : peaks()) { peakValues.push_back(pk->max); peakValues.push_back(pk->atTime); }
  // Everything goes into the temporary file, which is renamed only when complete.
  GlobalArrays arrays;
  arrays.reals = {{"bodies", bodyState}, {"paddles", paddleState}, {"probe_windows", windows}, {"probe_values", probeValues_},
                  {"diagnostic_peaks", peakValues}, {"bodies_left", bodyExits_.state()},
                  {"contact_history", contact_ ? contact_->history() : std::vector<double>{}}};
  arrays.ints = {{"rank_counts", rankCounts}, {"partition", partition}, {"complete", {1}}};
  writeParticleFile(comm_, path, n, fields, attrs, arrays);
  checkpoints_.push_back(path);
  lastCheckpointStep_ = step_;
  lastCheckpointWall_ = MPI_Wtime();
  if (rank_ == 0) {
    while (static_cast<int>(checkpoints_.size()) > scene_.checkpoint.keep) {
      std::remove(checkpoints_.front().c_str());
      checkpoints_.erase(checkpoints_.begin());
    }
    std::cout << "checkpoint " << path << " (step " << step_ << ", t = " << t_ << " s)\n" << std::flush;
  }
}

std::string Simulation::findLatestCheckpoint() const {
  std::string best;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(outDir_, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("checkpoint_", 0) != 0 || e.path().extension() != ".h5") continue;
    if (name > fs::path(best).filename().string()) {
      // Only complete checkpoints count.
      try {
        std::vector<std::int64_t> mark;
        readArray(comm_, e.path().string(), "complete", mark);
        if (!mark.empty() && mark[0] == 1) best = e.path().string();
      } catch (const IoError&) {
      }
    }
  }
  if (best.empty()) throw IoError("--restart latest: no complete checkpoint in '" + outDir_ + "'");
  return best;
}

void Simulation::restoreCheckpoint(const std::string& file, bool branch) {
  std::vector<std::int64_t> mark;
  try {
    readArray(comm_, file, "complete", mark);
  } catch (const IoError& e) {
    throw IoError("checkpoint '" + file + "' is incomplete or unreadable: " + e.what());
  }
  if (mark.empty() || mark[0] != 1) throw IoError("checkpoint '" + file + "' is incomplete (no completion mark)");
  const FileAttributes attrs = readAttributes(comm_, file);
  auto real = [&](const std::string& k) {
    for (const auto& [n, v] : attrs.reals) if (n == k) return v;
    throw IoError("checkpoint '" + file + "' lacks attribute '" + k + "'");
  };
  auto integer = [&](const std::string& k) {
    for (const auto& [n, v] : attrs.integers) if (n == k) return v;
    throw IoError("checkpoint '" + file + "' lacks attribute '" + k + "'");
  };
  std::int64_t format = 1;
  for (const auto& [n, v] : attrs.integers) if (n == "checkpoint_format") format = v;
  if (format > kCheckpointFormat)
    throw IoError("checkpoint '" + file + "' has format " + std::to_string(format) + ", written by a newer tsunagi; " +
                  "this one reads formats 1 to " + std::to_string(kCheckpointFormat));
  std::string fp;
  for (const auto& [n, v] : attrs.strings) if (n == "fingerprint") fp = v;
  if (branch && !scene_.bodies.empty())
    throw SceneError(scene_.file + ": bodies: --branch continues a checkpoint without its bodies, so the scene "
                     "given must have none (remove its bodies: block)");
  if (branch && withoutBodies(fp) != fingerprint(scene_, initialCounts_))
    throw IoError("checkpoint '" + file + "' belongs to another scene: without its bodies it has '" + withoutBodies(fp) +
                  "', this scene has '" + fingerprint(scene_, initialCounts_) + "'");
  if (!branch && fp != fingerprint(scene_, initialCounts_))
    throw IoError("checkpoint '" + file + "' belongs to another scene (it has '" + fp + "', this scene has '" +
                  fingerprint(scene_, initialCounts_) + "')");
  std::vector<std::int64_t> rankCounts, partition;
  readArray(comm_, file, "rank_counts", rankCounts);
  readArray(comm_, file, "partition", partition);
  const bool sameRanks = static_cast<int>(rankCounts.size()) == size_ &&
                         static_cast<long>(partition.size()) == domain_->decomposition().numBlocks();
  ReadSegment seg;
  const std::uint64_t total = particleCount(comm_, file);
  if (sameRanks) {
    for (int r = 0; r < rank_; ++r) seg.offset += static_cast<std::uint64_t>(rankCounts[r]);
    seg.count = static_cast<std::uint64_t>(rankCounts[rank_]);
  } else {
    seg.offset = total * rank_ / size_;
    seg.count = total * (rank_ + 1) / size_ - seg.offset;
  }
  std::vector<double> pos, vel, pres, off, ref;
  std::vector<std::int64_t> ids, kinds, groups;
  // A continuation on the same rank count rebuilds the halo and the neighbour list where the
  // saved run built them last; a branch (its bodies dropped) or another rank count builds anew.
  const bool exact = format >= 2 && sameRanks && !branch;
  if (exact) readField(comm_, file, "reference_position", seg, 3, ref);
  readField(comm_, file, "position", seg, 3, pos);
  readField(comm_, file, "velocity", seg, 3, vel);
  readField(comm_, file, "pressure", seg, 1, pres);
  readField(comm_, file, "offset", seg, 3, off);
  readField(comm_, file, "id", seg, 1, ids);
  readField(comm_, file, "kind", seg, 1, kinds);
  readField(comm_, file, "group", seg, 1, groups);
  p_ = Particles{};
  for (std::size_t i = 0; i < seg.count; ++i) {
    if (branch && static_cast<Kind>(kinds[i]) == Kind::Rigid) continue;  // the bodies stay behind
    const std::size_t k = p_.append(ids[i], static_cast<Kind>(kinds[i]), static_cast<std::int32_t>(groups[i]),
                                    {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]}, {vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]});
    p_.pressure[k] = pres[i];
    p_.offset[k] = {off[3 * i], off[3 * i + 1], off[3 * i + 2]};
  }
  p_.numOwned = p_.size();
  DomainStats saved;
  saved.removedFluid = integer("removed_fluid");
  saved.removedOther = integer("removed_other");
  if (format >= 2) {
    saved.rebuilds = integer("rebuilds");
    saved.repartitions = integer("repartitions");
    saved.globalOwned = integer("global_owned");
    saved.imbalance = real("imbalance");
    saved.ghostFraction = real("ghost_fraction");
  }
  if (exact) {
    domain_->decomposition().setOwners(std::vector<int>(partition.begin(), partition.end()));
    std::vector<Vec3> reference(seg.count);
    for (std::size_t i = 0; i < seg.count; ++i) reference[i] = {ref[3 * i], ref[3 * i + 1], ref[3 * i + 2]};
    domain_->restore(p_, reference, real("repartition_bar"), saved);
  } else {
    if (sameRanks) {
      domain_->decomposition().setOwners(std::vector<int>(partition.begin(), partition.end()));
      domain_->refresh(p_, kAllFields, true);
    } else {
      domain_->distribute(p_);
    }
    domain_->carryCounts(saved);
  }
  std::vector<double> bodyState, paddleState, windows, values;
  readArray(comm_, file, "bodies", bodyState);
  readArray(comm_, file, "paddles", paddleState);
  readArray(comm_, file, "probe_windows", windows);
  readArray(comm_, file, "probe_values", values);
  if ((!branch && bodyState.size() != 25 * bodies_.size()) || paddleState.size() != 3 * paddles_.size() || values.size() != probeValues_.size())
    throw IoError("checkpoint '" + file + "' does not match the scene's bodies, wave makers or probes");
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const double* v = &bodyState[25 * b];
    RigidBodyState& s = bodies_[b];
    s.x = {v[0], v[1], v[2]};
    s.q = Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
    s.momentum = {v[7], v[8], v[9]};
    s.angularMomentum = {v[10], v[11], v[12]};
    s.v = {v[13], v[14], v[15]};
    s.omega = {v[16], v[17], v[18]};
    s.fluidForce = {v[19], v[20], v[21]};
    s.fluidTorque = {v[22], v[23], v[24]};
  }
  if (!bodies_.empty()) {
    // The bodies that had left the domain (checkpoints written before this record have none).
    std::vector<double> left;
    for (const auto& [n, v] : attrs.integers)
      if (n == "bodies_left_count") readArray(comm_, file, "bodies_left", left);
    bodyExits_.restore(left);
    bodyExits_.recount(comm_, p_, domain_->stats().removedOther);
  }
  if (contact_ && !branch) {
    // The open contacts' tangential springs (a format-1 or -2 checkpoint has none: the contacts
    // then start with relaxed springs).
    std::vector<double> history;
    if (format >= 3) readArray(comm_, file, "contact_history", history);
    contact_->restoreHistory(history);
  }
  for (std::size_t w = 0; w < paddles_.size(); ++w) paddles_[w].restore(paddleState[3 * w], paddleState[3 * w + 1], paddleState[3 * w + 2]);
  std::size_t at = 0;
  for (auto& w : probeWindows_) {
    w.clear();
    const auto count = static_cast<std::size_t>(windows.at(at++));
    for (std::size_t k = 0; k < count; ++k, at += 3) w.push_back({windows.at(at), windows.at(at + 1), windows.at(at + 2)});
  }
  probeValues_ = values;
  t_ = real("time");
  lastDt_ = real("last_dt");
  nextOutput_ = real("next_output");
  nextProbe_ = real("next_probe");
  nextBodies_ = real("next_bodies");
  lastBodiesTime_ = t_;
  lastProbeTime_ = t_;
  if (format >= 2) {
    lastOutputTime_ = real("last_output_time");
    lastBodiesTime_ = real("last_bodies_time");
    lastProbeTime_ = real("last_probe_time");
    ppeResidualMax_ = real("ppe_residual_max");
    minMinDistance_ = real("min_distance_min");
    warnedCompressibility_ = integer("warned_compressibility") != 0;
    std::vector<double> peakValues;
    readArray(comm_, file, "diagnostic_peaks", peakValues);
    const std::vector<Peak*> all = peaks();
    if (peakValues.size() != 2 * all.size())
      throw IoError("checkpoint '" + file + "' holds " + std::to_string(peakValues.size() / 2) + " diagnostic maxima, "
                    "this tsunagi keeps " + std::to_string(all.size()));
    for (std::size_t k = 0; k < all.size(); ++k) *all[k] = {peakValues[2 * k], peakValues[2 * k + 1]};
  }
  wallAtRestart_ = real("wall_time_s");
  ppeIterationsSum_ = real("ppe_iterations_sum");
  energyInitial_ = real("energy_initial");
  diag_.waveMakerWork = real("wave_maker_work");
  diag_.prescribedWork = real("prescribed_work");
  step_ = integer("step");
  outputIndex_ = integer("output_index");
  ppeSolves_ = integer("ppe_solves");
  ppeIterationsMax_ = integer("ppe_iterations_max");
  // Before format 4 every solve built its AMG hierarchy.
  ppeSetups_ = format >= 4 ? integer("ppe_setups") : ppeSolves_;
  if (exact && format >= 4 && solver_ && integer("ppe_amg_width") > 0) {
    PressureSolver::SavedHierarchy amg;
    amg.width = static_cast<PetscInt>(integer("ppe_amg_width"));
    std::vector<double> values;
    readField(comm_, file, "ppe_amg_row", seg, 1, amg.row);
    readField(comm_, file, "ppe_amg_columns", seg, static_cast<int>(amg.width), amg.columns);
    readField(comm_, file, "ppe_amg_values", seg, static_cast<int>(amg.width), amg.values);
    amg.counters = {integer("ppe_amg_setup_iterations"), integer("ppe_amg_cycle_solves"), integer("ppe_amg_cycle_extra")};
    solver_->restoreHierarchy(p_, amg);
  }
  forceRebuild_ = false;  // restored above with a rebuild, as the straight run does after a checkpoint
  // Number densities and surface flags for the diagnostics of the restored state.
  if (hasFluid_) {
    numberDensity(p_, domain_->neighbours(), c_, neighbourCount_);
    markFreeSurface(p_, neighbourCount_, c_, scene_.mps.surfaceThreshold);
  }
  // The XDMF index lists the files written before the checkpoint.
  for (long k = 0; k < outputIndex_; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "particles_%06ld.h5", k);
    const std::string path = outDir_ + "/" + name;
    if (!fs::exists(path)) continue;
    const FileAttributes a = readAttributes(comm_, path);
    double time = 0;
    for (const auto& [n, v] : a.reals) if (n == "time") time = v;
    std::vector<std::uint8_t> u8;
    std::vector<FieldView> fields = {
        {"position", FieldView::Type::Float64, 3, nullptr}, {"id", FieldView::Type::Int64, 1, nullptr},
        {"kind", FieldView::Type::UInt8, 1, nullptr}, {"body", FieldView::Type::Int32, 1, nullptr},
        {"velocity", FieldView::Type::Float64, 3, nullptr}, {"pressure", FieldView::Type::Float64, 1, nullptr},
        {"number_density", FieldView::Type::Float64, 1, nullptr}, {"free_surface", FieldView::Type::UInt8, 1, nullptr},
        {"rank", FieldView::Type::Int32, 1, nullptr}};
    xdmf_->add(time, name, particleCount(comm_, path), fields);
  }
  // bodies.xmf goes on from the outlines written up to the checkpoint, like bodies.csv.
  if (bodyOutlines_ && !branch) {
    std::string err;
    if (rank_ == 0) {
      try {
        bodyOutlines_->resume(t_);
      } catch (const IoError& e) {
        err = e.what();
      }
    }
    agreeIo(comm_, err);
  }
  if (rank_ == 0) {
    std::cout << "restored " << file << ": step " << step_ << ", t = " << t_ << " s\n";
    if (format < 2 && !branch)
      std::cout << "note: the checkpoint has format " << format << " (no neighbour-list state): the run continues, "
                << "but not byte-identically to one that was not interrupted\n";
    std::cout << std::flush;
  }
}

}  // namespace tsunagi
