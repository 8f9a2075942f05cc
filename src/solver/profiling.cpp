#include "tsunagi/profiling.hpp"

#include <stdexcept>

namespace tsunagi {

const char* stageName(Stage s) {
  switch (s) {
    case Stage::Predict: return "predict";
    case Stage::Neighbours: return "neighbours_halo";
    case Stage::NumberDensity: return "number_density";
    case Stage::PpeAssembly: return "ppe_assembly";
    case Stage::AmgSetup: return "amg_setup";
    case Stage::CgSolve: return "cg_solve";
    case Stage::Correct: return "correct";
    case Stage::Bodies: return "bodies";
    case Stage::Probes: return "probes";
    case Stage::Output: return "output";
    case Stage::Count: break;
  }
  return "?";
}

StageClock::StageClock() {
  for (int i = 0; i < static_cast<int>(Stage::Count); ++i)
    if (PetscLogStageRegister(stageName(static_cast<Stage>(i)), &ids_[i]) != PETSC_SUCCESS)
      throw std::runtime_error("PetscLogStageRegister failed");
}

void StageClock::start(Stage s) {
  const int i = static_cast<int>(s);
  if (PetscLogStagePush(ids_[i]) != PETSC_SUCCESS) throw std::runtime_error("PetscLogStagePush failed");
  began_[i] = std::chrono::steady_clock::now();
}

void StageClock::stop(Stage s) {
  const int i = static_cast<int>(s);
  seconds_[i] += std::chrono::duration<double>(std::chrono::steady_clock::now() - began_[i]).count();
  if (PetscLogStagePop() != PETSC_SUCCESS) throw std::runtime_error("PetscLogStagePop failed");
}

}  // namespace tsunagi
