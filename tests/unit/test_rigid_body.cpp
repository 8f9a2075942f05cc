// LINK: tsunagi_physics
// Rigid-body mass properties and time integration (rigid_body.hpp, method.md section 3),
// including the paper's validation cases 1 and 2 (translation and rotation of a cube).
#include "tsunagi/rigid_body.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

using namespace tsunagi;
using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Mass sums of a lattice-filled box of n[0] x n[1] x n[2] particles centred on `centre`
/// (n[1] == 1 in 2D: particles at y = 0).
MassSums latticeBoxSums(const int n[3], double l0, const Vector3d& centre, const Vector3d& ref, int dim) {
  MassSums s;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) {
        Vector3d r(centre.x() + (i - 0.5 * (n[0] - 1)) * l0,
                   dim == 3 ? centre.y() + (j - 0.5 * (n[1] - 1)) * l0 : 0.0,
                   centre.z() + (k - 0.5 * (n[2] - 1)) * l0);
        const Vector3d d = r - ref;
        s.count += 1;
        s.first += d;
        s.second += d * d.transpose();
      }
  return s;
}

/// The paper's cube: edge 0.11 m (11 particles of l0 = 0.01), density 600 kg/m^3.
RigidBodyState paperCube(const Vector3d& centre) {
  const int n[3] = {11, 11, 11};
  const double l0 = 0.01, density = 600;
  const MassSums s = latticeBoxSums(n, l0, centre, centre + Vector3d(0.002, -0.001, 0.003), 3);
  return makeBody(s, centre + Vector3d(0.002, -0.001, 0.003), density * l0 * l0 * l0, l0, 3, Vec3{}, Vec3{});
}

double wrapAngle(double a) { return std::remainder(a, 2 * std::numbers::pi); }

// ---- mass properties ----------------------------------------------------------------------

TEST(MakeBody, LatticeCubeMatchesSolidCube) {
  // sum m (y^2 + z^2) over the lattice = M l0^2 (n^2 - 1) / 6; the per-particle self term
  // M l0^2 / 6 completes it to M a^2 / 6 exactly (a = n l0). Tolerance 1e-12: rounding.
  const Vector3d centre(0.3, 0.4, 0.5);
  const RigidBodyState b = paperCube(centre);
  const double l0 = 0.01, a = 0.11, M = 600 * a * a * a;
  EXPECT_NEAR(b.mass, M, 1e-12 * M);
  EXPECT_NEAR((b.x - centre).norm(), 0.0, 1e-14);
  const double I = M * a * a / 6;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.inertia0(k, k), I, 1e-12 * I) << k;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (r != c) {
        EXPECT_NEAR(b.inertia0(r, c), 0.0, 1e-12 * I) << r << "," << c;
      }
  EXPECT_NEAR((b.inertia0 * b.inertia0Inverse - Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_EQ(b.v.norm(), 0.0);
  EXPECT_EQ(b.omega.norm(), 0.0);
  (void)l0;
}

TEST(MakeBody, LatticeCuboidMatchesSolidCuboid) {
  // 11 x 7 x 5 particles: I_xx = M (b^2 + c^2) / 12 etc. exactly (same argument per axis).
  const int n[3] = {11, 7, 5};
  const double l0 = 0.02, rho = 2300, pm = rho * l0 * l0 * l0;
  const Vector3d centre(-1.0, 2.5, 0.25), ref(-1.01, 2.49, 0.26);
  const RigidBodyState b = makeBody(latticeBoxSums(n, l0, centre, ref, 3), ref, pm, l0, 3,
                                    Vec3{0.1, 0.2, 0.3}, Vec3{0.0, 0.0, 1.5});
  const double A = n[0] * l0, B = n[1] * l0, C = n[2] * l0, M = pm * n[0] * n[1] * n[2];
  EXPECT_NEAR(b.mass, M, 1e-12 * M);
  EXPECT_NEAR((b.x - centre).norm(), 0.0, 1e-13);
  EXPECT_NEAR(b.inertia0(0, 0), M * (B * B + C * C) / 12, 1e-12 * M * (B * B + C * C) / 12);
  EXPECT_NEAR(b.inertia0(1, 1), M * (A * A + C * C) / 12, 1e-12 * M * (A * A + C * C) / 12);
  EXPECT_NEAR(b.inertia0(2, 2), M * (A * A + B * B) / 12, 1e-12 * M * (A * A + B * B) / 12);
  // Initial velocities and their momenta.
  EXPECT_NEAR((b.momentum - M * Vector3d(0.1, 0.2, 0.3)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(b.angularMomentum.z(), b.inertia0(2, 2) * 1.5, 1e-12 * b.inertia0(2, 2));
  // Kinetic energy 1/2 M v^2 + 1/2 I w^2.
  const double ke = 0.5 * M * 0.14 + 0.5 * b.inertia0(2, 2) * 2.25;
  EXPECT_NEAR(b.kineticEnergy(), ke, 1e-12 * ke);
}

TEST(MakeBody, TwoDimensionalSquare) {
  // 2D (x-z plane), per unit depth: I_yy = M (a^2 + c^2) / 12 with the l0-square self term.
  const int n[3] = {9, 1, 6};
  const double l0 = 0.01, rho = 400, pm = rho * l0 * l0;
  const Vector3d centre(0.2, 0.0, 0.1);
  const RigidBodyState b = makeBody(latticeBoxSums(n, l0, centre, centre, 2), centre, pm, l0, 2,
                                    Vec3{1, 2, 3}, Vec3{4, 5, 6});
  const double A = n[0] * l0, C = n[2] * l0, M = pm * n[0] * n[2];
  EXPECT_NEAR(b.mass, M, 1e-12 * M);
  EXPECT_NEAR(b.inertia0(1, 1), M * (A * A + C * C) / 12, 1e-12 * M * (A * A + C * C) / 12);
  EXPECT_EQ(b.inertia0(0, 1), 0.0);
  EXPECT_EQ(b.inertia0(1, 2), 0.0);
  // 2D: translation in x, z, rotation about y only.
  EXPECT_EQ(b.v.y(), 0.0);
  EXPECT_EQ(b.v.x(), 1.0);
  EXPECT_EQ(b.v.z(), 3.0);
  EXPECT_EQ(b.omega.x(), 0.0);
  EXPECT_EQ(b.omega.z(), 0.0);
  EXPECT_EQ(b.omega.y(), 5.0);
}

// ---- translation (paper case 1) ------------------------------------------------------------

TEST(AdvanceBody, ConstantForceIsIntegratedExactly) {
  // a = 1 m/s^2 along +x for 2 s (dt = 1e-3), then free for 3 s: x = 0.5 a t^2 = 2.0 m,
  // v = 2.0 m/s, then 8.0 m at t = 5 s. The trapezoidal update is exact for a constant
  // force; 1e-9 relative allows for rounding of 5000 additions.
  const Vector3d x0(0.3, 0.4, 0.5);
  RigidBodyState b = paperCube(x0);
  const Vector3d start = b.x;  // x0 up to the rounding of the centre-of-mass sum
  BodyLoads loads;
  loads.force = Vector3d(b.mass * 1.0, 0, 0);
  const double dt = 1e-3;
  for (int s = 0; s < 2000; ++s) {
    advanceBody(b, loads, dt, 3);
    if (s == 999) {
      EXPECT_NEAR(b.x.x() - x0.x(), 0.5, 1e-9 * 0.5);  // t = 1 s
    }
  }
  EXPECT_NEAR(b.x.x() - x0.x(), 2.0, 1e-9 * 2.0);
  EXPECT_NEAR(b.v.x(), 2.0, 1e-9 * 2.0);
  const BodyLoads none;
  for (int s = 0; s < 3000; ++s) advanceBody(b, none, dt, 3);
  EXPECT_NEAR(b.x.x() - x0.x(), 8.0, 1e-9 * 8.0);
  EXPECT_NEAR(b.v.x(), 2.0, 1e-9 * 2.0);
  // No motion at all in y and z, no rotation.
  EXPECT_EQ(b.x.y(), start.y());
  EXPECT_EQ(b.x.z(), start.z());
  EXPECT_EQ(b.omega.norm(), 0.0);
  EXPECT_NEAR(std::fabs(b.q.w()), 1.0, 1e-15);
}

// ---- rotation (paper case 2) ---------------------------------------------------------------

TEST(AdvanceBody, ConstantTorqueThenFreeRotation) {
  // alpha = pi rad/s^2 for 2 s: omega_z = 2 pi; then one turn per second. The angle
  // theta = 0.5 alpha t^2 (t <= 2), 2 pi + 2 pi (t - 2) after, is exact with the midpoint
  // rate (linear omega); 1e-9 relative of the total angle covers rounding of 5000
  // quaternion products.
  const Vector3d x0(0.0, 0.0, 0.2);
  RigidBodyState b = paperCube(x0);
  const Vector3d start = b.x;
  const double pi = std::numbers::pi, alpha = pi, dt = 1e-3, t1 = 2.0;
  BodyLoads drive;
  drive.torque = Vector3d(0, 0, b.inertia0(2, 2) * alpha);
  const BodyLoads none;
  const Vector3d arm0(0.05, 0, 0);  // a particle 0.05 m from the centre
  double maxArmError = 0, minX = 1, maxX = -1;
  for (int s = 1; s <= 5000; ++s) {
    advanceBody(b, s <= 2000 ? drive : none, dt, 3);
    const double t = s * dt;
    const double theta = t <= t1 ? 0.5 * alpha * t * t : 0.5 * alpha * t1 * t1 + 2 * pi * (t - t1);
    const Matrix3d R = b.rotation();
    const double angle = std::atan2(R(1, 0), R(0, 0));
    ASSERT_NEAR(wrapAngle(angle - theta), 0.0, 1e-9 * std::max(theta, 1.0)) << "t = " << t;
    const Vector3d arm = R * arm0;
    maxArmError = std::max(maxArmError, std::fabs(arm.norm() - 0.05));
    minX = std::min(minX, arm.x());
    maxX = std::max(maxX, arm.x());
    ASSERT_NEAR(b.q.norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(b.omega.z(), 2 * pi, 1e-9 * 2 * pi);
  EXPECT_NEAR(b.omega.x(), 0.0, 1e-12);
  EXPECT_NEAR(b.omega.y(), 0.0, 1e-12);
  // 72 degrees per 0.2 s in the free phase.
  RigidBodyState c = b;
  const double before = std::atan2(c.rotation()(1, 0), c.rotation()(0, 0));
  for (int s = 0; s < 200; ++s) advanceBody(c, none, dt, 3);
  const double after = std::atan2(c.rotation()(1, 0), c.rotation()(0, 0));
  EXPECT_NEAR(wrapAngle(after - before), 72.0 * pi / 180, 1e-10);
  // The body does not deform: the particle stays 0.05 m from the centre, x in [-0.05, 0.05].
  EXPECT_LT(maxArmError, 1e-15);
  EXPECT_GE(minX, -0.05 - 1e-15);
  EXPECT_LE(maxX, 0.05 + 1e-15);
  EXPECT_LT(minX, -0.0499);
  EXPECT_GT(maxX, 0.0499);
  EXPECT_EQ(b.x, start);  // a pure torque does not move the centre
}

// ---- free rotation of an asymmetric body ----------------------------------------------------

RigidBodyState asymmetricBody() {
  RigidBodyState b;
  b.mass = 2.0;
  const Matrix3d Q = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  b.inertia0 = Q * Vector3d(1, 2, 3).asDiagonal() * Q.transpose();
  b.inertia0Inverse = b.inertia0.inverse();
  b.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vector3d(0, 1, 1).normalized()));
  // Tilted axis, near the intermediate axis so that the body really tumbles.
  b.omega = Vector3d(1.0, 2.0, -0.5);
  b.angularMomentum = b.inertia() * b.omega;
  return b;
}

double energyDrift(double dt, double T, double* maxQNormError, double* maxLError, double* axisTurn) {
  RigidBodyState b = asymmetricBody();
  const Vector3d L0 = b.angularMomentum, w0 = b.omega.normalized();
  const double E0 = b.kineticEnergy();
  const BodyLoads none;
  const long steps = std::lround(T / dt);
  *maxQNormError = *maxLError = 0;
  for (long s = 0; s < steps; ++s) {
    advanceBody(b, none, dt, 3);
    *maxQNormError = std::max(*maxQNormError, std::fabs(b.q.norm() - 1.0));
    *maxLError = std::max(*maxLError, (b.angularMomentum - L0).norm() / L0.norm());
    // omega = I(t)^-1 L at every step: I(t) omega reproduces L.
    *maxLError = std::max(*maxLError, (b.inertia() * b.omega - L0).norm() / L0.norm());
  }
  *axisTurn = std::acos(std::clamp(b.omega.normalized().dot(w0), -1.0, 1.0));
  return (b.kineticEnergy() - E0) / E0;
}

TEST(AdvanceBody, FreeAsymmetricRotationConservesMomentumAndEnergy) {
  // L is only changed by the torque (zero here), so it is conserved to rounding (the 1e-12
  // also covers I(t) omega = L, which holds because omega is recomputed from L after the
  // rotation). The quaternion is renormalised every step. The energy is not conserved
  // exactly: the rotation uses omega(q_n) over the step (explicit, first order on the
  // rotation group), so the drift is O(dt): measured 1.88e-5 relative after 1 s at
  // dt = 1e-4 (9.4e-6 at dt/2; omega turns by 0.28 rad). Asserted: below 1e-4 (5x margin),
  // and first-order convergence (ratio of drifts at dt and dt/2 in [1.8, 2.2]).
  double qErr = 0, lErr = 0, turn = 0;
  const double drift = energyDrift(1e-4, 1.0, &qErr, &lErr, &turn);
  EXPECT_LT(qErr, 1e-12);
  EXPECT_LT(lErr, 1e-12);
  EXPECT_GT(turn, 0.2) << "omega should precess: the test needs a tumbling body";
  EXPECT_LT(std::fabs(drift), 1e-4);
  double q2 = 0, l2 = 0, t2 = 0;
  const double drift2 = energyDrift(0.5e-4, 1.0, &q2, &l2, &t2);
  EXPECT_LT(q2, 1e-12);
  EXPECT_LT(l2, 1e-12);
  const double ratio = drift / drift2;
  EXPECT_GT(ratio, 1.8) << drift << " " << drift2;
  EXPECT_LT(ratio, 2.2) << drift << " " << drift2;
}

// ---- 2D restriction -------------------------------------------------------------------------

TEST(AdvanceBody, TwoDimensionalRestriction) {
  // In the x-z plane: forces/torques out of the plane must not move the body out of it.
  const int n[3] = {9, 1, 6};
  const double l0 = 0.01;
  const Vector3d centre(0.2, 0.0, 0.1);
  // A body that is not symmetric about its centre (an L shape): I has an x-z product.
  MassSums s = latticeBoxSums(n, l0, centre, centre, 2);
  const int m[3] = {3, 1, 3};
  const MassSums extra = latticeBoxSums(m, l0, centre + Vector3d(0.06, 0, 0.045), centre, 2);
  s.count += extra.count;
  s.first += extra.first;
  s.second += extra.second;
  RigidBodyState b = makeBody(s, centre, 1000 * l0 * l0, l0, 2, Vec3{0.1, 0.2, -0.1}, Vec3{0.3, 1.0, 0.4});
  ASSERT_NE(b.inertia0(0, 2), 0.0);
  const Vector3d y0 = b.x;
  BodyLoads loads;
  loads.force = Vector3d(1.0, 5.0, -2.0);
  loads.torque = Vector3d(0.7, 0.01, -0.9);
  for (int k = 0; k < 1000; ++k) {
    advanceBody(b, loads, 1e-3, 2);
    ASSERT_EQ(b.x.y(), y0.y());
    ASSERT_EQ(b.v.y(), 0.0);
    ASSERT_EQ(b.momentum.y(), 0.0);
    ASSERT_EQ(b.omega.x(), 0.0);
    ASSERT_EQ(b.omega.z(), 0.0);
    // The rotation stays about y: R maps y to y.
    const Vector3d ey = b.rotation() * Vector3d::UnitY();
    ASSERT_NEAR((ey - Vector3d::UnitY()).norm(), 0.0, 1e-12);
  }
  EXPECT_GT(std::fabs(b.omega.y()), 0.1);
  EXPECT_NEAR(b.v.x(), 0.1 + 1.0 * 1.0 / b.mass, 1e-9);
  // Kinematic advance obeys the same restriction.
  advanceBodyKinematic(b, Vector3d(1, 1, 1), Vector3d(1, 1, 1), 1e-3, 2);
  EXPECT_EQ(b.v.y(), 0.0);
  EXPECT_EQ(b.omega.x(), 0.0);
  EXPECT_EQ(b.omega.z(), 0.0);
  EXPECT_EQ(b.x.y(), y0.y());
}

TEST(AdvanceBody, KinematicScheduleAndLookup) {
  // Prescribed velocity: x moves by the trapezoid of the old and new velocity.
  RigidBodyState b = paperCube(Vector3d(0, 0, 0));
  advanceBodyKinematic(b, Vector3d(1, 0, 0), Vector3d(0, 0, 0), 0.1, 3);
  EXPECT_NEAR(b.x.x(), 0.05, 1e-15);
  advanceBodyKinematic(b, Vector3d(1, 0, 0), Vector3d(0, 0, 0), 0.1, 3);
  EXPECT_NEAR(b.x.x(), 0.15, 1e-15);
  EXPECT_NEAR(b.momentum.x(), b.mass, 1e-15);
  BodySpec spec;
  spec.schedule.resize(2);
  spec.schedule[0].until = 1.0;
  spec.schedule[1].until = 2.0;
  EXPECT_EQ(scheduleAt(spec, 0.5), &spec.schedule[0]);
  EXPECT_EQ(scheduleAt(spec, 1.5), &spec.schedule[1]);
  EXPECT_EQ(scheduleAt(spec, 2.5), nullptr);
}

}  // namespace
