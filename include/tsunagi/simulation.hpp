#pragma once
// A run: scene -> particles on ranks -> time loop -> outputs. The time step reads like the
// method (method.md section 2); a scene builds only the stages it needs.
#include <mpi.h>

#include <array>
#include <deque>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tsunagi/body_exits.hpp"
#include "tsunagi/body_outlines.hpp"
#include "tsunagi/contact_stage.hpp"
#include "tsunagi/domain.hpp"
#include "tsunagi/mps.hpp"
#include "tsunagi/particle_io.hpp"
#include "tsunagi/pressure_solver.hpp"
#include "tsunagi/profiling.hpp"
#include "tsunagi/rigid_body.hpp"
#include "tsunagi/scene.hpp"
#include "tsunagi/wave_maker.hpp"

namespace tsunagi {

struct RunOptions {
  std::string outputDirectory;   // overrides output.directory when not empty
  std::string restart;           // "", "latest" or a checkpoint file
  std::string branch;            // a checkpoint of this scene with bodies, continued without them
  bool checkOnly = false;
  std::vector<std::string> commandLine;  // for provenance
};

/// Why a run stopped early; the name goes into summary.json's "reason".
enum class Breakdown { None, NonFinite, VelocityBlowup, PpeDiverged, AllFluidLost, Interrupted };
const char* breakdownName(Breakdown b);

/// Thrown collectively (every rank) when the run cannot continue.
class BreakdownError : public std::runtime_error {
 public:
  BreakdownError(Breakdown why, const std::string& what) : std::runtime_error(what), why_(why) {}
  Breakdown why() const { return why_; }
 private:
  Breakdown why_;
};

struct StepDiagnostics {
  double compressibilityMean = 0, compressibilityMax = 0;  // |n - n0| / n0, interior fluid
  double divergenceRms = 0;                                // 1/s, after correction
  double fluidVolume = 0, initialFluidVolume = 0;          // m^d
  double kineticFluid = 0, potentialFluid = 0;             // J (per unit depth in 2D)
  double kineticBodies = 0, potentialBodies = 0;
  double waveMakerWork = 0, prescribedWork = 0;            // J done on the system so far
  double minDistance = 0;                                  // over l0
  double maxCourant = 0;
  double maxSpeed = 0;
};

/// Bytes a particle of `scene` needs while it runs: its fields with ghosts, its neighbour
/// list and, with fluid, its share of the PPE matrix and AMG hierarchy. The figure of --check's
/// memory estimate and of the refusal of a scene too large for the job's memory.
double memoryPerParticle(const SceneSpec& scene, const MpsConstants& c, bool hasFluid);

class Simulation {
 public:
  Simulation(MPI_Comm comm, SceneSpec scene, RunOptions options);
  ~Simulation();
  /// Run to the end (or --check). Returns the process exit code; writes summary.json.
  int run();

  // Accessors for tests.
  const Particles& particles() const { return p_; }
  const std::vector<RigidBodyState>& bodies() const { return bodies_; }
  const MpsConstants& constants() const { return c_; }
  double time() const { return t_; }
  long step() const { return step_; }
  const StepDiagnostics& diagnostics() const { return diag_; }
  const ContactStage* contact() const { return contact_.get(); }
  const std::string& outputDirectory() const { return outDir_; }
  /// One time step (public for tests).
  void advance();
  /// Build particles and distribute them (called by the constructor).
  Domain& domain() { return *domain_; }

 private:
  // Stages of a step, in the order of the method.
  double chooseTimeStep() const;
  void predict(double dt);
  void numberDensityAndSurface();
  void solvePressure(double dt);
  void fixPressureLevel();  // water without a free surface, when the scene names its level
  void checkPressureReference();  // set-up: the reference lies in water that has no free surface
  void bodyForces();
  void paddleWork(double dt);
  void correct(double dt);
  void shift(double dt);  // particle shifting, when the scene asks for it
  void integrateBodies(double dt);
  void sampleProbes(double dt);
  void checkHealth();
  // Set-up and outputs.
  void refuseIfTooLarge() const;
  void warnOfEmptyMeshes();
  void setUpBodies();
  void computeDiagnostics();
  void writeOutputs(bool force);
  void writeParticles();
  void writeBodyOutlines();
  void writeBodiesRows();
  void writeProbesRow();
  void writeDiagnosticsRow();
  void writeSummary(const std::string& status, const std::string& reason, const std::string& message);
  void printProgress(bool force);
  void printCheck();
  void maybeCheckpoint(bool force);
  void writeCheckpoint();
  /// branch: the checkpoint is of this scene with bodies (--branch); their particles are dropped.
  void restoreCheckpoint(const std::string& file, bool branch);
  std::string findLatestCheckpoint() const;

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  SceneSpec scene_;
  RunOptions options_;
  std::string outDir_;
  MpsConstants c_;
  Particles p_;
  std::unique_ptr<Domain> domain_;
  std::unique_ptr<PressureSolver> solver_;
  std::unique_ptr<ContactStage> contact_;  // only when a free body can touch something
  StageClock clock_;
  bool hasFluid_ = false;
  double t_ = 0, lastDt_ = 0;
  long step_ = 0;
  bool forceRebuild_ = false;
  double velocityLimit_ = 10;  // m/s, a faster particle is a numerical blow-up

  std::vector<RigidBodyState> bodies_;
  std::vector<Eigen::Matrix<double, 6, 1>> bodyLoads_;  // fluid force, torque per body
  std::vector<double> bodyLevel_;  // Pa, per body: the pressure eq. 15 measures from (mps.body_pressure_level)
  BodyExits bodyExits_;  // bodies that left the domain
  /// Per body, the corners of the outline bodies.xmf draws, in the body frame (the world
  /// frame at t = 0, about the initial centre of mass); BodyOutline gives their order.
  std::vector<std::array<Eigen::Vector3d, 8>> bodyFrameOutlines_;
  std::vector<PaddleMotion> paddles_;
  std::vector<std::int32_t> neighbourCount_;
  std::vector<Vec3> acc_;
  std::vector<std::uint8_t> isRow_;
  RowRange ppeRows_;

  // PPE statistics.
  PpeResult lastPpe_;
  long ppeSolves_ = 0;
  long ppeSetups_ = 0;  // solves that built a new AMG hierarchy (-ppe_amg_reuse keeps it otherwise)
  double ppeIterationsSum_ = 0;
  long ppeIterationsMax_ = 0;
  double ppeResidualMax_ = 0;
  // fluid.pressure_reference: steps at which it set the level, the last shift (Pa), and
  // whether the run has been told of water leaving the point or of a void.
  long referenceSteps_ = 0;
  double referenceShift_ = 0;
  bool referenceIdleWarned_ = false, referenceVoidWarned_ = false;
  std::int64_t initialCounts_[4] = {0, 0, 0, 0};
  std::int64_t initialTotal_ = 0;
  std::vector<std::int64_t> meshPoints_;  // per geometry item from a mesh: lattice points inside it (all ranks)

  // Probes: moving-average windows of pressure probes (time, value, dt).
  struct Sample { double t, value, dt; };
  std::vector<std::deque<Sample>> probeWindows_;
  std::vector<double> probeValues_;
  double gaugeSlabWidth_ = 0;  // m, the periodic width in y of a 3D slab (wave gauges average across it)

  StepDiagnostics diag_;
  struct Peak { double max = 0; double atTime = 0; };
  Peak peakCompressibility_, peakDivergence_, peakCourant_, peakCompressibilityMean_, peakKinetic_, peakEnergy_,
      peakVolumeError_;
  /// The running maxima above, in the order a checkpoint stores them.
  std::vector<Peak*> peaks() {
    return {&peakCompressibility_, &peakDivergence_, &peakCourant_, &peakCompressibilityMean_, &peakKinetic_,
            &peakEnergy_, &peakVolumeError_};
  }
  double minMinDistance_ = 1e300;
  double energyInitial_ = 0;
  bool warnedCompressibility_ = false;

  // Output bookkeeping.
  std::unique_ptr<XdmfSeries> xdmf_;
  std::unique_ptr<BodyOutlineSeries> bodyOutlines_;  // scenes with bodies; written by rank 0
  long outputIndex_ = 0;
  double lastOutputTime_ = -1;
  double nextOutput_ = 0, nextProbe_ = 0, nextBodies_ = 0, lastBodiesTime_ = -1, lastProbeTime_ = -1;
  std::ofstream bodiesCsv_, contactsCsv_, probesCsv_, diagnosticsCsv_;
  double wallStart_ = 0, lastProgress_ = 0, wallAtRestart_ = 0;
  long lastProgressStep_ = -1;
  long stepsAtStart_ = 0;
  double tAtStart_ = 0;
  double particleSteps_ = 0;
  long checkpointIndex_ = 0;
  double lastCheckpointWall_ = 0;
  long lastCheckpointStep_ = -1;  // the step of the last checkpoint written
  std::vector<std::string> checkpoints_;
};

/// Set by the signal handler (SIGTERM, SIGUSR1, the first SIGINT); polled once per step and agreed across ranks.
void installSignalHandlers();
bool interruptRequested();

}  // namespace tsunagi
