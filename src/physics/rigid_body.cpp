#include "tsunagi/rigid_body.hpp"

#include <cmath>

namespace tsunagi {
namespace {
/// In 2D (x-z plane) a body translates in x, z and rotates about y only.
void restrictTo2D(Eigen::Vector3d& translation, Eigen::Vector3d& rotation) {
  translation.y() = 0;
  rotation.x() = 0;
  rotation.z() = 0;
}

void rotate(RigidBodyState& b, const Eigen::Vector3d& omegaMid, double dt) {
  const double rate = omegaMid.norm();
  const double theta = rate * dt;
  if (theta > 0) {
    const Eigen::Vector3d axis = omegaMid / rate;
    const Eigen::Quaterniond dq(std::cos(0.5 * theta), axis.x() * std::sin(0.5 * theta),
                                axis.y() * std::sin(0.5 * theta), axis.z() * std::sin(0.5 * theta));
    b.q = dq * b.q;
  }
  b.q.normalize();
}
}  // namespace

RigidBodyState makeBody(const MassSums& s, const Eigen::Vector3d& ref, double particleMass,
                        double l0, int dimension, const Vec3& velocity, const Vec3& angularVelocity) {
  RigidBodyState b;
  b.mass = particleMass * s.count;
  const Eigen::Vector3d mean = s.first / s.count;
  b.x = ref + mean;
  // Second moment about the centre of mass: sum r r^T - n mean mean^T.
  Eigen::Matrix3d second = s.second - s.count * mean * mean.transpose();
  // Inertia tensor I = sum m (|r|^2 E - r r^T), plus each particle's own l0-cube (square).
  Eigen::Matrix3d I = particleMass * (second.trace() * Eigen::Matrix3d::Identity() - second);
  const double self = particleMass * s.count * l0 * l0 / 6.0;
  I += self * Eigen::Matrix3d::Identity();
  if (dimension == 2) {
    // Only I_yy matters; keep the others positive so the inverse exists.
    I(0, 1) = I(1, 0) = I(1, 2) = I(2, 1) = 0;
  }
  b.inertia0 = I;
  b.inertia0Inverse = I.inverse();
  b.v = toEigen(velocity);
  b.omega = toEigen(angularVelocity);
  if (dimension == 2) restrictTo2D(b.v, b.omega);
  b.momentum = b.mass * b.v;
  b.angularMomentum = b.inertia() * b.omega;
  return b;
}

void advanceBody(RigidBodyState& b, const BodyLoads& loads, double dt, int dimension) {
  Eigen::Vector3d force = loads.force, torque = loads.torque;
  if (dimension == 2) restrictTo2D(force, torque);
  const Eigen::Vector3d vOld = b.v, omegaOld = b.omega;
  b.momentum += force * dt;                    // eq. 4
  b.angularMomentum += torque * dt;            // eq. 5
  b.v = b.momentum / b.mass;                   // eq. 7
  b.omega = b.inertiaInverse() * b.angularMomentum;  // eqs. 8, 10
  if (dimension == 2) restrictTo2D(b.v, b.omega);
  b.x += 0.5 * (vOld + b.v) * dt;              // eq. 3, trapezoidal
  rotate(b, 0.5 * (omegaOld + b.omega), dt);   // eqs. 11-12
  // omega = I(t+dt)^-1 L keeps L exact when the body turns.
  b.omega = b.inertiaInverse() * b.angularMomentum;
  if (dimension == 2) restrictTo2D(b.v, b.omega);
}

void advanceBodyKinematic(RigidBodyState& b, const Eigen::Vector3d& v, const Eigen::Vector3d& omega,
                          double dt, int dimension) {
  Eigen::Vector3d vNew = v, omegaNew = omega;
  if (dimension == 2) restrictTo2D(vNew, omegaNew);
  b.x += 0.5 * (b.v + vNew) * dt;
  rotate(b, 0.5 * (b.omega + omegaNew), dt);
  b.v = vNew;
  b.omega = omegaNew;
  b.momentum = b.mass * b.v;
  b.angularMomentum = b.inertia() * b.omega;
}

const ScheduleEntry* scheduleAt(const BodySpec& spec, double t) {
  for (const auto& e : spec.schedule)
    if (t < e.until - 1e-12) return &e;
  return nullptr;
}

}  // namespace tsunagi
