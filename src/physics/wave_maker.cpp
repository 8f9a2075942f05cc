#include "tsunagi/wave_maker.hpp"

#include <algorithm>
#include <cmath>

namespace tsunagi {
namespace {
// The paddle starts where the wave's leading tail is 0.2 % of H: sech^2(3.8) ~ 0.002.
constexpr double kStartPhase = 3.8;
double sech2(double a) { const double c = std::cosh(a); return 1.0 / (c * c); }
}  // namespace

double SolitaryWave::k() const { return std::sqrt(3.0 * H / (4.0 * h * h * h)); }
double SolitaryWave::celerity() const { return std::sqrt(g * (h + H)); }
double SolitaryWave::stroke() const { return std::sqrt(16.0 * H * h / 3.0); }
double SolitaryWave::elevation(double x, double t, double x0) const {
  return H * sech2(k() * (x - x0 - celerity() * t));
}

PaddleMotion::PaddleMotion(const WaveMakerSpec& spec, double gravity) : spec_(spec) {
  wave_.H = spec.height;
  wave_.h = spec.depth;
  wave_.g = gravity;
  t_ = 0;
  x_ = 0;
  v_ = rate(0, 0);
}

double PaddleMotion::rate(double t, double x) const {
  const double ts = t - spec_.start;
  if (ts < 0) return 0;
  if (spec_.law == PaddleLaw::Table) {
    const auto& tab = spec_.table;
    if (ts <= tab.front().first || ts >= tab.back().first) return 0;
    const auto it = std::upper_bound(tab.begin(), tab.end(), ts, [](double a, const auto& e) { return a < e.first; });
    const auto& b = *it;
    const auto& a = *(it - 1);
    return (b.second - a.second) / (b.first - a.first);
  }
  const double eta = wave_.H * sech2(wave_.k() * (wave_.celerity() * ts - x) - kStartPhase);
  return wave_.celerity() * eta / (wave_.h + eta);
}

void PaddleMotion::advanceTo(double t) {
  if (t <= t_) return;
  if (spec_.law == PaddleLaw::Table) {
    // Tabulated: interpolate the displacement directly.
    const auto& tab = spec_.table;
    const double ts = std::clamp(t - spec_.start, tab.front().first, tab.back().first);
    const auto it = std::upper_bound(tab.begin(), tab.end(), ts, [](double a, const auto& e) { return a < e.first; });
    if (it == tab.end()) x_ = tab.back().second - tab.front().second;
    else {
      const auto& b = *it;
      const auto& a = *(it - 1);
      x_ = a.second + (b.second - a.second) * (ts - a.first) / (b.first - a.first) - tab.front().second;
    }
    t_ = t;
    v_ = rate(t, x_);
    return;
  }
  // Solitary: the paddle velocity depends on its own position (implicit): RK4 sub-steps.
  const int sub = std::max(1, static_cast<int>(std::ceil((t - t_) / 2e-4)));
  const double h = (t - t_) / sub;
  for (int s = 0; s < sub; ++s) {
    const double k1 = rate(t_, x_);
    const double k2 = rate(t_ + 0.5 * h, x_ + 0.5 * h * k1);
    const double k3 = rate(t_ + 0.5 * h, x_ + 0.5 * h * k2);
    const double k4 = rate(t_ + h, x_ + h * k3);
    x_ += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    t_ += h;
  }
  t_ = t;
  v_ = rate(t_, x_);
}

}  // namespace tsunagi
