#include "tsunagi/mps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tsunagi {

MpsConstants latticeConstants(int dim, double l0, double reRatio, DensityKernel kernel) {
  MpsConstants c;
  c.dim = dim;
  c.l0 = l0;
  c.re = reRatio * l0;
  c.densityKernel = kernel;
  const int range = static_cast<int>(std::ceil(reRatio));
  double sumW = 0, sumR2W = 0, sumDensity = 0;
  int count = 0;
  for (int i = -range; i <= range; ++i)
    for (int j = (dim == 3 ? -range : 0); j <= (dim == 3 ? range : 0); ++j)
      for (int k = -range; k <= range; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const double r = l0 * std::sqrt(double(i * i + j * j + k * k));
        const double w = weight(r, c.re);
        if (w <= 0) continue;
        sumDensity += densityWeight(r * r, c.re, kernel);
        sumW += w;
        sumR2W += r * r * w;
        ++count;
      }
  c.n0 = sumW;
  c.densityN0 = kernel == DensityKernel::Singular ? sumW : sumDensity;
  c.lambda = sumR2W / sumW;
  c.N0 = count;
  return c;
}

void numberDensity(Particles& p, const NeighbourList& nl, const MpsConstants& c,
                   std::vector<std::int32_t>& neighbourCount) {
  neighbourCount.resize(p.numOwned);
  const double re2 = c.re * c.re;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    double n = 0;
    std::int32_t count = 0;
    if (p.kind[i] == Kind::Dummy) {  // its list holds only walls (NeighbourList::build): not needed
      p.numberDensity[i] = 0;
      neighbourCount[i] = 0;
      continue;
    }
    for (const std::uint32_t j : nl.of(i)) {
      const double r2 = norm2(p.position[j] - p.position[i]);
      if (r2 >= re2) continue;
      n += densityWeight(r2, c.re, c.densityKernel);
      ++count;
    }
    p.numberDensity[i] = n;
    neighbourCount[i] = count;
  }
}

void markFreeSurface(Particles& p, const std::vector<std::int32_t>& neighbourCount,
                     const MpsConstants& c, double threshold) {
  const double limit = threshold * c.N0;
  for (std::size_t i = 0; i < p.numOwned; ++i)
    p.surface[i] = hasPressure(p.kind[i]) && neighbourCount[i] < limit ? 1 : 0;
}

void viscousAcceleration(const Particles& p, const NeighbourList& nl, const MpsConstants& c,
                         double viscosity, std::vector<Vec3>& acc) {
  acc.assign(p.numOwned, Vec3{});
  if (viscosity <= 0) return;
  const double coef = viscosity * 2.0 * c.dim / (c.lambda * c.n0);
  const double re2 = c.re * c.re;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    Vec3 lap;
    for (const std::uint32_t j : nl.of(i)) {
      const double r2 = norm2(p.position[j] - p.position[i]);
      if (r2 >= re2) continue;
      lap += (p.velocity[j] - p.velocity[i]) * weight(std::sqrt(r2), c.re);
    }
    acc[i] = lap * coef;
  }
}

double velocityDivergence(const Particles& p, const NeighbourList& nl, const MpsConstants& c, std::size_t i) {
  const double re2 = c.re * c.re;
  double div = 0;
  for (const std::uint32_t j : nl.of(i)) {
    if (!hasPressure(p.kind[j])) continue;
    const Vec3 rij = p.position[j] - p.position[i];
    const double r2 = norm2(rij);
    if (r2 >= re2) continue;
    div += dot(p.velocity[j] - p.velocity[i], rij) * weight(std::sqrt(r2), c.re) / r2;
  }
  return div * c.dim / c.n0;
}

namespace {

// The pressure gradient's sums over the neighbours in one pass: the smallest pressure Phat,
// sum r_ij P_j w / r^2 and sum r_ij w / r^2 (the gradient sum r_ij (P_j - Phat) w / r^2 is the
// first minus Phat times the second) and, for the corrected gradient, the moment matrix
// sum w / r^2 r_ij r_ij^T. Three passes over the same neighbours (the minimum, the gradient,
// the matrix) read every neighbour's position three times; this reads it once.
struct GradientSums {
  Vec3 pressure, unit;
  double pmin = 0;
  Eigen::Matrix3d moment;
};

template <bool kMoment>
GradientSums gradientSums(const Particles& p, const NeighbourList& nl, const MpsConstants& c, std::size_t i) {
  // Every neighbour counts here, dummies too (with the pressure extrapolated from the
  // wall): without them a particle next to a wall sees one layer of pressure on the wall
  // side and two on the fluid side, and is pushed into the wall.
  const double re2 = c.re * c.re;
  GradientSums s;
  if constexpr (kMoment) s.moment.setZero();
  double pmin = p.pressure[i];
  for (const std::uint32_t j : nl.of(i)) {
    const Vec3 rij = p.position[j] - p.position[i];
    const double r2 = norm2(rij);
    if (r2 >= re2 || r2 <= 0) continue;
    const double wr2 = weight(std::sqrt(r2), c.re) / r2;
    const Vec3 a = rij * wr2;
    s.pressure += a * p.pressure[j];
    s.unit += a;
    pmin = std::min(pmin, p.pressure[j]);
    if constexpr (kMoment) {
      const Eigen::Vector3d r(rij.x, rij.y, rij.z);
      s.moment.noalias() += wr2 * (r * r.transpose());
    }
  }
  // On the free surface the stencil is one-sided and the Phat term, (P_i - Phat) sum r w / r^2,
  // would push the particle out of the water whenever a neighbour's pressure is lower: the
  // surface particle uses its own pressure (with P = 0 there, as by default, nothing changes).
  s.pmin = p.surface[i] ? p.pressure[i] : pmin;
  return s;
}

Vec3 gradientOf(const GradientSums& s) { return s.pressure - s.unit * s.pmin; }

// Below this fraction of the lattice determinant the stencil is too one-sided to invert.
constexpr double kGradientCorrectionMinDet = 0.2;

// C_i = (sum w / r^2 r r^T)^-1, or the lattice's d/n0 where the stencil is too one-sided.
Eigen::Matrix3d invertMoment(Eigen::Matrix3d m, const MpsConstants& c) {
  const double lattice = c.n0 / c.dim;  // m on the lattice is lattice * I
  if (c.dim == 2) m(1, 1) = lattice;
  if (!(m.determinant() > kGradientCorrectionMinDet * lattice * lattice * lattice))
    return Eigen::Matrix3d::Identity() / lattice;
  return m.inverse();
}

}  // namespace

Vec3 pressureGradient(const Particles& p, const NeighbourList& nl, const MpsConstants& c, std::size_t i) {
  return gradientOf(gradientSums<false>(p, nl, c, i)) * (c.dim / c.n0);
}

void extrapolateDummyPressure(Particles& p, const NeighbourList& nl, const MpsConstants& c, const Vec3& rhoG) {
  const double re2 = c.re * c.re;
  const bool hydrostatic = norm2(rhoG) > 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Dummy) continue;
    double sum = 0, wsum = 0;
    for (const std::uint32_t j : nl.of(i)) {
      if (p.kind[j] != Kind::Wall) continue;
      const double r2 = norm2(p.position[j] - p.position[i]);
      if (r2 >= re2) continue;
      const double w = weight(std::sqrt(r2), c.re);
      sum += w * (hydrostatic ? p.pressure[j] + dot(rhoG, p.position[i] - p.position[j]) : p.pressure[j]);
      wsum += w;
    }
    p.pressure[i] = wsum > 0 ? sum / wsum : 0.0;
    if (hydrostatic) p.pressure[i] = std::max(0.0, p.pressure[i]);
  }
}

double pndWeight(const PpeParameters& pp) {
  if (!(pp.pndRelaxationTime > 0)) return pp.gamma;
  const double ratio = pp.dt / pp.pndRelaxationTime;
  return std::min(1.0, ratio * ratio);
}

void ppeRow(const Particles& p, const NeighbourList& nl, const MpsConstants& c,
            const PpeParameters& pp, std::size_t i, PpeRow& row) {
  row.columns.clear();
  row.values.clear();
  const double re2 = c.re * c.re;
  const double lapCoef = 2.0 * c.dim / (c.lambda * c.n0);
  double diag = pp.density * pp.compressibility / (pp.dt * pp.dt);
  const bool surfaceRow = pp.extrapolatedSurface && p.surface[i];
  Vec3 moment;  // sum_j w_ij r_ij, only a surface row needs it
  bool surfaceNeighbour = false;
  // The velocity divergence of the source shares this loop (same neighbours, same weights,
  // same order of summation as velocityDivergence()): one pass over the neighbours, not two.
  double divergenceSum = 0;
  // Dummy neighbours as Neumann ghosts, P_j - P_i = wallGhost.r_ij: a known term of the row.
  const bool ghosts = norm2(pp.wallGhost) > 0;
  double ghostSum = 0;
  for (const std::uint32_t j : nl.of(i)) {
    if (!hasPressure(p.kind[j])) {
      if (ghosts) {
        const Vec3 rij = p.position[j] - p.position[i];
        const double r2 = norm2(rij);
        if (r2 < re2) ghostSum += lapCoef * weight(std::sqrt(r2), c.re) * dot(pp.wallGhost, rij);
      }
      continue;
    }
    const Vec3 rij = p.position[j] - p.position[i];
    const double r2 = norm2(rij);
    if (r2 >= re2) continue;
    const double w = weight(std::sqrt(r2), c.re);
    const double a = lapCoef * w;
    diag += a;
    if (surfaceRow) moment += rij * w;
    else divergenceSum += dot(p.velocity[j] - p.velocity[i], rij) * w / r2;
    surfaceNeighbour = surfaceNeighbour || p.surface[j];
    if (p.ppeRow[j] >= 0) {
      row.columns.push_back(p.ppeRow[j]);
      row.values.push_back(-a);
    }
  }
  if (surfaceRow) {
    row.diagonal = diag + lapCoef * (2.0 / c.l0) * norm(moment);
    row.rhs = 0;
    return;
  }
  row.diagonal = diag;
  const double div = divergenceSum * c.dim / c.n0;
  const double pndError = (p.numberDensity[i] - c.densityN0) / c.densityN0;
  // With the zero on the water's surface, a row next to a surface particle has a kernel that
  // reaches past the water: its number density is low by truncation, not by expansion, and
  // the PND source would pull the surface layer down (docs/numerics.md, "The free-surface
  // pressure"). Such rows keep the divergence source only.
  const double gamma = pp.extrapolatedSurface && surfaceNeighbour ? 0.0 : pndWeight(pp);
  const double source = (1.0 - gamma) * pp.density / pp.dt * div -
                        gamma * pp.density / (pp.dt * pp.dt) * pndError;
  row.rhs = ghosts ? ghostSum - source : -source;  // the mean: bitwise the row without ghosts
}

Eigen::Matrix3d gradientCorrection(const Particles& p, const NeighbourList& nl, const MpsConstants& c,
                                   std::size_t i) {
  return invertMoment(gradientSums<true>(p, nl, c, i).moment, c);
}

void correctFluid(Particles& p, const NeighbourList& nl, const MpsConstants& c, double density, double dt,
                  bool corrected) {
  // Gradients first for all, then the update: the gradient must see the uncorrected state.
  static thread_local std::vector<Vec3> du;
  du.assign(p.numOwned, Vec3{});
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    Vec3 grad;
    if (corrected) {  // C_i sum r_ij (P_j - Phat) w / r^2, in place of d/n0
      const GradientSums s = gradientSums<true>(p, nl, c, i);
      const Vec3 raw = gradientOf(s);
      const Eigen::Vector3d g = invertMoment(s.moment, c) * Eigen::Vector3d(raw.x, raw.y, raw.z);
      grad = Vec3{g.x(), g.y(), g.z()};
    } else {
      grad = pressureGradient(p, nl, c, i);
    }
    du[i] = grad * (-dt / density);
  }
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    p.velocity[i] += du[i];
    p.position[i] += du[i] * dt;
  }
}

std::size_t collide(Particles& p, const NeighbourList& nl, double distance, double wallDistance,
                    double restitution, double dt) {
  static thread_local std::vector<Vec3> dv;
  dv.assign(p.numOwned, Vec3{});
  const double fluid2 = distance * distance, wall2 = wallDistance * wallDistance;
  std::size_t collisions = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    for (const std::uint32_t j : nl.of(i)) {
      const Vec3 rij = p.position[j] - p.position[i];
      const double r2 = norm2(rij);
      if (r2 >= (p.kind[j] == Kind::Fluid ? fluid2 : wall2) || r2 <= 0) continue;
      const double approach = dot(p.velocity[j] - p.velocity[i], rij);  // < 0: approaching
      if (approach >= 0) continue;
      // Equal masses share the impulse; walls and bodies act as infinite masses.
      const double share = p.kind[j] == Kind::Fluid ? 0.5 : 1.0;
      dv[i] += rij * ((1.0 + restitution) * share * approach / r2);
      ++collisions;
    }
  }
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    p.velocity[i] += dv[i];
    p.position[i] += dv[i] * dt;
  }
  return collisions;
}

double shiftParticles(Particles& p, const NeighbourList& nl, const MpsConstants& c, double coefficient,
                      double dt, double maxShift) {
  static thread_local std::vector<Vec3> shift;
  shift.assign(p.numOwned, Vec3{});
  const double re2 = c.re * c.re;
  double largest = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    Vec3 gradC;
    bool nearSurface = p.surface[i] != 0;
    for (const std::uint32_t j : nl.of(i)) {
      const Vec3 rij = p.position[j] - p.position[i];
      const double r2 = norm2(rij);
      if (r2 >= re2 || r2 <= 0) continue;
      gradC += rij * (weight(std::sqrt(r2), c.re) / r2);
      if (p.kind[j] == Kind::Fluid && p.surface[j]) nearSurface = true;
    }
    gradC = gradC * (c.dim / c.n0);
    Vec3 dr = gradC * (-coefficient * c.re * norm(p.velocity[i]) * dt);
    if (nearSurface) {
      const double g = norm(gradC);
      if (g <= 0) continue;
      const Vec3 n = gradC * (1.0 / g);
      dr -= n * dot(dr, n);
    }
    const double len = norm(dr);
    if (len > maxShift) dr = dr * (maxShift / len);
    shift[i] = dr;
    largest = std::max(largest, std::min(len, maxShift));
  }
  for (std::size_t i = 0; i < p.numOwned; ++i) p.position[i] += shift[i];
  return largest;
}

}  // namespace tsunagi

namespace tsunagi {

Vec3 pressureInteractionForce(const Particles& p, const NeighbourList& nl, const MpsConstants& c,
                              std::size_t i, double cn, std::span<const double> bodyLevel, bool faceCorrection) {
  const double re2 = c.re * c.re;
  const bool levels = !bodyLevel.empty() && p.kind[i] == Kind::Rigid;
  const double ownLevel = levels ? bodyLevel[p.group[i]] : 0.0;
  const double volume = c.dim == 2 ? c.l0 * c.l0 : c.l0 * c.l0 * c.l0;
  // present: the pair sum without the pressures (the face's geometry); ideal: the share the
  // lattice gives the other phase, minus the body's own share, s_i = -sum_{j in body} r_ij w / r^2
  // (a body keeps its lattice, and over a complete lattice sum_j r_ij w / r^2 = 0; zero inside).
  Vec3 sum, present, ideal;
  for (const std::uint32_t j : nl.of(i)) {
    if (!hasPressure(p.kind[j])) continue;
    const bool sameBody = p.kind[i] == Kind::Rigid && p.kind[j] == Kind::Rigid && p.group[j] == p.group[i];
    if (sameBody && !faceCorrection) continue;                           // internal pairs cancel
    if (p.kind[i] == Kind::Wall && p.kind[j] == Kind::Wall) continue;    // a paddle feels the fluid only
    const Vec3 rij = p.position[j] - p.position[i];
    const double r2 = norm2(rij);
    if (r2 >= re2) continue;
    const double w = weight(std::sqrt(r2), c.re);
    if (sameBody) {
      if (r2 > 0) ideal -= rij * (w / r2);
      continue;
    }
    const double level = levels && p.kind[j] == Kind::Rigid ? std::min(ownLevel, bodyLevel[p.group[j]]) : ownLevel;
    sum += rij * ((p.pressure[i] + p.pressure[j] - 2.0 * level) * w / r2);
    if (faceCorrection) present += rij * (w / r2);
  }
  double correction = 1.0;
  if (faceCorrection && p.kind[i] == Kind::Rigid) {
    const double idealNorm = norm(ideal);
    // A particle of a flat face holds 1.61 / l0 (2D), 2.38 / l0 (3D); a tenth of that is
    // a particle one row further in, whose few far neighbours say nothing about the density.
    if (idealNorm > 0.1 * c.dim / c.l0) {
      const double f = dot(present, ideal) / (idealNorm * idealNorm);  // 1 on the lattice
      if (f >= 0.8) correction = 1.0 / std::min(f, 1.2);
      else if (f > 0.5) correction = 1.0 + 0.25 * (f - 0.5) / 0.3;  // partly wet: back to eq. 15
    }
  }
  return sum * (-volume * c.dim * correction / (cn * c.n0));
}

Vec3 velocityChangeForce(const Particles& p, const NeighbourList& nl, const MpsConstants& c, std::size_t i) {
  const double volume = c.dim == 2 ? c.l0 * c.l0 : c.l0 * c.l0 * c.l0;
  return pressureGradient(p, nl, c, i) * (-volume);
}

ProbeSums pressureProbeSums(const Particles& p, const MpsConstants& c, const Vec3& x) {
  ProbeSums s;
  const double re2 = c.re * c.re;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (!hasPressure(p.kind[i])) continue;
    const double r2 = norm2(p.position[i] - x);
    if (r2 >= re2) continue;
    const double w = r2 > 0 ? weight(std::sqrt(r2), c.re) : weight(1e-3 * c.l0, c.re);
    s.weightedPressure += w * p.pressure[i];
    s.weight += w;
  }
  return s;
}

double gaugeColumnDepth(const Particles& p, const MpsConstants& c, const Vec3& line, double halfWidth,
                        double periodicWidthY) {
  const double w = halfWidth > 0 ? halfWidth : 2.0 * c.l0;  // along the flume (x)
  const double wy = 2.0 * c.l0;  // across, when not periodic
  const bool slab = c.dim == 3 && periodicWidthY > 0;
  const double volume = c.dim == 2 ? c.l0 * c.l0 : c.l0 * c.l0 * c.l0;
  double depth = 0;
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const double ax = 1.0 - std::fabs(p.position[i].x - line.x) / w;
    if (ax <= 0) continue;
    double weightXY = ax / w;
    if (slab) {
      weightXY /= periodicWidthY;  // uniform across a periodic slab: every y is the same flume
    } else if (c.dim == 3) {
      const double ay = 1.0 - std::fabs(p.position[i].y - line.y) / wy;
      if (ay <= 0) continue;
      weightXY *= ay / wy;
    }
    depth += volume * weightXY;
  }
  return depth;
}

double runupHeight(const Particles& p, const NeighbourList& nl, const MpsConstants& c, double from, int minNeighbours) {
  double best = -std::numeric_limits<double>::infinity();
  const double touch2 = 2.25 * c.l0 * c.l0, re2 = c.re * c.re;
  if (nl.numRows() < p.numOwned) return best;  // no lists built yet
  for (std::size_t i = 0; i < p.numOwned; ++i) {
    if (p.kind[i] != Kind::Fluid || p.position[i].x < from || !(p.position[i].z > best)) continue;
    int fluid = 0;
    bool bed = false;
    for (const std::uint32_t j : nl.of(i)) {
      const double r2 = norm2(p.position[j] - p.position[i]);
      if (p.kind[j] == Kind::Fluid && r2 < re2) ++fluid;
      else if (p.kind[j] == Kind::Wall && p.group[j] < 0 && r2 < touch2) bed = true;
    }
    if (bed && fluid >= minNeighbours) best = p.position[i].z;
  }
  return best;
}

}  // namespace tsunagi
