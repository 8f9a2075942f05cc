// Outputs of a run: particle files + XDMF, bodies.csv, bodies.xmf, probes.csv, diagnostics.csv,
// summary.json, progress lines; and the run loop that ties them to the steps.
#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "agree_io.hpp"
#include "json.hpp"
#include "tsunagi/exit_codes.hpp"
#include "tsunagi/mpi_check.hpp"
#include "tsunagi/simulation.hpp"

namespace tsunagi {
namespace fs = std::filesystem;

namespace {
std::string csvNumber(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void writeTextAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw IoError("cannot write '" + tmp + "': " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) { std::remove(tmp.c_str()); throw IoError("write to '" + tmp + "' failed: " + std::strerror(errno)); }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw IoError("cannot rename '" + tmp + "' to '" + path + "'");
}

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = static_cast<long>(s + 0.5);
  std::ostringstream o;
  if (t >= 3600) o << t / 3600 << "h" << std::setw(2) << std::setfill('0') << (t % 3600) / 60 << "m";
  else if (t >= 60) o << t / 60 << "m" << std::setw(2) << std::setfill('0') << t % 60 << "s";
  else o << t << "s";
  return o.str();
}
}  // namespace

void Simulation::computeDiagnostics() {
  // Ghosts must match the owners' current state for the divergence and distances.
  domain_->forward(p_, kPosition | kVelocity);
  const double m = scene_.fluid.density * std::pow(scene_.spacing, scene_.dimension);
  const Vec3 g = scene_.gravity;
  double sums[6] = {0, 0, 0, 0, 0, 0};  // ke, pe, compress sum, compress count, div^2 sum, fluid count
  double maxima[3] = {0, 0, 0};         // compress max, speed max, -min distance
  double minDist2 = INFINITY;
  const auto& nl = domain_->neighbours();
  for (std::size_t i = 0; i < p_.numOwned; ++i) {
    if (p_.kind[i] != Kind::Fluid) continue;
    const Vec3& u = p_.velocity[i];
    sums[0] += 0.5 * m * norm2(u);
    sums[1] += -m * dot(g, p_.position[i]);
    sums[5] += 1;
    maxima[1] = std::max(maxima[1], norm(u));
    if (hasFluid_ && !p_.surface[i]) {
      const double e = std::fabs(p_.numberDensity[i] - c_.densityN0) / c_.densityN0;
      sums[2] += e;
      sums[3] += 1;
      maxima[0] = std::max(maxima[0], e);
      const double div = velocityDivergence(p_, nl, c_, i);
      sums[4] += div * div;
    }
    if (i < nl.numRows())
      for (const std::uint32_t j : nl.of(i)) minDist2 = std::min(minDist2, norm2(p_.position[j] - p_.position[i]));
  }
  maxima[2] = -std::sqrt(minDist2);
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, sums, 6, MPI_DOUBLE, MPI_SUM, comm_));
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, maxima, 3, MPI_DOUBLE, MPI_MAX, comm_));
  diag_.kineticFluid = sums[0];
  diag_.potentialFluid = sums[1];
  diag_.compressibilityMean = sums[3] > 0 ? sums[2] / sums[3] : 0;
  diag_.compressibilityMax = maxima[0];
  diag_.divergenceRms = sums[3] > 0 ? std::sqrt(sums[4] / sums[3]) : 0;
  diag_.fluidVolume = sums[5] * std::pow(scene_.spacing, scene_.dimension);
  diag_.maxSpeed = maxima[1];
  diag_.minDistance = std::isfinite(maxima[2]) ? -maxima[2] / scene_.spacing : 0;
  diag_.maxCourant = maxima[1] * lastDt_ / scene_.spacing;
  diag_.kineticBodies = diag_.potentialBodies = 0;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    diag_.kineticBodies += bodies_[b].kineticEnergy();
    diag_.potentialBodies += -bodies_[b].mass * dot(g, toVec3(bodies_[b].x));
  }
  if (step_ > 0) {
    auto peak = [this](Peak& p, double v) { if (v > p.max) { p.max = v; p.atTime = t_; } };
    peak(peakCompressibility_, diag_.compressibilityMax);
    peak(peakDivergence_, diag_.divergenceRms);
    peak(peakCourant_, diag_.maxCourant);
    peak(peakCompressibilityMean_, diag_.compressibilityMean);
    peak(peakKinetic_, diag_.kineticFluid);
    peak(peakEnergy_, diag_.kineticFluid + diag_.potentialFluid + diag_.kineticBodies + diag_.potentialBodies);
    if (diag_.initialFluidVolume > 0) peak(peakVolumeError_, std::fabs(diag_.fluidVolume / diag_.initialFluidVolume - 1.0));
    minMinDistance_ = std::min(minMinDistance_, diag_.minDistance);
  }
  if (!warnedCompressibility_ && diag_.compressibilityMean > scene_.output.compressibilityWarning && step_ > 0) {
    warnedCompressibility_ = true;
    if (rank_ == 0)
      std::cout << "warning: mean compressibility error " << diag_.compressibilityMean * 100 << " % exceeds "
                << scene_.output.compressibilityWarning * 100 << " % (output.compressibility_warning) at t = " << t_
                << " s; consider a smaller dt_max or spacing\n" << std::flush;
  }
}

void Simulation::writeParticles() {
  const std::size_t n = p_.numOwned;
  std::vector<std::uint8_t> kind(n);
  for (std::size_t i = 0; i < n; ++i) kind[i] = static_cast<std::uint8_t>(p_.kind[i]);
  const std::vector<std::int32_t> rankField(n, rank_);  // which rank owns it: the decomposition
  std::vector<FieldView> fields = {
      {"position", FieldView::Type::Float64, 3, p_.position.data()},
      {"id", FieldView::Type::Int64, 1, p_.id.data()},
      {"kind", FieldView::Type::UInt8, 1, kind.data()},
      {"body", FieldView::Type::Int32, 1, p_.group.data()},
      {"velocity", FieldView::Type::Float64, 3, p_.velocity.data()},
      {"pressure", FieldView::Type::Float64, 1, p_.pressure.data()},
      {"number_density", FieldView::Type::Float64, 1, p_.numberDensity.data()},
      {"free_surface", FieldView::Type::UInt8, 1, p_.surface.data()},
      {"rank", FieldView::Type::Int32, 1, rankField.data()},
  };
  char name[64];
  std::snprintf(name, sizeof name, "particles_%06ld.h5", outputIndex_);
  FileAttributes attrs;
  attrs.reals = {{"time", t_}, {"spacing", scene_.spacing}};
  attrs.integers = {{"step", step_}, {"dimension", scene_.dimension}};
  attrs.strings = {{"scene", scene_.text}};
  writeParticleFile(comm_, outDir_ + "/" + name, n, fields, attrs);
  long long total = static_cast<long long>(n);
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_LONG_LONG, MPI_SUM, comm_));
  xdmf_->add(t_, name, static_cast<std::uint64_t>(total), fields);
  std::string err;
  if (rank_ == 0) {
    try { xdmf_->write(); } catch (const std::exception& e) { err = e.what(); }
  }
  agreeIo(comm_, err);
  ++outputIndex_;
}

void Simulation::writeBodyOutlines() {
  // Every rank holds the same body states: rank 0 alone writes, and every rank learns of a
  // failure.
  std::string err;
  if (rank_ == 0) {
    try {
      std::vector<BodyOutline> outlines(bodies_.size());
      for (std::size_t b = 0; b < bodies_.size(); ++b) {
        const RigidBodyState& s = bodies_[b];
        const Eigen::Matrix3d R = s.rotation();
        BodyOutline& o = outlines[b];
        for (std::size_t k = 0; k < o.corners.size(); ++k) o.corners[k] = toVec3(s.x + R * bodyFrameOutlines_[b][k]);
        o.velocity = toVec3(s.v);
        o.angularVelocity = toVec3(s.omega);
        o.fluidForce = toVec3(s.fluidForce);
        o.contactForce = toVec3(s.contactForce);
      }
      bodyOutlines_->add(t_, outlines);
      bodyOutlines_->write();
    } catch (const IoError& e) {
      err = e.what();
    }
  }
  agreeIo(comm_, err);
}

void Simulation::writeBodiesRows() {
  if (rank_ != 0 || bodies_.empty()) return;
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const RigidBodyState& s = bodies_[b];
    bodiesCsv_ << csvNumber(t_) << ',' << scene_.bodies[b].name;
    const double vals[] = {s.x.x(), s.x.y(), s.x.z(), s.q.w(), s.q.x(), s.q.y(), s.q.z(),
                           s.v.x(), s.v.y(), s.v.z(), s.omega.x(), s.omega.y(), s.omega.z(),
                           s.fluidForce.x(), s.fluidForce.y(), s.fluidForce.z(),
                           s.fluidTorque.x(), s.fluidTorque.y(), s.fluidTorque.z(),
                           s.contactForce.x(), s.contactForce.y(), s.contactForce.z(),
                           s.contactTorque.x(), s.contactTorque.y(), s.contactTorque.z()};
    for (const double v : vals) bodiesCsv_ << ',' << csvNumber(v);
    bodiesCsv_ << '\n';
  }
  bodiesCsv_.flush();
  if (!contact_) return;
  // The contacts that carried a force over the last step: the partner's name, `walls` (tanks
  // and solids) or the wave maker's.
  const int nb = static_cast<int>(bodies_.size());
  for (const Contact& c : contact_->contacts()) {
    if (c.force.isZero(0)) continue;
    const std::string& partner = c.partner < nb ? scene_.bodies[c.partner].name
                                 : c.partner == nb ? std::string("walls")
                                                   : scene_.waveMakers[c.partner - nb - 1].name;
    const double fn = c.force.dot(c.normal);
    const Eigen::Vector3d ft = c.force - fn * c.normal;
    contactsCsv_ << csvNumber(t_) << ',' << scene_.bodies[c.a].name << ',' << partner;
    const double vals[] = {c.point.x(), c.point.y(), c.point.z(), c.normal.x(), c.normal.y(), c.normal.z(),
                           fn, ft.x(), ft.y(), ft.z()};
    for (const double v : vals) contactsCsv_ << ',' << csvNumber(v);
    contactsCsv_ << '\n';
  }
  contactsCsv_.flush();
}

void Simulation::writeProbesRow() {
  if (rank_ != 0 || scene_.probes.empty()) return;
  probesCsv_ << csvNumber(t_);
  for (const double v : probeValues_) probesCsv_ << ',' << csvNumber(v);
  probesCsv_ << '\n';
  probesCsv_.flush();
}

void Simulation::writeDiagnosticsRow() {
  if (rank_ != 0) return;
  const StepDiagnostics& d = diag_;
  const double wall = MPI_Wtime() - wallStart_ + wallAtRestart_;
  const double rel = lastPpe_.rhsNorm > 0 ? lastPpe_.residualNorm / lastPpe_.rhsNorm : 0.0;
  const double total = d.kineticFluid + d.potentialFluid + d.kineticBodies + d.potentialBodies;
  const double vals[] = {t_, wall, static_cast<double>(step_), lastDt_, d.compressibilityMean, d.compressibilityMax,
                         d.divergenceRms, static_cast<double>(lastPpe_.iterations), rel, d.fluidVolume,
                         d.initialFluidVolume > 0 ? d.fluidVolume / d.initialFluidVolume - 1.0 : 0.0,
                         d.kineticFluid, d.potentialFluid, d.kineticBodies, d.potentialBodies, total,
                         d.waveMakerWork, d.prescribedWork, d.minDistance, d.maxCourant,
                         static_cast<double>(domain_->stats().removedFluid + domain_->stats().removedOther),
                         domain_->stats().imbalance, domain_->stats().ghostFraction};
  for (std::size_t k = 0; k < std::size(vals); ++k) diagnosticsCsv_ << (k ? "," : "") << csvNumber(vals[k]);
  diagnosticsCsv_ << '\n';
  diagnosticsCsv_.flush();
}

void Simulation::writeOutputs(bool force) {
  StageScope s(clock_, Stage::Output);
  // The final forced output must not repeat the last sample (a duplicate time in probes.csv).
  const bool probeDue = !scene_.probes.empty() && (force || t_ >= nextProbe_ - 1e-9) && t_ != lastProbeTime_;
  if (probeDue) {
    writeProbesRow();
    lastProbeTime_ = t_;
    while (nextProbe_ <= t_ + 1e-9) nextProbe_ += scene_.time.probeInterval;
  }
  if (!bodies_.empty() && (force || t_ >= nextBodies_ - 1e-9) && t_ != lastBodiesTime_) {
    writeBodiesRows();
    lastBodiesTime_ = t_;
    while (nextBodies_ <= t_ + 1e-9) nextBodies_ += scene_.time.bodiesInterval;
  }
  if (scene_.output.diagnosticsEveryStep && !(force || t_ >= nextOutput_ - 1e-9)) {
    computeDiagnostics();
    writeDiagnosticsRow();
  }
  if (!(force || t_ >= nextOutput_ - 1e-9)) return;
  // The final forced output may repeat the last (the particle files' count cannot tell: a
  // scene without them would write its last rows twice).
  if (t_ == lastOutputTime_) return;
  lastOutputTime_ = t_;
  computeDiagnostics();
  if (scene_.output.particles) writeParticles();
  if (!bodies_.empty()) writeBodyOutlines();  // also without particle files: the poses alone
  writeDiagnosticsRow();
  while (nextOutput_ <= t_ + 1e-9) nextOutput_ += scene_.time.outputInterval;
}

void Simulation::printProgress(bool force) {
  const double now = MPI_Wtime();
  if (!force && now - lastProgress_ < scene_.time.progressInterval) return;
  if (force && step_ == lastProgressStep_) return;  // the final line would repeat the last
  lastProgress_ = now;
  lastProgressStep_ = step_;
  if (rank_ != 0) return;
  const double wall = now - wallStart_;
  const double done = t_ / scene_.time.end;
  const double rate = wall > 0 ? particleSteps_ / wall : 0;
  const double simRate = wall > 0 ? (t_ - (stepsAtStart_ > 0 ? tAtStart_ : 0.0)) / wall : 0;
  const double eta = simRate > 0 ? (scene_.time.end - t_) / simRate : NAN;
  std::ostringstream o;
  o << "step " << std::setw(7) << step_ << "  t = " << std::fixed << std::setprecision(4) << t_ << " s ("
    << std::setprecision(1) << std::setw(5) << 100 * done << " %)  dt = " << std::scientific << std::setprecision(2)
    << lastDt_ << " s  wall " << hms(wall) << "  ETA " << hms(eta) << "  " << std::setprecision(2) << rate
    << " particle-steps/s";
  if (hasFluid_) o << "  PPE " << lastPpe_.iterations << " it";
  if (size_ > 1)
    o << "  imbalance " << std::fixed << std::setprecision(2) << domain_->stats().imbalance << " ghosts "
      << std::setprecision(0) << 100 * domain_->stats().ghostFraction << " %";
  std::cout << o.str() << '\n' << std::flush;
}

void Simulation::writeSummary(const std::string& status, const std::string& reason, const std::string& message) {
  double mem = 0;
  {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    mem = static_cast<double>(u.ru_maxrss) / 1024.0;
  }
  std::vector<double> mems(static_cast<std::size_t>(size_), 0.0);
  TSUNAGI_MPI(MPI_Gather(&mem, 1, MPI_DOUBLE, mems.data(), 1, MPI_DOUBLE, 0, comm_));
  std::vector<double> stageSeconds;
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s) stageSeconds.push_back(clock_.seconds(static_cast<Stage>(s)));
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, stageSeconds.data(), static_cast<int>(stageSeconds.size()), MPI_DOUBLE, MPI_MAX, comm_));
  long long counts[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < p_.numOwned; ++i) ++counts[static_cast<int>(p_.kind[i])];
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, counts, 4, MPI_LONG_LONG, MPI_SUM, comm_));
  if (rank_ != 0) return;
  const double wall = MPI_Wtime() - wallStart_;
  const long steps = step_ - stepsAtStart_;
  JsonWriter j;
  j.begin();
  j.field("status", status).field("reason", reason).field("message", message);
  j.field("scene", scene_.file).field("title", scene_.title).field("ranks", size_).field("dimension", scene_.dimension);
  j.field("spacing_m", scene_.spacing);
  // A branch's initial energy is its parent's, bodies included (docs/scene.md, checkpoint).
  if (!options_.branch.empty()) j.field("branched_from", options_.branch);
  j.open("particles");
  static const char* names[] = {"fluid", "wall", "dummy", "rigid"};
  for (int k = 0; k < 4; ++k) j.field(names[k], static_cast<long long>(initialCounts_[k]));
  j.close();
  j.field("particles_start", static_cast<long long>(initialTotal_));
  j.field("particles_end", counts[0] + counts[1] + counts[2] + counts[3]);
  j.field("particles_removed", static_cast<long long>(domain_->stats().removedFluid + domain_->stats().removedOther));
  j.field("steps", step_).field("steps_this_run", steps).field("simulated_time", t_).field("end_time", scene_.time.end);
  j.field("wall_time_s", wall);
  // From t = 0: the wall times of the runs this one restarted from (a branch: its parent's).
  j.field("wall_time_total_s", wall + wallAtRestart_);
  j.open("stage_wall_time_s");
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s) j.field(stageName(static_cast<Stage>(s)), stageSeconds[s]);
  j.close();
  j.field("us_per_particle_step", particleSteps_ > 0 ? 1e6 * wall * size_ / particleSteps_ : 0.0);
  j.field("us_per_particle_step_note", "wall time x ranks / (particles x steps): core-microseconds");
  j.open("ppe_iterations");
  j.field("mean", ppeSolves_ > 0 ? ppeIterationsSum_ / ppeSolves_ : 0.0).field("max", ppeIterationsMax_);
  j.field("solves", ppeSolves_).field("amg_setups", ppeSetups_).field("max_relative_residual", ppeResidualMax_);
  if (solver_) j.field("rtol", solver_->relativeTolerance());  // -ppe_ksp_rtol: what the residual is held to
  j.close();
  if (scene_.fluid.reference.enabled) {  // fluid.pressure_reference (since this run's start or restart)
    j.open("pressure_reference");
    j.field("steps_applied", referenceSteps_).field("last_shift_Pa", referenceShift_);
    j.close();
  }
  j.open("diagnostics");
  const StepDiagnostics& d = diag_;
  const double energy = d.kineticFluid + d.potentialFluid + d.kineticBodies + d.potentialBodies;
  const double simulated = t_ > 0 ? t_ : 1.0;
  j.field("compressibility_mean_final", d.compressibilityMean).field("compressibility_max_final", d.compressibilityMax);
  j.field("compressibility_max", peakCompressibility_.max).field("compressibility_max_at_s", peakCompressibility_.atTime);
  j.field("divergence_rms_final", d.divergenceRms).field("divergence_rms_max", peakDivergence_.max);
  j.field("fluid_volume_error_final", d.initialFluidVolume > 0 ? d.fluidVolume / d.initialFluidVolume - 1.0 : 0.0);
  j.field("energy_total_initial_J", energyInitial_).field("energy_total_final_J", energy);
  j.field("kinetic_fluid_final_J", d.kineticFluid).field("potential_fluid_final_J", d.potentialFluid);
  j.field("kinetic_bodies_final_J", d.kineticBodies).field("potential_bodies_final_J", d.potentialBodies);
  j.field("wave_maker_work_J", d.waveMakerWork).field("prescribed_work_J", d.prescribedWork);
  j.field("min_distance_over_l0", std::isfinite(minMinDistance_) && minMinDistance_ < 1e299 ? minMinDistance_ : d.minDistance);
  j.field("max_courant", peakCourant_.max).field("max_courant_final", d.maxCourant);
  j.field("compressibility_mean_max", peakCompressibilityMean_.max);
  j.field("kinetic_fluid_max_J", peakKinetic_.max).field("energy_total_max_J", std::max(peakEnergy_.max, energyInitial_));
  j.field("fluid_volume_error_max", peakVolumeError_.max);
  j.field("wall_seconds_per_simulated_second", wall / simulated);
  j.close();
  j.open("decomposition");
  j.field("imbalance", domain_->stats().imbalance).field("ghost_fraction", domain_->stats().ghostFraction);
  j.field("rebuilds", domain_->stats().rebuilds).field("repartitions", domain_->stats().repartitions);
  j.close();
  if (!bodies_.empty()) {
    j.open("bodies");
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      const BodySpec& spec = scene_.bodies[b];
      j.open(spec.name);
      j.field("density", spec.density).field("mass", bodies_[b].mass);
      j.field("motion", spec.motion == BodyMotion::Free ? "free" : spec.motion == BodyMotion::Fixed ? "fixed" : "prescribed");
      j.field("x", bodies_[b].x.x()).field("y", bodies_[b].x.y()).field("z", bodies_[b].x.z());
      j.close();
    }
    j.close();
    j.openList("bodies_left_domain");
    for (const BodyExits::Exit& e : bodyExits_.exits()) {
      j.openItem();
      j.field("name", scene_.bodies[e.body].name).field("time", e.time);
      j.field("x", e.centre.x).field("y", e.centre.y).field("z", e.centre.z);
      j.field("particles", static_cast<long long>(bodyExits_.initialParticles(e.body)));
      j.field("particles_removed",
              static_cast<long long>(bodyExits_.initialParticles(e.body) - bodyExits_.particles(e.body)));
      j.close();
    }
    j.closeList();
  }
  j.field("coupling", scene_.mps.coupling == Coupling::Pressure ? "pressure" : "velocity");
  j.field("peak_memory_mib_max", *std::max_element(mems.begin(), mems.end()));
  std::ostringstream per;
  for (std::size_t r = 0; r < mems.size(); ++r) per << (r ? " " : "") << csvNumber(mems[r]);
  j.field("peak_memory_mib_per_rank", per.str());
  j.field("output_directory", outDir_).field("particle_files", outputIndex_);
  j.end();
  writeTextAtomically(outDir_ + "/summary.json", j.str());
}

}  // namespace tsunagi
