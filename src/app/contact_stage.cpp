// The contact stage's driver: candidate pairs, the measure's place in the body-force
// reduction, and the sub-stepped advance of the free bodies (docs/numerics.md, "Contact").
#include "tsunagi/contact_stage.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "tsunagi/mpi_check.hpp"

namespace tsunagi {
namespace {
// Automatic sub-steps per contact duration T = pi sqrt(m_eff / k). T / 20 keeps the
// kick-drift-kick stable and its energy error ~(h w)^2 small, but a dashpot contact starts with
// a jump of its force (c v at the first touch), which any step resolves to first order only:
// measured on a box bouncing with e = 0.7 (docs/numerics.md), the bounce ratios scatter by
// +-5 % at T / 20, +-3 % at T / 50 and +-1.2 % at T / 100 about the model's own. A sub-step
// costs a few operations per contact and body, nothing per particle.
constexpr double kStepsPerContact = 100;
}  // namespace

bool ContactStage::wanted(const SceneSpec& s) {
  if (!s.contact.enabled) return false;
  bool anyFree = false;
  for (const auto& b : s.bodies) anyFree |= b.integratedFromLoads();
  if (!anyFree) return false;
  bool walls = !s.waveMakers.empty();
  for (const auto& g : s.geometry) walls |= g.type != GeometryType::FluidBox;
  return walls || s.bodies.size() >= 2;
}

ContactStage::ContactStage(MPI_Comm comm, const SceneSpec& s, const Particles& p,
                           const std::vector<RigidBodyState>& bodies)
    : dim_(s.dimension), nb_(static_cast<int>(s.bodies.size())), np_(static_cast<int>(s.waveMakers.size())),
      l0_(s.spacing), spec_(s.contact) {
  TSUNAGI_MPI(MPI_Comm_rank(comm, &rank_));
  TSUNAGI_MPI(MPI_Comm_size(comm, &size_));
  // Search margin: pairs closer than l0 + margin are followed through the step. A body moves at
  // most kBodyCourant l0 per step (the Courant limit of body particles), two bodies twice that;
  // with room, 2.5 times: 0.5 l0.
  margin_ = 2.5 * kBodyCourant * l0_;
  const double g = norm(s.gravity);
  gravity_ = g > 0 ? g : 9.81;
  for (const auto& b : s.bodies) {
    material_.push_back(b.material);
    free_.push_back(b.integratedFromLoads() ? 1 : 0);
  }
  radius_.assign(static_cast<std::size_t>(nb_), 0.0);
  for (std::size_t i = 0; i < p.numOwned; ++i)
    if (p.kind[i] == Kind::Rigid) radius_[p.group[i]] = std::max(radius_[p.group[i]], norm(p.offset[i]));
  TSUNAGI_MPI(MPI_Allreduce(MPI_IN_PLACE, radius_.data(), nb_, MPI_DOUBLE, MPI_MAX, comm));
  for (double& r : radius_) r += l0_;  // the particles' cubes reach past their centres
  slots_.numBodies = nb_;
  slots_.numPartners = nb_ + 1 + np_;
  slots_.numRanks = size_;
  slots_.rank = rank_;
  (void)bodies;
}

std::size_t ContactStage::prepare(const std::vector<RigidBodyState>& bodies) {
  // Broad phase on the replicated states: every rank lists the same candidates. Free-free pairs
  // once (a < b: the measure takes each particle pair along both bodies' axes, so the lower
  // index's particles see both sides); every free body against the walls and each paddle.
  slots_.base.assign(static_cast<std::size_t>(nb_) * slots_.numPartners, -1);
  int keys = 0;
  for (int a = 0; a < nb_; ++a) {
    if (!free_[a]) continue;
    for (int q = 0; q < slots_.numPartners; ++q) {
      if (q == a) continue;
      if (q < nb_) {
        if (free_[q] && q < a) continue;
        const double reach = radius_[a] + radius_[q] + margin_ + l0_;
        if ((bodies[a].x - bodies[q].x).squaredNorm() > reach * reach) continue;
      }
      slots_.base[static_cast<std::size_t>(a) * slots_.numPartners + q] = kFacesPerKey * keys++;
    }
  }
  slots_.numKeys = keys;
  return slots_.size();
}

void ContactStage::measure(const Particles& p, const NeighbourList& nl, const std::vector<RigidBodyState>& bodies,
                           std::span<double> buffer) const {
  ContactBodies cb{bodies, free_, np_};
  measureContacts(p, nl, cb, slots_, l0_, margin_, dim_, buffer);
}

ContactLaw ContactStage::lawFor(int a, int partner, const std::vector<RigidBodyState>& bodies) const {
  const bool freePartner = partner < nb_ && free_[partner];
  const double ma = bodies[a].mass;
  const double meff = freePartner ? ma * bodies[partner].mass / (ma + bodies[partner].mass) : ma;
  const std::string& m1 = material_[a];
  const std::string& m2 = partner < nb_ ? material_[partner] : spec_.wallMaterial;
  double e = spec_.restitution, mu = spec_.friction;
  for (const auto& pr : spec_.pairs)
    if ((pr.first == m1 && pr.second == m2) || (pr.first == m2 && pr.second == m1)) {
      e = pr.restitution;
      mu = pr.friction;
    }
  // Stiffness from the allowed overlap: a body resting on its weight sinks overlap * l0.
  const double k = spec_.stiffness > 0 ? spec_.stiffness : meff * gravity_ / (spec_.overlap * l0_);
  return makeContactLaw(k, e, mu, meff);
}

std::vector<double> ContactStage::history() const {
  std::vector<double> state;
  state.reserve(6 * contacts_.size());
  for (const Contact& c : contacts_) {
    const double v[] = {static_cast<double>(c.a), static_cast<double>(c.partner), static_cast<double>(c.face),
                        c.spring.x(), c.spring.y(), c.spring.z()};
    state.insert(state.end(), std::begin(v), std::end(v));
  }
  return state;
}

void ContactStage::restoreHistory(const std::vector<double>& state) {
  contacts_.clear();
  partnerVelocity0_.clear();
  for (std::size_t k = 0; k + 6 <= state.size(); k += 6) {
    Contact c;
    c.a = static_cast<int>(state[k]);
    c.partner = static_cast<int>(state[k + 1]);
    c.face = static_cast<int>(state[k + 2]);
    c.spring = {state[k + 3], state[k + 4], state[k + 5]};
    contacts_.push_back(c);
  }
}

void ContactStage::collect(std::span<const double> buffer, const std::vector<RigidBodyState>& bodies) {
  std::map<long, Eigen::Vector3d> history;
  for (const Contact& c : contacts_)
    history[(static_cast<long>(c.a) * slots_.numPartners + c.partner) * kFacesPerKey + c.face] = c.spring;
  contacts_.clear();
  partnerVelocity0_.clear();
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  for (int a = 0; a < nb_; ++a) {
    const Eigen::Matrix3d Ra = bodies[a].rotation();
    for (int q = 0; q < slots_.numPartners; ++q) {
      const int base = slots_.base.empty() ? -1 : slots_.slot(a, q);
      if (base < 0) continue;
      const Eigen::Matrix3d Rq = q < nb_ ? bodies[q].rotation() : identity;
      for (const FaceContact& fc : faceContacts(&buffer[static_cast<std::size_t>(base) * slots_.stride()], slots_, Ra, Rq, margin_)) {
        const double* s = fc.s.data();
        Contact c;
        c.a = a;
        c.partner = q;
        c.face = fc.face;
        // The pairs as springs of k / s[0] each: the overlapping ones at their mean overlap, the
        // others as one group at the smallest gap, as many as lie within kNearBand l0 of it.
        if (s[5] > 0) {
          c.overlapGap = -s[15] / s[5];
          c.overlapShare = s[5] / s[0];
        }
        if (s[0] > s[5]) {
          double deepest = 0;
          for (int r = 0; r < size_; ++r) deepest = std::max(deepest, s[17 + r]);
          c.nearGap = margin_ - deepest;
          c.nearShare = std::min(s[0] - s[5], s[16] * std::exp(c.nearGap / (kNearBand * l0_))) / s[0];
        }
        c.normal = fc.normal;
        c.start = Eigen::Vector3d(s[2], s[3], s[4]) / s[1];
        c.pointA = Ra.transpose() * (c.start - bodies[a].x);
        c.pointB = q < nb_ ? Eigen::Vector3d(Rq.transpose() * (c.start - bodies[q].x)) : c.start;
        c.law = lawFor(a, q, bodies);
        if (s[5] > 0) {
          const double no = s[5];
          const Eigen::Vector3d mean(s[6] / no, s[7] / no, s[8] / no);
          Eigen::Matrix3d C;
          C << s[9] / no, s[12] / no, s[13] / no, s[12] / no, s[10] / no, s[14] / no, s[13] / no, s[14] / no, s[11] / no;
          C -= mean * mean.transpose();
          // m = r x n = -[n]x r, so mean m m^T = [n]x C [n]x^T.
          Eigen::Matrix3d nx;
          nx << 0, -c.normal.z(), c.normal.y(), c.normal.z(), 0, -c.normal.x(), -c.normal.y(), c.normal.x(), 0;
          c.patch = nx * C * nx.transpose();
        }
        // The history follows the patch when its deepest pair moves to the other side's face.
        auto h = history.find((static_cast<long>(a) * slots_.numPartners + q) * kFacesPerKey + fc.face);
        if (h == history.end() && fc.other >= 0)
          h = history.find((static_cast<long>(a) * slots_.numPartners + q) * kFacesPerKey + fc.other);
        if (h != history.end()) c.spring = h->second;
        Eigen::Vector3d vB = Eigen::Vector3d::Zero();
        if (q < nb_) vB = bodies[q].v + bodies[q].omega.cross(c.start - bodies[q].x);
        contacts_.push_back(c);
        partnerVelocity0_.push_back(vB);
      }
    }
  }
}

void ContactStage::advance(std::vector<RigidBodyState>& bodies, const std::vector<BodyLoads>& external,
                           const std::vector<double>& paddleVelocity, double dt) {
  for (auto& b : bodies) { b.contactForce.setZero(); b.contactTorque.setZero(); }
  if (contacts_.empty()) {
    for (int a = 0; a < nb_; ++a)
      if (free_[a]) advanceBody(bodies[a], external[a], dt, dim_);
    lastSubsteps_ = 1;
    return;
  }
  int n = spec_.substeps;
  if (n == 0) {
    double T = 1e300;
    for (const Contact& c : contacts_) T = std::min(T, contactDuration(c.law));
    n = std::max(1, static_cast<int>(std::ceil(dt / (T / kStepsPerContact) - 1e-9)));
  }
  lastSubsteps_ = n;
  const double h = dt / n;
  std::vector<BodyLoads> fc(bodies.size());
  std::vector<Eigen::Vector3d> fk(contacts_.size());  // per contact, for contacts.csv
  for (Contact& c : contacts_) c.force.setZero();
  auto evaluate = [&](double elapsed, double hist) {
    for (auto& l : fc) l = BodyLoads{};
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      Contact& c = contacts_[k];
      const RigidBodyState& A = bodies[c.a];
      const Eigen::Vector3d xA = A.x + A.rotation() * c.pointA;
      const Eigen::Vector3d vA = A.v + A.omega.cross(xA - A.x);
      Eigen::Vector3d xB, vB, wB = Eigen::Vector3d::Zero();
      if (c.partner < nb_ && free_[c.partner]) {
        const RigidBodyState& B = bodies[c.partner];
        xB = B.x + B.rotation() * c.pointB;
        vB = B.v + B.omega.cross(xB - B.x);
        wB = B.omega;
      } else {
        // Walls, fixed and prescribed bodies move with their step-start velocity over the step.
        vB = c.partner < nb_ ? partnerVelocity0_[k] : Eigen::Vector3d::Zero();
        if (c.partner > nb_) vB.x() = paddleVelocity[c.partner - nb_ - 1];
        xB = c.start + vB * elapsed;
      }
      if (c.partner < nb_ && !free_[c.partner]) wB = bodies[c.partner].omega;
      Eigen::Vector3d rocking;
      const Eigen::Vector3d f = contactForce(c, xA, vA, xB, vB, A.omega, wB, hist, rocking);
      fk[k] = f;
      // +F on a and -F on the partner at one point: the contact point as carried by the body
      // that does not own the face (the corner's or the sliding box's; a's on a face of the
      // partner, as on every wall face): the same whichever body is called a.
      const Eigen::Vector3d xm = c.face < 6 ? xA : xB;
      fc[c.a].force += f;
      fc[c.a].torque += (xm - A.x).cross(f) + rocking;
      if (c.partner < nb_) {
        fc[c.partner].force -= f;
        fc[c.partner].torque -= (xm - bodies[c.partner].x).cross(f) + rocking;
      }
      c.point = xm;
    }
  };
  auto kick = [&](double tau) {
    for (std::size_t k = 0; k < contacts_.size(); ++k) contacts_[k].force += fk[k] * tau;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      bodies[b].contactForce += fc[b].force * tau;
      bodies[b].contactTorque += fc[b].torque * tau;
      if (!free_[b]) continue;
      BodyLoads l = external[b];
      l.force += fc[b].force;
      l.torque += fc[b].torque;
      kickBody(bodies[b], l, tau, dim_);
    }
  };
  evaluate(0, 0);
  for (int s = 0; s < n; ++s) {
    kick(0.5 * h);
    for (int b = 0; b < nb_; ++b)
      if (free_[b]) driftBody(bodies[b], h, dim_);
    evaluate((s + 1) * h, h);
    kick(0.5 * h);
  }
  for (auto& b : bodies) { b.contactForce /= dt; b.contactTorque /= dt; }
  for (Contact& c : contacts_) c.force /= dt;  // c.point: the last evaluate's, at the step end
}

}  // namespace tsunagi
