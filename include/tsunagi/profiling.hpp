#pragma once
// Wall time per stage of the step, also registered as PETSc log stages so that -log_view
// shows the same breakdown.
#include <petscsys.h>

#include "tsunagi/petsc_compat.hpp"

#include <array>
#include <chrono>
#include <string>

namespace tsunagi {

enum class Stage { Predict, Neighbours, NumberDensity, PpeAssembly, AmgSetup, CgSolve, Correct, Bodies, Probes, Output, Count };
const char* stageName(Stage s);

class StageClock {
 public:
  StageClock();
  void start(Stage s);
  void stop(Stage s);
  double seconds(Stage s) const { return seconds_[static_cast<int>(s)]; }
  void add(Stage s, double sec) { seconds_[static_cast<int>(s)] += sec; }
  void restoreSeconds(Stage s, double sec) { seconds_[static_cast<int>(s)] = sec; }

 private:
  std::array<PetscLogStage, static_cast<int>(Stage::Count)> ids_{};
  std::array<double, static_cast<int>(Stage::Count)> seconds_{};
  std::array<std::chrono::steady_clock::time_point, static_cast<int>(Stage::Count)> began_{};
};

/// RAII: time a stage for the scope.
class StageScope {
 public:
  StageScope(StageClock& c, Stage s) : c_(c), s_(s) { c_.start(s_); }
  ~StageScope() { c_.stop(s_); }
  StageScope(const StageScope&) = delete;
  StageScope& operator=(const StageScope&) = delete;
 private:
  StageClock& c_;
  Stage s_;
};

}  // namespace tsunagi
