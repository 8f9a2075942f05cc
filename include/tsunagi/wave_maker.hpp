#pragma once
// Piston wave-maker laws: Goring's (1978) solitary-wave paddle motion and a tabulated
// time-displacement law. The paddle moves along +x.
#include <utility>
#include <vector>

#include "tsunagi/scene.hpp"

namespace tsunagi {

/// First-order Boussinesq solitary wave of height H on depth h.
struct SolitaryWave {
  double H = 0, h = 0, g = 9.81;
  double k() const;       // sqrt(3H / (4 h^3)), 1/m
  double celerity() const;  // sqrt(g (h + H)), m/s
  double stroke() const;  // sqrt(16 H h / 3), m
  /// Surface elevation at x, t for a crest at x_c(t) = x0 + c t.
  double elevation(double x, double t, double x0) const;
};

class PaddleMotion {
 public:
  PaddleMotion() = default;
  PaddleMotion(const WaveMakerSpec& spec, double gravity);

  /// Advance the paddle to time t (t increases monotonically). Solves the implicit
  /// Goring equation dX/dt = c eta(X, t) / (h + eta(X, t)) by RK4 sub-steps.
  void advanceTo(double t);
  double displacement() const { return x_; }  // X(t), m
  double velocity() const { return v_; }      // dX/dt, m/s
  double time() const { return t_; }
  /// Restore (checkpoint).
  void restore(double t, double x, double v) { t_ = t; x_ = x; v_ = v; }

 private:
  double rate(double t, double x) const;
  WaveMakerSpec spec_;
  SolitaryWave wave_;
  double t_ = 0, x_ = 0, v_ = 0;
};

}  // namespace tsunagi
