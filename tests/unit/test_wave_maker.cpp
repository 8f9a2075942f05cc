// LINK: tsunagi_physics
// Piston wave maker (wave_maker.hpp): Goring's solitary-wave paddle law and the tabulated
// law. Reference wave parameters for the paper's flume (h = 0.45 m, H = 3.0/3.9/4.8 cm).
#include "tsunagi/wave_maker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using namespace tsunagi;

TEST(SolitaryWave, ReferenceParametersOfThePaperFlume) {
  // k = sqrt(3H / 4h^3), c = sqrt(g (h + H)), S = sqrt(16 H h / 3), quoted to 3 significant
  // digits: the computed value must round to the quoted one (half a unit in the last digit).
  struct Ref { double H, k, c, S; };
  const Ref refs[] = {{0.030, 0.497, 2.170, 0.268}, {0.039, 0.567, 2.190, 0.306}, {0.048, 0.629, 2.210, 0.339}};
  for (const Ref& r : refs) {
    SolitaryWave w;
    w.H = r.H;
    w.h = 0.45;
    w.g = 9.81;
    EXPECT_NEAR(w.k(), r.k, 0.5e-3) << "H = " << r.H;
    EXPECT_NEAR(w.celerity(), r.c, 0.5e-2 + 1e-12) << "H = " << r.H;  // 2.17 (3 digits)
    EXPECT_NEAR(w.celerity(), r.c, 1.0e-3) << "H = " << r.H;           // and to the 4th quoted digit
    EXPECT_NEAR(w.stroke(), r.S, 0.5e-3) << "H = " << r.H;
    // Stroke = 2H / (k h): the integral of the paddle law over the whole wave.
    EXPECT_NEAR(w.stroke(), 2 * r.H / (w.k() * w.h), 1e-12);
  }
}

TEST(SolitaryWave, ElevationProfile) {
  SolitaryWave w;
  w.H = 0.039;
  w.h = 0.45;
  const double c = w.celerity(), k = w.k();
  EXPECT_NEAR(w.elevation(2.0 + c * 1.5, 1.5, 2.0), w.H, 1e-15);  // crest at x0 + c t
  const double x = 2.0 + c * 1.5 + 1.0 / k;
  EXPECT_NEAR(w.elevation(x, 1.5, 2.0), w.H / std::pow(std::cosh(1.0), 2), 1e-15);
  EXPECT_NEAR(w.elevation(x - 2.0 / k, 1.5, 2.0), w.elevation(x, 1.5, 2.0), 1e-15);  // symmetric
}

struct Trace {
  std::vector<double> t, x, v;
};

Trace runPaddle(const WaveMakerSpec& spec, double dt, double end) {
  PaddleMotion m(spec, 9.81);
  Trace tr;
  tr.t.push_back(0);
  tr.x.push_back(m.displacement());
  tr.v.push_back(m.velocity());
  const long steps = std::lround(end / dt);
  for (long s = 1; s <= steps; ++s) {
    m.advanceTo(s * dt);
    EXPECT_NEAR(m.time(), s * dt, 1e-12);
    tr.t.push_back(s * dt);
    tr.x.push_back(m.displacement());
    tr.v.push_back(m.velocity());
  }
  return tr;
}

WaveMakerSpec solitarySpec(double H, double start) {
  WaveMakerSpec spec;
  spec.law = PaddleLaw::Solitary;
  spec.height = H;
  spec.depth = 0.45;
  spec.start = start;
  return spec;
}

class GoringPaddle : public ::testing::TestWithParam<double> {};

TEST_P(GoringPaddle, StrokePeakVelocityAndImplicitLaw) {
  const double H = GetParam(), h = 0.45, start = 0.3, dt = 1e-3;
  SolitaryWave w;
  w.H = H;
  w.h = h;
  w.g = 9.81;
  const double c = w.celerity(), S = w.stroke();
  const Trace tr = runPaddle(solitarySpec(H, start), dt, 20.0);

  // At rest before the start.
  for (std::size_t n = 0; tr.t[n] < start - 1e-9; ++n) {
    ASSERT_EQ(tr.x[n], 0.0) << tr.t[n];
    ASSERT_EQ(tr.v[n], 0.0) << tr.t[n];
  }
  // The paddle only moves forward, and after the wave has passed it has travelled the
  // stroke: the integral of the law over the whole wave is exactly S; starting the paddle
  // where the wave's leading tail is small loses a fraction of a percent. Within 2 %.
  for (std::size_t n = 1; n < tr.x.size(); ++n) ASSERT_GE(tr.x[n], tr.x[n - 1]);
  EXPECT_NEAR(tr.x.back(), S, 0.02 * S);
  EXPECT_LE(tr.x.back(), S);
  EXPECT_LT(tr.v.back(), 1e-6 * c);  // at rest again

  // Peak velocity: eta = H at the crest, dX/dt = c H / (h + H). The samples every 1 ms
  // straddle the peak, which is flat to second order: 1e-5 relative.
  const auto peak = std::max_element(tr.v.begin(), tr.v.end());
  const std::size_t np = static_cast<std::size_t>(peak - tr.v.begin());
  EXPECT_NEAR(*peak, c * H / (h + H), 1e-5 * c * H / (h + H));

  // velocity() is the derivative of displacement(): central differences (error
  // dt^2/6 X''' ~ 1e-8 of the peak velocity) agree to 1e-6 of the peak.
  const double vmax = *peak;
  for (std::size_t n = 1; n + 1 < tr.x.size(); n += 97) {
    const double fd = (tr.x[n + 1] - tr.x[n - 1]) / (2 * dt);
    if (tr.t[n - 1] < start) continue;  // the kink at the start
    ASSERT_NEAR(fd, tr.v[n], 1e-6 * vmax) << "t = " << tr.t[n];
  }

  // The implicit Goring equation dX/dt = c eta(X, t) / (h + eta(X, t)), eta the elevation
  // of a wave whose crest reaches the paddle at the time of the peak velocity: locate that
  // time by a parabola through the three samples around the maximum, then check the
  // equation by central differences at times around the crest. Measured residual 5e-7 of
  // the peak velocity (from the crest-time estimate); asserted 1e-5.
  ASSERT_GT(np, 0u);
  ASSERT_LT(np + 1, tr.v.size());
  const double v0 = tr.v[np - 1], v1 = tr.v[np], v2 = tr.v[np + 1];
  const double shift = 0.5 * (v0 - v2) / (v0 - 2 * v1 + v2);
  const double tc = tr.t[np] + shift * dt;
  const double xc = tr.x[np] + shift * dt * v1;  // X at tc (first order is enough here)
  const double x0 = xc - c * (tc - start);        // crest position at the paddle's start
  int checked = 0;
  for (double offset : {-2.0, -1.0, -0.5, -0.2, 0.0, 0.3, 0.7, 1.5, 2.5}) {
    const std::size_t n = static_cast<std::size_t>(std::lround((tc + offset) / dt));
    const double fd = (tr.x[n + 1] - tr.x[n - 1]) / (2 * dt);
    const double eta = w.elevation(tr.x[n], tr.t[n] - start, x0);
    const double law = c * eta / (h + eta);
    EXPECT_NEAR(fd, law, 1e-5 * vmax) << "t - tc = " << offset;
    ++checked;
  }
  EXPECT_EQ(checked, 9);
  // The crest comes a while after the start (the paddle starts on the leading tail).
  EXPECT_GT(tc - start, 2.0 / (w.k() * c));
}

INSTANTIATE_TEST_SUITE_P(Heights, GoringPaddle, ::testing::Values(0.030, 0.039, 0.048),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return info.param < 0.035 ? "H30mm" : info.param < 0.045 ? "H39mm" : "H48mm";
                         });

TEST(GoringPaddleSteps, IndependentOfTheCallerStep) {
  // advanceTo sub-steps internally (RK4): coarse and fine caller steps agree to 1e-9 m.
  const WaveMakerSpec spec = solitarySpec(0.039, 0.0);
  PaddleMotion a(spec, 9.81), b(spec, 9.81);
  for (int s = 1; s <= 100; ++s) a.advanceTo(s * 0.05);
  for (int s = 1; s <= 5000; ++s) b.advanceTo(s * 1e-3);
  EXPECT_NEAR(a.displacement(), b.displacement(), 1e-9);
  EXPECT_NEAR(a.velocity(), b.velocity(), 1e-9);
  // Going back in time is ignored.
  const double x = a.displacement();
  a.advanceTo(1.0);
  EXPECT_EQ(a.displacement(), x);
  EXPECT_NEAR(a.time(), 5.0, 1e-12);
}

// ---- tabulated law --------------------------------------------------------------------------

TEST(TablePaddle, InterpolatesTheTableLinearly) {
  // The CSV rows (t, X) as parseScene reads them; the paddle starts at `start` and its
  // displacement is X(t - start) - X(first row), linear between rows, constant after.
  WaveMakerSpec spec;
  spec.law = PaddleLaw::Table;
  spec.start = 0.5;
  spec.table = {{0.0, 0.0}, {1.0, 0.1}, {2.0, 0.3}, {3.0, 0.3}, {3.5, 0.25}};
  PaddleMotion m(spec, 9.81);
  EXPECT_EQ(m.displacement(), 0.0);
  EXPECT_EQ(m.velocity(), 0.0);
  struct Expect { double t, x, v; };
  const Expect ex[] = {
      {0.2, 0.0, 0.0},     // before the start
      {1.0, 0.05, 0.1},    // ts = 0.5, first segment
      {1.5, 0.1, 0.2},     // ts = 1.0: on a row (right-hand slope)
      {2.0, 0.2, 0.2},     // ts = 1.5
      {3.0, 0.3, 0.0},     // ts = 2.5, flat segment
      {3.75, 0.275, -0.1}, // ts = 3.25, moving back
      {4.5, 0.25, 0.0},    // after the table: stays at the last row
      {9.0, 0.25, 0.0},
  };
  for (const Expect& e : ex) {
    m.advanceTo(e.t);
    EXPECT_NEAR(m.displacement(), e.x, 1e-14) << "t = " << e.t;
    EXPECT_NEAR(m.velocity(), e.v, 1e-12) << "t = " << e.t;
    EXPECT_NEAR(m.time(), e.t, 1e-15);
  }
}

TEST(TablePaddle, DisplacementRelativeToFirstRow) {
  // A table that starts at X = 0.02 and t = 0.2: the paddle is at rest at its generated
  // position until the first row, then follows X - 0.02.
  WaveMakerSpec spec;
  spec.law = PaddleLaw::Table;
  spec.start = 0.0;
  spec.table = {{0.2, 0.02}, {0.6, 0.06}};
  PaddleMotion m(spec, 9.81);
  m.advanceTo(0.1);
  EXPECT_NEAR(m.displacement(), 0.0, 1e-15);
  m.advanceTo(0.4);
  EXPECT_NEAR(m.displacement(), 0.02, 1e-15);
  EXPECT_NEAR(m.velocity(), 0.1, 1e-12);
  m.advanceTo(1.0);
  EXPECT_NEAR(m.displacement(), 0.04, 1e-15);
  EXPECT_EQ(m.velocity(), 0.0);
}

TEST(TablePaddle, FineTableReproducesGoringMotion) {
  // A table sampled from the solitary law every 10 ms is followed to within the linear
  // interpolation error (dt^2/8 max|X''| ~ 2e-6 m for H = 3.9 cm).
  const WaveMakerSpec sol = solitarySpec(0.039, 0.0);
  const Trace tr = runPaddle(sol, 0.01, 8.0);
  WaveMakerSpec spec;
  spec.law = PaddleLaw::Table;
  for (std::size_t n = 0; n < tr.t.size(); ++n) spec.table.emplace_back(tr.t[n], tr.x[n]);
  PaddleMotion m(spec, 9.81), ref(sol, 9.81);
  double worst = 0;
  for (int s = 1; s <= 7990; ++s) {
    const double t = s * 1e-3 + 0.0005;
    m.advanceTo(t);
    ref.advanceTo(t);
    worst = std::max(worst, std::fabs(m.displacement() - ref.displacement()));
  }
  EXPECT_LT(worst, 5e-6);
}

}  // namespace
